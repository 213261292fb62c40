// SPDX-License-Identifier: MIT
// figview/sequence.js: the figure view's Fig. 109 sequences, painted per pixel, and their morph.

export const SEQ_SIZE = 64; // pixels per frame (square)

// Frame f of n (f in [0, n - 1]) of each sequence, with its feature line. A: a ball moving
// left to right and bouncing at the middle frame (piecewise linear between the key frames, so
// the key-framed line follows it exactly); B: a bar turning through 90 degrees about the
// centre. Both are painted pixel by pixel (the images the library morphs).
function sequenceFrame(which, f, n) {
  const S = SEQ_SIZE;
  const data = new Uint8ClampedArray(4 * S * S);
  const u = f / (n - 1);
  let inside;
  let color;
  let line;
  if (which === 'a') {
    const cx = 14 + 36 * u;
    const cy = 18 + 28 * (1 - Math.abs(2 * u - 1));
    const r = 10.5; // half-integer sizes: no pixel centre falls on an edge
    inside = (x, y) => (x - cx) ** 2 + (y - cy) ** 2 <= r * r;
    color = [208, 118, 58];
    line = [[cx - r, cy], [cx + r, cy]];
  } else {
    const angle = (Math.PI / 2) * u;
    const [ux, uy] = [Math.cos(angle), Math.sin(angle)];
    const half = [20.5, 6.5];
    inside = (x, y) => {
      const dx = x - S / 2;
      const dy = y - S / 2;
      return Math.abs(dx * ux + dy * uy) <= half[0] && Math.abs(-dx * uy + dy * ux) <= half[1];
    };
    color = [63, 111, 193];
    line = [[S / 2 - half[0] * ux, S / 2 - half[0] * uy], [S / 2 + half[0] * ux, S / 2 + half[0] * uy]];
  }
  for (let y = 0; y < S; y++)
    for (let x = 0; x < S; x++) {
      const c = inside(x, y) ? color : [246, 244, 238];
      data.set([c[0], c[1], c[2], 255], 4 * (y * S + x));
    }
  return { image: { width: S, height: S, data }, line };
}

// The Fig. 109 view's model: the two sequences of n frames, their morph by ib.sequenceMorph
// with the feature lines key-framed at the first, middle and last frames, and the lines per frame.
export function buildSequence(ib, n) {
  const a = [];
  const b = [];
  for (let f = 0; f < n; f++) {
    a.push(sequenceFrame('a', f, n));
    b.push(sequenceFrame('b', f, n));
  }
  const keyFrames = [0, (n - 1) / 2, n - 1].filter((f, i, all) => Number.isInteger(f) && all.indexOf(f) === i);
  const lineKeys = keyFrames.map((f) => ({ frame: f, lines: [[a[f].line, b[f].line]] }));
  const seq = ib.sequenceMorph(a.map((x) => x.image), b.map((x) => x.image), lineKeys, { interpolation: 'centerAngleLength' });
  try {
    const frames = [];
    const lines = [];
    for (let f = 0; f < n; f++) {
      frames.push(seq.frame(f));
      const pair = seq.linesAt(f)[0];
      const t = f / (n - 1);
      lines.push({ a: pair.a, b: pair.b, m: ib.interpolateLines([[pair.a, pair.b]], t, { interpolation: 'centerAngleLength' })[0] });
    }
    // The ends of the morphed row are the sequences' own ends (t = 0 and t = 1).
    const maxDiff = (p, q) => p.reduce((m, v, k) => Math.max(m, Math.abs(v - q[k])), 0);
    return {
      view: 'sequence', n, keyFrames, a: a.map((x) => x.image), b: b.map((x) => x.image), frames, lines,
      firstGap: maxDiff(frames[0].data, a[0].image.data), lastGap: maxDiff(frames[n - 1].data, b[n - 1].image.data),
    };
  } finally {
    seq.dispose();
  }
}
