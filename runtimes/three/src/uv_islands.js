// A mesh's UV islands for tiling by real size (docs/meshes.md, "Tiling by
// real size"), by the core's rule (fur/mesh/uv_islands.hpp): two triangles
// are in one island when they share an edge whose ends are welded in
// position (fins.js, weldedVertices) and have the same UVs at both, or when
// they share a vertex; each island's mesh units per UV unit is
// sqrt(surface area / UV area), 0 where it has no UV area. The shaders
// take it per vertex (aUnitsPerUv, shaders/modules/tiling.glsl).

import { weldedVertices } from './fins.js';

// Below this a UV area is none (kMinUvArea).
const kMinUvArea = 1e-12;

// Per vertex, its island's mesh units per UV unit (0 for a vertex in no
// triangle): `positions` x, y, z and `uvs` u, v a vertex (the rest pose,
// as the core stores them), `indices` the triangles.
export function vertexUnitsPerUv(positions, uvs, indices) {
    const vertices = positions.length / 3;
    const triangles = Math.floor(indices.length / 3);
    const parent = Array.from({ length: triangles }, (_, t) => t);
    const find = (t) => {
        while (parent[t] !== t)
            t = parent[t] = parent[parent[t]];
        return t;
    };
    const join = (a, b) => {
        a = find(a);
        b = find(b);
        if (a !== b)
            parent[Math.max(a, b)] = Math.min(a, b);
    };
    const welded = weldedVertices(positions);
    const firstOfVertex = new Int32Array(vertices).fill(-1);
    const firstOfEdge = new Map();
    // A UV's bits, -0 as +0 (the core's bitsOf), as a key.
    const f32 = new Float32Array(1);
    const u32 = new Uint32Array(f32.buffer);
    const bits = (v) => {
        f32[0] = v === 0 ? 0 : v;
        return u32[0];
    };
    for (let t = 0; t < triangles; ++t)
        for (let c = 0; c < 3; ++c) {
            const corner = indices[t * 3 + c];
            if (firstOfVertex[corner] < 0)
                firstOfVertex[corner] = t;
            else
                join(firstOfVertex[corner], t);
            let a = corner, b = indices[t * 3 + (c + 1) % 3];
            if (welded[a] === welded[b])
                continue;
            if (welded[a] > welded[b])
                [a, b] = [b, a];
            const key = `${welded[a]},${welded[b]},${bits(uvs[a * 2])},${bits(uvs[a * 2 + 1])},` +
                `${bits(uvs[b * 2])},${bits(uvs[b * 2 + 1])}`;
            const first = firstOfEdge.get(key);
            if (first === undefined)
                firstOfEdge.set(key, t);
            else
                join(first, t);
        }
    const surface = new Map(), uvArea = new Map();
    const islandOf = new Int32Array(vertices).fill(-1);
    for (let t = 0; t < triangles; ++t) {
        const root = find(t);
        const [i0, i1, i2] = [indices[t * 3], indices[t * 3 + 1], indices[t * 3 + 2]];
        const p = (i, k) => positions[i * 3 + k];
        const e1 = [0, 1, 2].map((k) => p(i1, k) - p(i0, k));
        const e2 = [0, 1, 2].map((k) => p(i2, k) - p(i0, k));
        const cross = [e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]];
        const du = [uvs[i1 * 2] - uvs[i0 * 2], uvs[i1 * 2 + 1] - uvs[i0 * 2 + 1]];
        const dv = [uvs[i2 * 2] - uvs[i0 * 2], uvs[i2 * 2 + 1] - uvs[i0 * 2 + 1]];
        surface.set(root, (surface.get(root) ?? 0) + 0.5 * Math.hypot(...cross));
        uvArea.set(root, (uvArea.get(root) ?? 0) + 0.5 * Math.abs(du[0] * dv[1] - du[1] * dv[0]));
        for (const i of [i0, i1, i2])
            islandOf[i] = root;
    }
    const out = new Float32Array(vertices);
    for (let v = 0; v < vertices; ++v) {
        const root = islandOf[v];
        if (root >= 0) {
            const area = uvArea.get(root);
            out[v] = area > kMinUvArea ? Math.sqrt(surface.get(root) / area) : 0;
        }
    }
    return out;
}
