// SPDX-License-Identifier: MIT
// kit/drag3d.js: dragging 3D handles (control points) in a three.js view, shared by the 3D
// pages that edit points; a press away from every handle is left to the orbit control.
//
// drag3d(canvas, { camera, handles, plane, onPress, onDrag, onRelease, enabled }) ->
//   { pick(x, y, touch), grabsTouch(clientX, clientY), get dragging, destroy() }
//   handles() -> [{ id, position: [x, y, z] }]: what can be grabbed now.
//   A press (mouse button 0, pen, one finger) within 22 CSS pixels of a handle's screen
//   position (32 for touch; of two close handles the nearer to the camera) grabs it:
//   onPress(id, ev) runs (returning false refuses the drag, the press is still kept from
//   the orbit control), then every move intersects the pointer's ray with
//   plane(position, ev, camera) (a THREE.Plane, by default viewPlane: through the handle,
//   facing the camera) and calls onDrag(id, [x, y, z], ev) with the point the handle goes to
//   (the grab offset kept, so the handle does not jump to the pointer; when the plane turns,
//   e.g. Shift switching to a vertical plane, the offset is taken again there). onRelease(id)
//   at the end. Presses and moves it takes are stopped before the orbit control sees them
//   (capture listeners on the canvas); grabsTouch is orbitControl's option of that name, so
//   that a finger on a handle does not scroll the page.
//   The cursor shows what a press would do: pointer over a handle, grab elsewhere, grabbing.
// viewPlane(position, ev, camera), horizontalPlane(position), verticalPlane(position, ev,
//   camera): the planes pages choose from.
import * as THREE from 'three';

export const PICK_RADIUS = { mouse: 22, touch: 32 };

export const viewPlane = (p, ev, camera) =>
  new THREE.Plane().setFromNormalAndCoplanarPoint(camera.getWorldDirection(new THREE.Vector3()), new THREE.Vector3(...p));

export const horizontalPlane = (p) => new THREE.Plane(new THREE.Vector3(0, 1, 0), -p[1]);

// The vertical plane through p that faces the camera (for moving a point up and down).
export function verticalPlane(p, ev, camera) {
  const n = new THREE.Vector3().subVectors(camera.position, new THREE.Vector3(...p));
  n.y = 0;
  if (n.lengthSq() < 1e-9) n.set(0, 0, 1);
  return new THREE.Plane().setFromNormalAndCoplanarPoint(n.normalize(), new THREE.Vector3(...p));
}

// Screen position (CSS pixels from the canvas's top left) and depth (NDC z) of p.
export function screenOf(p, camera, width, height) {
  const v = new THREE.Vector3(...p).project(camera);
  return [((v.x + 1) / 2) * width, ((1 - v.y) / 2) * height, v.z];
}

export function drag3d(canvas, { camera, handles, plane = viewPlane, onPress = () => {}, onDrag, onRelease = () => {}, enabled = () => true }) {
  let drag = null;  // { id, pointerId, offset, normal }
  const raycaster = new THREE.Raycaster();
  const local = (ev) => {
    const r = canvas.getBoundingClientRect();
    return [ev.clientX - r.left, ev.clientY - r.top];
  };

  function pick(x, y, touch) {
    const r = canvas.getBoundingClientRect();
    const radius = touch ? PICK_RADIUS.touch : PICK_RADIUS.mouse;
    let best = null;
    let bestD = Infinity;
    let bestZ = Infinity;
    for (const h of handles()) {
      const [sx, sy, sz] = screenOf(h.position, camera, r.width, r.height);
      if (sz > 1) continue;  // behind the camera
      const d = Math.hypot(sx - x, sy - y);
      if (!(d < radius)) continue;
      // Within 2 px of the best so far, the nearer to the camera wins.
      if (d < bestD - 2 || (d < bestD + 2 && sz < bestZ)) {
        bestD = Math.min(bestD, d);
        bestZ = sz;
        best = h.id;
      }
    }
    return best;
  }

  const positionOf = (id) => handles().find((h) => String(h.id) === String(id))?.position ?? null;

  function hitAt(x, y, pl) {
    const r = canvas.getBoundingClientRect();
    raycaster.setFromCamera(new THREE.Vector2((x / r.width) * 2 - 1, 1 - (y / r.height) * 2), camera);
    return raycaster.ray.intersectPlane(pl, new THREE.Vector3());
  }

  // The offset from the pointer's hit on plane pl to the handle at p.
  function anchor(x, y, p, pl) {
    const hit = hitAt(x, y, pl);
    return hit ? new THREE.Vector3(...p).sub(hit) : new THREE.Vector3();
  }

  const down = (ev) => {
    if (ev.button !== 0 || drag || !enabled()) return;
    const [x, y] = local(ev);
    const id = pick(x, y, ev.pointerType === 'touch');
    if (id === null) return;  // the orbit control takes it
    ev.preventDefault();
    ev.stopImmediatePropagation();
    canvas.focus({ preventScroll: true });
    if (onPress(id, ev) === false) return;
    const p = positionOf(id);
    const pl = plane(p, ev, camera);
    drag = { id, pointerId: ev.pointerId, offset: anchor(x, y, p, pl), normal: pl.normal.clone() };
    try {
      canvas.setPointerCapture(ev.pointerId);
    } catch {
      /* synthetic events have no active pointer */
    }
    canvas.style.cursor = 'grabbing';
  };

  const move = (ev) => {
    const [x, y] = local(ev);
    if (!drag) {
      if (ev.pointerType !== 'touch' && ev.buttons === 0) canvas.style.cursor = pick(x, y, false) !== null ? 'pointer' : 'grab';
      return;
    }
    if (ev.pointerId !== drag.pointerId) return;
    ev.preventDefault();
    ev.stopImmediatePropagation();
    const p = positionOf(drag.id);
    if (!p) return;
    const pl = plane(p, ev, camera);
    if (pl.normal.distanceToSquared(drag.normal) > 1e-12) {
      drag.offset = anchor(x, y, p, pl);
      drag.normal.copy(pl.normal);
    }
    const hit = hitAt(x, y, pl);
    if (hit) onDrag(drag.id, hit.add(drag.offset).toArray(), ev);
  };

  const end = (ev) => {
    if (!drag || ev.pointerId !== drag.pointerId) return;
    const { id } = drag;
    drag = null;
    canvas.style.cursor = 'grab';
    onRelease(id);
  };

  canvas.addEventListener('pointerdown', down, { capture: true });
  canvas.addEventListener('pointermove', move, { capture: true });
  canvas.addEventListener('pointerup', end, { capture: true });
  canvas.addEventListener('pointercancel', end, { capture: true });
  return {
    pick,
    grabsTouch(clientX, clientY) {
      const r = canvas.getBoundingClientRect();
      return enabled() && pick(clientX - r.left, clientY - r.top, true) !== null;
    },
    get dragging() { return drag !== null; },
    destroy() {
      canvas.removeEventListener('pointerdown', down, { capture: true });
      canvas.removeEventListener('pointermove', move, { capture: true });
      canvas.removeEventListener('pointerup', end, { capture: true });
      canvas.removeEventListener('pointercancel', end, { capture: true });
    },
  };
}
