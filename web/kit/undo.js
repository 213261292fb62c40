// SPDX-License-Identifier: MIT
// kit/undo.js: undo / redo of a page's edited data, by snapshots.
//
// undoStack({ capture, restore, limit, undoButton, redoButton }) -> { commit(), undo(),
//   redo(), reset(), canUndo, canRedo, size }
//   capture() -> a JSON-able snapshot of the edited data (not view settings); restore(s)
//   puts it back and redraws. commit() after an edit records the new snapshot when it
//   differs from the last one (a drag commits once, at its end; so does a slider drag: commits
//   while a slider is held are skipped, its change event commits). The buttons (optional) are
//   enabled while there is something to undo / redo. Ctrl+Z / Cmd+Z undo, Ctrl+Shift+Z,
//   Cmd+Shift+Z and Ctrl+Y redo, anywhere on the page but in text fields (which have their
//   own undo).
const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);

// A slider held by the pointer: its input events are one step, taken when it is let go.
let pressing = false;
if (typeof document !== 'undefined') {
  document.addEventListener('pointerdown', () => { pressing = true; }, true);
  for (const t of ['pointerup', 'pointercancel']) document.addEventListener(t, () => { pressing = false; }, true);
}
const slidingNow = () => pressing && !!document.activeElement?.matches?.('input[type="range"]');
const copy = (v) => JSON.parse(JSON.stringify(v));

export function undoStack({ capture, restore, limit = 100, undoButton = null, redoButton = null }) {
  let past = [copy(capture())];  // past[past.length - 1] is the current state
  let future = [];
  const sync = () => {
    if (undoButton) undoButton.disabled = past.length < 2;
    if (redoButton) redoButton.disabled = future.length === 0;
  };
  const stack = {
    commit() {
      if (slidingNow()) return false;
      const now = copy(capture());
      if (same(now, past[past.length - 1])) return false;
      past.push(now);
      if (past.length > limit + 1) past.shift();
      future = [];
      sync();
      return true;
    },
    undo() {
      if (past.length < 2) return false;
      future.push(past.pop());
      restore(copy(past[past.length - 1]));
      sync();
      return true;
    },
    redo() {
      if (!future.length) return false;
      const s = future.pop();
      past.push(s);
      restore(copy(s));
      sync();
      return true;
    },
    // Forget the history (the current state becomes its only entry).
    reset() {
      past = [copy(capture())];
      future = [];
      sync();
    },
    get canUndo() { return past.length > 1; },
    get canRedo() { return future.length > 0; },
    get size() { return past.length - 1; },
  };
  document.addEventListener('change', (ev) => {
    if (ev.target.matches?.('input[type="range"]')) setTimeout(() => stack.commit());
  });
  undoButton?.addEventListener('click', () => stack.undo());
  redoButton?.addEventListener('click', () => stack.redo());
  document.addEventListener('keydown', (ev) => {
    if (!(ev.ctrlKey || ev.metaKey) || ev.altKey) return;
    if (ev.target.closest?.('input[type="text"], input[type="number"], input:not([type]), textarea, [contenteditable="true"]')) return;
    const k = ev.key.toLowerCase();
    if (k === 'z' && !ev.shiftKey) {
      ev.preventDefault();
      stack.undo();
    } else if ((k === 'z' && ev.shiftKey) || (k === 'y' && ev.ctrlKey)) {
      ev.preventDefault();
      stack.redo();
    }
  });
  sync();
  return stack;
}

// Undo and Redo buttons (for a page's panel or stage): { el, undo, redo }.
export function undoButtons() {
  const el = document.createElement('div');
  el.className = 'row undo-row';
  const make = (label, key, cls) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = cls;
    b.textContent = label;
    b.title = `${label} (${key})`;
    b.disabled = true;
    return b;
  };
  const mac = typeof navigator !== 'undefined' && /Mac|iPhone|iPad/.test(navigator.platform || '');
  const undo = make('Undo', mac ? '⌘Z' : 'Ctrl+Z', 'undo');
  const redo = make('Redo', mac ? '⇧⌘Z' : 'Ctrl+Shift+Z', 'redo');
  el.append(undo, redo);
  return { el, undo, redo };
}
