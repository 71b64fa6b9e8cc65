// `three` for the unit tests where the package has no node_modules of its
// own (Fur Studio's checkout: scripts/install-deps puts the pinned three.js
// into build/npm/three-runtime): node --import ./tools/three_path.mjs.
import { register } from 'node:module';

register('./three_resolve.mjs', import.meta.url);
