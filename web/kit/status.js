// SPDX-License-Identifier: MIT
// kit/status.js: one line that tells the user what is wrong, instead of the console.
//
// statusLine(el) -> { info(text), warn(text), error(errOrText), clear(), text }.
// error() shows a library RangeError/TypeError by its message (the message names the
// function, the argument and the rule); anything else is shown as an unexpected error.

export function describeError(err) {
  if (err instanceof RangeError || err instanceof TypeError) return err.message;
  if (err instanceof Error) return `Unexpected error: ${err.message}`;
  return String(err);
}

export function statusLine(el) {
  el.setAttribute('role', 'status');
  el.setAttribute('aria-live', 'polite');
  const set = (kind, text) => {
    el.dataset.kind = kind;
    el.textContent = text;
    el.hidden = !text;
  };
  set('info', '');
  return {
    info: (text) => set('info', text),
    warn: (text) => set('warn', text),
    error: (err) => set('error', typeof err === 'string' ? err : describeError(err)),
    clear: () => set('info', ''),
    get text() { return el.textContent; },
    get kind() { return el.dataset.kind; },
  };
}
