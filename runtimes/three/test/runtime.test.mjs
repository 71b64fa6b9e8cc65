// The runtime's fast unit tests (node --test; no browser): the shader
// assembly from the core's own GLSL, the refusals by name, and the shells
// and wind against figures worked by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

import { assembleShader } from '../src/assemble.js';
import * as THREE from 'three';

import { finIndices, meshEdges } from '../src/fins.js';
import { stageFromScene } from '../src/fur_lights.js';
import { closeUpShellCount, furDepthPixels } from '../src/shell_plan.js';
import { channelValues } from '../src/slot_channels.js';
import { vertexUnitsPerUv } from '../src/uv_islands.js';
import {
    authoredShellColours, gustFactor, materialUniforms, rampUniforms, sampleRamp, shellFrame, unsupportedFeatures,
    variantDefines, wrappedPhase,
} from '../src/fur_model.js';

const shaderDir = join(dirname(fileURLToPath(import.meta.url)), '../../../shaders');
const sources = {};
for (const folder of [shaderDir, join(shaderDir, 'modules')])
    for (const name of readdirSync(folder))
        if (/\.(vert|frag|glsl)$/.test(name))
            sources[name] = readFileSync(join(folder, name), 'utf8');
const leopardFile = JSON.parse(readFileSync(join(shaderDir, '../presets/leopard.json'), 'utf8'));
// As fur export --gltf writes it: the generated slots baked into textures.
const baked = (preset) => ({ ...preset, textures: { ...preset.textures,
    diffuse: { texture: { index: 0 }, channel: 'auto' }, alpha: { texture: { index: 1 }, channel: 'red' } } });
const leopard = baked(leopardFile);
const builtin = (name) => baked(JSON.parse(readFileSync(join(shaderDir, `../presets/${name}.json`), 'utf8')));

test('an entry is assembled for GLSL ES 3.00 with its defines after the version line', () => {
    const text = assembleShader('shells.vert', sources, ['FUR_SHELLS', 'FUR_WIND']);
    const lines = text.split('\n');
    assert.equal(lines[0], '#version 300 es');
    assert.ok(lines.slice(1, 6).includes('precision highp float;'));
    assert.ok(text.includes('#define FUR_SHELLS\n#define FUR_WIND\n'));
    assert.ok(!text.includes('#include'));
    assert.ok(!text.includes('#version 330'));
    // Each module once: vertex_common.glsl is included by several.
    assert.equal(text.split('vec3 safeNormalize(').length - 1, 1);
    // The core's own lines, not a copy: the sway's formula as shaders/modules/wind.glsl has it.
    assert.ok(text.includes(sources['wind.glsl'].split('\n').find((l) => l.includes('0.1376'))));
});

test('the uniform blocks become plain uniforms, their members as written', () => {
    const text = assembleShader('fur.frag', sources, ['FUR_SHELLS']);
    assert.deepEqual(text.match(/layout\(std140\) uniform \w+/g), ['layout(std140) uniform ShellColours']);
    assert.ok(text.includes('uniform mat4 uModelViewProjection;'));
    assert.ok(text.includes('uniform int uRampCount;'));
    assert.ok(text.includes('uniform vec4 uRampColour[kMaxStops];'));
    assert.ok(!/^\s*\};\s*$/m.test(text.split('// uniform block FurPass')[1].split('\n').slice(0, 14).join('\n')));
    assert.equal(assembleShader('fur.frag', sources, [], { version: false }).split('\n')[0],
        'precision highp float;');
});

test('a module that is not there is named', () => {
    assert.throws(() => assembleShader('x.vert', { 'x.vert': '#version 330 core\n#include "nothing.glsl"\n' }),
        /no shader module named 'nothing.glsl'/);
});

test('the demo presets are drawn; what is not is refused by its field', () => {
    assert.deepEqual(unsupportedFeatures(leopard), []);
    // Lit, shaped: drawn.
    for (const name of ['silky-fur', 'velvet-plush', 'lit-moss', 'curly-wool'])
        assert.deepEqual(unsupportedFeatures(builtin(name)), [], name);
    const selfShadowed = { ...leopard, shading: { model: 'hair', selfShadow: { strength: 0.5 } } };
    assert.match(unsupportedFeatures(selfShadowed).join('\n'), /\/shading\/selfShadow\/strength/);
    assert.deepEqual(unsupportedFeatures(builtin('shaggy-fur')), []);
    const groups = { ...leopard, shells: { ...leopard.shells, count: 5 } };
    assert.deepEqual(unsupportedFeatures(groups), []);
    assert.match(unsupportedFeatures({ ...leopard, lod: { enabled: true } }).join('\n'), /\/lod\/enabled/);
    const generated = leopardFile;
    assert.match(unsupportedFeatures(generated).join('\n'), /\/textures\/diffuse: a generator/);
});

test('each term of the hair model is a variant, there only when it is on', () => {
    const frame = { wind: true, opacityCorrected: false };
    const silky = variantDefines(builtin('silky-fur'), frame, 3);
    for (const d of ['FUR_LIT', 'FUR_LIGHTS 3', 'FUR_LOBES', 'FUR_RIM', 'FUR_MASK_STRAND', 'FUR_WIND'])
        assert.ok(silky.shells.includes(d), d);
    assert.deepEqual(silky.base, ['FUR_LIT', 'FUR_LIGHTS 3']);
    // Lit Moss: no lobe, no rim.
    const moss = variantDefines(builtin('lit-moss'), frame, 3);
    assert.ok(moss.shells.includes('FUR_LIT'));
    assert.ok(!moss.shells.some((d) => /LOBES|RIM|MASK/.test(d)), moss.shells.join(' '));
    // No light: the lobes and the rim go; more than four lights are four.
    assert.ok(!variantDefines(builtin('silky-fur'), frame, 0).shells.some((d) => /LOBES|RIM/.test(d)));
    assert.ok(variantDefines(builtin('silky-fur'), frame, 9).shells.includes('FUR_LIGHTS 4'));
    assert.ok(variantDefines(builtin('curly-wool'), frame, 1).shells.includes('FUR_STRAND_SHAPE'));
    // Unlit presets stay the demo's program.
    assert.deepEqual(variantDefines(leopard, frame, 3), { shells: ['FUR_SHELLS', 'FUR_WIND'], base: [], fins: null });
    // Fins: the shells' program without the opacity correction.
    assert.deepEqual(variantDefines({ ...leopard, fins: { strength: 0.5 } }, { wind: false, opacityCorrected: true }).fins,
        ['FUR_SHELLS', 'FUR_FINS']);
    // Grooming: gravity alone, or a direction map's comb; a strength without a map combs nothing.
    const hanging = { ...leopard, groom: { gravity: 0.5 } };
    assert.ok(variantDefines(hanging, frame).shells.includes('FUR_GROOM'));
    assert.equal(materialUniforms(hanging).uGroomAngle, 0);
    const noMap = { ...leopard, groom: { strength: 0.8 } };
    assert.ok(!variantDefines(noMap, frame).shells.includes('FUR_GROOM'));
    const combed = { ...noMap, textures: { ...leopard.textures, direction: { texture: { index: 2 } } } };
    assert.ok(variantDefines(combed, frame).shells.includes('FUR_GROOM'));
    assert.ok(Math.abs(materialUniforms(combed).uGroomAngle - 0.8 * Math.PI / 2) < 1e-15);
    // Triplanar needs a tile size; by size without it, each UV island by its own size.
    const planes = { ...leopard, textures: { ...leopard.textures, tileSize: 20, projection: 'triplanar' } };
    assert.ok(variantDefines(planes, frame).shells.includes('FUR_TRIPLANAR'));
    assert.ok(variantDefines(planes, frame).base.includes('FUR_TRIPLANAR'));
    assert.equal(materialUniforms(planes).uTileScale, 1 / 20);
    assert.deepEqual(unsupportedFeatures(planes), []);
    const bySize = { ...planes, textures: { ...planes.textures, projection: 'uv' } };
    assert.deepEqual(unsupportedFeatures(bySize), []);
    assert.ok(variantDefines(bySize, frame).base.includes('FUR_TILE_BY_SIZE'));
    // The motion bend: its uniforms as the core's (-strength / the 1/30 s sample).
    const moving = { ...leopard, motion: { strength: 0.2, maxBend: 3 } };
    assert.deepEqual(unsupportedFeatures(moving), []);
    assert.ok(Math.abs(materialUniforms(moving).uMotionScale + 0.2 * 30) < 1e-12);
    assert.equal(materialUniforms(moving).uMotionMaxBend, 3);
    // The clump seed alone shapes nothing.
    assert.ok(!variantDefines({ ...leopard, strand: { clumpSeed: 7 } }, frame).shells.includes('FUR_STRAND_SHAPE'));
});

test('a lit preset\'s colours go to the shaders in linear light', () => {
    // decode(0.5) = ((0.5 + 0.055) / 1.055)^2.4 = 0.2140411 (the sRGB curve's own table value).
    const lit = { shading: { model: 'hair', primary: { colour: [0.5, 1, 0], strength: 2 } },
        colour: { stops: [{ position: 0, rgba: [0.5, 0.02, 1, 0.5] }] } };
    const r = rampUniforms(lit);
    assert.ok(Math.abs(r.colours[0] - 0.2140411) < 1e-6);
    assert.ok(Math.abs(r.colours[1] - 0.02 / 12.92) < 1e-9); // the linear toe
    assert.equal(r.colours[2], 1);
    assert.equal(r.colours[3], 0.5); // alpha is data
    // Unlit: as stored.
    assert.equal(rampUniforms({ colour: lit.colour }).colours[0], Math.fround(0.5));
    const m = materialUniforms(lit);
    assert.ok(Math.abs(m.uPrimaryColour[0] - 2 * 0.2140411) < 2e-6);
    assert.equal(m.uPrimaryColour[1], 2);
    // The defaults of docs/preset-format.md where the preset says nothing.
    assert.equal(m.uSecondaryExponent, 24);
    assert.equal(m.uOcclusion, 0.5);
    assert.equal(m.uClumps, 8);
    assert.deepEqual(m.uRimColour, [0, 0, 0]); // strength 0
});

// sum c_j Y_j(n), bands 0 and 1 (the stages below have no band 2).
function ambientAt(sh, n) {
    const k0 = 0.282094791773878, k1 = 0.48860251190292;
    return sh[0].x * k0 + (sh[1].x * n[1] + sh[2].x * n[2] + sh[3].x * n[0]) * k1;
}

test('three.js lights become the core\'s stage: the radiance a white surface reflects', () => {
    const scene = new THREE.Scene();
    // A directional light of intensity pi reflects 1 from a white Lambertian surface facing it.
    const sun = new THREE.DirectionalLight(0xffffff, Math.PI);
    sun.position.set(0, 0, 10);
    scene.add(sun);
    // Sky white above, black ground, along +Y.
    const hemi = new THREE.HemisphereLight(new THREE.Color(1, 1, 1), new THREE.Color(0, 0, 0), Math.PI);
    hemi.position.set(0, 5, 0);
    scene.add(hemi);
    const warnings = [];
    const s = stageFromScene(scene, new THREE.Vector3(), (w) => warnings.push(w));
    assert.equal(s.count, 1);
    assert.ok(s.directions[0].distanceTo(new THREE.Vector3(0, 0, 1)) < 1e-12);
    assert.ok(Math.abs(s.radiance[0].x - 1) < 1e-12);
    assert.ok(Math.abs(ambientAt(s.sh, [0, 1, 0]) - 1) < 1e-12);
    assert.ok(Math.abs(ambientAt(s.sh, [0, -1, 0])) < 1e-12);
    assert.ok(Math.abs(ambientAt(s.sh, [1, 0, 0]) - 0.5) < 1e-12);
    assert.deepEqual(warnings, []);

    // A constant environment of radiance 1: its projection's band 0 is
    // 4 pi Y0; a white surface reflects 1 whichever way it faces.
    const probe = new THREE.LightProbe();
    probe.sh.coefficients[0].setScalar(4 * Math.PI * 0.282094791773878);
    const ambient = new THREE.AmbientLight(new THREE.Color(0.5, 0.5, 0.5), Math.PI);
    const lit = new THREE.Scene();
    lit.add(probe, ambient);
    assert.ok(Math.abs(ambientAt(stageFromScene(lit, new THREE.Vector3()).sh, [0, 0, 1]) - 1.5) < 1e-12);

    // A point light 2 away, decay 2, intensity 4 pi: 1 at the fur's centre,
    // said to be taken as directional; a hidden light is no light.
    const room = new THREE.Scene();
    const bulb = new THREE.PointLight(0xffffff, 4 * Math.PI, 0, 2);
    bulb.position.set(3, 0, 0);
    const off = new THREE.DirectionalLight(0xffffff, 1);
    off.visible = false;
    room.add(bulb, off);
    const said = [];
    const r = stageFromScene(room, new THREE.Vector3(1, 0, 0), (w) => said.push(w));
    assert.equal(r.count, 1);
    assert.ok(Math.abs(r.radiance[0].x - 1) < 1e-12);
    assert.ok(r.directions[0].distanceTo(new THREE.Vector3(1, 0, 0)) < 1e-12);
    assert.match(said.join('\n'), /PointLight: lit as a directional light from the fur's centre/);

    // Five lights: the brightest four, said.
    const many = new THREE.Scene();
    for (let i = 1; i <= 5; ++i) {
        const l = new THREE.DirectionalLight(0xffffff, i);
        l.position.set(i, 1, 0);
        many.add(l);
    }
    const told = [];
    const m = stageFromScene(many, new THREE.Vector3(), (w) => told.push(w));
    assert.equal(m.count, 4);
    assert.ok(Math.abs(m.radiance[3].x - 2 / Math.PI) < 1e-12);
    assert.match(told.join('\n'), /5 directional, point and spot lights: the fur takes the brightest 4/);
});

test('the shells and the wind at a time, worked by hand', () => {
    // Leopard: 20 shells of 0.15; wave 1.5 s, gust 8.31 s of depth 0.6.
    const t = 2.0;
    const f = shellFrame(leopard, t);
    assert.equal(f.authored, 20);
    assert.equal(f.drawn, 20);
    assert.ok(Math.abs(f.spacing - 0.15) < 1e-15);
    assert.equal(f.opacityCorrected, false);
    // phase: 2 pi x frac(2 / 1.5) = 2 pi / 3
    assert.ok(Math.abs(f.phase - 2 * Math.PI / 3) < 1e-12);
    // gust: 1 - 0.6 + 0.6 (sin(2 pi 2 / 8.31) / 2 + 0.5)
    const gust = 0.4 + 0.6 * (Math.sin(2 * Math.PI * 2 / 8.31) / 2 + 0.5);
    assert.ok(Math.abs(gustFactor({ ...leopard.wind }, t) - gust) < 1e-12);
    assert.ok(Math.abs(f.waveScale - 0.5 * gust) < 1e-12);
    assert.equal(wrappedPhase(3, 1.5), 0);
    // 10 shells drawn for 20: twice the spacing, opacity to the power 2.
    const fewer = shellFrame({ ...leopard, shells: { ...leopard.shells, count: 40 } }, 0);
    assert.equal(fewer.drawn, 40);
    assert.equal(fewer.spacing, 0.15 * 20 / 40);
    assert.equal(fewer.opacityExponent, 0.5);
});

test('the ramp goes to the shaders sorted, ties in their order', () => {
    const r = rampUniforms({ colour: { interpolation: 'smooth', stops: [
        { position: 1, rgba: [1, 1, 1, 0] }, { position: 0, rgba: [0, 0, 0, 1] }, { position: 1, rgba: [0.5, 0, 0, 1] }] } });
    assert.equal(r.count, 3);
    assert.equal(r.mode, 2);
    assert.deepEqual(Array.from(r.positions.slice(0, 3)), [0, 1, 1]);
    assert.deepEqual(Array.from(r.colours.slice(4, 12)), [1, 1, 1, 0, 0.5, 0, 0, 1]);
    const none = rampUniforms({ colour: { stops: [] } });
    assert.equal(none.count, 1);
    assert.deepEqual(Array.from(none.colours.slice(0, 4)), [1, 1, 1, 1]);
});

test('fins stand on each edge once, split vertices welded', () => {
    // A quad of two triangles: its four sides and the diagonal, in the order
    // of their first triangle and its winding.
    const quad = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0]);
    assert.deepEqual(meshEdges(quad, [0, 1, 2, 0, 2, 3]), [[0, 1], [1, 2], [2, 0], [2, 3], [3, 0]]);
    // Each edge a b b' and a b' a', the tips from vertex 4 on.
    assert.deepEqual(Array.from(finIndices(quad, [0, 1, 2], 4).slice(0, 6)), [0, 1, 5, 0, 5, 4]);
    // A cube split at its corners (each face its own 4 vertices, 24 in all):
    // 12 sides and 6 diagonals.
    const corners = [];
    const faces = [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]];
    const at = (c) => [c & 1, (c >> 1) & 1, (c >> 2) & 1];
    const indices = [];
    faces.forEach((f, i) => {
        f.forEach((c) => corners.push(...at(c)));
        indices.push(i * 4, i * 4 + 1, i * 4 + 2, i * 4, i * 4 + 2, i * 4 + 3);
    });
    assert.equal(meshEdges(new Float32Array(corners), indices).length, 18);
    // Copies a hundredth of the tolerance apart are one vertex; ten times it apart, two.
    const near = new Float32Array([...quad, 1 + 1e-7, 1, 0]);
    assert.equal(meshEdges(near, [0, 1, 2, 0, 4, 3]).length, 5);
    const far = new Float32Array([...quad, 1 + 1e-4, 1, 0]);
    assert.equal(meshEdges(far, [0, 1, 2, 0, 4, 3]).length, 6);
});

test('the buffer textures the core skins with become rows of a 2D texture', () => {
    const text = assembleShader('shells.vert', sources, ['FUR_SHELLS', 'FUR_SKIN', 'FUR_MORPH']);
    assert.ok(!/uniform samplerBuffer/.test(text));
    assert.ok(text.includes('uniform highp sampler2D uPalette;'));
    assert.ok(!/texelFetch\(u(Palette|Morph\w+),/.test(text));
    // The helper comes before every #ifdef, so each variant has it.
    assert.ok(text.indexOf('vec4 furBufferFetch(') < text.indexOf('#ifdef'));
});

test('a close-up adds shells by the core\'s rule, worked by hand', () => {
    // Leopard: 20 shells, opacity corrected; 4 px a shell, at most 4 x 20.
    assert.equal(closeUpShellCount(leopard, 80), 20); // not deeper than 20 x 4
    assert.equal(closeUpShellCount(leopard, 100), 25); // ceil(100 / 4)
    assert.equal(closeUpShellCount(leopard, 1000), 80);
    assert.equal(closeUpShellCount({ ...leopard, lod: { maxShells: 30 } }, 1000), 30);
    assert.equal(closeUpShellCount({ ...leopard, lod: { maxPixelsPerShell: 0 } }, 1000), 20);
    assert.equal(closeUpShellCount({ ...leopard, shells: { ...leopard.shells, opacityCorrection: false } }, 1000), 20);
    // A 90 degree view from 10 away of the box [-1, 1]^3: its nearest corner
    // 9 away, where the view is 2 x 9 x tan 45 = 18 tall: 1.8 long fur on
    // 100 px is 10 px deep.
    const camera = new THREE.PerspectiveCamera(90, 1, 0.5, 100);
    camera.position.set(0, 0, 10);
    camera.lookAt(0, 0, 0);
    camera.updateMatrixWorld();
    const box = new THREE.Box3(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    assert.ok(Math.abs(furDepthPixels(camera, box, 1.8, 100) - 10) < 1e-9);
    // From inside, the near plane: 2 x 0.5 x tan 45 = 1 tall.
    camera.position.set(0, 0, 0.5);
    camera.updateMatrixWorld();
    assert.ok(Math.abs(furDepthPixels(camera, box, 1.8, 100) - 180) < 1e-9);
});

test('shell groups: their variant, their colours, their window span', () => {
    // Leopard's 20 shells drawn as 5: each drawn shell a group's composite.
    const five = { ...leopard, shells: { ...leopard.shells, count: 5 } };
    const f = shellFrame(five, 0);
    assert.equal(f.drawn, 5);
    const d = variantDefines(five, f);
    assert.ok(d.shells.includes('FUR_SHELL_GROUPS'));
    assert.ok(!d.shells.includes('FUR_OPACITY_CORRECTION'));
    // Authored shell j's colour is the ramp at j / N: a ramp from black to
    // white over [0, 1] gives j / 20 for the first 20, zero after.
    const ramp = { shells: { layers: 20 }, colour: { stops: [
        { position: 0, rgba: [0, 0, 0, 1] }, { position: 1, rgba: [1, 1, 1, 1] }] } };
    const c = authoredShellColours(ramp);
    assert.equal(c.length, 256 * 4);
    assert.ok(Math.abs(c[7 * 4] - Math.fround(7 / 20)) < 1e-7);
    assert.equal(c[20 * 4 + 3], 0);
    // Tied stops: the last of them begins the next interval (ColourRamp::sample).
    const tied = { colour: { interpolation: 'linear', stops: [
        { position: 0, rgba: [0, 0, 0, 1] }, { position: 0.5, rgba: [1, 0, 0, 1] },
        { position: 0.5, rgba: [0, 1, 0, 1] }, { position: 1, rgba: [0, 0, 1, 1] }] } };
    assert.deepEqual(sampleRamp(tied, 0.5), [0, 1, 0, 1]);
    assert.deepEqual(sampleRamp(tied, 0.75), [0, 0.5, 0.5, 1]);
    // GLSL ES has no noperspective: the span goes as (span w, w), divided back.
    const vert = assembleShader('grouped.vert', sources, ['FUR_SHELLS', 'FUR_SHELL_GROUPS']);
    const frag = assembleShader('fur.frag', sources, ['FUR_SHELLS', 'FUR_SHELL_GROUPS']);
    assert.ok(!/noperspective (in|out)/.test(vert + frag));
    assert.ok(vert.includes('vGroupSpanW = vec3(vGroupSpan * gl_Position.w, gl_Position.w);'));
    assert.ok(frag.includes('#define vGroupSpan (vGroupSpanW.xy / vGroupSpanW.z)'));
    assert.equal(vert.split('\nvoid main()').length - 1, 1);
    // The shell colours stay a uniform block (floats only).
    assert.ok(frag.includes('layout(std140) uniform ShellColours {'));
});

test('a mask slot\'s channel is read as the core reads it', () => {
    // Two texels, RGBA: (200, 100, 50, 255) and (10, 20, 30, 128).
    const rgba = new Uint8Array([200, 100, 50, 255, 10, 20, 30, 128]);
    assert.deepEqual(Array.from(channelValues(rgba, 'green').values), [100, 20]);
    assert.deepEqual(Array.from(channelValues(rgba, 'alpha').values), [255, 128]);
    // Rec. 709: 0.2126 r + 0.7152 g + 0.0722 b, rounded to a byte.
    assert.deepEqual(Array.from(channelValues(rgba, 'luminance').values), [Math.round(42.52 + 71.52 + 3.61),
        Math.round(2.126 + 14.304 + 2.166)]);
    // auto: the alpha where it is not constant 1, else the red.
    assert.equal(channelValues(rgba, 'auto').chosen, 'alpha');
    assert.equal(channelValues(new Uint8Array([7, 8, 9, 255]), 'auto').chosen, 'red');
    assert.equal(channelValues(rgba, 'red').max, 200 / 255);
});

test('per-place length: the mesh\'s factors or the map, each a variant', () => {
    const frame = { wind: false, opacityCorrected: false };
    const vertex = { ...leopard, length: { source: 'vertex' } };
    assert.ok(variantDefines(vertex, frame, 0, { lengthVertex: true }).shells.includes('FUR_LENGTH_VERTEX'));
    // A mesh without factors: the preset's length unscaled, as the core.
    assert.ok(!variantDefines(vertex, frame, 0).shells.includes('FUR_LENGTH_VERTEX'));
    const map = { ...leopard, length: { source: 'texture', mapSpace: 'mesh' },
        textures: { ...leopard.textures, length: { texture: { index: 3 } } } };
    const d = variantDefines(map, frame).shells;
    assert.ok(d.includes('FUR_LENGTH_TEXTURE') && d.includes('FUR_LENGTH_MESH_UV'));
});

test('UV islands: each its mesh units per UV unit, worked by hand', () => {
    // Two quads side by side, not sharing UVs along their common edge (two
    // islands): the first 1 x 1 with UVs over [0, 0.5]^2 (2 units per UV
    // unit), the second 2 x 1 over [0.5, 1] x [0, 0.25] (2 / 0.5 = 4 along,
    // 1 / 0.25 = 4 across: 4).
    const positions = new Float32Array([0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0, 1, 0, 0, 3, 0, 0, 3, 1, 0, 1, 1, 0]);
    const uvs = new Float32Array([0, 0, 0.5, 0, 0.5, 0.5, 0, 0.5, 0.5, 0, 1, 0, 1, 0.25, 0.5, 0.25]);
    const indices = [0, 1, 2, 0, 2, 3, 4, 5, 6, 4, 6, 7];
    const units = vertexUnitsPerUv(positions, uvs, indices);
    assert.ok(Math.abs(units[0] - 2) < 1e-6);
    assert.ok(Math.abs(units[5] - 4) < 1e-6);
    // The same UVs along the shared edge join them: one island, sqrt(3 / 0.5).
    const shared = new Float32Array([0, 0, 0.5, 0, 0.5, 0.5, 0, 0.5, 0.5, 0, 1, 0, 1, 0.5, 0.5, 0.5]);
    const one = vertexUnitsPerUv(positions, shared, indices);
    assert.ok(Math.abs(one[0] - Math.sqrt(3 / 0.5)) < 1e-6);
    assert.equal(one[0], one[5]);
});
