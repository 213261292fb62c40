// SPDX-License-Identifier: MIT
// Typed usage of the mesh and surface-path API (checked by `npx tsc -p tests/types`).
import { load } from '../../wasm/js/index.js';
import type { Mesh, MeshTopology, PathEndReason, SurfacePathResult, DownhillPathResult } from '../../wasm/js/index.js';

const ib = await load();

const terrain: Mesh = ib.terrain({ size: 10, resolution: 32, seed: 7 });
const topo: MeshTopology = terrain.topology();
const euler: number = topo.eulerCharacteristic;
const h: number = ib.terrainHeight({ size: 10 }, 0.5, -1);
const n: Float64Array = terrain.vertexNormals();
const tri: Uint32Array = terrain.triangles;
const hit = terrain.closestPoint([0, h, 0]);
const onIt: [number, number, number] = hit.point;

const path: SurfacePathResult = ib.surfacePath(terrain, [-3, ib.terrainHeight({}, -3, 0), 0], [3, 0, 0], { tolerance: 1e-3 });
const why: PathEndReason = path.reason;
const planeNormal: number[] = path.plane.normal;
const down: DownhillPathResult = ib.downhillPath(terrain, onIt, { gravity: [0, -1, 0], maxSteps: 1000 });
const faces: Uint32Array = down.faces;
// plain mesh data works too
ib.surfacePath({ positions: [[0, 0, 0], [1, 0, 0], [0, 0, 1]], triangles: [[0, 2, 1]] }, [0.1, 0, 0.1], [0.2, 0, 0.3], { normal: new Float64Array([1, 0, -1]) });
{
  using sphere = ib.uvSphere({ radius: 2, segments: 16 });
  sphere.prepare();
}
terrain.dispose();

// @ts-expect-error: points are 3D
ib.downhillPath(terrain, [0, 0]);
// @ts-expect-error: the reason is a fixed set of strings
const wrong: PathEndReason = 'stopped';
// @ts-expect-error: unknown option
ib.terrain({ resolutoin: 8 });
// @ts-expect-error: positions are read-only
terrain.positions = new Float64Array(3);
// @ts-expect-error: a mesh needs triangles
ib.surfacePath({ positions: [[0, 0, 0]] }, [0, 0, 0], [1, 0, 0]);

void euler; void n; void tri; void why; void planeNormal; void faces; void wrong;
