// SPDX-License-Identifier: MIT
// morph/frametimes.js: the Morph page's frame times while playing: each frame's time (its
// maths, and with the pool the rows' way to and from the workers), the drawing of the result
// (putImageData), and the frames shown per second.
//
// frameTimes({ window }) -> { add(frameMs, drawMs), clear(), stats(), text() }
// stats(): { frameMs, drawMs (medians of the last `window` frames), fps (frames added in the
// last second), frames (how many are logged) }; text(): "frame 24.1 ms · draw 2.3 ms · 31 fps",
// or "" before two frames are logged.

const median = (xs) => {
  if (!xs.length) return NaN;
  const s = [...xs].sort((a, b) => a - b);
  return s[s.length >> 1];
};

export function frameTimes({ window: size = 30 } = {}) {
  let log = { frame: [], draw: [], shown: [] };
  const stats = () => {
    const now = performance.now();
    return { frameMs: median(log.frame), drawMs: median(log.draw), fps: log.shown.filter((t) => now - t <= 1000).length,
      frames: log.frame.length };
  };
  return {
    add(frameMs, drawMs) {
      const keep = (xs, v, n) => { xs.push(v); if (xs.length > n) xs.shift(); };
      keep(log.frame, frameMs, size);
      keep(log.draw, drawMs, size);
      keep(log.shown, performance.now(), 240);  // enough for one second at 240 fps
    },
    clear() { log = { frame: [], draw: [], shown: [] }; },
    stats,
    text() {
      if (log.frame.length < 2) return '';
      const f = stats();
      return `frame ${f.frameMs.toFixed(1)} ms · draw ${f.drawMs.toFixed(1)} ms · ${f.fps} fps`;
    },
  };
}
