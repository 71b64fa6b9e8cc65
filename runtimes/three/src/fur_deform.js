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
    // `placement` how (placement.js), `root` the file's scene (its local
    // space the file's: the core's model space; null: the world), `bake`
    // ({ linear, normalMatrix, loadModel }) a baked node's transforms: its
    // morph deltas', and the model matrix that keeps its baked vertices
    // where it is (its world at load, inverse, by the root's at load).
    // `motion`: the preset bends its strands against the motion (FUR_MOTION):
    // the pose a moment ago follows the pose now in the palette and weights.
    constructor(mesh, centre, { positions = null, placement = 'rigid', root = null, bake = null, motion = false } = {}) {
        this.mesh = mesh;
        this.centre = centre.clone();
        this.placement = placement;
        this.root = root;
        this.loadModel = bake?.loadModel ?? null;
        const stored = mesh.geometry.getAttribute('position');
        this.positions = positions ?? new Float32Array(Array.from({ length: stored.count * 3 },
            (_, i) => stored.getComponent(Math.floor(i / 3), i % 3)));
        const geometry = mesh.geometry;
        const count = geometry.getAttribute('position').count;
        // Skinned, or animated (rigid): the core's palette moves it, an
        // animated node's part its one entry (the node's world: gltf_import.cpp).
        this.skinned = !!mesh.isSkinnedMesh && !!geometry.getAttribute('skinIndex');
        this.rigid = !this.skinned && placement === 'rigid';
        this.jointed = this.skinned || this.rigid;
        this.attributes = {};
        this.uniforms = {};
        if (this.jointed) {
            const joints = geometry.getAttribute('skinIndex');
            const weights = geometry.getAttribute('skinWeight');
            const j0 = new Uint32Array(count * 4), w0 = new Float32Array(count * 4);
            for (let i = 0; i < count; ++i)
                for (let c = 0; c < 4; ++c) {
                    j0[i * 4 + c] = this.skinned ? joints.getComponent(i, c) : 0;
                    w0[i * 4 + c] = this.skinned ? weights.getComponent(i, c) : c === 0 ? 1 : 0;
                }
            this.attributes.aJoints0 = unsignedAttribute(j0, 4);
            this.attributes.aJoints1 = unsignedAttribute(new Uint32Array(count * 4), 4);
            this.attributes.aWeights0 = new THREE.BufferAttribute(w0, 4);
            this.attributes.aWeights1 = new THREE.BufferAttribute(new Float32Array(count * 4), 4);
            this.entries = this.jointMatrices().length;
            this.palette = bufferTexture(this.entries * 6 * (motion ? 2 : 1));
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
            this.weightCount = n;
            this.weights = bufferTexture(n * (motion ? 2 : 1));
            this.uniforms.uMorphDeltas = { value: this.deltas };
            this.uniforms.uMorphWeights = { value: this.weights };
        }
        // The past pose's palette entries and weights follow the current ones.
        this.motion = motion && (this.jointed || this.morphed);
        this.past = null;
        this.uniforms.uPaletteSize = { value: this.entries ?? 0 };
        this.uniforms.uMorphWeightCount = { value: this.weightCount ?? 0 };
    }

    // The posed mesh's bounds (in the space modelMatrix takes to the
    // world), as the core takes them for its shell plan (DeformationBounds::at, core/src/mesh/pose.cpp): each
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
            if (this.jointed) {
                b.perJoint = this.jointMatrices().map(() => new THREE.Box3());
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
        if (!this.jointed && !this.morphed)
            return b.stored.clone();
        let grow = 0;
        if (this.morphed)
            this.mesh.morphTargetInfluences.forEach((w, k) => { grow += Math.abs(w) * (b.maxDelta[k] ?? 0); });
        const out = new THREE.Box3();
        if (!b.unskinned.isEmpty())
            out.union(b.unskinned.clone().expandByScalar(grow));
        if (this.jointed) {
            const joints = this.jointMatrices();
            b.perJoint.forEach((box, j) => {
                if (!box.isEmpty())
                    out.union(box.clone().expandByScalar(grow).applyMatrix4(joints[j]));
            });
        }
        return out;
    }

    // The root's world now (the file's space to the world): identity without one.
    rootWorld() {
        if (!this.root)
            return new THREE.Matrix4();
        this.root.updateWorldMatrix(true, false);
        return this.root.matrixWorld.clone();
    }

    // Each palette entry's transform now, the file's space to the file's
    // space (the core's pose.palette): a skinned mesh's joints, joint world x
    // inverse bind matrix, as glTF skins it (§3.7.3; three.js's
    // AttachedBindMode with GLTFLoader's identity bind matrix is the same);
    // an animated node's part, the node's world. (GLTFLoader binds with an
    // identity bind matrix in AttachedBindMode: three.js skins the same.)
    jointMatrices() {
        const rootInverse = this.rootWorld().invert();
        if (this.skinned) {
            const skeleton = this.mesh.skeleton;
            return skeleton.bones.map((bone, j) =>
                rootInverse.clone().multiply(bone.matrixWorld).multiply(skeleton.boneInverses[j]));
        }
        if (this.rigid) {
            this.mesh.updateWorldMatrix(true, false);
            return [rootInverse.multiply(this.mesh.matrixWorld)];
        }
        return [];
    }

    // The fur's model matrix: the file's space to the world (the root's
    // world, the core's model), and for a baked node what it has moved
    // since the load: its world now x its world at load, inverse, x the
    // root's at load.
    modelMatrix() {
        if (this.loadModel) {
            this.mesh.updateWorldMatrix(true, false);
            return this.mesh.matrixWorld.clone().multiply(this.loadModel);
        }
        return this.rootWorld();
    }

    // Frees the pose's textures.
    dispose() {
        for (const t of [this.palette, this.deltas, this.weights])
            t?.dispose();
    }

    // The defines of the variant.
    defines() {
        return [...(this.jointed ? ['FUR_SKIN'] : []), ...(this.morphed ? ['FUR_MORPH'] : [])];
    }

    // The pose now, taken as the pose a moment ago (the motion bend's: the
    // caller poses the mesh there first, FurMesh.setTime).
    capturePast() {
        this.past = {
            joints: this.jointed ? this.jointMatrices() : [],
            weights: this.morphed ? [...this.mesh.morphTargetInfluences] : [],
        };
    }

    // The pose now: the palette from the joints (jointMatrices), taken to
    // and from the fur's origin (the bounds' centre); the weights from the
    // mesh's influences; with the motion bend, the pose a moment ago after
    // them (capturePast; the pose now where none was captured: no bend).
    update() {
        if (this.jointed) {
            const toCentre = new THREE.Matrix4().makeTranslation(this.centre);
            const fromCentre = new THREE.Matrix4().makeTranslation(this.centre.clone().negate());
            const data = this.palette.image.data;
            const normal = new THREE.Matrix3();
            const write = (m, j) => {
                m = m.clone().premultiply(fromCentre).multiply(toCentre);
                const e = m.elements; // column-major
                for (let r = 0; r < 3; ++r)
                    data.set([e[r], e[4 + r], e[8 + r], e[12 + r]], (j * 6 + r) * 4);
                normal.setFromMatrix4(m);
                if (Math.abs(normal.determinant()) > 1e-300)
                    normal.invert().transpose();
                const n = normal.elements;
                for (let r = 0; r < 3; ++r)
                    data.set([n[r], n[3 + r], n[6 + r], 0], (j * 6 + 3 + r) * 4);
            };
            const now = this.jointMatrices();
            now.forEach(write);
            if (this.motion)
                (this.past?.joints ?? now).forEach((m, j) => write(m, this.entries + j));
            this.palette.needsUpdate = true;
        }
        if (this.morphed) {
            const data = this.weights.image.data;
            const now = this.mesh.morphTargetInfluences;
            now.forEach((w, k) => { data[k * 4] = w; });
            if (this.motion)
                (this.past?.weights ?? now).forEach((w, k) => { data[(this.weightCount + k) * 4] = w; });
            this.weights.needsUpdate = true;
        }
    }
}
