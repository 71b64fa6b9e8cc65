// Web previews (fur export --web) in headless Chromium: serves ROOT over
// HTTP on 127.0.0.1, opens each PAGE (a path under ROOT with its query), waits
// for its title to become "ready" and writes its canvas as OUT/NAME.png, or
// for "error: ..." and writes that to OUT/NAME.error. Exits 1 when a page
// neither gets ready nor fails as expected (`--expect-error NAME` names a
// page that must fail), or a page throws.
//   node web_frames.mjs --root ROOT --out OUT [--gl swiftshader|lavapipe]
//                       [--frames N] [--screenshot WxH] [--expect-error NAME]... NAME=PAGE...
// With --frames N it also times N frames of each ready page (the page's
// window.furBench: each frame drawn and waited for by a pixel read back)
// and prints the median in ms.
// $FUR_GLTF_NPM names the folder whose node_modules has playwright-core.
import { createRequire } from 'node:module';
import { createServer } from 'node:http';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync, existsSync, statSync } from 'node:fs';
import { join, extname, normalize, resolve } from 'node:path';
import { tmpdir } from 'node:os';

const require = createRequire(`${resolve(process.env.FUR_GLTF_NPM ?? '.')}/node_modules/`);
const { chromium } = require('playwright-core');

const args = process.argv.slice(2);
const option = (name, fallback) => {
    const at = args.indexOf(`--${name}`);
    return at >= 0 ? args.splice(at, 2)[1] : fallback;
};
const rootArg = option('root');
const root = rootArg === undefined ? undefined : resolve(rootArg);
const out = option('out');
const gl = option('gl', 'swiftshader');
const frames = Number(option('frames', 0));
const screenshot = option('screenshot'); // WxH: also each ready page, controls and all, as OUT/NAME-page.png
const expectError = new Set();
for (let e; (e = option('expect-error')) !== undefined;)
    expectError.add(e);
const pages = args.map((a) => {
    const at = a.indexOf('=');
    return { name: a.slice(0, at), path: a.slice(at + 1) };
});
if (!root || !out || pages.length === 0 || pages.some((p) => !p.name || !p.path)) {
    console.error('usage: web_frames.mjs --root ROOT --out OUT [--gl swiftshader|lavapipe] NAME=PAGE...');
    process.exit(2);
}
const glFlags = {
    swiftshader: ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
    lavapipe: ['--use-gl=angle', '--use-angle=vulkan', '--ignore-gpu-blocklist', '--disable-gpu-driver-bug-workarounds'],
}[gl];

const types = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.glb': 'model/gltf-binary',
    '.png': 'image/png', '.json': 'application/json' };
const server = createServer((request, response) => {
    const path = normalize(decodeURIComponent(new URL(request.url, 'http://x').pathname));
    const file = join(root, path);
    if (!file.startsWith(normalize(root)) || !existsSync(file) || !statSync(file).isFile()) {
        response.writeHead(404);
        response.end();
        return;
    }
    response.writeHead(200, { 'Content-Type': types[extname(file)] ?? 'application/octet-stream' });
    response.end(readFileSync(file));
});
await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
const port = server.address().port;

mkdirSync(out, { recursive: true });
const context = await chromium.launchPersistentContext(mkdtempSync(join(tmpdir(), 'fur-web-chromium-')), {
    executablePath: process.env.FUR_CHROMIUM || '/usr/bin/chromium', headless: true,
    args: ['--no-sandbox', '--no-first-run', '--disable-background-networking', '--disable-component-update',
        ...glFlags],
    env: gl === 'lavapipe'
        ? { ...process.env, VK_ICD_FILENAMES: '/usr/share/vulkan/icd.d/lvp_icd.x86_64.json' } : process.env,
});
let failed = 0;
try {
    for (const { name, path } of pages) {
        const page = await context.newPage();
        if (screenshot) {
            const [w, h] = screenshot.split('x').map(Number);
            await page.setViewportSize({ width: w, height: h });
        }
        const problems = [];
        page.on('pageerror', (e) => problems.push(e.message));
        page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
        await page.goto(`http://127.0.0.1:${port}/${path}`, { waitUntil: 'load', timeout: 120000 });
        await page.waitForFunction(() => document.title === 'ready' || document.title.startsWith('error:'),
            null, { timeout: 180000 });
        const title = await page.title();
        if (title === 'ready') {
            const url = await page.evaluate(() => document.getElementById('view').toDataURL('image/png'));
            writeFileSync(join(out, `${name}.png`), Buffer.from(url.split(',')[1], 'base64'));
            if (screenshot)
                await page.screenshot({ path: join(out, `${name}-page.png`) });
            let timing = '';
            if (frames > 0) {
                // The page's own loop paused, its frames drawn and waited for one by one.
                await page.evaluate(() => document.getElementById('play').textContent === 'Pause' &&
                    document.getElementById('play').click());
                const ms = (await page.evaluate((n) => window.furBench(n), frames)).sort((a, b) => a - b);
                timing = `, frame median ${ms[ms.length >> 1].toFixed(2)} ms over ${frames}`;
            }
            console.log(`${name}: ready${timing}`);
            if (expectError.has(name)) {
                console.log(`${name}: FAILED, was to refuse`);
                ++failed;
            }
        } else {
            writeFileSync(join(out, `${name}.error`), title.slice('error: '.length) + '\n');
            console.log(`${name}: ${title}`);
            if (!expectError.has(name))
                ++failed;
        }
        const unexpected = problems.filter((p) => !title.startsWith('error:') || !title.includes(p.slice(0, 40)));
        if (unexpected.length > 0 && title === 'ready') {
            console.log(`${name}: page problems: ${unexpected.join(' | ')}`);
            ++failed;
        }
        await page.close();
    }
} finally {
    await context.close();
    server.close();
}
process.exit(failed > 0 ? 1 : 0);
