// SPDX-License-Identifier: MIT
// orientation/models.js: the Orientation page's 3D props: the small plane and the guide sphere.
import * as THREE from 'three';
import { makeLines, setLine, mergeParts } from '../kit/view3d.js';

// One mesh (one draw call): the parts merged with their colours as vertex colours.
export function makePlane() {
  const part = (geom, color, { rx = 0, pos = [0, 0, 0] } = {}) => {
    geom.rotateX(rx);
    geom.translate(...pos);
    return { geometry: geom, color };
  };
  const geom = mergeParts([
    part(new THREE.CylinderGeometry(0.07, 0.11, 0.9, 10), 0xe7e4dc, { rx: Math.PI / 2 }),
    part(new THREE.ConeGeometry(0.07, 0.26, 10), 0x3f6fc1, { rx: Math.PI / 2, pos: [0, 0, 0.58] }),
    part(new THREE.BoxGeometry(1.2, 0.035, 0.24), 0xe7e4dc, { pos: [0, 0, 0.05] }),
    part(new THREE.BoxGeometry(0.22, 0.05, 0.25), 0xd1493f, { pos: [0.58, 0, 0.05] }),
    part(new THREE.BoxGeometry(0.22, 0.05, 0.25), 0x8b94a3, { pos: [-0.58, 0, 0.05] }),
    part(new THREE.BoxGeometry(0.035, 0.3, 0.2), 0x3a9a4c, { pos: [0, 0.17, -0.36] }),
    part(new THREE.BoxGeometry(0.44, 0.03, 0.14), 0xe7e4dc, { pos: [0, 0.02, -0.38] }),
  ]);
  const g = new THREE.Mesh(geom, new THREE.MeshLambertMaterial({ vertexColors: true, flatShading: true }));
  g.scale.setScalar(0.92);
  return g;
}

// The guide sphere: its great circles and latitude rings as one set of line segments (one
// draw call, colours per vertex) and a faint shell behind them.
export function makeSphereGuide() {
  const g = new THREE.Group();
  const pos = [];
  const col = [];
  const ring = (axis, color, opacity, scale = 1, y = 0) => {
    // Blended against the background by hand: opaque lines, no sorting.
    const c = new THREE.Color(color).lerp(new THREE.Color(0xfdfdfb), 1 - opacity);
    let prev = null;
    for (let i = 0; i <= 96; i++) {
      const a = (i / 96) * Math.PI * 2;
      const p = new THREE.Vector3(Math.cos(a), Math.sin(a), 0);
      if (axis === 'x') p.set(0, p.x, p.y);
      if (axis === 'y') p.set(p.x, 0, p.y);
      p.multiplyScalar(scale);
      p.y += y;
      if (prev) {
        pos.push(prev.x, prev.y, prev.z, p.x, p.y, p.z);
        col.push(c.r, c.g, c.b, c.r, c.g, c.b);
      }
      prev = p;
    }
  };
  ring('y', 0x98a2b0, 0.55);
  ring('x', 0xc8cdd4, 0.5);
  ring('z', 0xc8cdd4, 0.5);
  for (let k = 1; k <= 2; k++) {
    const lat = (k * Math.PI) / 6;
    for (const s of [-1, 1]) ring('y', 0xdfe2e6, 0.5, Math.cos(lat), s * Math.sin(lat));
  }
  const lines = makeLines('segments');
  setLine(lines, pos, col);
  g.add(lines);
  // The faint shell: the disc a 16 % #dbe3ea veil over the background #fdfdfb would give,
  // drawn opaque behind everything (the far side of a sphere of radius 1.01, outside the
  // traces at 1.004 even where its facets dip) and after the opaque props, so it fills only
  // the pixels they leave: no blended layer over the whole disc in each view.
  const shell = new THREE.Mesh(new THREE.SphereGeometry(1.01, 40, 24),
    new THREE.MeshBasicMaterial({ color: new THREE.Color().setRGB(248 / 255, 249 / 255, 248 / 255, THREE.SRGBColorSpace), side: THREE.BackSide }));
  shell.renderOrder = 1;
  g.add(shell);
  return g;
}
