// SPDX-License-Identifier: MIT
// kit/urlnotice.js: the one-line notice a page shows when its link had parts it could not use.
//
// showUrlNotice({ clamped: [{ key, given, used }], rejected: [{ key, given }], unknown: [key] })
// puts "This link had values the page cannot show: n=80 is now 60, size=abc is not an option;
// the address shows what is used." under the top bar (after the figure note, if any), with a
// button that closes it. Hook for the tests: document.body.dataset.urlNotice = 'shown'.
const NOTE_ID = 'url-notice';
const MAX_SHOWN = 4;  // the line names the first few parts and counts the rest

const short = (s) => (s.length > 16 ? `${s.slice(0, 15)}…` : s);

export function urlNoticeText({ clamped = [], rejected = [], unknown = [] }) {
  const parts = [
    ...clamped.map((c) => `${c.key}=${short(c.given)} is now ${c.used}`),
    ...rejected.map((r) => `${r.key}=${short(String(r.given ?? ''))} is not valid (default used)`),
    ...unknown.map((k) => `${short(k)} is not a setting of this page`),
  ];
  if (!parts.length) return '';
  const shown = parts.slice(0, MAX_SHOWN).join('; ');
  const more = parts.length > MAX_SHOWN ? ` and ${parts.length - MAX_SHOWN} more` : '';
  return `This link had parts the page cannot use: ${shown}${more}. The address now shows the state in use.`;
}

export function showUrlNotice(report) {
  if (typeof document === 'undefined') return;
  const text = urlNoticeText(report);
  if (!text) return;
  document.getElementById(NOTE_ID)?.remove();
  const note = document.createElement('div');
  note.id = NOTE_ID;
  note.className = 'url-notice';
  note.setAttribute('role', 'status');
  const label = document.createElement('span');
  label.className = 'url-notice-text';
  label.textContent = text;
  const close = document.createElement('button');
  close.type = 'button';
  close.className = 'url-notice-close';
  close.textContent = 'OK';
  close.setAttribute('aria-label', 'Close this notice');
  close.addEventListener('click', () => {
    note.remove();
    delete document.body.dataset.urlNotice;
  });
  note.append(label, close);
  const anchor = document.getElementById('figure-note') || document.querySelector('.topbar');
  if (anchor) anchor.after(note);
  else document.body.prepend(note);
  document.body.dataset.urlNotice = 'shown';
}
