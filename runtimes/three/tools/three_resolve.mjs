// The resolve hook three_path.mjs registers: `three` and `three/...` as the
// package resolves them, else from $FUR_THREE_DIR or Fur Studio's
// build/npm/three-runtime.
import { pathToFileURL, fileURLToPath } from 'node:url';
import { join, dirname } from 'node:path';

const root = process.env.FUR_THREE_DIR ??
    join(dirname(fileURLToPath(import.meta.url)), '../../../build/npm/three-runtime/node_modules/three');

export async function resolve(specifier, context, next) {
    try {
        return await next(specifier, context);
    } catch (error) {
        if (specifier === 'three')
            return next(pathToFileURL(join(root, 'build/three.module.js')).href, context);
        if (specifier.startsWith('three/addons/'))
            return next(pathToFileURL(join(root, 'examples/jsm', specifier.slice(13))).href, context);
        throw error;
    }
}
