// A three.js mesh's fur, drawn as the core draws it (docs/design.md, "The
// original demo"): the mesh's triangles once (the base: diffuse x ramp(0)),
// then every shell in one instanced draw, blended over it, from the core's
// own shaders (assemble.js). Refuses by name what it cannot draw yet
// (fur_model.js, unsupportedFeatures).

import * as THREE from 'three';

import { assembleShader } from './assemble.js';
import { rampUniforms, shellFrame, unsupportedFeatures, variantDefines, windOf } from './fur_model.js';
import shaderSources from './shaders.js';

export class FurUnsupportedError extends Error {
    constructor(where, features) {
        super(`${where}: the three.js fur runtime cannot draw ${features.join('; ')}`);
        this.name = 'FurUnsupportedError';
        this.features = features;
    }
}

// A preset's texture as the core samples it: the values as stored (no
// colour conversion), repeating, linear, mipmapped only where the preset
// says so, v = 0 at the image's top row (glTF's, flipY false).
function furTexture(texture, mipmaps) {
    const t = texture ?? null;
    if (!t)
        return null;
    t.colorSpace = THREE.NoColorSpace;
    t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.magFilter = THREE.LinearFilter;
    t.minFilter = mipmaps ? THREE.LinearMipmapLinearFilter : THREE.LinearFilter;
    t.generateMipmaps = mipmaps;
    t.flipY = false;
    t.needsUpdate = true;
    return t;
}

const kWhite = new THREE.DataTexture(new Uint8Array([255, 255, 255, 255]), 1, 1);
kWhite.needsUpdate = true;

function uniformsFor(preset, furScale, textures) {
    const ramp = rampUniforms(preset);
    const t = preset.textures ?? {};
    const wind = windOf(preset);
    return {
        uModelViewProjection: { value: new THREE.Matrix4() },
        uMeshToFur: { value: 1 / furScale },
        uPhase: { value: 0 },
        uWaveScale: { value: 0 },
        uBend: { value: new THREE.Vector3() },
        uUvScale: { value: new THREE.Vector2(...(t.uvScale ?? [1, 1])) },
        uUvOffset: { value: new THREE.Vector2(...(t.uvOffset ?? [0, 0])) },
        uRampCount: { value: ramp.count },
        uRampMode: { value: ramp.mode },
        uRampPosition: { value: Array.from(ramp.positions) },
        uRampColour: {
            value: Array.from({ length: ramp.positions.length }, (_, i) =>
                new THREE.Vector4().fromArray(ramp.colours, i * 4)),
        },
        uLengthScale: { value: preset.length?.scale ?? 1 },
        uStiffness: { value: wind.stiffness },
        uShellSpacing: { value: 0 },
        uShellCount: { value: 1 },
        uFirstShell: { value: 0 },
        uAuthored: { value: 1 },
        uOpacityExponent: { value: 1 },
        uDiffuse: { value: textures.diffuse ?? kWhite },
        uAlphaMap: { value: textures.alpha ?? kWhite },
    };
}

// The fur of one three.js mesh (static: its geometry as stored, in the
// mesh's own space). `fur` is the extension object ({preset, furScale}),
// `textures` the slots' THREE.Textures by slot name.
export class FurMesh extends THREE.Group {
    constructor(mesh, fur, textures = {}, { where = 'fur' } = {}) {
        super();
        this.name = `${mesh.name || 'mesh'} fur`;
        const preset = fur.preset;
        const refused = unsupportedFeatures(preset);
        if (mesh.isSkinnedMesh)
            refused.push('a skinned mesh');
        if (mesh.morphTargetInfluences && mesh.morphTargetInfluences.length > 0)
            refused.push('morph targets');
        if (refused.length > 0)
            throw new FurUnsupportedError(where, refused);
        if (!(fur.furScale > 0))
            throw new Error(`${where}: furScale ${fur.furScale} is not a number above 0`);
        this.preset = preset;
        this.furScale = fur.furScale;
        this.timeSeconds = 0;

        const mipmaps = !!preset.textures?.mipmaps;
        const tex = {
            diffuse: furTexture(textures.diffuse, mipmaps),
            alpha: furTexture(textures.alpha, mipmaps),
        };
        // The core stores positions from the bounds' centre: the fur's
        // sway, a function of the position, is evaluated there.
        const source = mesh.geometry;
        source.computeBoundingBox();
        this.centre = source.boundingBox.getCenter(new THREE.Vector3());
        const geometry = new THREE.BufferGeometry();
        const position = source.getAttribute('position');
        const centred = new Float32Array(position.count * 3);
        for (let i = 0; i < position.count; ++i) {
            centred[i * 3] = position.getX(i) - this.centre.x;
            centred[i * 3 + 1] = position.getY(i) - this.centre.y;
            centred[i * 3 + 2] = position.getZ(i) - this.centre.z;
        }
        geometry.setAttribute('aPosition', new THREE.BufferAttribute(centred, 3));
        geometry.setAttribute('aNormal', source.getAttribute('normal'));
        geometry.setAttribute('aUv', source.getAttribute('uv') ??
            new THREE.BufferAttribute(new Float32Array(position.count * 2), 2));
        if (source.index)
            geometry.setIndex(source.index);
        geometry.boundingSphere = null;

        this.frame = shellFrame(preset, 0);
        const defines = variantDefines(preset, this.frame);
        this.uniforms = uniformsFor(preset, this.furScale, tex);
        const material = (entry, variant, shells) => new THREE.RawShaderMaterial({
            glslVersion: THREE.GLSL3,
            vertexShader: assembleShader(entry, shaderSources, variant, { version: false }),
            fragmentShader: assembleShader('fur.frag', shaderSources, variant, { version: false }),
            uniforms: this.uniforms,
            depthTest: true,
            depthWrite: true,
            depthFunc: THREE.LessDepth,
            // The base culls back faces; the shells draw both, blended as
            // the core blends them (the target's alpha kept).
            side: shells ? THREE.DoubleSide : THREE.FrontSide,
            forceSinglePass: true, // both sides in one draw, in the mesh's order, as the core draws them
            transparent: shells,
            blending: shells ? THREE.CustomBlending : THREE.NoBlending,
            blendEquation: THREE.AddEquation,
            blendSrc: THREE.SrcAlphaFactor,
            blendDst: THREE.OneMinusSrcAlphaFactor,
            blendEquationAlpha: THREE.AddEquation,
            blendSrcAlpha: THREE.ZeroFactor,
            blendDstAlpha: THREE.OneFactor,
        });
        const base = new THREE.Mesh(geometry, material('base.vert', defines.base, false));
        // Every shell one instance of the mesh's triangles.
        const shellGeometry = new THREE.InstancedBufferGeometry();
        for (const name of ['aPosition', 'aNormal', 'aUv'])
            shellGeometry.setAttribute(name, geometry.getAttribute(name));
        shellGeometry.setIndex(geometry.getIndex());
        shellGeometry.instanceCount = this.frame.drawn;
        const shells = new THREE.Mesh(shellGeometry, material('shells.vert', defines.shells, true));
        base.name = 'fur base';
        shells.name = 'fur shells';
        for (const m of [base, shells]) {
            m.frustumCulled = false;
            m.onBeforeRender = (renderer, scene, camera) => this.beforeRender(m, camera);
        }
        base.renderOrder = mesh.renderOrder;
        shells.renderOrder = mesh.renderOrder + 1; // over the base, as the core draws them
        this.add(base, shells);
        this.base = base;
        this.shells = shells;
        this.mesh = mesh;
        this.setTime(0);
    }

    // The wind at this time (seconds since the fur began).
    setTime(timeSeconds) {
        this.timeSeconds = timeSeconds;
        const f = shellFrame(this.preset, timeSeconds);
        this.frame = f;
        const u = this.uniforms;
        u.uPhase.value = f.phase;
        u.uWaveScale.value = f.waveScale;
        u.uBend.value.fromArray(f.bend);
        u.uShellSpacing.value = f.spacing;
        u.uShellCount.value = f.drawn;
        u.uAuthored.value = f.authored;
        u.uOpacityExponent.value = f.opacityExponent;
    }

    // The model-view-projection composed as the core composes it, in
    // double (JavaScript's numbers): projection x view x the mesh's world
    // x the bounds' centre x the fur scale (the shaders grow the fur in
    // preset units, uMeshToFur taking the mesh there).
    beforeRender(object, camera) {
        const model = new THREE.Matrix4()
            .multiplyMatrices(object.matrixWorld, new THREE.Matrix4().makeTranslation(this.centre))
            .multiply(new THREE.Matrix4().makeScale(this.furScale, this.furScale, this.furScale));
        this.uniforms.uModelViewProjection.value
            .multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse)
            .multiply(model);
    }
}
