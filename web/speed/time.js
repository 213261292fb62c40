// SPDX-License-Identifier: MIT
// speed/time.js: time: the cursor, play / pause, and the CSS-driven previews beside the library-driven ones.
import { describeError } from '../kit/status.js';
import { R3, WORLD } from '../kit/units.js';
import { app, clock, durationMs, loop, state, url } from './app.js';

export function setTime(t, { writeUrl = true } = {}) {
  state.t = Math.min(1, Math.max(0, t));
  if (clock.playing) clock.seek(state.t);
  else syncAnimations();
  if (writeUrl && !clock.playing) url.write(state);
  loop.request();
}

export function setPlaying(on) {
  if (on === clock.playing) return;
  if (on) {
    if (state.t >= 1) state.t = 0;
    clock.play(state.t);
  } else {
    clock.pause();
    state.t = R3(state.t);
    url.write(state);
  }
  syncAnimations();
  loop.request();
}

// The CSS-driven previews run on the document timeline from the same start time as the
// page's clock, so both show the same t; paused, they are held at t.
export function syncAnimations() {
  for (const a of app.anims) {
    if (clock.playing) {
      a.startTime = clock.start;
    } else {
      a.pause();
      a.currentTime = state.t * durationMs();
    }
  }
}

// ---- the CSS previews ------------------------------------------------------------------

export function trackWidth() {
  const track = document.querySelector('.track');
  return Math.max(0, track.clientWidth - 22);
}

export function rebuildAnimations() {
  for (const a of app.anims) a.cancel();
  app.anims = [];
  const ex = app.model?.exports;
  const puck = document.getElementById('puck-css');
  const obj = document.getElementById('obj-css');
  obj.style.offsetPath = '';
  if (!ex) return;
  const timing = { duration: durationMs(), iterations: Infinity, fill: 'both' };
  if (ex.linear) {
    const w = trackWidth();
    try {
      app.anims.push(puck.animate([{ transform: 'translateX(0px)' }, { transform: `translateX(${w}px)` }], { ...timing, easing: ex.linear.css }));
    } catch (err) {
      ex.errors.linear = `the browser refused this linear(): ${describeError(err)}`;
    }
  }
  if (ex.keyframes) {
    try {
      app.anims.push(obj.animate(ex.keyframes.keyframes, { ...timing, ...ex.keyframes.options }));
    } catch (err) {
      ex.errors.keyframes = `the browser refused these keyframes: ${describeError(err)}`;
    }
  }
  syncAnimations();
}

export function renderExports() {
  const ex = app.model?.exports;
  const lin = document.getElementById('out-linear');
  const bez = document.getElementById('out-bezier');
  const kf = document.getElementById('out-keyframes');
  const info = document.getElementById('linear-info');
  const copyBez = document.getElementById('copy-bezier');
  if (!ex) {
    lin.value = bez.value = kf.value = '';
    info.textContent = '';
    copyBez.disabled = true;
    return;
  }
  lin.value = ex.linear ? ex.linear.css : ex.errors.linear || '';
  info.textContent = ex.linear
    ? `${ex.linear.stops.length} stops, ${ex.linear.css.length} characters` +
      (ex.linear.digits ? ` (${ex.linear.digits} decimals; 6 digits: ${ex.linear.libraryChars})` : '') +
      `, max error ${ex.linear.maxError.toExponential(1)}`
    : '';
  bez.value = ex.bezier ?? (ex.errors.bezier || 'none: this ease is not a cubic Bézier (use linear())');
  copyBez.disabled = !ex.bezier;
  if (ex.keyframes) {
    const k = ex.keyframes;
    const frames = k.keyframes.map((f) => `  ${JSON.stringify(f)}`).join(',\n');
    const opts = JSON.stringify({ duration: durationMs(), iterations: Infinity, ...k.options });
    kf.value = (ex.errors.keyframes ? `// ${state.km} not possible (${ex.errors.keyframes}); transform instead\n` : '') +
      `element.animate([\n${frames}\n], ${opts});`;
  } else {
    kf.value = ex.errors.keyframes || '';
  }
  // The mini path of the preview.
  const svg = document.getElementById('mini-svg');
  const s = app.model.samples;
  let d = '';
  if (s) for (let i = 0; i < s.length / 2; i++) d += `${i ? 'L' : 'M'}${s[2 * i].toFixed(2)} ${s[2 * i + 1].toFixed(2)}`;
  svg.innerHTML = d ? `<path d="${d}" fill="none" stroke="#c9c5b9" stroke-width="0.8" vector-effect="non-scaling-stroke"/>` : '';
}

export function layoutMini() {
  const mini = document.getElementById('mini');
  const k = mini.clientWidth / (WORLD[2] - WORLD[0]);
  document.getElementById('mini-world').style.transform = `scale(${k})`;
}

export function updatePreviews() {
  const puck = document.getElementById('puck-lib');
  const obj = document.getElementById('obj-lib');
  const sync = document.getElementById('sync');
  if (!app.motion) {
    puck.style.transform = '';
    obj.style.transform = 'translate(-100px, -100px)';
    sync.textContent = '';
    return;
  }
  const t = state.t;
  const s = app.ease.at(t);
  puck.style.transform = `translateX(${(s * trackWidth()).toFixed(2)}px)`;
  const p = app.motion.position(t);
  obj.style.transform = `translate(${p[0].toFixed(3)}px, ${p[1].toFixed(3)}px)`;
  if (app.anims.length) {
    const gap = previewGap();
    sync.textContent = `CSS vs library now: ${gap.track.toFixed(1)} px on the track, ${gap.path.toFixed(1)} px on the path`;
  } else {
    sync.textContent = '';
  }
}

// How far apart the CSS-driven and the library-driven objects are right now (CSS pixels).
export function previewGap() {
  const centre = (id) => {
    const r = document.getElementById(id).getBoundingClientRect();
    return [r.left + r.width / 2, r.top + r.height / 2];
  };
  const g = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);
  // The two pucks run on two tracks one above the other: compare along the track only.
  return { track: Math.abs(centre('puck-css')[0] - centre('puck-lib')[0]), path: g(centre('obj-css'), centre('obj-lib')) };
}
