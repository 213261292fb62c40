// SPDX-License-Identifier: MIT
// kit/page.js: the skeleton every demo page shares: state and URL, status line, undo,
// play clock, ready mark, disposal, test hooks, touch-aware hints.
//
// createPage({ schema, hook, name, delay }) -> page
//   page.state      the state read from the URL by the schema (kit/urlstate.js: malformed
//                   values fall back to the default, numbers outside their control's range
//                   are clamped; the address is rewritten and a one-line notice says so)
//   page.url        the debounced URL writer: page.url.write(state), page.url.flush(state)
//   page.status     the #status line (kit/status.js)
//   page.defaults() a fresh default state; page.resetState() puts it into page.state in place
//   page.undo({ capture, restore, into })  an undo stack (kit/undo.js) with Undo / Redo
//                   buttons appended to the element `into`; Ctrl/Cmd+Z, Ctrl+Shift+Z, Ctrl+Y
//   page.clock({ durationMs, button, now, render })  a looping play clock (kit/loop.js) and
//                   a frame loop that calls render(now) and keeps requesting frames while the
//                   clock plays; Space toggles it. Returns { clock, loop, play, pause, toggle }.
//   page.ready()    marks the page ready (body data-ready, window[hook]) after two frames,
//                   once: call it after the first complete render
//   page.onDispose(fn)  fn runs on pagehide, after the URL is flushed
//   page.expose(api) window[name] = api plus state (a copy), flushUrl() and urlReport
//   page.touch      true on a touch-first device (coarse pointer); body data-touch="1" then,
//                   and the kit's CSS shows .touch-only hints instead of .keys-only ones
//   page.hint(el, { keys, touch })  sets the hint's HTML for the device in use
import { readState, defaults, urlWriter } from './urlstate.js';
import { statusLine } from './status.js';
import { markReady } from './boot.js';
import { frameLoop, playClock, onSpace } from './loop.js';
import { undoStack, undoButtons } from './undo.js';

export const isTouchDevice = () =>
  typeof matchMedia === 'function' && (matchMedia('(pointer: coarse)').matches || matchMedia('(hover: none)').matches);

export function createPage({ schema, hook, name, delay = 250 }) {
  const state = readState(schema);
  const url = urlWriter(schema, delay);
  const status = statusLine(document.getElementById('status'));
  const disposers = [];
  const touch = isTouchDevice();
  if (touch) document.body.dataset.touch = '1';
  let readyAsked = false;

  window.addEventListener('pagehide', () => {
    url.flush(state);
    for (const fn of disposers) {
      try {
        fn();
      } catch {
        /* the page is going away: nothing to report to */
      }
    }
  });

  const page = {
    state,
    schema,
    url,
    status,
    touch,
    defaults: () => defaults(schema),
    resetState() {
      for (const k of Object.keys(state)) if (!(k in schema)) delete state[k];
      Object.assign(state, defaults(schema));
      url.flush(state);
    },
    undo({ capture, restore, into = null, limit = 100 }) {
      const buttons = undoButtons();
      if (into) into.append(buttons.el);
      return undoStack({ capture, restore, limit, undoButton: buttons.undo, redoButton: buttons.redo });
    },
    clock({ durationMs, button = null, now, render }) {
      const clock = playClock({ durationMs, button, ...(now ? { now } : {}) });
      const loop = frameLoop((t) => {
        render(t);
        if (clock.playing) loop.request();
      });
      const ctl = {
        clock,
        loop,
        play(phase = 0) {
          clock.play(phase);
          loop.request();
        },
        pause() {
          clock.pause();
          loop.request();
        },
        toggle(phase = 0) {
          if (clock.playing) ctl.pause();
          else ctl.play(phase);
        },
      };
      onSpace(() => ctl.toggle(0));
      return ctl;
    },
    ready() {
      if (readyAsked) return;
      readyAsked = true;
      requestAnimationFrame(() => requestAnimationFrame(() => markReady(hook)));
    },
    onDispose(fn) {
      disposers.push(fn);
    },
    expose(api) {
      Object.defineProperties(api, {
        state: { get: () => JSON.parse(JSON.stringify(state)), configurable: true },
        urlReport: { get: () => window.__urlReport, configurable: true },
      });
      if (!api.flushUrl) api.flushUrl = () => url.flush(state);
      window[name] = api;
      return api;
    },
    hint(el, { keys, touch: touchText }) {
      el.innerHTML = touch && touchText ? touchText : keys;
    },
  };
  return page;
}
