// SPDX-License-Identifier: MIT
// kit/offthread.js: a page's heavy builds run in a worker (the package's loadWorker), so the
// page keeps drawing while they run.
//
// - workerApi(loadWorker, options): the worker's API, started once, on first use.
// - latest(work, { drop }): a build function where the newest request wins. One build runs
//   at a time; a request made while one runs waits, and replaces any request already
//   waiting (that one never starts); a build that a newer request overtook while it ran is
//   dropped (drop(value): dispose what it made) and its caller gets `undefined`. `work`
//   gets (args..., stale), where stale() says whether a newer request exists: a build of
//   several steps checks it between steps and stops early (a worker call itself cannot be
//   interrupted). With keepOvertaken, an overtaken build's value is still returned (an
//   animation's frame: the newest finished one is shown, or frames asked for faster than
//   they are made would never be).
// - progress(status, label, { delayMs }): a status line that counts the seconds of a running
//   build ("label ... 1.2 s", or "label ... 3 of 8 · 1.2 s" with step(done, total)), shown
//   once the build has run delayMs (default 0).
// - track(promise): other worker requests a page makes (a frame's positions) count as busy too.
// - nextTask(): resolves in a task of its own (scheduler.yield(), or a MessageChannel
//   message), for putting a large result on screen in steps: the page can draw and answer
//   input between them, and no step makes one long task of the whole.
// - window.__offThreadIdle(): resolves when nothing tracked is running or waiting;
//   window.__offThreadLog: { start, end } times of the last 200 tracked requests (for tests).

const running = new Set();  // promises of builds in flight, on every page's latest()
const log = [];  // { start, end } (performance.now()) of the last 200 of them, for tests
let idleWaiters = [];

/** Counts `promise` as work in flight until it settles (see idle()); returns it. */
export function track(promise) {
  const entry = { start: performance.now(), end: null };
  log.push(entry);
  if (log.length > 200) log.shift();
  promise.finally(() => { entry.end = performance.now(); }).catch(() => {});
  running.add(promise);
  promise.finally(() => {
    running.delete(promise);
    if (running.size === 0) {
      for (const r of idleWaiters) r();
      idleWaiters = [];
    }
  }).catch(() => {});
  return promise;
}

/** Resolves in a new task (see the file comment). */
export function nextTask() {
  if (typeof scheduler !== 'undefined' && typeof scheduler.yield === 'function') return scheduler.yield();
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(null);
  });
}

/** Resolves when no build of any latest() is running or waiting. */
export function idle() {
  return running.size === 0 ? Promise.resolve() : new Promise((r) => idleWaiters.push(r));
}
window.__offThreadIdle = idle;
window.__offThreadLog = log;
Object.defineProperty(window, '__offThreadBusy', { get: () => running.size > 0, configurable: true });

/** The worker API of loadWorker(options), started on the first call and shared after it. */
export function workerApi(loadWorker, options) {
  let api = null;
  return () => (api ??= loadWorker(options));
}

/** See the file comment: the newest request wins; overtaken results go to drop(). */
export function latest(work, { drop = () => {}, keepOvertaken = false } = {}) {
  let newest = 0;
  let chain = Promise.resolve();
  return (...args) => {
    const id = ++newest;
    const stale = () => id !== newest;
    const job = chain.then(async () => {
      if (stale()) return undefined;  // overtaken before it started
      const value = await work(...args, stale);
      if (stale() && !keepOvertaken) {
        drop(value);
        return undefined;
      }
      return value;
    });
    chain = job.catch(() => {});
    return track(job);
  };
}

/**
 * A status line for a running build: show() starts counting, step(done, total) adds a count
 * of steps, hide() clears it (only if the line still shows this build's text). With delayMs,
 * the line appears only once the build has run that long (a quick build shows nothing).
 */
export function progress(status, label, { delayMs = 0 } = {}) {
  let timer = 0, t0 = 0, steps = '', shown = '';
  const render = () => {
    if (performance.now() - t0 < delayMs) return;
    shown = `${label} … ${steps}${((performance.now() - t0) / 1000).toFixed(1)} s`;
    status.info(shown);
  };
  return {
    show() {
      clearInterval(timer);
      t0 = performance.now();
      steps = '';
      render();
      timer = setInterval(render, 100);
    },
    step(done, total) {
      steps = `${done} of ${total} · `;
      render();
    },
    hide() {
      clearInterval(timer);
      timer = 0;
      if (shown && status.text === shown) status.clear();
      shown = '';
    },
  };
}
