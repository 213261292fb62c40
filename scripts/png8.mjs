// SPDX-License-Identifier: MIT
// scripts/png8.mjs: a small palette PNG encoder for the figure thumbnails (no dependencies).
//
// encodePng8(rgba, width, height) -> Buffer: an 8-bit indexed PNG of an opaque RGBA image
// (alpha is ignored). The palette is the 256 most frequent colours at 5 bits per channel
// (popularity quantization: the thumbnails are line drawings on a flat background, where a
// few colours cover almost every pixel); each pixel takes the nearest palette colour. Rows
// are filtered with "none" or "up", whichever leaves the smaller sum, then deflated.
import { deflateSync } from 'node:zlib';

const CRC_TABLE = (() => {
  const t = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    t[n] = c >>> 0;
  }
  return t;
})();

function crc32(bytes) {
  let c = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) c = CRC_TABLE[(c ^ bytes[i]) & 0xff] ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

function chunk(type, data) {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'ascii');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
  return Buffer.concat([head, data, crc]);
}

const key15 = (r, g, b) => ((r >> 3) << 10) | ((g >> 3) << 5) | (b >> 3);

export function palette(rgba, size = 256) {
  const counts = new Map();
  for (let i = 0; i < rgba.length; i += 4) {
    const k = key15(rgba[i], rgba[i + 1], rgba[i + 2]);
    counts.set(k, (counts.get(k) || 0) + 1);
  }
  return [...counts.entries()].sort((a, b) => b[1] - a[1]).slice(0, size).map(([k]) => [
    ((k >> 10) & 31) * 8 + 4, ((k >> 5) & 31) * 8 + 4, (k & 31) * 8 + 4,
  ]);
}

export function encodePng8(rgba, width, height) {
  if (rgba.length !== 4 * width * height) throw new RangeError(`encodePng8: rgba must hold 4 * ${width} * ${height} bytes, got ${rgba.length}`);
  const colours = palette(rgba);
  const nearest = new Map(); // 15-bit key -> palette index
  const indexOf = (r, g, b) => {
    const k = key15(r, g, b);
    let idx = nearest.get(k);
    if (idx === undefined) {
      let best = Infinity;
      colours.forEach(([pr, pg, pb], j) => {
        const d = (pr - r) ** 2 + (pg - g) ** 2 + (pb - b) ** 2;
        if (d < best) { best = d; idx = j; }
      });
      nearest.set(k, idx);
    }
    return idx;
  };
  const stride = width + 1;
  const raw = Buffer.alloc(stride * height);
  let prev = new Uint8Array(width);
  for (let y = 0; y < height; y++) {
    const row = new Uint8Array(width);
    for (let x = 0; x < width; x++) {
      const i = 4 * (y * width + x);
      row[x] = indexOf(rgba[i], rgba[i + 1], rgba[i + 2]);
    }
    let sumNone = 0;
    let sumUp = 0;
    for (let x = 0; x < width; x++) {
      sumNone += row[x];
      sumUp += (row[x] - prev[x]) & 0xff;
    }
    const up = sumUp < sumNone;
    raw[y * stride] = up ? 2 : 0;
    for (let x = 0; x < width; x++) raw[y * stride + 1 + x] = up ? (row[x] - prev[x]) & 0xff : row[x];
    prev = row;
  }
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(width, 0);
  ihdr.writeUInt32BE(height, 4);
  ihdr[8] = 8; // bit depth
  ihdr[9] = 3; // indexed colour
  return Buffer.concat([
    Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]),
    chunk('IHDR', ihdr),
    chunk('PLTE', Buffer.from(colours.flat())),
    chunk('IDAT', deflateSync(raw, { level: 9 })),
    chunk('IEND', Buffer.alloc(0)),
  ]);
}
