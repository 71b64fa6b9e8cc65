// The core's shader entries assembled for WebGL 2 (GLSL ES 3.00), as the
// core assembles them for OpenGL (core/src/render/gl/shader_program.cpp):
// each `#include "name.glsl"` replaced by the module the first time, an
// empty line after; the variant's #defines after the version line. What
// differs is only what the language makes differ:
//   - `#version 330 core` becomes `#version 300 es` with highp precision;
//   - the std140 uniform blocks' members become plain uniforms: three.js
//     fills blocks as floats only, and the blocks hold ints and uints.
//   - a `noperspective` varying (the shell groups' window span), which
//     GLSL ES 3.00 lacks, becomes its value times w and w, interpolated
//     perspective-correct, and divided back: the same line in the window
//     (main renamed furMain, a main around it: noperspectiveVaryings);
//   - a buffer texture (samplerBuffer, the core's skin palette and morph
//     deltas), which GLSL ES 3.00 lacks, becomes a 2D float texture of
//     kBufferWidth texels a row, read by furBufferFetch(sampler, index)
//     (the runtime packs them so: fur_deform.js).
// No line of the core's GLSL is written twice.

const kInclude = /^#include "([^"]+)"/;
const kBlockStart = /^layout\(std140\) uniform (\w+) \{/;
// Blocks kept as blocks (floats only).
const kKeptBlocks = new Set(['ShellColours']);
const kBufferSampler = /^uniform samplerBuffer (\w+);/;

// Texels a row of a 2D texture standing for a buffer texture.
export const kBufferWidth = 1024;
const kBufferFetch = [
    `// A buffer texture's texel i, in rows of ${kBufferWidth} (assemble.js).`,
    'vec4 furBufferFetch(highp sampler2D data, int i)',
    '{',
    `    return texelFetch(data, ivec2(i % ${kBufferWidth}, i / ${kBufferWidth}), 0);`,
    '}',
];

// What follows `#version 300 es` (three.js writes that line itself for a
// RawShaderMaterial of glslVersion GLSL3, ahead of its own #defines).
export const kWebGLPrecision = [
    'precision highp float;',
    'precision highp int;',
    'precision highp sampler2D;',
    'precision highp sampler2DArray;',
].join('\n');

function expand(name, sources, seen, out, buffers) {
    const source = sources[name];
    if (source === undefined)
        throw new Error(`fur shaders: no shader module named '${name}' (shaders/modules/)`);
    seen.add(name);
    let block = null;
    for (const line of source.split('\n')) {
        const include = kInclude.exec(line);
        if (include) {
            if (!seen.has(include[1]))
                expand(include[1], sources, seen, out, buffers);
            else
                out.push('');
            continue;
        }
        const buffer = kBufferSampler.exec(line);
        if (buffer) {
            out.push(`uniform highp sampler2D ${buffer[1]}; // a samplerBuffer in the core`);
            buffers.add(buffer[1]);
            continue;
        }
        const start = kBlockStart.exec(line);
        if (start && kKeptBlocks.has(start[1])) {
            out.push(line);
            continue;
        }
        if (start) {
            block = start[1];
            out.push(`// uniform block ${block}, as plain uniforms`);
            continue;
        }
        if (block !== null) {
            if (/^\};/.test(line)) {
                block = null;
                out.push('');
                continue;
            }
            // A member: `    type name[...]; // comment`, or a comment line.
            out.push(/^\s+\w/.test(line) ? line.replace(/^\s+/, 'uniform ') : line);
            continue;
        }
        let text = line;
        for (const b of buffers)
            text = text.split(`texelFetch(${b}, `).join(`furBufferFetch(${b}, `);
        out.push(text);
    }
}

const kNoPerspective = /^noperspective (out|in) (vec[234]|float) (\w+);/;

// Each `noperspective` varying V as `smooth` V x w and w (vec3 for a vec2):
// perspective-correct interpolation of both gives sum(b V) / sum(b / w)
// and sum(b) / sum(b / w), whose quotient is V interpolated linearly in the
// window, exactly as `noperspective` interpolates it. The vertex stage
// writes V as before, into a plain variable, and a main around its own
// (renamed furMain) writes the pair; the fragment stage reads V as a macro
// of the pair, declared where V was (inside the same #ifdef).
function noperspectiveVaryings(lines) {
    const written = [];
    const out = [];
    for (const line of lines) {
        const m = kNoPerspective.exec(line);
        if (!m) {
            out.push(line);
            continue;
        }
        const [, direction, type, name] = m;
        const size = type === 'float' ? 1 : Number(type.slice(3));
        const pair = `vec${size + 1}`;
        const value = ['x', 'xy', 'xyz'][size - 1];
        const w = 'yzw'[size - 1];
        out.push(`// noperspective ${type} ${name}: as (${name} w, w) (assemble.js)`);
        if (direction === 'out') {
            out.push(`out ${pair} ${name}W;`, `${type} ${name};`);
            written.push(`    ${name}W = ${pair}(${name} * gl_Position.w, gl_Position.w);`);
        } else {
            out.push(`in ${pair} ${name}W;`, `#define ${name} (${name}W.${value} / ${name}W.${w})`);
        }
    }
    if (written.length === 0)
        return out;
    return [...out.map((line) => line.replace(/^void main\(\)/, 'void furMain()')),
        'void main()', '{', '    furMain();', ...written, '}'];
}

// The entry `entry` (e.g. "shells.vert") with `defines` (["FUR_SHELLS",
// "FUR_LIGHTS 2"]) from `sources` (file name -> text, src/shaders.js);
// with `version` false, without the #version line.
export function assembleShader(entry, sources, defines = [], { version = true } = {}) {
    const out = [];
    const buffers = new Set();
    expand(entry, sources, new Set(), out, buffers);
    if (!/^#version 330 core/.test(out[0] ?? ''))
        throw new Error(`fur shaders: ${entry} does not start with #version 330 core`);
    out.splice(0, out.length, ...noperspectiveVaryings(out));
    out[0] = (version ? '#version 300 es\n' : '') + kWebGLPrecision;
    const defineLines = defines.map((d) => `#define ${d}`);
    // The buffer reads' helper before everything, outside every #ifdef.
    out.splice(1, 0, ...defineLines, ...(buffers.size > 0 ? kBufferFetch : []));
    return out.join('\n');
}
