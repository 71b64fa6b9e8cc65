// The runtime's fast unit tests (node --test; no browser): the shader
// assembly from the core's own GLSL, the refusals by name, and the shells
// and wind against figures worked by hand.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

import { assembleShader } from '../src/assemble.js';
import { gustFactor, rampUniforms, shellFrame, unsupportedFeatures, wrappedPhase } from '../src/fur_model.js';

const shaderDir = join(dirname(fileURLToPath(import.meta.url)), '../../../shaders');
const sources = {};
for (const folder of [shaderDir, join(shaderDir, 'modules')])
    for (const name of readdirSync(folder))
        if (/\.(vert|frag|glsl)$/.test(name))
            sources[name] = readFileSync(join(folder, name), 'utf8');
const leopardFile = JSON.parse(readFileSync(join(shaderDir, '../presets/leopard.json'), 'utf8'));
// As fur export --gltf writes it: the generated slots baked into textures.
const leopard = { ...leopardFile, textures: { ...leopardFile.textures,
    diffuse: { texture: { index: 0 }, channel: 'auto' }, alpha: { texture: { index: 1 }, channel: 'red' } } };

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
    assert.ok(!/layout\(std140\)/.test(text));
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
    const lit = { ...leopard, shading: { model: 'hair' } };
    assert.match(unsupportedFeatures(lit).join('\n'), /\/shading\/model "hair"/);
    const shaped = { ...leopard, strand: { density: 0.5 } };
    assert.match(unsupportedFeatures(shaped).join('\n'), /\/strand\/density/);
    const groups = { ...leopard, shells: { ...leopard.shells, count: 5 } };
    assert.match(unsupportedFeatures(groups).join('\n'), /\/shells\/count/);
    const generated = leopardFile;
    assert.match(unsupportedFeatures(generated).join('\n'), /\/textures\/diffuse: a generator/);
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
