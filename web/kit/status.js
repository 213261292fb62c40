// SPDX-License-Identifier: MIT
// kit/status.js: one line that tells the user what is wrong, instead of the console.
//
// statusLine(el) -> { info(text), warn(text), error(errOrText, uiText?), clear(), text, kind }.
// error() shows a library RangeError/TypeError in the words of the page: uiText when the
// page gives one ("Key 2 needs at least 3 points"), else the library's message made readable
// (uiMessage: no function prefix, no C++ namespaces, camelCase names as words, indices
// counted from 1, long floats shortened); the library's own message sits under it in a
// "Details" line (and in el.dataset.message, for the tests). Anything else is shown as an
// unexpected error.

export function describeError(err) {
  if (err instanceof RangeError || err instanceof TypeError) return err.message;
  if (err instanceof Error) return `Unexpected error: ${err.message}`;
  return String(err);
}

const words = (name) => name.replace(/([a-z0-9])([A-Z])/g, '$1 $2').toLowerCase();

// "PolylineDeformer.deformed: newPolyline[1] turns back by 180.00000000000003 degrees" ->
// "New polyline 2 turns back by 180 degrees".
export function uiMessage(message) {
  let s = String(message);
  s = s.replace(/\b(?:inbetween|std)::/g, '');
  s = s.replace(/^(?:[A-Za-z_$][\w$]*(?:\.[A-Za-z_$][\w$]*)*(?:\(\))?:\s+)+/, '');  // "fn: ", "Class.method: "

  s = s.replace(/\b([a-z][\w$]*)\[(\d+)\]/g, (_, name, i) => `${name} ${Number(i) + 1}`);
  s = s.replace(/\b([a-z]+(?:[A-Z][a-z0-9]*)+)\b/g, (m) => words(m));
  s = s.replace(/-?\d+\.\d{5,}(?:e[-+]?\d+)?/gi, (m) => String(Number(Number(m).toPrecision(4))));
  return s ? s[0].toUpperCase() + s.slice(1) : s;
}

export function statusLine(el) {
  el.setAttribute('role', 'status');
  el.setAttribute('aria-live', 'polite');
  const set = (kind, text, detail = '') => {
    el.dataset.kind = kind;
    el.replaceChildren();
    if (text) {
      const line = document.createElement('span');
      line.className = 'status-text';
      line.textContent = text;
      el.append(line);
    }
    if (detail && detail !== text) {
      const more = document.createElement('details');
      more.className = 'status-details';
      const summary = document.createElement('summary');
      summary.textContent = 'Details';
      const code = document.createElement('code');
      code.textContent = detail;
      more.append(summary, code);
      el.append(more);
      el.dataset.message = detail;
    } else {
      delete el.dataset.message;
    }
    el.hidden = !text;
  };
  set('info', '');
  return {
    info: (text) => set('info', text),
    warn: (text) => set('warn', text),
    error: (err, uiText) => {
      if (typeof err === 'string') {
        set('error', uiText || err, uiText ? err : '');
        return;
      }
      const library = err instanceof RangeError || err instanceof TypeError;
      const message = describeError(err);
      set('error', uiText || (library ? uiMessage(message) : message), library || uiText ? message : '');
    },
    clear: () => set('info', ''),
    // The line as shown (without the details).
    get text() { return el.querySelector('.status-text')?.textContent ?? ''; },
    get kind() { return el.dataset.kind; },
  };
}
