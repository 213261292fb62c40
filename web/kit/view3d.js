// SPDX-License-Identifier: MIT
// kit/view3d.js: three.js (WebGL2) views for the 3D demos, sized and redrawn like
// kit/canvas.js, plus an orbit camera and an arcball (trackball) for pointer input.
//
// Pages import three.js through their import map ("three":
// "/node_modules/three/build/three.module.js", served by scripts/serve.mjs); nothing loads
// from the network.
//
// setupView3d(canvas, draw, { background }) -> { renderer, gl, width, height, dpr, frames,
//   redraw(), drawNow(), destroy() }
//   A WebGLRenderer on `canvas` (multisampled below 2 device pixels per CSS pixel, unless
//   the renderer is a software one: wantsAntialias()), its
//   drawing buffer kept at CSS size x pixelRatio() (devicePixelRatio, at most 2);
//   draw(renderer, { width, height, dpr }) renders one frame (CSS pixels).
//   Pages draw only when something changed (redraw() coalesces requests into one animation
//   frame); `frames` counts the frames drawn. The drawing buffer is preserved (so that
//   toDataURL reads the last frame) only when window.__inbetweenTest is true, as the browser
//   tests set it: preserving costs a copy per frame. Every view is listed in
//   window.__views3d, for the tests that count renders (render on change, idle pages).
//   renderViewport(renderer, scene, camera, { x, y, width, height }) draws into a rectangle
//   given in CSS pixels from the top left (scissored), for several views on one canvas.
//
// labelledViewport(label, cell) -> the part of cell (CSS pixels from the canvas's top left)
//   below its label: the label element (absolutely placed in the canvas's wrapper) is moved
//   to the cell's top left and kept within its width, and the view is drawn under it, so a
//   label never covers the picture, whatever its wrapped height (phones).
//
// orbitControl(canvas, { camera, target, distance, yaw, pitch, onChange, accept })
//   Pointer drag (mouse, pen, one finger) turns the camera about `target`, the wheel and a
//   two-finger pinch zoom. accept(ev) -> false leaves a press to someone else (e.g. a handle
//   under the pointer). Returns { yaw, pitch, distance, update(), set({...}), destroy() }.
//
// arcball(px, py, cx, cy, radius) -> [x, y, z]: Shoemake's arcball, the point on the unit
//   sphere under (px, py) for a ball centred at (cx, cy) (CSS pixels, y down); outside the
//   ball, the nearest point on its rim. arcballRotation(a, b) -> { axis, angle }: the
//   rotation taking sphere point a to b, in view coordinates (x right, y up, z towards the
//   viewer).
import * as THREE from 'three';

// The drawing buffer's pixels per CSS pixel: devicePixelRatio up to MAX_PIXEL_RATIO (a 3x
// phone screen draws 2.25 times fewer pixels, which it cannot tell apart at arm's length).
export const MAX_PIXEL_RATIO = 2;
export const pixelRatio = () => Math.min(MAX_PIXEL_RATIO, window.devicePixelRatio || 1);
// Multisampling only on screens of fewer than 2 device pixels per CSS pixel (on denser ones
// an edge's steps are too fine to see, and the samples would multiply the fill cost), and
// never in a software renderer (softwareRendering()): there the four samples cost four to
// five times the frame, and the page's thread waits for the frame when it is committed.
export const wantsAntialias = () => pixelRatio() < 2 && !softwareRendering();

// Renderers that shade every pixel on the CPU: Chromium's SwiftShader (a machine without a
// usable GPU, or one on the GPU block list), Mesa's llvmpipe / softpipe, Windows' Basic Render
// Driver, Apple's software renderer.
export const SOFTWARE_RENDERER = /swiftshader|llvmpipe|softpipe|basic render|software/i;
let software;
// softwareRendering() -> true when WebGL2 here is a software renderer, by the unmasked renderer
// name (WEBGL_debug_renderer_info) of a throwaway context, asked once per page; false when
// the browser does not say (failIfMajorPerformanceCaveat does not catch SwiftShader on ANGLE).
export function softwareRendering() {
  if (software === undefined) {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    software = Boolean(info && SOFTWARE_RENDERER.test(String(gl.getParameter(info.UNMASKED_RENDERER_WEBGL))));
    gl?.getExtension('WEBGL_lose_context')?.loseContext();
  }
  return software;
}

export function setupView3d(canvas, draw, { background = 0xfdfdfb } = {}) {
  const preserveDrawingBuffer = window.__inbetweenTest === true;
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: wantsAntialias(), preserveDrawingBuffer });
  renderer.setClearColor(background, 1);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  let width = 1;
  let height = 1;
  let dpr = 1;
  let pending = false;
  let frames = 0;

  function resize() {
    const rect = canvas.getBoundingClientRect();
    dpr = pixelRatio();
    width = Math.max(1, rect.width);
    height = Math.max(1, rect.height);
    renderer.setPixelRatio(dpr);
    const size = renderer.getSize(new THREE.Vector2());
    if (size.x !== width || size.y !== height) renderer.setSize(width, height, false);
  }

  function drawNow() {
    pending = false;
    renderer.setScissorTest(false);
    renderer.setViewport(0, 0, width, height);
    renderer.clear();
    draw(renderer, { width, height, dpr });
    frames++;
  }

  function redraw() {
    if (pending) return;
    pending = true;
    requestAnimationFrame(drawNow);
  }

  const observer = new ResizeObserver(() => {
    resize();
    redraw();
  });
  observer.observe(canvas);
  resize();

  const view = {
    canvas,
    renderer,
    gl: renderer.getContext(),
    get width() { return width; },
    get height() { return height; },
    get dpr() { return dpr; },
    get frames() { return frames; },
    redraw,
    drawNow() { resize(); drawNow(); },
    destroy() {
      observer.disconnect();
      renderer.dispose();
      const list = window.__views3d;
      if (list?.includes(view)) list.splice(list.indexOf(view), 1);
    },
  };
  (window.__views3d ??= []).push(view);
  return view;
}

// Draws scene with camera into a CSS-pixel rectangle measured from the canvas's top left.
export function renderViewport(renderer, scene, camera, { x, y, width, height }) {
  const full = renderer.getSize(new THREE.Vector2());
  const bottom = full.y - y - height;
  renderer.setViewport(x, bottom, width, height);
  renderer.setScissor(x, bottom, width, height);
  renderer.setScissorTest(true);
  if (camera.isPerspectiveCamera && camera.aspect !== width / height) {
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
  }
  renderer.render(scene, camera);
  renderer.setScissorTest(false);
}

export function labelledViewport(label, cell) {
  if (!label || label.hidden) return cell;
  const left = `${cell.x}px`;
  const top = `${cell.y}px`;
  const maxWidth = `${cell.width}px`;
  if (label.style.left !== left) label.style.left = left;
  if (label.style.top !== top) label.style.top = top;
  if (label.style.maxWidth !== maxWidth) label.style.maxWidth = maxWidth;
  const band = Math.min(cell.height / 2, label.offsetHeight);
  return { x: cell.x, y: cell.y + band, width: cell.width, height: cell.height - band };
}

export function orbitControl(canvas, options) {
  const {
    camera,
    target = new THREE.Vector3(),
    onChange = () => {},
    accept = () => true,
    minDistance = 0.5,
    maxDistance = 200,
    grabsTouch = () => false,
  } = options;
  const o = {
    yaw: options.yaw ?? 0.6,
    pitch: options.pitch ?? 0.45,
    distance: options.distance ?? 10,
    target,
  };
  const pointers = new Map(); // pointerId -> [x, y]
  let pinch = null;
  // Touch: a one-finger vertical swipe scrolls the page (pan-y); sideways it turns the view;
  // two fingers pinch to zoom and drag to tilt. A touch that starts on something the page
  // drags itself (grabsTouch(clientX, clientY) -> true, e.g. a control point) is kept from
  // scrolling.
  canvas.style.touchAction = 'pan-y';
  const touchStart = (ev) => {
    if (ev.touches.length === 1 && grabsTouch(ev.touches[0].clientX, ev.touches[0].clientY)) ev.preventDefault();
  };
  canvas.addEventListener('touchstart', touchStart, { passive: false });

  function update() {
    o.pitch = Math.max(-1.5, Math.min(1.5, o.pitch));
    o.distance = Math.max(minDistance, Math.min(maxDistance, o.distance));
    const c = Math.cos(o.pitch);
    camera.position.set(
      target.x + o.distance * c * Math.sin(o.yaw),
      target.y + o.distance * Math.sin(o.pitch),
      target.z + o.distance * c * Math.cos(o.yaw),
    );
    camera.up.set(0, 1, 0);
    camera.lookAt(target);
    camera.updateMatrixWorld();
  }

  const down = (ev) => {
    if (ev.button !== undefined && ev.button > 2) return;
    if (pointers.size === 0 && !accept(ev)) return;
    pointers.set(ev.pointerId, [ev.clientX, ev.clientY]);
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events may have no active pointer */
    }
    if (pointers.size === 2) {
      const [a, b] = [...pointers.values()];
      pinch = { d: Math.hypot(a[0] - b[0], a[1] - b[1]), distance: o.distance };
    }
    ev.preventDefault();
  };
  const move = (ev) => {
    const prev = pointers.get(ev.pointerId);
    if (!prev) return;
    const cur = [ev.clientX, ev.clientY];
    pointers.set(ev.pointerId, cur);
    if (pointers.size >= 2 && pinch) {
      const [a, b] = [...pointers.values()];
      const d = Math.hypot(a[0] - b[0], a[1] - b[1]);
      if (d > 1) o.distance = pinch.distance * (pinch.d / d);
      o.pitch += ((cur[1] - prev[1]) * 0.008) / 2;  // each finger moves the midpoint by half
    } else {
      o.yaw -= (cur[0] - prev[0]) * 0.008;
      o.pitch += (cur[1] - prev[1]) * 0.008;
    }
    update();
    onChange();
    ev.preventDefault();
  };
  const up = (ev) => {
    if (!pointers.delete(ev.pointerId)) return;
    if (pointers.size < 2) pinch = null;
  };
  const wheel = (ev) => {
    ev.preventDefault();
    o.distance *= Math.exp(ev.deltaY * 0.0012);
    update();
    onChange();
  };
  canvas.addEventListener('pointerdown', down);
  canvas.addEventListener('pointermove', move);
  canvas.addEventListener('pointerup', up);
  canvas.addEventListener('pointercancel', up);
  canvas.addEventListener('wheel', wheel, { passive: false });
  update();
  return Object.assign(o, {
    update,
    set(values) {
      Object.assign(o, values);
      update();
    },
    get dragging() { return pointers.size > 0; },
    destroy() {
      canvas.removeEventListener('touchstart', touchStart);
      canvas.removeEventListener('pointerdown', down);
      canvas.removeEventListener('pointermove', move);
      canvas.removeEventListener('pointerup', up);
      canvas.removeEventListener('pointercancel', up);
      canvas.removeEventListener('wheel', wheel);
    },
  });
}

export function arcball(px, py, cx, cy, radius) {
  let x = (px - cx) / radius;
  let y = -(py - cy) / radius;
  const r2 = x * x + y * y;
  if (r2 > 1) {
    const r = Math.sqrt(r2);
    x /= r;
    y /= r;
    return [x, y, 0];
  }
  return [x, y, Math.sqrt(1 - r2)];
}

export function arcballRotation(a, b) {
  const axis = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const len = Math.hypot(...axis);
  const d = Math.max(-1, Math.min(1, a[0] * b[0] + a[1] * b[1] + a[2] * b[2]));
  if (len < 1e-12) return { axis: [0, 0, 1], angle: 0 };
  return { axis: axis.map((v) => v / len), angle: Math.atan2(len, d) };
}

// Thin line helpers: a LineSegments / Line with per-vertex colours from flat arrays, whose
// buffers setLine(obj, positions, colors) rewrites in place (no new GPU buffer per frame).
export function makeLines(kind = 'segments', { width = 1, opacity = 1, vertexColors = true, color = 0xffffff } = {}) {
  const geom = new THREE.BufferGeometry();
  const mat = new THREE.LineBasicMaterial({
    vertexColors, color, linewidth: width, transparent: opacity < 1, opacity, depthWrite: opacity >= 1,
  });
  return kind === 'strip' ? new THREE.Line(geom, mat) : new THREE.LineSegments(geom, mat);
}

export function setLine(obj, positions, colors) {
  const g = obj.geometry;
  const count = positions.length / 3;
  writeAttribute(g, 'position', positions);
  if (colors) writeAttribute(g, 'color', colors);
  g.setDrawRange(0, count);
  g.computeBoundingSphere();
  obj.visible = positions.length >= 6;
}

// Copies values into the geometry's attribute in place (one upload of the used range), or
// gives it a new one with room to grow when it is too small; the draw range limits what is
// drawn, and the bounding sphere (which spans the whole buffer) stays conservative.
function writeAttribute(g, name, values) {
  let attr = g.getAttribute(name);
  if (!attr || attr.array.length < values.length) {
    const capacity = Math.max(6, 3 * 2 ** Math.ceil(Math.log2(Math.max(2, values.length / 3))));
    attr = new THREE.BufferAttribute(new Float32Array(capacity), 3);
    attr.setUsage(THREE.DynamicDrawUsage);
    g.setAttribute(name, attr);
  }
  attr.array.set(values);
  attr.clearUpdateRanges();
  attr.addUpdateRange(0, values.length);
  attr.needsUpdate = true;
}

// tube(points, radius, color, { segments, closed }): a thin tube through a dense polyline
// [[x, y, z], ...], for paths that must be thicker than WebGL's one-pixel lines: one ring of
// `segments` vertices per polyline point (the polyline is the path's resolution already),
// each ring turned along the path by parallel transport (no twist about the path; a closed
// path's leftover twist is spread evenly over its rings so the last meets the first). Built
// in one pass into typed arrays: a path of a thousand points costs well under a millisecond.
export function tube(points, radius, color, { segments = 6, closed = false } = {}) {
  const n = points.length;
  const geom = new THREE.BufferGeometry();
  const mesh = new THREE.Mesh(geom, new THREE.MeshLambertMaterial({ color }));
  if (n < 2) return mesh;
  const at = (i) => points[closed ? (i + n) % n : Math.max(0, Math.min(n - 1, i))];
  const tangents = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const a = at(i - 1), b = at(i + 1);
    let tx = b[0] - a[0], ty = b[1] - a[1], tz = b[2] - a[2];
    const l = Math.hypot(tx, ty, tz) || 1;
    tangents.set([tx / l, ty / l, tz / l], 3 * i);
  }
  // The first ring's normal: the world axis least along the first tangent, made perpendicular.
  const t0 = tangents.subarray(0, 3);
  const axis = [0, 1, 2].reduce((m, k) => (Math.abs(t0[k]) < Math.abs(t0[m]) ? k : m), 0);
  let nx = axis === 0 ? 1 : 0, ny = axis === 1 ? 1 : 0, nz = axis === 2 ? 1 : 0;
  const normals = new Float64Array(3 * n);
  for (let i = 0; i < n; i++) {
    const tx = tangents[3 * i], ty = tangents[3 * i + 1], tz = tangents[3 * i + 2];
    const d = nx * tx + ny * ty + nz * tz;
    nx -= d * tx; ny -= d * ty; nz -= d * tz;
    const l = Math.hypot(nx, ny, nz) || 1;
    nx /= l; ny /= l; nz /= l;
    normals[3 * i] = nx; normals[3 * i + 1] = ny; normals[3 * i + 2] = nz;
  }
  // Closed: the angle from the transported normal back to the first one, about the tangent.
  let twist = 0;
  if (closed) {
    const [ax, ay, az] = normals.subarray(0, 3), tx = t0[0], ty = t0[1], tz = t0[2];
    const bx = ty * az - tz * ay, by = tz * ax - tx * az, bz = tx * ay - ty * ax;
    twist = Math.atan2(nx * bx + ny * by + nz * bz, nx * ax + ny * ay + nz * az);
  }
  const position = new Float32Array(3 * n * segments);
  const normal = new Float32Array(3 * n * segments);
  for (let i = 0; i < n; i++) {
    const tx = tangents[3 * i], ty = tangents[3 * i + 1], tz = tangents[3 * i + 2];
    const ux = normals[3 * i], uy = normals[3 * i + 1], uz = normals[3 * i + 2];
    const vx = ty * uz - tz * uy, vy = tz * ux - tx * uz, vz = tx * uy - ty * ux;  // t x u
    const p = points[i];
    const turn = closed ? (-twist * i) / n : 0;
    for (let j = 0; j < segments; j++) {
      const angle = (2 * Math.PI * j) / segments + turn;
      const c = Math.cos(angle), s = Math.sin(angle);
      const dx = c * ux + s * vx, dy = c * uy + s * vy, dz = c * uz + s * vz;
      const o = 3 * (i * segments + j);
      normal[o] = dx; normal[o + 1] = dy; normal[o + 2] = dz;
      position[o] = p[0] + radius * dx; position[o + 1] = p[1] + radius * dy; position[o + 2] = p[2] + radius * dz;
    }
  }
  // Quads between consecutive rings, wound so that their front faces look outwards.
  const rings = closed ? n : n - 1;
  const index = new Uint32Array(6 * rings * segments);
  let k = 0;
  for (let i = 0; i < rings; i++) {
    const i1 = (i + 1) % n;
    for (let j = 0; j < segments; j++) {
      const j1 = (j + 1) % segments;
      const a = i * segments + j, b = i1 * segments + j, c = i1 * segments + j1, d = i * segments + j1;
      index[k++] = a; index[k++] = d; index[k++] = b;
      index[k++] = b; index[k++] = d; index[k++] = c;
    }
  }
  geom.setAttribute('position', new THREE.BufferAttribute(position, 3));
  geom.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
  geom.setIndex(new THREE.BufferAttribute(index, 1));
  geom.computeBoundingSphere();
  return mesh;
}

// Frees the geometry and material of obj and its children.
export function disposeObject(obj) {
  obj.traverse((o) => {
    o.geometry?.dispose();
    if (Array.isArray(o.material)) o.material.forEach((m) => m.dispose());
    else o.material?.dispose();
  });
}

// mergeParts([{ geometry, color }]) -> one BufferGeometry (non-indexed, position, normal,
// colour per vertex) of the parts as placed, for an object drawn in one call.
export function mergeParts(parts) {
  const flat = parts.map((p) => ({ g: p.geometry.index ? p.geometry.toNonIndexed() : p.geometry, color: new THREE.Color(p.color) }));
  const n = flat.reduce((sum, p) => sum + p.g.attributes.position.count, 0);
  const position = new Float32Array(3 * n);
  const normal = new Float32Array(3 * n);
  const color = new Float32Array(3 * n);
  let at = 0;
  for (const { g, color: c } of flat) {
    const count = g.attributes.position.count;
    position.set(g.attributes.position.array, 3 * at);
    normal.set(g.attributes.normal.array, 3 * at);
    for (let i = 0; i < count; i++) color.set([c.r, c.g, c.b], 3 * (at + i));
    at += count;
  }
  for (const p of parts) p.geometry.dispose();
  const out = new THREE.BufferGeometry();
  out.setAttribute('position', new THREE.BufferAttribute(position, 3));
  out.setAttribute('normal', new THREE.BufferAttribute(normal, 3));
  out.setAttribute('color', new THREE.BufferAttribute(color, 3));
  out.computeBoundingSphere();
  return out;
}

// bakeLambert(normals, albedo, { hemisphere, sun }) -> Float32Array of linear RGB per vertex:
// the diffuse light a MeshLambertMaterial (as a MeshStandardMaterial of metalness 0 and high
// roughness) reflects under a HemisphereLight and a DirectionalLight that do not move, for a
// MeshBasicMaterial with vertex colours. Static surfaces (terrain, ground) then cost no
// lighting per pixel, which is most of a frame in a software renderer. three.js's physical
// units: a light of intensity I gives albedo * I * max(0, n . l) / pi; the hemisphere light
// mixes ground and sky colours by (n . up + 1) / 2. albedo: one [r, g, b] (linear) or a flat
// array per vertex. hemisphere: { sky, ground, intensity }, sun: { direction: [x, y, z]
// towards the light, color, intensity } (colours as THREE.Color inputs, sRGB hex as three.js
// reads them).
export function bakeLambert(normals, albedo, { hemisphere, sun }) {
  const n = normals.length / 3;
  const out = new Float32Array(3 * n);
  const rgb = (c) => [c.r, c.g, c.b];
  const sky = rgb(new THREE.Color(hemisphere.sky).multiplyScalar(hemisphere.intensity));
  const ground = rgb(new THREE.Color(hemisphere.ground).multiplyScalar(hemisphere.intensity));
  const sunColor = rgb(new THREE.Color(sun.color).multiplyScalar(sun.intensity));
  const l = new THREE.Vector3(...sun.direction).normalize();
  const perVertex = albedo.length === 3 * n && n > 1;
  for (let i = 0; i < 3 * n; i += 3) {
    const nx = normals[i], ny = normals[i + 1], nz = normals[i + 2];
    const w = 0.5 * ny + 0.5;
    const d = Math.max(0, nx * l.x + ny * l.y + nz * l.z);
    for (let c = 0; c < 3; c++) {
      const light = ground[c] + (sky[c] - ground[c]) * w + sunColor[c] * d;
      const a = perVertex ? albedo[i + c] : albedo[c];
      out[i + c] = (a * light) / Math.PI;
    }
  }
  return out;
}
