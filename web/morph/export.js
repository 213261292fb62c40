// SPDX-License-Identifier: MIT
// morph/export.js: the Morph page's downloads: a file from a Blob, and a WebM of the result
// canvas recorded with MediaRecorder while t runs from 0 to 1.

/** Saves blob as a file called name (an <a download> clicked). */
export function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(a.href), 5000);
}

/** The WebM types this browser can record, best first (none: an empty list). */
export const webmType = () => (typeof MediaRecorder === 'function'
  ? ['video/webm;codecs=vp9', 'video/webm;codecs=vp8', 'video/webm'].find((t) => MediaRecorder.isTypeSupported(t)) : undefined);

/**
 * Records canvas while drawAt(u) draws t = u for u from 0 to 1 over `seconds`; drawAt returns a
 * promise when the frame is drawn later (a worker's), and the next frame waits for it.
 * onProgress(u) after each frame. Resolves to { type, blob, bytes }.
 */
export async function recordWebm(canvas, seconds, drawAt, onProgress) {
  const type = webmType();
  const rec = new MediaRecorder(canvas.captureStream(30), { mimeType: type });
  const chunks = [];
  rec.ondataavailable = (e) => e.data.size && chunks.push(e.data);
  const done = new Promise((r) => { rec.onstop = r; });
  rec.start();
  const t0 = performance.now(), dur = seconds * 1000;
  await new Promise((resolve) => {
    const step = () => {
      const u = Math.min(1, (performance.now() - t0) / dur);
      Promise.resolve(drawAt(u)).then(() => {
        onProgress(u);
        if (u < 1) requestAnimationFrame(step);
        else resolve();
      });
    };
    requestAnimationFrame(step);
  });
  rec.stop();
  await done;
  return { type, blob: new Blob(chunks, { type: 'video/webm' }), bytes: chunks.reduce((s, c) => s + c.size, 0) };
}
