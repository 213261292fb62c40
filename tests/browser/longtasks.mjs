// SPDX-License-Identifier: MIT
// tests/browser/longtasks.mjs: watches a page's long tasks and long animation frames (not a
// test file itself; used by longtasks.test.mjs and scripts/longtasks.mjs).
//
// WATCH (an init script, runs before the page's own scripts) records every 'longtask' entry
// and every 'long-animation-frame' (LoAF) entry with its attribution. Chromium's LoAF entry
// splits a frame's time into
//   scripts   the entry points that ran over 5 ms (event handlers, timers, promise
//             callbacks, animation-frame callbacks), each with its source file and function:
//             this is our JavaScript, and the WebGL calls it makes (three.js's render), and
//             the library's WebAssembly it calls
//   render    from renderStart to the frame's end: the animation-frame callbacks (also
//             listed as scripts), then style, layout, paint and the commit to the compositor
// so a long frame whose time is neither in a script nor in style / layout is the browser's
// own work (on a machine without a GPU, the wait for SwiftShader to raster the canvases).
//
// summary(entries, from) -> one row per long animation frame since `from` (ms, page clock):
//   { start, duration, scripts: ms in script entry points, longestScript: { ms, where },
//     styleLayout: ms from styleAndLayoutStart to the end, other: the rest }.
export const WATCH = `(() => {
  const w = window.__longWatch = { tasks: [], frames: [] };
  const name = (s) => {
    const file = (s.sourceURL || '').replace(/^.*\\//, '').replace(/\\?.*$/, '');
    return [s.invokerType, s.invoker, file && (file + (s.sourceFunctionName ? ':' + s.sourceFunctionName : ''))].filter(Boolean).join(' ');
  };
  try {
    new PerformanceObserver((l) => { for (const e of l.getEntries()) w.tasks.push([e.startTime, e.duration]); })
      .observe({ type: 'longtask', buffered: true });
    new PerformanceObserver((l) => {
      for (const e of l.getEntries()) {
        w.frames.push({
          start: e.startTime, duration: e.duration, blocking: e.blockingDuration,
          renderStart: e.renderStart, styleAndLayoutStart: e.styleAndLayoutStart,
          scripts: e.scripts.map((s) => ({ ms: s.duration, start: s.startTime, where: name(s), layout: s.forcedStyleAndLayoutDuration })),
        });
      }
    }).observe({ type: 'long-animation-frame', buffered: true });
  } catch (e) { w.error = String(e); }
})();`;

// The page clock now, and the watch's lists from then on.
export const mark = (page) => page.evaluate(() => performance.now());
export const entries = (page, from) => page.evaluate((t0) => {
  const w = window.__longWatch;
  return { error: w.error, tasks: w.tasks.filter(([s]) => s >= t0), frames: w.frames.filter((f) => f.start >= t0) };
}, from);

export function summary(frames) {
  return frames.map((f) => {
    const end = f.start + f.duration;
    const scripts = f.scripts.reduce((a, s) => a + s.ms, 0);
    const longest = f.scripts.reduce((a, s) => (s.ms > a.ms ? s : a), { ms: 0, where: '' });
    const styleLayout = f.styleAndLayoutStart > 0 ? end - f.styleAndLayoutStart : 0;
    return {
      start: f.start, duration: f.duration, scripts, longestScript: { ms: longest.ms, where: longest.where },
      styleLayout, other: Math.max(0, f.duration - scripts - styleLayout),
    };
  });
}

const r0 = (x) => Math.round(x);
// One line: the longest task, and the longest frame with its parts.
// The part of each long task after its animation frame's end (the commit to the compositor,
// where a software compositor reads a WebGL canvas back and waits for it to be drawn): ms.
export function afterFrame(got) {
  return got.tasks.map(([s, d]) => {
    // A frame's rendering runs in the task that starts at its renderStart (the frame itself
    // may begin earlier, with an input or timer task).
    const f = got.frames.find((g) => g.renderStart >= s - 1 && g.renderStart <= s + d);
    return f ? Math.max(0, s + d - (f.start + f.duration)) : null;
  });
}
export function describe(name, got) {
  const rows = summary(got.frames);
  const after = afterFrame(got).filter((x) => x !== null);
  const noFrame = afterFrame(got).filter((x) => x === null).length;
  const longestTask = Math.max(0, ...got.tasks.map(([, d]) => d));
  const worst = rows.reduce((a, r) => (r.duration > (a?.duration ?? -1) ? r : a), null);
  const worstScript = rows.reduce((a, r) => (r.longestScript.ms > (a?.longestScript.ms ?? -1) ? r : a), null);
  const part = (r) => (r ? `${r0(r.duration)} ms (scripts ${r0(r.scripts)}, style/layout/paint ${r0(r.styleLayout)}, other ${r0(r.other)})` : '-');
  return `${name}: ${got.tasks.length} long tasks, longest ${r0(longestTask)} ms; ${rows.length} long frames, longest ${part(worst)}; ` +
    `longest script ${worstScript ? `${r0(worstScript.longestScript.ms)} ms ${worstScript.longestScript.where}` : '-'}; ` +
    `long tasks without a long frame ${noFrame}, after-frame part max ${r0(Math.max(0, ...after))} ms`;
}

// The script entry points that ran longer than limit ms (each one runs in one task: an event
// handler with the promise callbacks it resolves, a timer, an animation-frame callback):
// [{ ms, where }], longest first.
export function longScripts(got, limit) {
  return got.frames.flatMap((f) => f.scripts).filter((s) => s.ms > limit)
    .sort((a, b) => b.ms - a.ms).map((s) => ({ ms: Math.round(s.ms), where: s.where }));
}

// ---- the main thread's CPU time per task, from Chromium's trace --------------------------
//
// A task's wall time on a machine with more runnable threads than cores measures the load as
// much as the task (at a load average of 14 on 2 cores a 20 ms frame takes 140 ms), and it
// includes the time the thread waits for the GPU process. The trace gives each task's thread
// time as well (tdur): what the page's thread computed in it, which is what our code decides.

// startTrace(page) -> stop(): starts a trace of the page's browser; stop() ends it and resolves
// to its events.
export async function startTrace(page) {
  const client = await page.context().newCDPSession(page);
  await client.send('Tracing.start', {
    transferMode: 'ReturnAsStream',
    traceConfig: { includedCategories: ['toplevel', 'devtools.timeline'], recordMode: 'recordAsMuchAsPossible' },
  });
  return async () => {
    const complete = new Promise((resolve) => client.once('Tracing.tracingComplete', resolve));
    await client.send('Tracing.end');
    const { stream } = await complete;
    const parts = [];
    for (;;) {
      const r = await client.send('IO.read', { handle: stream, size: 1 << 22 });
      parts.push(r.base64Encoded ? Buffer.from(r.data, 'base64').toString() : r.data);
      if (r.eof) break;
    }
    await client.send('IO.close', { handle: stream });
    await client.detach();
    const text = parts.join('');
    const json = JSON.parse(text);
    return Array.isArray(json) ? json : json.traceEvents;
  };
}

// The page's tasks from a trace: [{ start, wall, cpu (ms), what: the script entry points,
// events and lifecycle steps in it, by their CPU time (nested ones count in each) }] on the
// renderer main thread that ran scripts from origin (the page's own process), start in ms of
// the trace clock.
export function tasksOf(events, origin) {
  const names = new Map();
  for (const e of events) if (e.ph === 'M' && e.name === 'thread_name') names.set(`${e.pid}:${e.tid}`, e.args.name);
  const byThread = new Map();
  for (const e of events) {
    const key = `${e.pid}:${e.tid}`;
    if (names.get(key) !== 'CrRendererMain' || e.ph !== 'X') continue;
    if (!byThread.has(key)) byThread.set(key, { events: [], ours: 0, cpu: 0 });
    const t = byThread.get(key);
    t.events.push(e);
    if (String(e.args?.data?.url ?? '').startsWith(origin)) t.ours++;
    if (e.name === 'ThreadControllerImpl::RunTask') t.cpu += e.tdur ?? e.dur;
  }
  // The page's process: the one that ran our scripts, else (a page idle but for an inline
  // script) the busiest renderer.
  const main = [...byThread.values()].sort((a, b) => (b.ours > 0) - (a.ours > 0) || b.cpu - a.cpu)[0];
  if (!main) return [];
  const evs = main.events.sort((a, b) => a.ts - b.ts);
  const tasks = evs.filter((e) => e.name === 'ThreadControllerImpl::RunTask');
  const label = (e) => {
    const d = e.args?.data ?? {};
    const file = String(d.url ?? '').replace(/^.*\//, '').replace(/\?.*$/, '');
    if (e.name === 'FunctionCall') return `${file}:${d.functionName || '(anonymous)'}`;
    if (e.name === 'EventDispatch') return `event ${d.type}`;
    if (e.name === 'TimerFire') return 'timer';
    if (e.name === 'FireAnimationFrame') return 'animation frame';
    return e.name;
  };
  const KINDS = new Set(['FunctionCall', 'EventDispatch', 'TimerFire', 'FireAnimationFrame', 'Layout', 'UpdateLayoutTree',
    'Paint', 'Commit', 'MajorGC', 'MinorGC', 'V8.GC_MARK_COMPACTOR', 'V8.GC_SCAVENGER', 'v8.compile', 'ParseHTML', 'EvaluateScript',
    'RunMicrotasks']);
  let j = 0;
  return tasks.map((t) => {
    const end = t.ts + t.dur;
    while (j < evs.length && evs[j].ts < t.ts) j++;
    const parts = new Map();
    for (let k = j; k < evs.length && evs[k].ts < end; k++) {
      const e = evs[k];
      if (!KINDS.has(e.name) || e === t) continue;
      const l = label(e);
      parts.set(l, (parts.get(l) ?? 0) + (e.tdur ?? e.dur) / 1000);
    }
    const what = [...parts].sort((a, b) => b[1] - a[1]).slice(0, 4).map(([l, ms]) => `${l} ${ms.toFixed(0)}`);
    return { start: t.ts / 1000, wall: t.dur / 1000, cpu: (t.tdur ?? t.dur) / 1000, what };
  });
}

// One line about the trace's tasks: the longest by wall time and by CPU time, with what ran.
export function describeCpu(tasks, limit) {
  const byWall = tasks.reduce((a, t) => (t.wall > (a?.wall ?? -1) ? t : a), null);
  const byCpu = tasks.reduce((a, t) => (t.cpu > (a?.cpu ?? -1) ? t : a), null);
  const f = (t) => (t ? `${Math.round(t.wall)} ms wall / ${Math.round(t.cpu)} ms CPU (${t.what.join(', ')})` : '-');
  return `tasks over ${limit} ms wall ${tasks.filter((t) => t.wall > limit).length}, longest ${f(byWall)}; ` +
    `over ${limit} ms CPU ${tasks.filter((t) => t.cpu > limit).length}, longest ${f(byCpu)}`;
}
