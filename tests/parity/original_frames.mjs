// The original demo's frames for the parity harness (scripts/parity,
// docs/parity.md): loads the served demo in headless Chromium with its clock
// frozen (Date fixed, so the turntable, the wind and the fur's timers stay at
// their first frame's 0), selects each preset with the page's own
// #nextPreset button, and reads the canvas back within the frame that drew
// it (a requestAnimationFrame callback queued after the page's own: its
// drawing buffer is not yet presented, so toDataURL holds that frame).
//
//   node original_frames.mjs --url URL --out DIR [--window 1280x720] [--gl swiftshader|lavapipe]
//                            [--prefix original] [--measure SECONDS]
//
// --measure: after each preset's frame, its frame time too: the intervals
// between the page's requestAnimationFrame callbacks over SECONDS, after
// 3 s for its name's overlay to fade (their median, in the JSON line).
//
// Writes DIR/<prefix>-<index>.png for the five presets and prints one JSON
// line per preset (its name, the canvas's size and samples, the renderer).
import { createRequire } from 'module';
import fs from 'fs';
import os from 'os';
import path from 'path';

const require = createRequire(path.join(process.env.FUR_PARITY_NPM || '.', 'node_modules') + '/');
const { chromium } = require('playwright-core');

function arg(name, fallback) {
  const i = process.argv.indexOf('--' + name);
  return i > 0 && i + 1 < process.argv.length ? process.argv[i + 1] : fallback;
}
const url = arg('url', 'http://127.0.0.1:8765/');
const out = arg('out', '.');
const [width, height] = arg('window', '1280x720').split('x').map(Number);
const glFlags = {
  swiftshader: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
  lavapipe: ['--use-gl=angle', '--use-angle=vulkan', '--ignore-gpu-blocklist', '--disable-gpu-driver-bug-workarounds'],
}[arg('gl', 'swiftshader')];
if (!glFlags) {
  console.error('original_frames.mjs: --gl must be swiftshader or lavapipe');
  process.exit(2);
}

// Every Date the page makes reads this instant; elapsed time is 0 forever.
const frozenClock = () => {
  const instant = 1700000000000;
  const RealDate = Date;
  class FrozenDate extends RealDate {
    constructor(...args) { super(...(args.length ? args : [instant])); }
    static now() { return instant; }
  }
  window.Date = FrozenDate;
};

fs.mkdirSync(out, { recursive: true });
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'fur-parity-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.FUR_PARITY_CHROMIUM || '/usr/bin/chromium', headless: true,
  args: ['--no-sandbox', '--no-first-run', '--disable-background-networking', '--disable-component-update',
    ...glFlags, `--window-size=${width},${height}`],
  viewport: { width, height }, deviceScaleFactor: 1,
  env: arg('gl', 'swiftshader') === 'lavapipe'
    ? { ...process.env, VK_ICD_FILENAMES: '/usr/share/vulkan/icd.d/lvp_icd.x86_64.json' } : process.env,
});
let failed = false;
try {
  const page = context.pages()[0] || await context.newPage();
  const problems = [];
  page.on('pageerror', e => problems.push(e.message));
  await context.addInitScript(frozenClock);
  await page.goto(url, { waitUntil: 'load', timeout: 120000 });
  const loaded = () => page.waitForFunction(() => {
    const progress = document.getElementById('row-progress');
    return progress && getComputedStyle(progress).display === 'none' && window.gl;
  }, null, { timeout: 120000 });
  await loaded();
  const info = await page.evaluate(() => ({
    renderer: (e => e ? gl.getParameter(e.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER))(
      gl.getExtension('WEBGL_debug_renderer_info')),
    version: gl.getParameter(gl.VERSION),
    names: requirejs('FurPresets').presets.map(p => p.name),
    antialias: gl.getContextAttributes().antialias,
    samples: gl.getParameter(gl.SAMPLES), // the canvas's own: what the parity frame multisamples with
  }));
  for (let index = 0; index < info.names.length; ++index) {
    if (index > 0) {
      await page.evaluate(() => document.getElementById('nextPreset').click());
      await page.waitForFunction(n => document.getElementById('presetName').textContent === n, info.names[index],
        { timeout: 60000 });
    }
    // The textures swap in at the next drawn frame; a few more settle it.
    const png = await page.evaluate(() => new Promise(resolve => {
      let frames = 0;
      const after = () => {
        if (++frames < 8) { requestAnimationFrame(after); return; }
        resolve(gl.canvas.toDataURL('image/png'));
      };
      requestAnimationFrame(after);
    }));
    const file = path.join(out, `${arg('prefix', 'original')}-${index}.png`);
    fs.writeFileSync(file, Buffer.from(png.split(',')[1], 'base64'));
    let frameMs;
    const seconds = Number(arg('measure', '0'));
    if (seconds > 0) {
      await page.waitForTimeout(3000);
      const intervals = await page.evaluate(ms => new Promise(resolve => {
        const times = [];
        const tick = () => {
          times.push(performance.now());
          if (times[times.length - 1] - times[0] < ms) requestAnimationFrame(tick);
          else resolve(times.slice(1).map((t, i) => t - times[i]));
        };
        requestAnimationFrame(tick);
      }), seconds * 1000);
      intervals.sort((a, b) => a - b);
      frameMs = +intervals[Math.floor(intervals.length / 2)].toFixed(1);
    }
    const size = await page.evaluate(() => [gl.canvas.width, gl.canvas.height]);
    const current = await page.evaluate(() => requirejs('FurPresets').current().name);
    if (current !== info.names[index]) throw new Error(`preset ${index}: the page shows ${current}`);
    console.log(JSON.stringify({ index, preset: current, canvas: size.join('x'), file,
      renderer: info.renderer, antialias: info.antialias, samples: info.samples, frameMs }));
  }
  if (problems.length) {
    console.error('original_frames.mjs: the page reported errors:\n  ' + problems.join('\n  '));
    failed = true;
  }
} finally {
  await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
