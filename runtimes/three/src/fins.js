// Where fins stand (docs/strand-shape.md, "Fins"): each edge of the furred
// triangles once, two vertices welded where they lie within a tolerance
// (the copies a UV or normal seam splits), by the core's rule
// (fur/mesh/mesh_edges.hpp: meshEdges, weldedVertices), and the fins'
// triangles over the mesh's vertices taken twice, the copies from
// `tipFirst` on standing at the tip (shaders/fins.vert).

// Vertices closer than this share a position: a fraction of the largest
// side of the positions' bounds (kWeldTolerance).
export const kWeldTolerance = 1e-5;

// positions: x, y, z per vertex (a Float32Array as stored).
export function weldTolerance(positions) {
    const count = positions.length / 3;
    if (count === 0)
        return 0;
    const lo = [Infinity, Infinity, Infinity];
    const hi = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < count; ++i)
        for (let c = 0; c < 3; ++c) {
            lo[c] = Math.min(lo[c], positions[i * 3 + c]);
            hi[c] = Math.max(hi[c], positions[i * 3 + c]);
        }
    return kWeldTolerance * Math.max(hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]);
}

// For each vertex, a vertex before it within the tolerance on every axis
// that is itself welded to none (the lowest such in the first of the 27
// grid cells around it that has one, in the core's order); else itself.
export function weldedVertices(positions) {
    const count = positions.length / 3;
    const eps = weldTolerance(positions);
    const cellOf = (v) => [0, 1, 2].map((c) => (eps > 0 ? Math.floor(positions[v * 3 + c] / eps) : 0));
    const cells = new Map(); // "x,y,z" -> the representatives in that cell
    const welded = new Uint32Array(count);
    for (let v = 0; v < count; ++v) {
        const c = cellOf(v);
        let found = v;
        // The cells in the core's order, stopping at the first that has one.
        for (let dz = -1; dz <= 1 && found === v; ++dz)
            for (let dy = -1; dy <= 1 && found === v; ++dy)
                for (let dx = -1; dx <= 1 && found === v; ++dx)
                    for (const r of cells.get(`${c[0] + dx},${c[1] + dy},${c[2] + dz}`) ?? []) {
                        const near = [0, 1, 2].every(
                            (k) => Math.abs(positions[r * 3 + k] - positions[v * 3 + k]) <= eps);
                        if (near && (found === v || r < found))
                            found = r;
                    }
        if (found === v) {
            const key = c.join(',');
            if (!cells.has(key))
                cells.set(key, []);
            cells.get(key).push(v);
        }
        welded[v] = found;
    }
    return welded;
}

// Every edge of the triangles once, in the order of its first triangle, in
// that triangle's winding: [a, b] pairs of vertex indices.
export function meshEdges(positions, indices) {
    const welded = weldedVertices(positions);
    const seen = new Set();
    const edges = [];
    for (let t = 0; t + 2 < indices.length; t += 3)
        for (let k = 0; k < 3; ++k) {
            const a = indices[t + k], b = indices[t + (k + 1) % 3];
            const wa = welded[a], wb = welded[b];
            if (wa === wb)
                continue;
            const key = wa < wb ? wa * 4294967296 + wb : wb * 4294967296 + wa;
            if (!seen.has(key)) {
                seen.add(key);
                edges.push([a, b]);
            }
        }
    return edges;
}

// The fins' triangles: per edge (a, b), a b b' and a b' a', x' = x + tipFirst.
export function finIndices(positions, indices, tipFirst) {
    const edges = meshEdges(positions, indices);
    const out = new Uint32Array(edges.length * 6);
    edges.forEach(([a, b], e) => out.set([a, b, b + tipFirst, a, b + tipFirst, a + tipFirst], e * 6));
    return out;
}
