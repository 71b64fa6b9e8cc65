// A three.js mesh's fur, drawn as the core draws it (docs/design.md, "The
// original demo"): the mesh's triangles once (the base: diffuse x ramp(0)),
// then every shell in one instanced draw, blended over it, from the core's
// own shaders (assemble.js). Refuses by name what it cannot draw yet
// (fur_model.js, unsupportedFeatures).

import * as THREE from 'three';

import { assembleShader } from './assemble.js';
import { finIndices } from './fins.js';
import { FurDeformation } from './fur_deform.js';
import { emptyStage, stageFromScene } from './fur_lights.js';
import { maxFurReach, planShells } from './shell_plan.js';
import { corePositions, fileWorld } from './placement.js';
import { imagePixels, maskTexture } from './slot_channels.js';
import { vertexUnitsPerUv } from './uv_islands.js';
import {
    authoredShellColours, combsWithMap, groomOf, groomed, isLit, kMaxLights, materialUniforms, rampUniforms,
    kMotionSampleSeconds, motionOf, shellFrame, tilesByIsland, unsupportedFeatures, variantDefines, windOf,
} from './fur_model.js';
import shaderSources from './shaders.js';

export class FurUnsupportedError extends Error {
    constructor(where, features) {
        super(`${where}: the three.js fur runtime cannot draw ${features.join('; ')}`);
        this.name = 'FurUnsupportedError';
        this.features = features;
    }
}

// A preset's texture as the core samples it: repeating, linear, mipmapped
// only where the preset says so, v = 0 at the image's top row (glTF's,
// flipY false); the values as stored, or with `srgb` decoded from sRGB as
// they are read (a lit preset's colours: the GPU decodes an SRGB8_ALPHA8
// texture before filtering, as the core's sRGB copy).
function furTexture(texture, mipmaps, srgb = false) {
    const t = texture ?? null;
    if (!t)
        return null;
    t.colorSpace = srgb ? THREE.SRGBColorSpace : THREE.NoColorSpace;
    t.wrapS = t.wrapT = THREE.RepeatWrapping;
    t.magFilter = THREE.LinearFilter;
    t.minFilter = mipmaps ? THREE.LinearMipmapLinearFilter : THREE.LinearFilter;
    t.generateMipmaps = mipmaps;
    t.flipY = false;
    t.needsUpdate = true;
    return t;
}

// Normals baked by the node's normal matrix, unit length (the core's importer's).
function bakedNormals(normals, normalMatrix) {
    const out = new Float32Array(normals.count * 3);
    const n = new THREE.Vector3();
    for (let i = 0; i < normals.count; ++i) {
        n.fromBufferAttribute(normals, i).applyMatrix3(normalMatrix);
        const length = n.length();
        (length > 1e-30 ? n.divideScalar(length) : n.set(0, 0, 1)).toArray(out, i * 3);
    }
    return new THREE.BufferAttribute(out, 3);
}

// Tangents baked by the node's linear part, kept orthogonal to the baked
// normal, their handedness flipped by a mirroring transform (the core's).
function bakedTangents(tangents, linear, normals, mirrored) {
    const out = new Float32Array(tangents.count * 4);
    const t = new THREE.Vector3();
    const n = new THREE.Vector3();
    for (let i = 0; i < tangents.count; ++i) {
        t.set(tangents.getX(i), tangents.getY(i), tangents.getZ(i)).applyMatrix3(linear);
        n.fromBufferAttribute(normals, i);
        t.addScaledVector(n, -n.dot(t));
        const length = t.length();
        if (length > 1e-12)
            t.divideScalar(length).toArray(out, i * 4);
        else
            out.set([1, 0, 0], i * 4);
        out[i * 4 + 3] = (tangents.getW(i) < 0) !== mirrored ? -1 : 1;
    }
    return new THREE.BufferAttribute(out, 4);
}

// What a bare part is drawn with: lit (the stage's lights), no fur.
function barePreset(mipmaps) {
    return { shading: { model: 'hair' }, shells: { layers: 1 }, wind: { waveScale: 0 }, textures: { mipmaps } };
}

// A material's colour for the bare pass, as the core uploads it (core/src/
// material/base_colours.cpp): its base colour texture times its colour
// factor (and opacity) on every channel, or the factor alone as one 8-bit
// texel (glTF's factors are linear already). A copy: the material keeps
// its own.
function bareColour(material) {
    const c = material?.color ?? new THREE.Color(1, 1, 1);
    const factor = [c.r, c.g, c.b, material?.opacity ?? 1];
    const map = material?.map;
    if (map && factor.every((f) => f === 1)) {
        const t = map.clone();
        t.needsUpdate = true;
        return t;
    }
    const byte = (v) => Math.min(Math.max(Math.round(v * 255), 0), 255);
    if (map?.image) {
        const pixels = map.image.data ?? imagePixels(map.image);
        const out = new Uint8Array(pixels.length);
        for (let i = 0; i < pixels.length; ++i)
            out[i] = byte(pixels[i] / 255 * factor[i % 4]);
        const t = new THREE.DataTexture(out, map.image.width, map.image.height);
        t.needsUpdate = true;
        return t;
    }
    const t = new THREE.DataTexture(new Uint8Array(factor.map(byte)), 1, 1);
    t.userData.factorOnly = true; // linear already: not decoded in a linear frame
    t.needsUpdate = true;
    return t;
}

function topAncestor(object) {
    while (object.parent)
        object = object.parent;
    return object;
}

// The entry's vertex shader and fur.frag, for a variant's defines.
function shaderText(entry, defines) {
    return {
        vertexShader: assembleShader(entry, shaderSources, defines, { version: false }),
        fragmentShader: assembleShader('fur.frag', shaderSources, defines, { version: false }),
    };
}

const kWhite = new THREE.DataTexture(new Uint8Array([255, 255, 255, 255]), 1, 1);
kWhite.needsUpdate = true;

function uniformsFor(preset, furScale, textures) {
    const stage = emptyStage();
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
        uFinTipFirst: { value: 0 },
        uDiffuse: { value: textures.diffuse ?? kWhite },
        uAlphaMap: { value: textures.alpha ?? kWhite },
        uDirectionMap: { value: textures.direction ?? kWhite },
        uLengthMap: { value: textures.length ?? kWhite },
        uGravity: { value: new THREE.Vector3(0, 0, -1) },
        uViewportHalf: { value: new THREE.Vector2(1, 1) },
        // The lit model's frame (set each frame from the scene's lights).
        uModelLinear: { value: new THREE.Matrix3() },
        uNormalMatrix: { value: new THREE.Matrix3() },
        uEyeFromOrigin: { value: new THREE.Vector3() },
        uAmbientSH: { value: stage.sh },
        uLightDirection: { value: stage.directions },
        uLightRadiance: { value: stage.radiance },
        ...Object.fromEntries(Object.entries(materialUniforms(preset)).map(([name, v]) => [name, {
            value: Array.isArray(v) ? new (v.length === 2 ? THREE.Vector2 : THREE.Vector3)(...v) : v,
        }])),
    };
}

// The fur of one three.js mesh, its vertices placed as the core places
// them (placement.js) and posed as three.js poses the mesh (fur_deform.js).
// `fur` is the extension object ({preset, furScale, up}), `textures` the
// slots' THREE.Textures by slot name. dispose() frees what it made.
export class FurMesh extends THREE.Group {
    // `bare` ({ linear, mipmaps }): instead of fur, a part without it drawn
    // as the core draws one (its material's colour, Lambert and the ambient
    // under the scene's lights; docs/shading.md, "The base mesh"): in a
    // frame lit in linear light (a lit preset's) its colour texture decoded
    // from sRGB, else its values as stored; `fur` then only gives the up.
    // `scene` ({ placement, origin, root }, the plugin's): where the core
    // places this mesh's vertices, the file's origin and its root (the
    // glTF scene: its space the core's model space; placement.js); without
    // it the vertices as stored and moved by their world, from their own
    // bounds' centre, the world the file's space.
    constructor(mesh, fur, textures = {}, { where = 'fur', bare = null, scene = null } = {}) {
        super();
        this.name = `${mesh.name || 'mesh'} ${bare ? 'bare' : 'fur'}`;
        this.isFurMesh = true;
        this.bare = bare;
        this.companions = []; // the file's other meshes (furBounds)
        if (bare) {
            fur = { preset: barePreset(bare.mipmaps), furScale: 1, up: fur?.up };
            textures = { diffuse: bareColour(mesh.material) };
        }
        const preset = fur.preset;
        // The mesh's own colour under the fur: its material's, as a bare part's.
        if (!bare && preset.textures?.diffuse?.source === 'mesh')
            textures = { ...textures, diffuse: bareColour(mesh.material) };
        const refused = unsupportedFeatures(preset);
        if (combsWithMap(preset) && !mesh.geometry.getAttribute('tangent'))
            refused.push('/textures/direction on a mesh without tangents (glTF TANGENT): combing by the map');
        if (refused.length > 0)
            throw new FurUnsupportedError(where, refused);
        if (!(fur.furScale > 0))
            throw new Error(`${where}: furScale ${fur.furScale} is not a number above 0`);
        this.preset = preset;
        this.furScale = fur.furScale;
        this.timeSeconds = 0;
        // Lit (the hair model): in linear light under the scene's lights;
        // draw the scene through a FurLinearFrame (linear_frame.js).
        this.lit = isLit(preset);
        this.warnings = new Set();

        const mipmaps = !!preset.textures?.mipmaps;
        const diffuseSlot = preset.textures?.diffuse ?? {};
        const meshColour = !!bare || diffuseSlot.source === 'mesh';
        const decode = meshColour ? (bare ? bare.linear : this.lit) && !textures.diffuse?.userData.factorOnly
            : this.lit && diffuseSlot.colourSpace !== 'linear';
        // The masks' channels as the core reads them (slot_channels.js); the
        // length map's largest value bounds the fur (its reach, the plan).
        const slots = preset.textures ?? {};
        const length = preset.length ?? {};
        const lengthMap = length.source === 'texture' && textures.length
            ? maskTexture(textures.length, slots.length?.channel) : null;
        const tex = {
            diffuse: furTexture(textures.diffuse, mipmaps, decode),
            alpha: furTexture(textures.alpha && maskTexture(textures.alpha, slots.alpha?.channel).texture, mipmaps),
            direction: furTexture(textures.direction, mipmaps),
            length: lengthMap ? furTexture(lengthMap.texture, mipmaps) : null,
        };
        this.maxLength = lengthMap ? lengthMap.max : 1;
        // The textures made here, not the loader's (dispose).
        this.ownTextures = [tex.diffuse, tex.alpha, tex.length].filter((t) => t?.isDataTexture ||
            (t && meshColour && t === tex.diffuse));
        // The mesh's up (a built-in shape's +Z from the extension, glTF's
        // +Y): gravity's default is its reverse.
        this.up = new THREE.Vector3(...(fur.up ?? [0, 1, 0])).normalize();
        // The vertices where the core stores them (placement.js): baked into
        // the scene at load for a static node, as stored for an animated
        // one or a skinned mesh; from the file's origin (the plugin's), else
        // from this mesh's own bounds' centre. The sway, a function of the
        // position, is evaluated there, as fur render evaluates it.
        const source = mesh.geometry;
        const position = source.getAttribute('position');
        const root = scene?.root ?? null;
        this.placement = scene?.placement ?? (mesh.isSkinnedMesh ? 'skinned' : 'rigid');
        const baked = this.placement === 'baked';
        const stored = corePositions(mesh, this.placement, root);
        this.centre = scene?.origin?.clone() ??
            new THREE.Box3().setFromArray(stored).getCenter(new THREE.Vector3());
        const geometry = new THREE.BufferGeometry();
        const centred = new Float32Array(stored.length);
        for (let i = 0; i < stored.length; i += 3) {
            centred[i] = stored[i] - this.centre.x;
            centred[i + 1] = stored[i + 1] - this.centre.y;
            centred[i + 2] = stored[i + 2] - this.centre.z;
        }
        geometry.setAttribute('aPosition', new THREE.BufferAttribute(centred, 3));
        // A baked node's transform in the file at load: its normals',
        // tangents' and morph deltas' too.
        const linear = new THREE.Matrix3().setFromMatrix4(fileWorld(mesh, root));
        const mirrored = baked && linear.determinant() < 0;
        const normalMatrix = linear.clone().invert().transpose();
        const normals = source.getAttribute('normal');
        geometry.setAttribute('aNormal', baked && normals ? bakedNormals(normals, normalMatrix) : normals);
        geometry.setAttribute('aUv', source.getAttribute('uv') ??
            new THREE.BufferAttribute(new Float32Array(position.count * 2), 2));
        // Per-vertex length: _FURLENGTH, else COLOR_0's red (the core's
        // importer's choice), never below 0.
        const factors = source.getAttribute('_furlength') ?? source.getAttribute('color');
        this.lengthVertex = length.source === 'vertex' && !!factors;
        if (this.lengthVertex) {
            const values = new Float32Array(position.count);
            for (let i = 0; i < position.count; ++i)
                values[i] = Math.max(factors.getX(i), 0);
            geometry.setAttribute('aLength', new THREE.BufferAttribute(values, 1));
            this.maxLength = values.reduce((a, b) => Math.max(a, b), 0);
        }
        if (groomed(preset)) {
            // Gravity alone needs no tangent: where none is, the shader's own fallback.
            const tangents = source.getAttribute('tangent');
            geometry.setAttribute('aTangent', !tangents
                ? new THREE.BufferAttribute(new Float32Array(position.count * 4), 4)
                : baked ? bakedTangents(tangents, linear, geometry.getAttribute('aNormal'), mirrored) : tangents);
        }
        // A skinned or morphed mesh: its pose, three.js's (fur_deform.js).
        // Where baked, the model keeps the baked vertices where the node is:
        // its world now x (its world at load)^-1 x the root's at load.
        const loadModel = baked
            ? mesh.matrixWorld.clone().invert().multiply(root ? root.matrixWorld : new THREE.Matrix4()) : null;
        this.deformation = new FurDeformation(mesh, this.centre, {
            positions: stored, placement: this.placement, root,
            bake: baked ? { linear, normalMatrix, loadModel } : null, motion: !bare && motionOf(preset).on,
        });
        for (const [name, attribute] of Object.entries(this.deformation.attributes))
            geometry.setAttribute(name, attribute);
        // Triangles: a mirroring bake turns them back, as the core's importer does.
        const triangles = source.index ? Array.from(source.index.array)
            : Array.from({ length: position.count }, (_, i) => i);
        if (mirrored)
            for (let t = 0; t + 2 < triangles.length; t += 3)
                [triangles[t + 1], triangles[t + 2]] = [triangles[t + 2], triangles[t + 1]];
        geometry.setIndex(triangles); // (a non-indexed primitive too: the draw takes its count from it)
        // Tiling by real size: each vertex its UV island's mesh units per UV unit.
        if (tilesByIsland(preset))
            geometry.setAttribute('aUnitsPerUv', new THREE.BufferAttribute(vertexUnitsPerUv(stored,
                Float32Array.from({ length: position.count * 2 },
                    (_, i) => geometry.getAttribute('aUv').getComponent(i >> 1, i & 1)), triangles), 1));
        geometry.boundingSphere = null;

        this.frame = shellFrame(preset, 0);
        this.lights = 0;
        this.drawnShells = undefined; // the preset's count, until a close-up adds shells (planFrame)
        this.added = false;
        const defines = this.variant();
        this.uniforms = { ...uniformsFor(preset, this.furScale, tex), ...this.deformation.uniforms };
        this.poseFrame = -1;
        const material = (entry, variant, shells, depthWrite = true) => new THREE.RawShaderMaterial({
            glslVersion: THREE.GLSL3,
            ...shaderText(entry, variant),
            uniforms: this.uniforms,
            depthTest: true,
            depthWrite,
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
        for (const [name, attribute] of Object.entries(geometry.attributes))
            shellGeometry.setAttribute(name, attribute);
        shellGeometry.setIndex(geometry.getIndex());
        shellGeometry.instanceCount = this.frame.drawn; // (setTime sets it per frame)
        // (A bare part has no shell pass: its shells are made but never drawn.)
        const shells = new THREE.Mesh(shellGeometry, material(this.shellEntry(), defines.shells ?? [], true));
        // Shell groups' colours: authored shell j's ramp colour, a uniform block.
        const colours = authoredShellColours(preset);
        const group = new THREE.UniformsGroup();
        group.setName('ShellColours');
        group.add(new THREE.Uniform(Array.from({ length: colours.length / 4 },
            (_, j) => new THREE.Vector4().fromArray(colours, j * 4))));
        this.shellColours = group; // attached where the variant declares the block (refreshVariant)
        shells.material.uniformsGroups = this.shellEntry() === 'grouped.vert' ? [group] : [];
        base.name = 'fur base';
        shells.name = 'fur shells';
        // Fins (docs/strand-shape.md): a quad on each edge over the mesh's
        // vertices taken twice, drawn after the base and before the
        // shells, depth-tested, writing no depth.
        let fins = null;
        if (defines.fins) {
            const finGeometry = new THREE.BufferGeometry();
            for (const [name, from] of Object.entries(geometry.attributes)) {
                const size = from.itemSize;
                // (Values as read, denormalized: floats, but integers stay integers.)
                const twice = from.gpuType === THREE.IntType ? new from.array.constructor(from.count * size * 2)
                    : new Float32Array(from.count * size * 2);
                for (let i = 0; i < from.count; ++i)
                    for (let c = 0; c < size; ++c)
                        twice[i * size + c] = twice[(from.count + i) * size + c] = from.getComponent(i, c);
                const attribute = new THREE.BufferAttribute(twice, size);
                attribute.gpuType = from.gpuType;
                finGeometry.setAttribute(name, attribute);
            }
            finGeometry.setIndex(new THREE.BufferAttribute(finIndices(stored, triangles, position.count), 1));
            this.uniforms.uFinTipFirst.value = position.count;
            fins = new THREE.Mesh(finGeometry, material('fins.vert', defines.fins, true, false));
            fins.name = 'fur fins';
        }
        this.passes = bare ? [[base, () => 'base.vert', 'base']]
            : [[base, () => 'base.vert', 'base'], ...(fins ? [[fins, () => 'fins.vert', 'fins']] : []),
                [shells, () => this.shellEntry(), 'shells']];
        if (bare)
            this.uniforms.uOcclusion.value = 0; // the root's occlusion is the fur's, not a bare part's
        this.passes.forEach(([m], i) => {
            m.frustumCulled = false;
            m.onBeforeRender = (renderer, scene, camera) => this.beforeRender(m, renderer, scene, camera);
            m.renderOrder = mesh.renderOrder + i; // in the core's order: base, fins, shells
            this.add(m);
        });
        this.base = base;
        this.fins = fins;
        this.shells = shells;
        this.variantKey = JSON.stringify(defines);
        this.mesh = mesh;
        this.setTime(0);
    }

    // The wind at this time (seconds since the fur began). With `mixer`
    // (the THREE.AnimationMixer posing the mesh) and a preset with the
    // motion bend, the pose kMotionSampleSeconds before is taken too, as the
    // core takes it (the mixer left at `timeSeconds`).
    setTime(timeSeconds, mixer = null) {
        if (mixer && this.deformation?.motion) {
            const root = this.deformation.root ?? topAncestor(this.mesh);
            mixer.setTime(timeSeconds - kMotionSampleSeconds);
            root.updateMatrixWorld(true);
            this.deformation.capturePast();
            mixer.setTime(timeSeconds);
            root.updateMatrixWorld(true);
        }
        this.timeSeconds = timeSeconds;
        const f = shellFrame(this.preset, timeSeconds, this.drawnShells);
        this.frame = f;
        this.shells.geometry.instanceCount = f.drawn;
        const u = this.uniforms;
        u.uPhase.value = f.phase;
        u.uWaveScale.value = f.waveScale;
        u.uBend.value.fromArray(f.bend);
        u.uShellSpacing.value = f.spacing;
        u.uShellCount.value = f.drawn;
        u.uAuthored.value = f.authored;
        u.uOpacityExponent.value = f.opacityExponent;
    }

    // The shell pass's vertex shader: each drawn shell its group's where
    // fewer are drawn than authored (opacity corrected), else one shell.
    shellEntry() {
        const f = this.frame;
        return f.opacityCorrected && f.drawn < f.authored ? 'grouped.vert' : 'shells.vert';
    }

    // Each pass's #defines: the preset's variant for the lights now, posed
    // where the mesh is.
    variant() {
        const defines = variantDefines(this.preset, this.frame, this.lights, { lengthVertex: this.lengthVertex });
        const pose = this.deformation.defines();
        if (this.bare)
            return { base: [...defines.base, 'FUR_BARE', 'FUR_MESH_COLOUR', ...pose], shells: null, fins: null };
        // The motion bend where the pose a moment ago is known (setTime's mixer).
        const motion = this.deformation.motion && this.deformation.past ? ['FUR_MOTION'] : [];
        for (const pass of ['shells', 'fins'])
            if (defines[pass])
                defines[pass].push(...motion);
        for (const pass of ['base', 'shells', 'fins'])
            if (defines[pass])
                defines[pass].push(...pose);
        return defines;
    }

    // Frees the fur's geometries, programs, uniform block and the textures
    // it made (the file's own textures are the loader's).
    dispose() {
        const geometries = new Set(this.passes.map(([m]) => m.geometry));
        geometries.add(this.shells.geometry);
        for (const g of geometries)
            g.dispose();
        for (const m of new Set([...this.passes.map(([mesh]) => mesh.material), this.shells.material]))
            m.dispose();
        this.shellColours.dispose();
        for (const t of this.ownTextures)
            t.dispose();
        this.deformation.dispose();
    }

    // What the fur draws otherwise than asked (fur_lights.js): said once each.
    warn(text) {
        if (this.warnings.has(text))
            return;
        this.warnings.add(text);
        console.warn(`${this.name}: ${text}`);
    }

    // The model-view-projection composed as the core composes it, in
    // double (JavaScript's numbers): projection x view x the mesh's world
    // x the bounds' centre x the fur scale (the shaders grow the fur in
    // preset units, uMeshToFur taking the mesh there). Lit: the model's
    // linear part and its normal matrix, the eye from the model's origin,
    // and the stage from the scene's lights, the shader variant following
    // their count.
    beforeRender(object, renderer, scene, camera) {
        const model = new THREE.Matrix4()
            .multiplyMatrices(this.deformation.modelMatrix(), new THREE.Matrix4().makeTranslation(this.centre))
            .multiply(new THREE.Matrix4().makeScale(this.furScale, this.furScale, this.furScale));
        const u = this.uniforms;
        u.uModelViewProjection.value
            .multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse)
            .multiply(model);
        // The pass's world is the fur's model: three.js takes its front faces
        // from its sign (a baked mirroring node's triangles are turned back
        // already, placement.js).
        object.matrixWorld.copy(model);
        const viewport = renderer.getCurrentViewport(new THREE.Vector4());
        u.uViewportHalf.value.set(viewport.z / 2, viewport.w / 2);
        if (renderer.info.render.frame !== this.poseFrame) {
            this.poseFrame = renderer.info.render.frame;
            this.deformation.update();
            // Gravity, a world direction, in the mesh's space: fur hangs down as the model turns.
            const g = groomOf(this.preset).gravityDirection;
            const world = g ? new THREE.Vector3(...g).normalize() : this.up.clone().negate();
            const linear = new THREE.Matrix3().setFromMatrix4(model);
            u.uGravity.value.copy(Math.abs(linear.determinant()) > 1e-300
                ? world.applyMatrix3(linear.invert()).normalize() : world);
            const target = renderer.getRenderTarget();
            this.planFrame(camera, target ? target.height : renderer.getDrawingBufferSize(new THREE.Vector2()).y);
        }
        // The model's linear part, its normal matrix and the eye from its
        // origin: the lighting's, and the fins' fade whether lit or not.
        const origin = new THREE.Vector3().setFromMatrixPosition(model);
        u.uModelLinear.value.setFromMatrix4(model);
        const normal = u.uModelLinear.value.clone();
        u.uNormalMatrix.value.copy(Math.abs(normal.determinant()) > 1e-300 ? normal.invert().transpose() : normal);
        u.uEyeFromOrigin.value.setFromMatrixPosition(camera.matrixWorld).sub(origin);
        if (!this.lit) {
            this.refreshVariant();
            return;
        }
        const stage = stageFromScene(scene, origin, (text) => this.warn(text));
        for (let i = 0; i < kMaxLights; ++i) {
            u.uLightDirection.value[i].copy(stage.directions[i]);
            u.uLightRadiance.value[i].copy(stage.radiance[i]);
        }
        stage.sh.forEach((c, j) => u.uAmbientSH.value[j].copy(c));
        this.lights = stage.count;
        this.refreshVariant();
    }

    // The shells this frame draws from `camera` into a target `viewportHeight`
    // px tall (shell_plan.js: a close-up adds shells), set for the draw;
    // { drawn, added, pixels }. A page blends a frame with shells added in a
    // float target (FurLinearFrame), as the core does.
    planFrame(camera, viewportHeight) {
        camera.updateMatrixWorld();
        this.mesh.updateWorldMatrix(true, false);
        const plan = planShells(this.preset, {
            camera, worldBounds: this.furBounds({ furredOnly: true }), model: this.deformation.rootWorld(),
            furScale: this.furScale,
            viewportHeight, maxLength: this.planMaxLength ?? this.maxLength,
        });
        const drawn = plan.added ? plan.drawn : undefined;
        if (drawn !== this.drawnShells) {
            this.drawnShells = drawn;
            this.setTime(this.timeSeconds);
        }
        this.added = plan.added;
        return plan;
    }

    // The posed mesh's bounds in the file's space now (conservative, as the
    // core's: its model space).
    posedFileBounds() {
        this.mesh.updateWorldMatrix(true, false);
        const toFile = this.deformation.rootWorld().invert().multiply(this.deformation.modelMatrix());
        return this.deformation.posedBounds().applyMatrix4(toFile);
    }

    // The fur's bounds in the world now, as the core fits a camera's clip
    // planes to them (furBounds, then the model): the whole file's meshes
    // posed (this one and its `companions`, the plugin's: the file's other
    // meshes, bare ones among them), in the file's space grown by the fur's
    // reach at the file's longest length factor (`planMaxLength`, the
    // plugin's; else this mesh's own), then taken into the world. With
    // `furredOnly`, the furred meshes' alone, as the core plans its shells
    // (planShells' furred bounds: a bare prop around the eye adds no shells).
    furBounds({ furredOnly = false } = {}) {
        const box = this.posedFileBounds();
        const fromWorld = this.deformation.rootWorld().invert();
        for (const other of this.companions) {
            if (other.isFurMesh)
                box.union(other.posedFileBounds());
            else if (!furredOnly)
                box.union(new THREE.Box3().setFromObject(other, true).applyMatrix4(fromWorld));
        }
        return box.expandByScalar(maxFurReach(this.preset) * (this.preset.length?.scale ?? 1) *
                                  (this.planMaxLength ?? this.maxLength) * this.furScale)
            .applyMatrix4(this.deformation.rootWorld());
    }

    // The programs for the variant now (the lights' count, the opacity
    // correction of a close-up's shells): rebuilt where it changed.
    refreshVariant() {
        const defines = this.variant();
        const key = JSON.stringify(defines);
        if (key === this.variantKey)
            return;
        this.variantKey = key;
        for (const [mesh, entry, pass] of this.passes) {
            Object.assign(mesh.material, shaderText(entry(), defines[pass]));
            mesh.material.needsUpdate = true;
        }
        this.shells.material.uniformsGroups = this.shellEntry() === 'grouped.vert' ? [this.shellColours] : [];
    }
}
