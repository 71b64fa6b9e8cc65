// Fur Studio's shell fur in three.js (README.md): the GLTFLoader plugin for
// FURSTUDIO_shell_fur, the fur object it makes, and the linear-light frame
// lit fur is drawn through.
export { FurGLTFPlugin, registerFur } from './gltf_plugin.js';
export { FurMesh, FurUnsupportedError } from './fur_mesh.js';
export { FurFrame, FurLinearFrame } from './linear_frame.js';
export { stageFromScene } from './fur_lights.js';
export { maxFurReach, planShells } from './shell_plan.js';
export { assembleShader } from './assemble.js';
export { isLit, kExtensionName, shellFrame, unsupportedFeatures } from './fur_model.js';
