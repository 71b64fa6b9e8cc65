// Fur Studio's shell fur in three.js (README.md): the GLTFLoader plugin for
// FURSTUDIO_shell_fur and the fur object it makes.
export { FurGLTFPlugin, registerFur } from './gltf_plugin.js';
export { FurMesh, FurUnsupportedError } from './fur_mesh.js';
export { assembleShader } from './assemble.js';
export { kExtensionName, shellFrame, unsupportedFeatures } from './fur_model.js';
