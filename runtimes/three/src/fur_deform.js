// A skinned or morphed three.js mesh's pose as the core's shaders take it
// (shaders/modules/deformation.glsl, FUR_SKIN and FUR_MORPH): per vertex
// its joints and weights (two sets of four; three.js has one) and its run
// of morph deltas, and per frame the palette (per joint the rows of its
// 3 x 4 transform, then the rows of its normal matrix) and the morph
// weights, each a float texture standing for the core's buffer texture
// (assemble.js: kBufferWidth texels a row). The pose is three.js's own: its
// skeleton as its animation mixer left it, its morphTargetInfluences, so
// the fur moves with the mesh three.js draws.

import * as THREE from 'three';

import { kBufferWidth } from './assemble.js';

// A float RGBA texture of `texels` texels in rows of kBufferWidth.
function bufferTexture(texels) {
    const width = Math.min(Math.max(texels, 1), kBufferWidth);
    const height = Math.max(Math.ceil(texels / kBufferWidth), 1);
    const t = new THREE.DataTexture(new Float32Array(width * height * 4), width, height, THREE.RGBAFormat,
                                    THREE.FloatType);
    t.minFilter = t.magFilter = THREE.NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    return t;
}

// An integer attribute (uvec) from any stored one.
function unsignedAttribute(values, size) {
    const a = new THREE.BufferAttribute(new Uint32Array(values), size);
    a.gpuType = THREE.IntType; // three.js binds it with vertexAttribIPointer
    return a;
}

export class FurDeformation {
    // `mesh` the three.js mesh, `centre` where the fur's positions are
    // stored from; `positions` its vertices as the core stores them and
    // `placement` how (placement.js), `loadWorldInverse` the inverse of a
    // baked node's world at load, `bake` ({ linear, normalMatrix }) its
    // morph deltas' transforms where baked.
    constructor(mesh, centre, { positions = null, placement = 'rigid', loadWorldInverse = null, bake = null } = {}) {
        this.mesh = mesh;
        this.centre = centre.clone();
        this.placement = placement;
        this.loadWorldInverse = loadWorldInverse ?? new THREE.Matrix4();
        const stored = mesh.geometry.getAttribute('position');
        this.positions = positions ?? new Float32Array(Array.from({ length: stored.count * 3 },
            (_, i) => stored.getComponent(Math.floor(i / 3), i % 3)));
        const geometry = mesh.geometry;
        const count = geometry.getAttribute('position').count;
        this.skinned = !!mesh.isSkinnedMesh && !!geometry.getAttribute('skinIndex');
        this.attributes = {};
        this.uniforms = {};
        if (this.skinned) {
            const joints = geometry.getAttribute('skinIndex');
            const weights = geometry.getAttribute('skinWeight');
            const j0 = new Uint32Array(count * 4), w0 = new Float32Array(count * 4);
            for (let i = 0; i < count; ++i)
                for (let c = 0; c < 4; ++c) {
                    j0[i * 4 + c] = joints.getComponent(i, c);
                    w0[i * 4 + c] = weights.getComponent(i, c);
                }
            this.attributes.aJoints0 = unsignedAttribute(j0, 4);
            this.attributes.aJoints1 = unsignedAttribute(new Uint32Array(count * 4), 4);
            this.attributes.aWeights0 = new THREE.BufferAttribute(w0, 4);
            this.attributes.aWeights1 = new THREE.BufferAttribute(new Float32Array(count * 4), 4);
            this.palette = bufferTexture(mesh.skeleton.bones.length * 6);
            this.uniforms.uPalette = { value: this.palette };
        }
        const targets = geometry.morphAttributes.position ?? [];
        this.morphed = targets.length > 0 && (mesh.morphTargetInfluences?.length ?? 0) > 0;
        if (this.morphed) {
            if (!geometry.morphTargetsRelative)
                throw new Error(`${mesh.name || 'mesh'}: morph targets as absolute positions (glTF's are deltas)`);
            const normals = geometry.morphAttributes.normal ?? [];
            // Every vertex its run of all the targets' deltas, in target
            // order; its weights the mesh's, from 0.
            const n = targets.length;
            this.deltas = bufferTexture(count * n * 2);
            const d = this.deltas.image.data;
            for (let v = 0; v < count; ++v)
                for (let k = 0; k < n; ++k) {
                    const at = ((v * n + k) * 2) * 4;
                    const dp = new THREE.Vector3().fromBufferAttribute(targets[k], v);
                    if (bake)
                        dp.applyMatrix3(bake.linear);
                    d.set([dp.x, dp.y, dp.z, 0], at);
                    if (normals[k]) {
                        const dn = new THREE.Vector3().fromBufferAttribute(normals[k], v);
                        if (bake)
                            dn.applyMatrix3(bake.normalMatrix);
                        d.set([dn.x, dn.y, dn.z, 0], at + 4);
                    }
                }
            const runs = new Uint32Array(count * 3);
            for (let v = 0; v < count; ++v)
                runs.set([v * n, 0, n], v * 3);
            this.attributes.aMorph = unsignedAttribute(runs, 3);
            this.weights = bufferTexture(n);
            this.uniforms.uMorphDeltas = { value: this.deltas };
            this.uniforms.uMorphWeights = { value: this.weights };
        }
    }

    // The posed mesh's bounds (in the space modelMatrix takes to the world), as the core takes them for its
    // shell plan (DeformationBounds::at, core/src/mesh/pose.cpp): each
    // joint's box of the vertices it moves, transformed by it; the rest's
    // box; every box grown by the most the morphs can move a vertex,
    // sum |w_k| max |delta_k|.
    posedBounds() {
        if (!this.bounds) {
            const geometry = this.mesh.geometry;
            const positions = this.positions;
            const count = positions.length / 3;
            const p = new THREE.Vector3();
            this.bounds = { stored: new THREE.Box3().setFromArray(positions), unskinned: new THREE.Box3(),
                perJoint: [], maxDelta: [] };
            const b = this.bounds;
            if (this.skinned) {
                b.perJoint = this.mesh.skeleton.bones.map(() => new THREE.Box3());
                const joints = this.attributes.aJoints0.array, weights = this.attributes.aWeights0.array;
                for (let v = 0; v < count; ++v) {
                    p.fromArray(positions, v * 3);
                    let influenced = false;
                    for (let k = 0; k < 4; ++k)
                        if (weights[v * 4 + k] > 0 && b.perJoint[joints[v * 4 + k]]) {
                            b.perJoint[joints[v * 4 + k]].expandByPoint(p);
                            influenced = true;
                        }
                    if (!influenced)
                        b.unskinned.expandByPoint(p);
                }
            } else {
                b.unskinned.copy(b.stored);
            }
            if (this.morphed) {
                // The deltas as stored (the shaders' texture holds them baked).
                const d = this.deltas.image.data;
                const n = geometry.morphAttributes.position.length;
                b.maxDelta = Array.from({ length: n }, (_, k) => {
                    let most = 0;
                    for (let v = 0; v < count; ++v)
                        most = Math.max(most, Math.hypot(...d.subarray(((v * n + k) * 2) * 4, ((v * n + k) * 2) * 4 + 3)));
                    return most;
                });
            }
        }
        const b = this.bounds;
        if (!this.skinned && !this.morphed)
            return b.stored.clone();
        let grow = 0;
        if (this.morphed)
            this.mesh.morphTargetInfluences.forEach((w, k) => { grow += Math.abs(w) * (b.maxDelta[k] ?? 0); });
        const out = new THREE.Box3();
        if (!b.unskinned.isEmpty())
            out.union(b.unskinned.clone().expandByScalar(grow));
        if (this.skinned) {
            const mesh = this.mesh;
            const m = new THREE.Matrix4();
            b.perJoint.forEach((box, j) => {
                if (box.isEmpty())
                    return;
                m.multiplyMatrices(mesh.skeleton.bones[j].matrixWorld, mesh.skeleton.boneInverses[j]);
                out.union(box.clone().expandByScalar(grow).applyMatrix4(m));
            });
        }
        return out;
    }

    // The mesh's model matrix for its fur: its world matrix (times the
    // inverse of a baked node's world at load), or for a skinned mesh none
    // (the palette takes it to the world, glTF's rule).
    modelMatrix() {
        if (this.skinned)
            return new THREE.Matrix4();
        // Baked: what the node has moved since the load; as stored: its world.
        return this.mesh.matrixWorld.clone().multiply(this.loadWorldInverse);
    }

    // The defines of the variant.
    defines() {
        return [...(this.skinned ? ['FUR_SKIN'] : []), ...(this.morphed ? ['FUR_MORPH'] : [])];
    }

    // The pose now: the palette from the skeleton, the weights from the
    // mesh's influences. Each joint's transform takes the stored vertex to
    // the world as glTF skins it (§3.7.3), joint world x inverse bind
    // matrix, the skinned mesh's own node transform ignored (three.js
    // applies it once, as its bindMatrix; fur render does not); taken to and
    // from the fur's origin (the bounds' centre). The fur of a skinned mesh
    // is drawn in the world: its model matrix holds no node transform
    // (modelMatrix).
    update() {
        if (this.skinned) {
            const mesh = this.mesh;
            const skeleton = mesh.skeleton;
            const toCentre = new THREE.Matrix4().makeTranslation(this.centre);
            const fromCentre = new THREE.Matrix4().makeTranslation(this.centre.clone().negate());
            const data = this.palette.image.data;
            const m = new THREE.Matrix4();
            const normal = new THREE.Matrix3();
            skeleton.bones.forEach((bone, j) => {
                m.multiplyMatrices(bone.matrixWorld, skeleton.boneInverses[j]);
                m.premultiply(fromCentre).multiply(toCentre);
                const e = m.elements; // column-major
                for (let r = 0; r < 3; ++r)
                    data.set([e[r], e[4 + r], e[8 + r], e[12 + r]], (j * 6 + r) * 4);
                normal.setFromMatrix4(m);
                if (Math.abs(normal.determinant()) > 1e-300)
                    normal.invert().transpose();
                const n = normal.elements;
                for (let r = 0; r < 3; ++r)
                    data.set([n[r], n[3 + r], n[6 + r], 0], (j * 6 + 3 + r) * 4);
            });
            this.palette.needsUpdate = true;
        }
        if (this.morphed) {
            const data = this.weights.image.data;
            this.mesh.morphTargetInfluences.forEach((w, k) => { data[k * 4] = w; });
            this.weights.needsUpdate = true;
        }
    }
}
