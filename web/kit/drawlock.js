// SPDX-License-Identifier: MIT
// kit/drawlock.js: the Draw button of a page where a finger draws on a picture (Smoothing,
// Morph). Off (the default), a swipe over the picture scrolls the page; on, a finger draws.
// A mouse and a pen always draw, whatever the button says.
//
// drawLock(button, { target }) -> { on (read), set(on) }: the button toggles it on click and
// shows it (aria-pressed, the kit's primary style, "Drawing: on" / "Draw"); target, optional,
// gets the class 'drawing' while it is on.

export function drawLock(button, { target = null } = {}) {
  let on = false;
  const lock = {
    get on() { return on; },
    set(value) {
      on = Boolean(value);
      button.setAttribute('aria-pressed', String(on));
      button.classList.toggle('primary', on);
      button.textContent = on ? 'Drawing: on' : 'Draw';
      target?.classList.toggle('drawing', on);
    },
  };
  button.addEventListener('click', () => lock.set(!on));
  lock.set(false);
  return lock;
}
