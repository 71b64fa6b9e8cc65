// A GLTFLoader plugin for FURSTUDIO_shell_fur (docs/gltf-extension.md): each
// mesh whose material carries the extension gets its fur (fur_mesh.js), the
// slots' textures loaded from the file. Fur it cannot draw is refused by
// name: the load fails with a FurUnsupportedError, never a silent fallback
// (unless `onUnsupported` is given: then the mesh keeps its glTF material,
// KHR_materials_sheen's fallback, and the callback hears why).

import { FurMesh } from './fur_mesh.js';
import { animatedNodeNames, hiddenBySingularTransform, placementOf, sceneOrigin } from './placement.js';
import { kExtensionName } from './fur_model.js';

export class FurGLTFPlugin {
    // `bareParts`: the meshes without fur drawn as the core draws them
    // (their colour, Lambert and the ambient under the scene's lights,
    // FurMesh's `bare`, in linear light where any fur is lit) instead of by
    // their own three.js materials; a mesh whose fur was refused keeps its
    // glTF material.
    constructor(parser, { onUnsupported = null, bareParts = false } = {}) {
        this.parser = parser;
        this.name = kExtensionName;
        this.onUnsupported = onUnsupported;
        this.bareParts = bareParts;
    }

    async afterRoot(result) {
        const parser = this.parser;
        const json = parser.json;
        const furs = [];
        const meshes = [];
        result.scene.traverse((object) => {
            if (object.isMesh)
                meshes.push(object);
        });
        // Where the core puts each mesh's vertices, and the file's origin (placement.js).
        result.scene.updateMatrixWorld(true);
        const root = result.scene;
        const animated = animatedNodeNames(result.animations);
        const origin = sceneOrigin(meshes, animated, root);
        const scene = (mesh) => ({ placement: placementOf(mesh, animated), origin, root });
        for (const mesh of meshes) {
            if (hiddenBySingularTransform(mesh, root))
                continue; // the core's importer skips it
            const association = parser.associations.get(mesh.material);
            const index = association?.materials;
            if (index === undefined)
                continue;
            const fur = json.materials?.[index]?.extensions?.[kExtensionName];
            if (!fur)
                continue;
            const name = json.materials[index].name;
            const where = `material ${index}${name ? ` "${name}"` : ''}`;
            const textures = {};
            for (const [slot, value] of Object.entries(fur.preset?.textures ?? {}))
                if (value && typeof value === 'object' && value.texture)
                    textures[slot] = await parser.getDependency('texture', value.texture.index);
            let furMesh;
            try {
                furMesh = new FurMesh(mesh, fur, textures, { where, scene: scene(mesh) });
            } catch (error) {
                if (this.onUnsupported && error.name === 'FurUnsupportedError') {
                    this.onUnsupported(error);
                    mesh.userData.furRefused = true; // it keeps its glTF material
                    continue;
                }
                throw error;
            }
            // The fur's base draws the mesh's surface: its own material is
            // kept (mesh.userData.furFallbackMaterial) but not drawn.
            mesh.userData.furFallbackMaterial = mesh.material;
            mesh.material = mesh.material.clone();
            mesh.material.visible = false;
            mesh.add(furMesh);
            furs.push(furMesh);
        }
        result.userData.furs = furs;
        result.userData.bareParts = [];
        if (this.bareParts && furs.length > 0) {
            // The frame is linear where any fur is lit; the fur's up and mipmaps are the first's.
            const linear = furs.some((f) => f.lit);
            const first = furs[0];
            for (const mesh of meshes) {
                if (mesh.userData.furFallbackMaterial || mesh.userData.furRefused || Array.isArray(mesh.material) ||
                    hiddenBySingularTransform(mesh, root))
                    continue;
                const bare = new FurMesh(mesh, { up: first.up.toArray() }, {}, {
                    where: `mesh "${mesh.name}"`, bare: { linear, mipmaps: !!first.preset.textures?.mipmaps },
                    scene: scene(mesh),
                });
                mesh.userData.bareMaterial = mesh.material;
                mesh.material = mesh.material.clone();
                mesh.material.visible = false;
                mesh.add(bare);
                result.userData.bareParts.push(bare);
            }
        }
        // Each fur plans its shells over the whole file's bounds, as the core does.
        const drawn = new Set([...furs, ...result.userData.bareParts].map((f) => f.mesh));
        const others = meshes.filter((m) => !drawn.has(m));
        // ... at the file's longest length factor (the core's content maxima are the whole mesh's).
        const planMaxLength = Math.max(1e-30, ...furs.map((f) => f.maxLength));
        for (const fur of furs) {
            fur.companions = [...furs, ...result.userData.bareParts].filter((f) => f !== fur).concat(others);
            fur.planMaxLength = planMaxLength;
        }
    }
}

// The plugin registered on `loader`, for loader.load / loader.parseAsync;
// the fur objects are in `gltf.userData.furs` (setTime(t) moves their wind).
export function registerFur(loader, options = {}) {
    loader.register((parser) => new FurGLTFPlugin(parser, options));
    return loader;
}
