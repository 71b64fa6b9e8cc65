// How many shells a frame draws, by the core's rule (core/src/render/
// shell_plan.cpp; docs/preset-format.md, "Close-ups add shells"): the
// authored count, or `shells.count`, or up close more: wherever the fur is
// more than `lod.maxPixelsPerShell` px deep on screen per authored shell,
// ceil(depth / maxPixelsPerShell) shells, at most `lod.maxShells` (0: 4 x
// the authored count, at most 128), each opacity corrected. The fur's depth
// on screen is its length at the fur bounds' nearest view depth.

import * as THREE from 'three';

import { kMaxLayers, kMinLayers, motionOf } from './fur_model.js';

const kCloseUpShellLimit = 128;

function authoredOf(preset) {
    return Math.min(Math.max(Math.round(preset.shells?.layers ?? 20), kMinLayers), kMaxLayers);
}

// How far the fur reaches past the mesh, preset units (maxFurReach): its
// length and each sway axis's wave, with the wind's bend and the motion
// bend's longest.
export function maxFurReach(preset) {
    const shells = preset.shells ?? {};
    const wind = preset.wind ?? {};
    const motion = motionOf(preset);
    return (shells.thickness ?? 0.15) * (shells.layers ?? 20) + Math.sqrt(3) * (wind.waveScale ?? 0.5) +
        (wind.strength ?? 0) + (motion.on ? motion.maxBend : 0);
}

// The fur's depth in window pixels (projectedFurDepthPixels): `furLength`
// world units at the nearest view depth of `worldBounds` (a Box3), never
// nearer than the near plane, for a perspective camera.
export function furDepthPixels(camera, worldBounds, furLength, viewportHeight) {
    if (worldBounds.isEmpty() || viewportHeight <= 0 || !camera.isPerspectiveCamera)
        return 0;
    const view = camera.matrixWorldInverse;
    let depth = Infinity;
    const c = new THREE.Vector3();
    for (let i = 0; i < 8; ++i) {
        c.set(i & 1 ? worldBounds.max.x : worldBounds.min.x, i & 2 ? worldBounds.max.y : worldBounds.min.y,
              i & 4 ? worldBounds.max.z : worldBounds.min.z);
        depth = Math.min(depth, -c.applyMatrix4(view).z);
    }
    const eye = new THREE.Vector3().setFromMatrixPosition(camera.matrixWorld);
    if (worldBounds.containsPoint(eye))
        depth = camera.near;
    depth = Math.max(depth, camera.near);
    const viewHeight = 2 * depth * Math.tan(THREE.MathUtils.degToRad(camera.fov) / 2);
    return furLength * viewportHeight / viewHeight;
}

// The shells a close-up draws at `pixels` of fur depth (closeUpShellCount).
export function closeUpShellCount(preset, pixels) {
    const authored = authoredOf(preset);
    const perShell = preset.lod?.maxPixelsPerShell ?? 4;
    if (!(perShell > 0) || !preset.shells?.opacityCorrection || !Number.isFinite(pixels) ||
        !(pixels > perShell * authored))
        return authored;
    const maxShells = preset.lod?.maxShells ?? 0;
    const cap = Math.min(Math.max(maxShells > 0 ? maxShells : Math.min(4 * authored, kCloseUpShellLimit), authored),
                         kMaxLayers);
    return Math.min(Math.ceil(pixels / perShell), cap);
}

// The frame's shells for fur whose bounds in the world are `worldBounds`
// (the posed mesh grown by the fur's reach: FurMesh.furBounds) under
// `model` (the fur's model matrix: only its scale counts, for the fur's
// length), at `furScale` mesh units per preset unit: { drawn, added,
// pixels } (planShells, the LOD rule aside: the runtime refuses /lod/enabled).
// `maxLength` the largest length factor in use (the mesh's or the map's).
export function planShells(preset, { camera, worldBounds, model, furScale, viewportHeight, maxLength = 1 }) {
    const authored = authoredOf(preset);
    const world = worldBounds;
    // The fur's length in world units: the model may scale.
    const e = model.elements;
    const scale = Math.max(Math.hypot(e[0], e[1], e[2]), Math.hypot(e[4], e[5], e[6]), Math.hypot(e[8], e[9], e[10]));
    const furLength = (preset.shells?.thickness ?? 0.15) * authored * (preset.length?.scale ?? 1) * maxLength *
        furScale * scale;
    const pixels = furDepthPixels(camera, world, furLength, viewportHeight);
    const count = preset.shells?.count ?? 0;
    const drawn = count > 0 ? Math.min(Math.max(count, 1), kMaxLayers) : closeUpShellCount(preset, pixels);
    return { drawn, added: drawn > authored && count <= 0, pixels };
}
