// SPDX-License-Identifier: MIT
// kit/loop.js: the animation-frame scheduling and the looping play clock the pages share.
//
// frameLoop(render) -> { request(), pending }
//   Coalesces redraw requests: request() any number of times, render(now) runs once in the
//   next animation frame (now is its timestamp). render may call request() to keep running,
//   e.g. while a clock plays.
//
// playClock({ durationMs, now, button }) -> { playing, start, play(phase), pause(),
//   toggle(phase), seek(phase), phase(time) }
//   A clock that loops over durationMs() (read on every call, so the duration may change).
//   play(phase) starts it at phase (0..1); seek(phase) re-anchors a playing clock (after a
//   scrub or a new duration) and does nothing when paused; phase(time) is where the loop is
//   at `time` (a requestAnimationFrame timestamp, default now()), in [0, 1): a frame stamped
//   a little before play() or seek() reads as the phase they set, never an earlier one. now() is the
//   clock's time base (performance.now; the Speed page uses the document timeline so that its
//   CSS animations run in step, with `start`, the time of phase 0, as their startTime).
//   button: a Play/Pause button whose label and aria-label follow the clock.
//
// onSpace(fn): the Space key calls fn (the pages' play/pause key), except in form fields and
//   buttons (where Space types or clicks) and with Ctrl / Meta / Alt held.

export function frameLoop(render) {
  let pending = false;
  function run(now) {
    pending = false;
    render(now);
  }
  return {
    request() {
      if (pending) return;
      pending = true;
      requestAnimationFrame(run);
    },
    get pending() { return pending; },
  };
}

export function playClock({ durationMs, now = () => performance.now(), button = null }) {
  let playing = false;
  let start = 0;    // clock time at which phase 0 of the current loop began
  let anchored = 0; // clock time of the last play() or seek(): no phase reads before it
  const label = () => {
    if (!button) return;
    const text = playing ? 'Pause' : 'Play';
    button.textContent = text;
    button.setAttribute('aria-label', text);
  };
  const clock = {
    get playing() { return playing; },
    get start() { return start; },
    play(phase = 0) {
      playing = true;
      anchored = now();
      start = anchored - phase * durationMs();
      label();
    },
    pause() {
      playing = false;
      label();
    },
    toggle(phase = 0) {
      if (playing) clock.pause();
      else clock.play(phase);
    },
    seek(phase) {
      if (!playing) return;
      anchored = now();
      start = anchored - phase * durationMs();
    },
    phase(time = now()) {
      const d = durationMs();
      // A frame stamped before play() or seek() reads as the phase they set, never earlier.
      const elapsed = Math.max(time, anchored) - start;
      return (elapsed % d) / d;
    },
  };
  return clock;
}

export function onSpace(fn) {
  document.addEventListener('keydown', (ev) => {
    if (ev.key !== ' ' || ev.ctrlKey || ev.metaKey || ev.altKey) return;
    if (ev.target.closest?.('input, select, button, textarea')) return;
    ev.preventDefault();
    fn();
  });
}
