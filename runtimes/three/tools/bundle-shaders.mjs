// The core's GLSL (shaders/*.vert, *.frag, modules/*.glsl) as one ES module,
// src/shaders.js: `export default {"shells.vert": "...", ...}`, each file by
// its name alone as the core embeds them (shaders/CMakeLists.txt). The
// build runs it (and `npm run build`); the file is never committed.
//   node tools/bundle-shaders.mjs SHADER_DIR OUT.js
import { readdirSync, readFileSync, writeFileSync, mkdirSync } from 'node:fs';
import { join, dirname } from 'node:path';

const [dir, out] = process.argv.slice(2);
if (!dir || !out) {
    console.error('usage: bundle-shaders.mjs SHADER_DIR OUT.js');
    process.exit(2);
}
const sources = {};
for (const folder of [dir, join(dir, 'modules')])
    for (const name of readdirSync(folder).sort())
        if (/\.(vert|frag|glsl)$/.test(name))
            sources[name] = readFileSync(join(folder, name), 'utf8');
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out, '// Made by tools/bundle-shaders.mjs from the core\'s shaders/: do not edit.\n' +
                   `export default ${JSON.stringify(sources, null, 1)};\n`);
