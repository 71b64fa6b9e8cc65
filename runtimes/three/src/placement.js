// Where the core puts a glTF file's vertices (core/src/mesh/gltf_import.cpp,
// docs/meshes.md), so that what depends on a vertex's place (the sway, the
// shell plan's bounds, the fins' welding) is evaluated where fur render
// evaluates it:
//   - a static node's vertices are baked into the scene by its world
//     transform at load (normals by its normal matrix, tangents by its
//     linear part and flipped by a mirroring one, morph deltas alike, a
//     mirroring one's triangles turned back), and the fur's model matrix is
//     what the node has moved since: identity until the scene moves it;
//   - a node a clip animates (or a child of one: `rigid`) keeps its vertices
//     as stored and moves with its world matrix, as the core's palette
//     entry of its own moves it;
//   - a skinned mesh keeps its vertices as stored, its joints place them
//     (its own node transform ignored, glTF's rule: fur_deform.js);
// and every vertex is stored from the whole file's bounds' centre (Mesh::
// origin: the centre of all the parts' vertices so placed).

import * as THREE from 'three';

// The names of the nodes the file's clips animate (a track's node name).
export function animatedNodeNames(animations = []) {
    const names = new Set();
    for (const clip of animations)
        for (const track of clip.tracks)
            names.add(THREE.PropertyBinding.parseTrackName(track.name).nodeName);
    return names;
}

// 'skinned', 'rigid' (it or an ancestor animated) or 'baked'.
export function placementOf(mesh, animated) {
    if (mesh.isSkinnedMesh)
        return 'skinned';
    for (let o = mesh; o; o = o.parent)
        if (animated.has(o.name) || animated.has(o.uuid))
            return 'rigid';
    return 'baked';
}

// The mesh's vertices as the core stores them, before the origin is taken
// off: x, y, z a vertex (the node's world at load applied where baked).
export function corePositions(mesh, placement) {
    const position = mesh.geometry.getAttribute('position');
    const out = new Float32Array(position.count * 3);
    const p = new THREE.Vector3();
    for (let i = 0; i < position.count; ++i) {
        p.fromBufferAttribute(position, i);
        if (placement === 'baked')
            p.applyMatrix4(mesh.matrixWorld);
        out.set([p.x, p.y, p.z], i * 3);
    }
    return out;
}

// The whole file's origin: the centre of the bounds of every mesh's
// vertices as the core stores them. `meshes` with their placements.
export function sceneOrigin(meshes, animated) {
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const mesh of meshes) {
        const positions = corePositions(mesh, placementOf(mesh, animated));
        for (let i = 0; i < positions.length; i += 3)
            box.expandByPoint(p.fromArray(positions, i));
    }
    return box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
}
