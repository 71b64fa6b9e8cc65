// The web preview `fur export --web` writes (docs/gltf-extension.md, "The
// web preview"): fur.glb drawn by the three.js runtime, with orbit
// controls and a time slider. URL parameters set the view as `fur
// render`'s flags do:
//   ?eye=X,Y,Z&target=X,Y,Z&fov=DEG  a camera (fov default 30, as fur render's)
//   camera=demo                      the original demo's camera (the built-in box's default)
//   time=S                           the fur's wind clock, seconds; with animation, the clip's too
//   animation=NAME|INDEX             a clip of the file played (looped), as fur render --animation
//   yaw=RAD                          the model turned about its up axis
//   size=WxH                         the canvas (default: the window)
//   paused=1                         hold the time
//   samples=N                        multisampled (default: none)
// Once the first frame at `time` is drawn the title becomes "ready"; a
// failure (fur the runtime cannot draw among them) makes it "error: ...".
// Lit fur is drawn under stage.json's lights (the stage fur export --web
// was given, as fur render takes it) through a FurLinearFrame; what of it
// the page cannot draw is listed at the top right.

import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { FurFrame, registerFur } from './fur/index.js';

const params = new URLSearchParams(location.search);
const numbers = (name, count) => {
    const text = params.get(name);
    if (text === null)
        return null;
    const v = text.split(',').map(Number);
    if (v.length !== count || v.some((x) => !Number.isFinite(x)))
        throw new Error(`?${name}=${text}: ${count} numbers separated by commas`);
    return v;
};

function fail(error) {
    document.getElementById('error').textContent = String(error?.message ?? error);
    document.title = `error: ${error?.message ?? error}`;
    console.error(error);
}

// The mesh's up axis as fur render takes it: the extension's `up`
// (a built-in shape's +Z), else glTF's +Y.
function upAxis(gltf) {
    for (const material of gltf.parser.json.materials ?? []) {
        const up = material.extensions?.FURSTUDIO_shell_fur?.up;
        if (up)
            return new THREE.Vector3(...up).normalize();
    }
    return new THREE.Vector3(0, 1, 0);
}

// fur render's clip planes for a camera (fitClipPlanes): the far plane past
// the fur's bounds, the near as far out as they allow, at least far / 1e4.
function fitClipPlanes(camera, sphere) {
    const d = camera.position.distanceTo(sphere.center);
    const r = Math.max(sphere.radius, 1e-9);
    camera.far = (d + r) * 1.05;
    camera.near = Math.max((d - r) * 0.95, camera.far * 1e-4);
}

// fur render's background (--background's default), as it comes out.
const kBackground = [0.3, 0.3, 0.3];

// stage.json (docs/web-runtime.md, "The stage") as three.js lights, which
// the fur turns back into the core's stage (fur_lights.js: radiance =
// colour x intensity / pi): a camera light a child of the camera, a world
// light in the scene, the ambient a light probe. What the page cannot draw
// is returned, one line each.
function addStage(stage, scene, camera, lit) {
    const told = [];
    stage.lights.forEach((l, i) => {
        const light = new THREE.DirectionalLight(
            new THREE.Color().setRGB(...l.colour, THREE.SRGBColorSpace), l.intensity * Math.PI);
        light.name = `stage light ${i}`;
        light.position.fromArray(l.direction);
        const parent = l.space === 'camera' ? camera : scene;
        parent.add(light);
        parent.add(light.target); // at the parent's origin: the light comes along its direction
        if (l.shadows && lit)
            told.push(`light ${i} casts the body's shadow in fur render; the web preview draws none`);
    });
    if (!camera.parent)
        scene.add(camera);
    // c_j (a white Lambertian surface's reflection) back to the radiance's
    // projection three.js's probe holds: / (A_l / pi).
    const probe = new THREE.LightProbe();
    // A lit preset's frame in linear light; an unlit preset's bare parts under the colours as stored.
    (lit ? stage.ambient : stage.ambientAsStored).forEach((c, j) => {
        const band = j === 0 ? 1 : j < 4 ? 2 / 3 : 1 / 4;
        probe.sh.coefficients[j].fromArray(c).multiplyScalar(1 / band);
    });
    probe.name = 'stage ambient';
    scene.add(probe);
    return told;
}

async function main() {
    const size = params.get('size');
    let width = window.innerWidth;
    let height = window.innerHeight;
    if (size !== null) {
        const m = /^(\d+)x(\d+)$/.exec(size);
        if (!m)
            throw new Error(`?size=${size}: WIDTHxHEIGHT`);
        [width, height] = [Number(m[1]), Number(m[2])];
    }
    const samples = Number(params.get('samples') ?? 0);
    const paused = params.get('paused') === '1';
    const startTime = Number(params.get('time') ?? 0);
    const yaw = Number(params.get('yaw') ?? 0);

    // The parts without fur drawn as fur render draws them, lit by the stage.
    const loader = registerFur(new GLTFLoader(), { bareParts: true });
    const gltf = await loader.loadAsync('fur.glb');
    const furs = gltf.userData.furs ?? [];
    const lit = furs.some((f) => f.lit);
    // Unlit fur: colours as the core writes them, no colour management
    // anywhere (the original demo's). Lit fur: three.js's linear workflow.
    THREE.ColorManagement.enabled = lit;
    const canvas = document.getElementById('view');
    const renderer = new THREE.WebGLRenderer({
        canvas, antialias: samples > 0, alpha: false, preserveDrawingBuffer: true,
    });
    renderer.outputColorSpace = THREE.LinearSRGBColorSpace;
    renderer.setPixelRatio(1);
    renderer.setSize(width, height, false);
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    renderer.setClearColor(new THREE.Color().setRGB(...kBackground, THREE.SRGBColorSpace), 1);
    // The frame as the core draws it: lit fur in linear light, a close-up's
    // added shells in a float frame, else straight into the canvas.
    let frame = new FurFrame(renderer, furs, { samples, background: kBackground });
    // fur render fits the clip planes to each frame's posed fur (but for the
    // demo camera on the built-in box): so does the page, as the clip moves
    // the mesh and the orbit moves the eye.
    let fitsPlanes = false;
    const draw = () => {
        if (fitsPlanes) {
            scene.updateMatrixWorld();
            fitClipPlanes(camera, furSphere());
            camera.updateProjectionMatrix();
        }
        frame.render(scene, camera);
    };

    const up = upAxis(gltf);
    const turntable = new THREE.Group();
    turntable.quaternion.setFromAxisAngle(up, yaw);
    turntable.add(gltf.scene);
    const scene = new THREE.Scene();
    scene.add(turntable);
    // The clip, as fur render --animation names it: its name, else its index.
    let mixer = null;
    const clipName = params.get('animation');
    if (clipName !== null) {
        const clip = gltf.animations.find((a) => a.name === clipName) ??
            (/^\d+$/.test(clipName) ? gltf.animations[Number(clipName)] : undefined);
        if (!clip)
            throw new Error(`?animation=${clipName}: the file's clips are ${
                gltf.animations.map((a, i) => `${i} "${a.name}"`).join(', ') || 'none'}`);
        mixer = new THREE.AnimationMixer(gltf.scene);
        mixer.clipAction(clip).play();
    }
    const pose = (t) => {
        if (mixer)
            mixer.setTime(t);
    };
    pose(startTime);
    scene.updateMatrixWorld(true);

    // The fur's bounds as fur render fits its clip planes to them: every
    // mesh of the file posed, grown by the fur's reach (FurMesh.furBounds).
    const furSphere = () => {
        const bounds = new THREE.Box3();
        for (const fur of furs)
            bounds.union(fur.furBounds());
        return bounds.getBoundingSphere(new THREE.Sphere());
    };
    const sphere = furSphere();
    // The built-in box (a shape's up in the extension, its node "box") keeps
    // the demo camera's planes, as fur render does.
    const builtinBox = gltf.parser.json.materials?.some((m) => m.extensions?.FURSTUDIO_shell_fur?.up) &&
        gltf.parser.json.nodes?.some((n) => n.name === 'box');

    const camera = new THREE.PerspectiveCamera(30, width / height, 0.1, 1000);
    const eye = numbers('eye', 3);
    const target = numbers('target', 3);
    const demo = params.get('camera') === 'demo' || (!eye && up.z > 0.999);
    if (demo) {
        camera.fov = 15;
        camera.position.set(190, 0, 270);
        camera.up.set(0, 0, 1);
        camera.lookAt(0, 0, 0);
        camera.near = 20;
        camera.far = 1000;
        if (!builtinBox)
            fitClipPlanes(camera, sphere);
    } else if (eye) {
        camera.position.fromArray(eye);
        camera.up.copy(up);
        camera.lookAt(new THREE.Vector3().fromArray(target ?? [0, 0, 0]));
        fitClipPlanes(camera, sphere);
    } else {
        // Framed from the front and a little above, the fur's bounds filling the view.
        const distance = sphere.radius / Math.sin(THREE.MathUtils.degToRad(camera.fov) / 2);
        const side = Math.abs(up.y) > 0.999 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
        camera.position.copy(sphere.center).addScaledVector(side, distance * 0.88).addScaledVector(up, distance * 0.48);
        camera.up.copy(up);
        camera.lookAt(sphere.center);
        fitClipPlanes(camera, sphere);
    }
    if (params.has('fov'))
        camera.fov = Number(params.get('fov'));
    camera.aspect = width / height;
    camera.updateProjectionMatrix();
    fitsPlanes = !(demo && builtinBox);

    const warnings = [];
    if (lit || (gltf.userData.bareParts ?? []).length > 0) {
        const response = await fetch('stage.json');
        if (!response.ok)
            throw new Error(`stage.json: ${response.status} ${response.statusText}`);
        const stage = await response.json();
        warnings.push(...addStage(stage, scene, camera, lit));
        frame = new FurFrame(renderer, furs, {
            exposure: stage.exposure, toneMapping: stage.toneMapping, samples, background: kBackground,
        });
    }

    const controls = new OrbitControls(camera, canvas);
    controls.target.copy(target ? new THREE.Vector3().fromArray(target) : params.get('camera') === 'demo' ||
        (!eye && up.z > 0.999) ? new THREE.Vector3() : sphere.center);
    controls.update();

    const slider = document.getElementById('time');
    const play = document.getElementById('play');
    let time = startTime;
    let running = !paused;
    let last = performance.now();
    slider.value = String(time);
    play.textContent = running ? 'Pause' : 'Play';
    slider.addEventListener('input', () => { time = Number(slider.value); });
    play.addEventListener('click', () => {
        running = !running;
        play.textContent = running ? 'Pause' : 'Play';
    });

    // For timing (tests/gltf/web_frames.mjs --frames): n frames at the
    // current time, each waited for (a pixel read back), in ms.
    window.furBench = (n) => {
        const gl = renderer.getContext();
        const pixel = new Uint8Array(4);
        const times = [];
        for (let i = 0; i < n; ++i) {
            const start = performance.now();
            draw();
            gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, pixel);
            times.push(performance.now() - start);
        }
        return times;
    };

    let first = true;
    renderer.setAnimationLoop((now) => {
        if (running && !first)
            time += (now - last) / 1000;
        last = now;
        pose(time);
        for (const fur of furs)
            fur.setTime(time, mixer); // (the mixer: the pose a moment ago, for the motion bend)
        if (running)
            slider.value = String(time % Number(slider.max));
        document.getElementById('clock').textContent = `${time.toFixed(2)} s`;
        draw();
        if (first) {
            first = false;
            // What the fur draws otherwise than fur render would (fur_lights.js).
            for (const fur of furs)
                warnings.push(...fur.warnings);
            document.getElementById('warnings').textContent = [...new Set(warnings)].join('\n');
            document.title = 'ready';
        }
    });
}

main().catch(fail);
