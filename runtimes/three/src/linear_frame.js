// A frame lit in linear light, as the core draws a lit preset's
// (docs/shading.md, "Linear light"): the scene drawn into a half-float
// target, so no shell's linear colour rounds to 8 bits as the shells blend,
// then resolved into the renderer's target by the core's own resolve
// (shaders/dither.frag: the exposure, the tone curve, the sRGB encoding and
// an 8 x 8 ordered dither, in that order). The background comes out as the
// colour given: the target is cleared to its inverse through all that.

import * as THREE from 'three';

import { assembleShader } from './assemble.js';
import { srgbToLinear } from './fur_model.js';
import shaderSources from './shaders.js';

// Narkowicz's ACES fit's constants (fur/lighting/tone_mapping.hpp).
const kA = 2.51, kB = 0.03, kC = 2.43, kD = 0.59, kE = 0.14;

// The tone curve's inverse at y in [0, 1] (the core's toneMappedInverse).
export function toneMappedInverse(y, curve) {
    const v = Math.min(Math.max(y, 0), 1);
    if (curve !== 'filmic')
        return v;
    const qa = kA - kC * v, qb = kB - kD * v, qc = -kE * v;
    return (-qb + Math.sqrt(qb * qb - 4 * qa * qc)) / (2 * qa);
}

export class FurLinearFrame {
    // `exposure` in stops, `toneMapping` 'none' or 'filmic' (a stage's look,
    // docs/shading.md); `samples` multisamples the linear target;
    // `background` the sRGB colour the frame shows behind the scene.
    // `linear` false: a float frame of unlit fur (a close-up's added
    // shells blend in it, as the core's do), its values as blended, not
    // encoded and not graded, only dithered.
    constructor(renderer, {
        exposure = 0, toneMapping = 'none', samples = 0, background = [0.3, 0.3, 0.3], linear = true,
    } = {}) {
        if (toneMapping !== 'none' && toneMapping !== 'filmic')
            throw new Error(`FurLinearFrame: toneMapping "${toneMapping}" is neither "none" nor "filmic"`);
        this.renderer = renderer;
        this.linear = linear;
        this.exposure = linear ? exposure : 0;
        this.toneMapping = linear ? toneMapping : 'none';
        this.background = background;
        this.target = new THREE.WebGLRenderTarget(1, 1, {
            type: THREE.HalfFloatType,
            format: THREE.RGBAFormat,
            colorSpace: THREE.LinearSRGBColorSpace,
            minFilter: THREE.NearestFilter,
            magFilter: THREE.NearestFilter,
            depthBuffer: true,
            samples,
        });
        this.material = new THREE.RawShaderMaterial({
            glslVersion: THREE.GLSL3,
            vertexShader: assembleShader('viewport.vert', shaderSources, [], { version: false }),
            fragmentShader: assembleShader('dither.frag', shaderSources, [], { version: false }),
            uniforms: {
                uFloatColour: { value: this.target.texture },
                uOrigin: { value: [0, 0] },
                uExposure: { value: 1 },
                uFilmic: { value: 0 },
                uEncodeSrgb: { value: linear ? 1 : 0 },
            },
            depthTest: false,
            depthWrite: false,
            blending: THREE.NoBlending,
        });
        // viewport.vert makes its one triangle from gl_VertexID: three
        // vertices whose values it never reads.
        const geometry = new THREE.BufferGeometry();
        geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
        this.triangle = new THREE.Mesh(geometry, this.material);
        this.triangle.frustumCulled = false;
        this.resolveScene = new THREE.Scene();
        this.resolveScene.add(this.triangle);
        this.resolveCamera = new THREE.OrthographicCamera();
    }

    // The linear value the target is cleared to, so that the resolve gives
    // the background back.
    clearValue() {
        if (!this.linear)
            return [...this.background];
        const scale = Math.pow(2, this.exposure);
        return this.background.map((c) => toneMappedInverse(srgbToLinear(c), this.toneMapping) / scale);
    }

    // `scene` from `camera` into the linear target, then resolved into the
    // renderer's current target (the canvas when none is set).
    render(scene, camera) {
        const renderer = this.renderer;
        const size = renderer.getDrawingBufferSize(new THREE.Vector2());
        if (this.target.width !== size.x || this.target.height !== size.y)
            this.target.setSize(size.x, size.y);
        const output = renderer.getRenderTarget();
        const clearColour = renderer.getClearColor(new THREE.Color());
        const clearAlpha = renderer.getClearAlpha();
        renderer.setRenderTarget(this.target);
        renderer.setClearColor(new THREE.Color().setRGB(...this.clearValue()), 1);
        renderer.clear();
        const autoClear = renderer.autoClear;
        renderer.autoClear = false;
        renderer.render(scene, camera);
        renderer.autoClear = autoClear;
        renderer.setRenderTarget(output);
        renderer.setClearColor(clearColour, clearAlpha); // (three.js converts it for the target current now)
        const u = this.material.uniforms;
        u.uExposure.value = Math.pow(2, this.exposure);
        u.uFilmic.value = this.toneMapping === 'filmic' ? 1 : 0;
        renderer.render(this.resolveScene, this.resolveCamera);
    }

    dispose() {
        this.target.dispose();
        this.material.dispose();
        this.triangle.geometry.dispose();
    }
}

// A frame of fur drawn as the core draws it, whatever the fur asks: lit fur
// (the hair model) through a FurLinearFrame; unlit fur straight into the
// renderer's target, its values as the core writes them (no colour
// management: the original demo's), unless a close-up adds shells, which
// then blend in a float frame as the core's do. `furs` the fur objects
// (gltf.userData.furs); the other options as FurLinearFrame's, `background`
// (sRGB) by default the renderer's clear colour.
export class FurFrame {
    constructor(renderer, furs, { exposure = 0, toneMapping = 'none', samples = 0, background = null } = {}) {
        this.renderer = renderer;
        this.furs = furs;
        this.options = { exposure, toneMapping, samples };
        this.background = background;
        this.litFrame = null;
        this.closeUpFrame = null;
    }

    // The background as it comes out, sRGB.
    backgroundNow() {
        if (this.background)
            return this.background;
        const c = this.renderer.getClearColor(new THREE.Color()).getRGB({ r: 0, g: 0, b: 0 }, THREE.SRGBColorSpace);
        return [c.r, c.g, c.b];
    }

    render(scene, camera) {
        const renderer = this.renderer;
        if (this.furs.some((f) => f.lit)) {
            this.litFrame ??= new FurLinearFrame(renderer, { ...this.options, background: this.backgroundNow() });
            this.litFrame.background = this.backgroundNow();
            return this.litFrame.render(scene, camera);
        }
        const target = renderer.getRenderTarget();
        const height = target ? target.height : renderer.getDrawingBufferSize(new THREE.Vector2()).y;
        // The pose now (the bones' worlds), as the draw will see it.
        scene.updateMatrixWorld();
        if (this.furs.some((f) => f.planFrame(camera, height).added)) {
            this.closeUpFrame ??= new FurLinearFrame(renderer, { ...this.options, linear: false });
            this.closeUpFrame.background = this.backgroundNow();
            return this.closeUpFrame.render(scene, camera);
        }
        return renderer.render(scene, camera);
    }

    dispose() {
        this.litFrame?.dispose();
        this.closeUpFrame?.dispose();
    }
}
