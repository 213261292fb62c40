// SPDX-License-Identifier: MIT
// speed/main.js: the Speed demo (method text EQ 44-52, Figs. 40-49): wiring and start-up.
import { load } from 'inbetween';
import { boot } from '../kit/boot.js';
import { setupCanvas } from '../kit/canvas.js';
import { codePanel } from '../kit/code.js';
import { copyField } from '../kit/copy.js';
import { editor2d } from '../kit/editor2d.js';
import { onSpace } from '../kit/loop.js';
import { app, changed, clock, loop, page, state, status, url } from './app.js';
import { build, disposeAll } from './build.js';
import { keyLists, keysView, pathLists, scrubbable, selectHandle } from './editing.js';
import { code } from './code.js';
import { buildGallery } from './gallery.js';
import { applyPreset, buildControls, refreshControls, renderLegend, renderPanel, renderStatus, updateTimeUi } from './panel.js';
import { bezierHandles, drawKeys, drawPlot, keyRows, plotInfo } from './plots.js';
import { drawStage } from './stage.js';
import { layoutMini, previewGap, rebuildAnimations, renderExports, setPlaying, setTime, updatePreviews } from './time.js';

export function frame(now) {
  if (!app.ib) return;
  if (clock.playing) state.t = clock.phase(now);
  if (app.dirty) {
    app.dirty = false;
    build();
    renderPanel();
    renderStatus();
    renderExports();
    rebuildAnimations();
    app.keysCanvas?.drawNow();
  }
  app.stage.drawNow();
  for (const p of app.plots) p.drawNow();
  updatePreviews();
  updateTimeUi();
  if (clock.playing) loop.request();
  page.ready();
}

// ---- reset, copy, start ---------------------------------------------------------------------

export function reset() {
  setPlaying(false);
  page.resetState();
  app.handles?.select(null);
  app.keyHandles?.select(null);
  refreshControls();
  changed({ writeUrl: false });
}

export function wireCopy(buttonId, textareaId, feedbackId) {
  document.getElementById(buttonId).addEventListener('click', () => {
    copyField(document.getElementById(textareaId), document.getElementById(feedbackId));
  });
}

export async function main() {
  renderLegend();
  buildControls();
  wireButtons();
  const { canvas, keysCanvas } = setupCanvases();
  const booted = await boot({ status, load });
  if (!booted) return;
  app.ib = booted.ib;
  codePanel(() => code(state));
  setupUndo();
  setupHandles(canvas, keysCanvas);
  exposeForTests(canvas);
  page.onDispose(disposeAll);
  buildGallery(document.getElementById('gallery'), (entry) => {
    if (state.src === 'pins') state.src = 'editor';
    applyPreset(entry);
    document.getElementById('stage').scrollIntoView?.({ block: 'nearest', behavior: 'smooth' });
  });
  app.onFrame = frame;
  changed({ writeUrl: false });
}

// Reset, Play, the time slider, the Copy buttons and Space.
function wireButtons() {
  document.getElementById('reset').addEventListener('click', reset);
  document.getElementById('play').addEventListener('click', () => setPlaying(!clock.playing));
  const timeSlider = document.getElementById('time');
  timeSlider.addEventListener('input', () => {
    setPlaying(false);
    setTime(Number(timeSlider.value));
  });
  wireCopy('copy-linear', 'out-linear', 'copied-linear');
  wireCopy('copy-bezier', 'out-bezier', 'copied-bezier');
  wireCopy('copy-keyframes', 'out-keyframes', 'copied-keyframes');
  onSpace(() => setPlaying(!clock.playing));
}

// The path canvas, the s / v / a plots (scrubbable), the key editor and the mini previews.
function setupCanvases() {
  const canvas = document.getElementById('stage');
  app.stage = setupCanvas(canvas, drawStage);
  app.plots = ['s', 'v', 'a'].map((w) => {
    const c = document.getElementById(`plot-${w}`);
    scrubbable(c, w);
    return setupCanvas(c, drawPlot(w));
  });
  const keysCanvas = document.getElementById('keys');
  app.keysCanvas = setupCanvas(keysCanvas, drawKeys);
  const mini = document.getElementById('mini');
  new ResizeObserver(() => {
    layoutMini();
    if (app.ib) {
      rebuildAnimations();
      loop.request();
    }
  }).observe(mini);
  layoutMini();
  return { canvas, keysCanvas };
}

// Dragging the path's points or pins, and the keys of the key editor.
function setupHandles(canvas, keysCanvas) {
  const edited = () => changed();
  const flush = () => url.flush(state);
  app.handles = editor2d(canvas, {
    view: () => app.view,
    lists: pathLists(),
    onChange: edited,
    onSelect: selectHandle,
    onHover: () => loop.request(),
    onDragEnd: flush,
    undo: app.undo,
  });
  app.keyHandles = editor2d(keysCanvas, {
    view: keysView,
    lists: keyLists(),
    onChange: edited,
    onSelect: () => app.keysCanvas.redraw(),
    onDragEnd: flush,
    undo: app.undo,
    hitRadius: 16,
  });
}

// Undo / Redo: everything the user set but the time cursor.
function setupUndo() {
  app.undo = page.undo({
    capture: () => Object.fromEntries(Object.entries(state).filter(([k]) => k !== 't')),
    restore: (snap) => {
      Object.assign(state, snap);
      app.handles?.select(null);
      app.keyHandles?.select(null);
      refreshControls();
      changed();
    },
    into: document.getElementById('stage-tools'),
  });
}

// What the browser tests read and drive (page.expose).
function exposeForTests(canvas) {
  page.expose({
    get model() { return app.model; },
    get undoSize() { return app.undo.size; },
    get playing() { return clock.playing; },
    get t() { return state.t; },
    play: () => setPlaying(true),
    pause: () => setPlaying(false),
    setTime: (t) => setTime(t),
    liveInstances: () => app.ib.liveInstances(),
    // Page x (CSS pixels) of the cursor on each plot, and the dot on the path.
    cursorXs: () => ['s', 'v', 'a'].map((w) => {
      const r = document.getElementById(`plot-${w}`).getBoundingClientRect();
      return plotInfo[w] ? r.left + plotInfo[w].cursorX : null;
    }),
    dot: () => {
      if (!app.dotScreen) return null;
      const r = canvas.getBoundingClientRect();
      return [r.left + app.dotScreen[0], r.top + app.dotScreen[1]];
    },
    toScreen: (p) => app.view.toScreen(p),
    // CSS pixels inside the key editor canvas of key i.
    keyScreen: (i) => {
      const r = keyRows()[i];
      return r && app.keysInfo ? app.keysInfo.toScreen(r[0], r[1]) : null;
    },
    previewGap,
    // CSS pixels inside plot-s of cubic-bezier handle i (0, 1), or null.
    bezierScreen: (i) => {
      const bz = bezierHandles();
      return bz && plotInfo.s ? plotInfo.s.toScreen(bz[i][0], bz[i][1]) : null;
    },
    // Share of the plotted samples of a plot ('s', 'v', 'a') inside its plotting area.
    insidePlot: (which) => {
      const info = plotInfo[which];
      const p = app.model?.plots;
      if (!info || !p) return null;
      const ys = p[which];
      let inside = 0;
      for (let i = 0; i < ys.length; i++) {
        const [, y] = info.toScreen(p.ts[i], ys[i]);
        if (y >= info.area.top - 0.5 && y <= info.area.top + info.area.height + 0.5) inside++;
      }
      return inside / ys.length;
    },
    position: (t) => app.motion?.position(t) ?? null,
    ib: app.ib,
  });
}

main();
