// SPDX-License-Identifier: MIT
// kit/served.js: a classic (non-module) script, so that it runs even from file://, where the
// pages' modules and the WebAssembly cannot load: it tells the visitor to serve the pages.
// It also marks a touch-first device (html data-touch="1") before the page is drawn.
(function () {
  // Touch-first devices get touch hints (.touch-only) instead of keyboard ones (.keys-only).
  if (window.matchMedia && (matchMedia('(pointer: coarse)').matches || matchMedia('(hover: none)').matches)) {
    document.documentElement.dataset.touch = '1';
  }
  if (location.protocol !== 'file:') return;
  function show() {
    var note = document.createElement('div');
    note.className = 'served-note';
    note.setAttribute('role', 'alert');
    var page = location.pathname.split('/').pop() || 'index.html';
    note.innerHTML = 'These pages must be served over http, not opened as files (a browser does not run ' +
      'their modules and WebAssembly from <code>file://</code>). In the repository run <code>npm start</code> ' +
      'and open <code>http://127.0.0.1:8080/web/' + page + '</code> (<code>PORT=9000 npm start</code> for another port).';
    document.body.prepend(note);
    document.body.dataset.ready = 'error';
  }
  if (document.body) show();
  else document.addEventListener('DOMContentLoaded', show);
})();
