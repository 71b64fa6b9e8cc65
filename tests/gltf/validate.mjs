// The Khronos glTF validator (npm gltf-validator) over the .glb files named:
// prints every issue it reports and exits 1 when any file has an error or
// a warning (infos and hints, such as the extension it does not know, are
// printed but pass). With --schema FILE, every FURSTUDIO_shell_fur object in
// the files' materials must also hold to that JSON Schema (Ajv, draft
// 2020-12). $FUR_GLTF_NPM names the folder whose node_modules has both
// (scripts/install-deps installs them into build/npm/gltf-tests).
import { createRequire } from 'node:module';
import { readFileSync } from 'node:fs';
import { basename, resolve } from 'node:path';

const require = createRequire(`${resolve(process.env.FUR_GLTF_NPM ?? '.')}/node_modules/`);
const validator = require('gltf-validator');
const severities = ['error', 'warning', 'info', 'hint'];

const args = process.argv.slice(2);
let checkSchema = null;
const schemaAt = args.indexOf('--schema');
if (schemaAt >= 0) {
    const Ajv2020 = require('ajv/dist/2020').default;
    const ajv = new Ajv2020({ allErrors: true, strict: true });
    checkSchema = ajv.compile(JSON.parse(readFileSync(args[schemaAt + 1], 'utf8')));
    args.splice(schemaAt, 2);
}

// A GLB's JSON chunk.
function glbJson(bytes) {
    const length = bytes.readUInt32LE(12);
    return JSON.parse(bytes.subarray(20, 20 + length).toString('utf8'));
}

let failed = 0;
for (const file of args) {
    const bytes = readFileSync(file);
    const report = await validator.validateBytes(new Uint8Array(bytes), { uri: basename(file), maxIssues: 0 });
    const { numErrors, numWarnings, numInfos, numHints, messages } = report.issues;
    console.log(`${file}: ${numErrors} errors, ${numWarnings} warnings, ${numInfos} infos, ${numHints} hints`);
    for (const m of messages)
        console.log(`  ${severities[m.severity]}: ${m.code} at ${m.pointer ?? ''}: ${m.message}`);
    let bad = numErrors > 0 || numWarnings > 0;
    if (checkSchema) {
        const materials = glbJson(bytes).materials ?? [];
        let checked = 0;
        materials.forEach((material, i) => {
            const fur = material.extensions?.FURSTUDIO_shell_fur;
            if (fur === undefined)
                return;
            checked += 1;
            if (!checkSchema(fur)) {
                bad = true;
                for (const e of checkSchema.errors)
                    console.log(`  schema: /materials/${i}/extensions/FURSTUDIO_shell_fur${e.instancePath}: ${e.message}`);
            }
        });
        console.log(`${file}: ${checked} FURSTUDIO_shell_fur object(s) checked against the schema`);
    }
    if (bad)
        failed += 1;
}
process.exit(failed > 0 ? 1 : 0);
