// SPDX-License-Identifier: MIT
// speed/app.js: the page object, the shared mutable state, the play clock and the change entry point.
import { frameLoop, playClock } from '../kit/loop.js';
import { createPage } from '../kit/page.js';
import { SCHEMA } from './schema.js';

export const page = createPage({ schema: SCHEMA, hook: '__speedReady', name: '__speed' });
export const { state, url, status } = page;
if (state.k1 > state.k2) state.k2 = state.k1;
if (state.t1 > state.t2) state.t2 = state.t1;
if (state.jump === 'none' && state.n < 2) state.n = 2;

// Everything the modules share that changes: the library, the objects the last build made
// (all disposed in disposeAll()), what was drawn last (for pointer input) and the canvases.
export const app = {
  ib: null,
  curve: null,    // the path (editor curve or fitted curve)
  ease: null,     // the ease driving the motion
  userEase: null, // velocity keys as drawn (normalize 'none'), for comparison
  motion: null,
  fit: null,      // fitPositionTime result (its curve is \`curve\`)
  model: null,    // what the last build produced, for drawing
  view: null,     // the path canvas's world view
  anims: [],      // the CSS-driven preview animations
  dotScreen: null, // the object's dot on the path canvas (CSS pixels)
  keysInfo: null, // the key editor's last plot() result
  stage: null,
  plots: [],
  keysCanvas: null,
  handles: null,
  keyHandles: null,
  dirty: true,    // the state changed since the last build
  undo: null,
  plotDrag: false, // a cubic-bezier handle is being dragged on the s plot
  onFrame: () => {},
};
export const controls = [];

export const durationMs = () => state.dur * 1000;
// The clock runs on the document timeline, like the CSS previews (its start is theirs).
export const clock = playClock({
  durationMs, now: () => document.timeline.currentTime ?? performance.now(), button: document.getElementById('play'),
});
export const loop = frameLoop((now) => app.onFrame(now));

// Every edit: rebuild (structural) or redraw, write the URL, record an undo step unless a
// drag is still going on (a drag is one step, recorded at its end).
export function changed({ structural = true, writeUrl = true } = {}) {
  if (structural) app.dirty = true;
  if (writeUrl) url.write(state);
  if (!app.handles?.dragging && !app.keyHandles?.dragging && !app.plotDrag) app.undo?.commit();
  loop.request();
}
