// SPDX-License-Identifier: MIT
// kit/figure.js: the note a demo page shows when it was opened from the figure index
// (web/figures.html): "Fig. 51: caption · All figures", under the top bar.
//
// The index links to PAGE.html?STATE&figure=N. kit/urlstate.js reads the key (so every page
// gets the note without code of its own) and calls clearFigureNote() when the page's state
// first differs from the one it was opened with. The caption comes from figures.json (the
// index's data, beside the pages); until it has loaded, or if it cannot, the note says
// "Fig. N" alone. Hook for the tests: document.body.dataset.figure = N while the note shows.

export const FIGURE_KEY = 'figure';
const NOTE_ID = 'figure-note';

// "51" -> 51; anything but a plain 1-3 digit number -> undefined.
export function parseFigure(s) {
  return /^\d{1,3}$/.test(s) ? Number(s) : undefined;
}

export function showFigureNote(n) {
  if (typeof document === 'undefined' || document.getElementById(NOTE_ID)) return;
  const note = document.createElement('div');
  note.id = NOTE_ID;
  note.className = 'figure-note';
  note.setAttribute('role', 'note');
  const label = document.createElement('span');
  label.className = 'figure-label';
  label.textContent = `Fig. ${n}`;
  const back = document.createElement('a');
  back.href = `figures.html#fig-${n}`;
  back.textContent = 'All figures';
  note.append(label, back);
  const topbar = document.querySelector('.topbar');
  if (topbar) topbar.after(note);
  else document.body.prepend(note);
  document.body.dataset.figure = String(n);
  fetch('figures.json')
    .then((r) => (r.ok ? r.json() : null))
    .then((data) => {
      const entry = data?.figures?.find((f) => f.n === n);
      if (entry && note.isConnected) label.textContent = `Fig. ${n}: ${entry.title}`;
    })
    .catch(() => { /* the number alone is still right */ });
}

export function clearFigureNote() {
  document.getElementById(NOTE_ID)?.remove();
  delete document.body.dataset.figure;
}
