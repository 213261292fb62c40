// SPDX-License-Identifier: MIT
// Exercises wasm/js/mesh.d.ts (the shared mesh and its generators) as a user would; the lines
// marked ts-expect-error pin what the types reject. The surface paths: surface.ts.
import { load, Mesh } from 'inbetween';
import type { Inbetween, MeshTopology, ClosestPoint, Point3 } from 'inbetween';

const ib: Inbetween = await load();

const meshes: Mesh[] = [
  ib.mesh([[0, 0, 0], [1, 0, 0], [0, 0, 1]], [[0, 2, 1]]),
  ib.mesh(new Float64Array([0, 0, 0, 1, 0, 0, 0, 0, 1]), new Uint32Array([0, 2, 1])),
  ib.terrain({ size: 10, resolution: 8, seed: 3, height: 1, octaves: 2 }),
  ib.planeGrid({ width: 2, depth: 1, nx: 4, nz: 2 }),
  ib.cube({ size: 2, subdivisions: 2 }),
  ib.uvSphere({ radius: 1, segments: 12, rings: 6 }),
  ib.torus({ majorRadius: 2, minorRadius: 0.5, radial: 12, tubular: 8 }),
  ib.cylinder({ radius: 1, height: 2, segments: 12, stacks: 2, capped: true }),
];
const m = meshes[0]!;
const counts: number = m.vertexCount + m.triangleCount + m.positions.length + m.triangles.length;
const topo: MeshTopology = m.topology();
const euler: number = topo.eulerCharacteristic + topo.components + topo.edges + topo.boundaryEdges + topo.nonManifoldEdges;
const flags: boolean = topo.closed && topo.manifold;
const normals: Float64Array[] = [m.vertexNormals(), m.faceNormals()];
const across = m.neighbours();
const { min, max } = m.bounds();
const hit: ClosestPoint = m.prepare().closestPoint([0.2, 1, 0.2]);
const at: Point3 = hit.point;
const info: number = hit.triangle + hit.distance + hit.barycentric[0] + min[0] + max[2];
const h: number = ib.terrainHeight({ size: 10, seed: 3 }, 0.5, -1);
{
  using scoped = ib.cube();
  scoped.vertexCount;
}
for (const x of meshes) x.dispose();
const gone: boolean = m.disposed;

// @ts-expect-error meshes come from the factories
new Mesh();
// @ts-expect-error unknown generator option
ib.cube({ segments: 4 });
// @ts-expect-error positions are read-only
m.positions = new Float64Array(9);
// @ts-expect-error a point is 3D
m.closestPoint([0, 0]);

export { counts, euler, flags, normals, across, at, info, h, gone };
