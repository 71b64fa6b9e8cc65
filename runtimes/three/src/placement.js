// Where the core puts a glTF file's vertices (core/src/mesh/gltf_import.cpp,
// docs/meshes.md), so that what depends on a vertex's place (the sway, the
// shell plan's bounds, the fins' welding) is evaluated where fur render
// evaluates it:
//   - a static node's vertices are baked into the scene by its world
//     transform at load (normals by its normal matrix, tangents by its
//     linear part and flipped by a mirroring one, morph deltas alike, a
//     mirroring one's triangles turned back), and the fur's model matrix is
//     what the node has moved since: identity until the scene moves it;
//   - a node a clip moves (its transform, or an ancestor's: `rigid`) keeps
//     its vertices as stored and is moved by a palette entry of its own,
//     its world, as the core moves it (fur_deform.js: a one-joint skin);
//   - a skinned mesh keeps its vertices as stored, its joints place them
//     (its own node transform ignored, glTF's rule: fur_deform.js);
// and every vertex is stored from the whole file's bounds' centre (Mesh::
// origin: the centre of all the parts' vertices so placed). "The scene" is
// the file's (its root's local space, the core's model space: a turntable
// or a scale above the root is the core's model matrix). A node whose
// transform is singular (zero scale: how exporters hide one) has no part.

import * as THREE from 'three';

// The names of the nodes the file's clips move (a track's node name; morph
// weights move no node, as the core's movingNodes has it).
export function animatedNodeNames(animations = []) {
    const names = new Set();
    for (const clip of animations)
        for (const track of clip.tracks) {
            const binding = THREE.PropertyBinding.parseTrackName(track.name);
            if (binding.propertyName !== 'morphTargetInfluences')
                names.add(binding.nodeName);
        }
    return names;
}

// The mesh's world in the file's space (its root's local space).
export function fileWorld(mesh, root = null) {
    mesh.updateWorldMatrix(true, false);
    if (!root)
        return mesh.matrixWorld.clone();
    root.updateWorldMatrix(true, false);
    return root.matrixWorld.clone().invert().multiply(mesh.matrixWorld);
}

// A node hidden by a singular transform (the core's importer skips it).
export function hiddenBySingularTransform(mesh, root = null) {
    const det = new THREE.Matrix3().setFromMatrix4(fileWorld(mesh, root)).determinant();
    return !(Math.abs(det) > 1e-300) || !Number.isFinite(det);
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
// off: x, y, z a vertex (where baked, the node's world in the file at load
// applied).
export function corePositions(mesh, placement, root = null) {
    const position = mesh.geometry.getAttribute('position');
    const out = new Float32Array(position.count * 3);
    const p = new THREE.Vector3();
    const world = fileWorld(mesh, root);
    for (let i = 0; i < position.count; ++i) {
        p.fromBufferAttribute(position, i);
        if (placement === 'baked')
            p.applyMatrix4(world);
        out.set([p.x, p.y, p.z], i * 3);
    }
    return out;
}

// The whole file's origin: the centre of the bounds of every mesh's
// vertices as the core stores them. `meshes` with their placements.
export function sceneOrigin(meshes, animated, root = null) {
    const box = new THREE.Box3();
    const p = new THREE.Vector3();
    for (const mesh of meshes) {
        if (hiddenBySingularTransform(mesh, root))
            continue;
        const positions = corePositions(mesh, placementOf(mesh, animated), root);
        for (let i = 0; i < positions.length; i += 3)
            box.expandByPoint(p.fromArray(positions, i));
    }
    return box.isEmpty() ? new THREE.Vector3() : box.getCenter(new THREE.Vector3());
}
