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
//   A WebGLRenderer on `canvas` (antialiased, preserveDrawingBuffer so that tests and
//   screenshots can read the pixels), its drawing buffer kept at CSS size x
//   devicePixelRatio; draw(renderer, { width, height, dpr }) renders one frame (CSS pixels).
//   renderViewport(renderer, scene, camera, { x, y, width, height }) draws into a rectangle
//   given in CSS pixels from the top left (scissored), for several views on one canvas.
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

export function setupView3d(canvas, draw, { background = 0xfdfdfb } = {}) {
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setClearColor(background, 1);
  renderer.outputColorSpace = THREE.SRGBColorSpace;
  let width = 1;
  let height = 1;
  let dpr = 1;
  let pending = false;
  let frames = 0;

  function resize() {
    const rect = canvas.getBoundingClientRect();
    dpr = window.devicePixelRatio || 1;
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

  return {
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
    },
  };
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
// geometry can be replaced in place (setLine(obj, positions, colors)).
export function makeLines(kind = 'segments', { width = 1, opacity = 1, vertexColors = true, color = 0xffffff } = {}) {
  const geom = new THREE.BufferGeometry();
  const mat = new THREE.LineBasicMaterial({
    vertexColors, color, linewidth: width, transparent: opacity < 1, opacity, depthWrite: opacity >= 1,
  });
  return kind === 'strip' ? new THREE.Line(geom, mat) : new THREE.LineSegments(geom, mat);
}

export function setLine(obj, positions, colors) {
  const g = obj.geometry;
  g.setAttribute('position', new THREE.Float32BufferAttribute(positions, 3));
  if (colors) g.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  g.computeBoundingSphere();
  obj.visible = positions.length >= 6;
}

// tube(points, radius, color): a thin tube through a dense polyline [[x, y, z], ...], for
// paths that must be thicker than WebGL's one-pixel lines.
export function tube(points, radius, color, { segments = 6, closed = false } = {}) {
  const curve = new THREE.CatmullRomCurve3(points.map((p) => new THREE.Vector3(...p)), closed, 'centripetal');
  const geom = new THREE.TubeGeometry(curve, Math.max(2, points.length * 2), radius, segments, closed);
  const mat = new THREE.MeshStandardMaterial({ color, roughness: 0.6, metalness: 0 });
  return new THREE.Mesh(geom, mat);
}

// Frees the geometry and material of obj and its children.
export function disposeObject(obj) {
  obj.traverse((o) => {
    o.geometry?.dispose();
    if (Array.isArray(o.material)) o.material.forEach((m) => m.dispose());
    else o.material?.dispose();
  });
}
