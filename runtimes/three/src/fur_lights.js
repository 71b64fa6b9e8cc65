// A three.js scene's lights as the core's light stage (docs/web-runtime.md,
// "Lights"): at most four directional lights, each a unit direction towards
// it and a radiance, and the ambient as nine SH coefficients, all in world
// space and linear light, as the core's FurFrame block holds them
// (shaders/modules/uniform_blocks.glsl).
//
// three.js gives a light's colour x intensity as the irradiance it brings,
// which a white Lambertian surface reflects / pi (its BRDF_Lambert); the
// core's radiance is what that surface reflects facing the light. So the
// core's radiance is colour x intensity / pi, and the fur and three.js's own
// materials are lit alike by the same lights.

import * as THREE from 'three';

import { kMaxLights } from './fur_model.js';

// The real SH basis's constants, bands 0 and 1 (docs/shading.md, "Ambient").
const kY0 = 0.282094791773878;
const kY1 = 0.48860251190292;
// A white Lambertian surface's reflection of band l of the radiance: A_l / pi.
const kBandReflection = [1, 2 / 3, 1 / 4];

// An empty stage: no light, no ambient.
export function emptyStage() {
    return {
        directions: Array.from({ length: kMaxLights }, () => new THREE.Vector3()),
        radiance: Array.from({ length: kMaxLights }, () => new THREE.Vector3()),
        count: 0,
        sh: Array.from({ length: 9 }, () => new THREE.Vector3()),
    };
}

function colourTimes(colour, k) {
    return new THREE.Vector3(colour.r * k, colour.g * k, colour.b * k);
}

// three.js's distance falloff of a point or spot light (getDistanceAttenuation).
function distanceFalloff(light, distance) {
    let f = 1 / Math.max(Math.pow(distance, light.decay), 0.01);
    if (light.distance > 0) {
        const x = Math.min(Math.max(1 - Math.pow(distance / light.distance, 4), 0), 1);
        f *= x * x;
    }
    return f;
}

function smoothstep(a, b, x) {
    const t = Math.min(Math.max((x - a) / (b - a), 0), 1);
    return t * t * (3 - 2 * t);
}

// The stage the fur at `centre` (world) sees in `scene`: its visible lights.
// `warn(text)` hears what is drawn otherwise than three.js draws it (once
// per text is the caller's business): a point or spot light taken as a
// directional light from the fur's centre, lights past the fourth, shadows.
export function stageFromScene(scene, centre, warn = () => {}) {
    const stage = emptyStage();
    const direct = [];
    const p = new THREE.Vector3();
    const q = new THREE.Vector3();
    scene.traverseVisible((light) => {
        if (!light.isLight)
            return;
        const name = light.name ? ` "${light.name}"` : '';
        if (light.isDirectionalLight || light.isPointLight || light.isSpotLight) {
            if (light.castShadow)
                warn(`${light.type}${name}: the fur receives no three.js shadow`);
            light.getWorldPosition(p);
            let radiance = light.intensity / Math.PI;
            let direction;
            if (light.isDirectionalLight) {
                light.target.getWorldPosition(q);
                direction = p.clone().sub(q);
            } else {
                // The core's lights are directional: a point or spot light
                // is one from the fur's centre, at its falloff there.
                warn(`${light.type}${name}: lit as a directional light from the fur's centre`);
                direction = p.clone().sub(centre);
                radiance *= distanceFalloff(light, direction.length());
                if (light.isSpotLight) {
                    light.target.getWorldPosition(q);
                    const axis = q.clone().sub(p).normalize();
                    const toFur = centre.clone().sub(p).normalize();
                    radiance *= smoothstep(Math.cos(light.angle), Math.cos(light.angle * (1 - light.penumbra)),
                                           axis.dot(toFur));
                }
            }
            if (direction.lengthSq() === 0)
                return;
            direct.push({ direction: direction.normalize(), radiance: colourTimes(light.color, radiance), name });
        } else if (light.isHemisphereLight) {
            // mix(ground, sky, (1 + N.up) / 2): SH bands 0 and 1 exactly.
            const up = light.getWorldPosition(p).normalize();
            const sky = colourTimes(light.color, light.intensity / Math.PI);
            const ground = colourTimes(light.groundColor, light.intensity / Math.PI);
            stage.sh[0].addScaledVector(sky.clone().add(ground), 0.5 / kY0);
            const slope = sky.clone().sub(ground).multiplyScalar(0.5 / kY1);
            stage.sh[1].addScaledVector(slope, up.y);
            stage.sh[2].addScaledVector(slope, up.z);
            stage.sh[3].addScaledVector(slope, up.x);
        } else if (light.isAmbientLight) {
            stage.sh[0].add(colourTimes(light.color, light.intensity / Math.PI / kY0));
        } else if (light.isLightProbe) {
            light.sh.coefficients.forEach((c, j) => {
                const band = j === 0 ? 0 : j < 4 ? 1 : 2;
                stage.sh[j].addScaledVector(c, light.intensity * kBandReflection[band]);
            });
        } else {
            warn(`${light.type}${name}: not a light the fur takes`);
        }
    });
    if (direct.length > kMaxLights) {
        // The brightest four.
        direct.sort((a, b) => b.radiance.length() - a.radiance.length());
        warn(`${direct.length} directional, point and spot lights: the fur takes the brightest ${kMaxLights}`);
        direct.length = kMaxLights;
    }
    direct.forEach((l, i) => {
        stage.directions[i].copy(l.direction);
        stage.radiance[i].copy(l.radiance);
    });
    stage.count = direct.length;
    return stage;
}
