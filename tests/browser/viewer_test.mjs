// tests/browser/viewer_test.mjs: the page of `orient animate --html` in headless Chromium.
//
//   node viewer_test.mjs --orient BUILD/src/cli/orient --modules BUILD/tests/browser/node_modules
//        --chromium /usr/bin/chromium --scenes A.json,B.json --work DIR [--screenshot FILE.png]
//
// For each scene: runs `orient animate SCENE --html DIR/NAME.html` and opens the page from
// file:// in headless Chromium (playwright-core drives it; Debian's chromium, software WebGL).
// Checks: no console error, no page error, no request other than file:, data: or blob: (the page
// is self-contained); the viewer's hook reports ready; two screenshots of the 3D view at
// different times are not blank (most pixels of a blank view are its white background) and
// differ where the object is (it moved); playing advances the time and changes the picture; the
// LERP/SLERP/SQUAD and the Euler views render objects and change with their sliders. The first
// scene's whole page is saved to --screenshot.
// Exit status: 0 passed, 1 failed, 77 skipped (Chromium not installed), 2 bad usage.
import { spawnSync } from 'node:child_process';
import { existsSync, mkdirSync, statSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { basename, join, resolve } from 'node:path';
import { pathToFileURL } from 'node:url';

function parseArgs(argv) {
  const args = {};
  for (let i = 0; i < argv.length; i += 2) {
    if (!argv[i].startsWith('--') || i + 1 >= argv.length) {
      console.error(`viewer_test: bad argument "${argv[i]}"`);
      process.exit(2);
    }
    args[argv[i].slice(2)] = argv[i + 1];
  }
  for (const need of ['orient', 'modules', 'chromium', 'scenes', 'work'])
    if (!args[need]) {
      console.error(`viewer_test: missing --${need}`);
      process.exit(2);
    }
  return args;
}

const args = parseArgs(process.argv.slice(2));
if (!existsSync(args.chromium)) {
  console.log(`SKIPPED: ${args.chromium} is not installed, so the --html viewer was not tested in a ` +
    'browser (Debian: apt-get install chromium; or configure -DORIENT_CHROMIUM=PATH)');
  process.exit(77);
}
const require = createRequire(join(resolve(args.modules), 'noop.js'));
let playwright;
try {
  playwright = require('playwright-core');
} catch (e) {
  console.error(`viewer_test: playwright-core is not installed in ${args.modules} ` +
    '(build the target orient_browser_test_deps: it runs npm ci on tests/browser/package-lock.json)');
  process.exit(1);
}

let failures = 0;
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) ++failures;
}

/// Pixel statistics of PNG screenshots, decoded by the browser itself (a 2D canvas).
async function analyse(page, pngs) {
  return page.evaluate(async (list) => {
    const decode = async (b64) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + b64;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height);
    };
    const images = [];
    for (const b64 of list) images.push(await decode(b64));
    const stats = images.map((im) => {
      let ink = 0;
      let red = 0;
      let green = 0;
      let blue = 0;
      const d = im.data;
      for (let i = 0; i < d.length; i += 4) {
        const [r, g, b] = [d[i], d[i + 1], d[i + 2]];
        if (255 - Math.min(r, g, b) > 24) ++ink;
        if (r > 150 && g < 90 && b < 90) ++red;
        if (g > 120 && r < 100 && b < 100) ++green;
        if (b > 130 && r < 90 && g < 160 && b - r > 60) ++blue;
      }
      return { width: im.width, height: im.height, pixels: im.width * im.height, ink, red, green, blue };
    });
    /// Pixels that differ (any channel by more than 24) between image 0 and each other image, and
    /// the box they lie in.
    const diffs = images.slice(1).map((im) => {
      const a = images[0].data;
      const b = im.data;
      let changed = 0;
      let x0 = Infinity;
      let y0 = Infinity;
      let x1 = -1;
      let y1 = -1;
      for (let i = 0; i < a.length; i += 4) {
        if (Math.abs(a[i] - b[i]) > 24 || Math.abs(a[i + 1] - b[i + 1]) > 24 || Math.abs(a[i + 2] - b[i + 2]) > 24) {
          ++changed;
          const p = i / 4;
          const x = p % im.width;
          const y = Math.floor(p / im.width);
          x0 = Math.min(x0, x), y0 = Math.min(y0, y), x1 = Math.max(x1, x), y1 = Math.max(y1, y);
        }
      }
      return { changed, box: [x0, y0, x1, y1] };
    });
    return { stats, diffs };
  }, pngs.map((b) => b.toString('base64')));
}

/// Changed pixels within `radius` of point (x, y) between two images (decoded in the page).
async function changedNear(page, a, b, x, y, radius) {
  return page.evaluate(async ([a64, b64, cx, cy, r]) => {
    const decode = async (b64) => {
      const img = new Image();
      img.src = 'data:image/png;base64,' + b64;
      await img.decode();
      const c = document.createElement('canvas');
      c.width = img.width;
      c.height = img.height;
      const g = c.getContext('2d');
      g.drawImage(img, 0, 0);
      return g.getImageData(0, 0, c.width, c.height);
    };
    const A = await decode(a64);
    const B = await decode(b64);
    let changed = 0;
    for (let y = Math.max(0, Math.round(cy - r)); y < Math.min(A.height, Math.round(cy + r)); ++y)
      for (let x = Math.max(0, Math.round(cx - r)); x < Math.min(A.width, Math.round(cx + r)); ++x) {
        const i = 4 * (y * A.width + x);
        if (Math.abs(A.data[i] - B.data[i]) > 24 || Math.abs(A.data[i + 1] - B.data[i + 1]) > 24 ||
            Math.abs(A.data[i + 2] - B.data[i + 2]) > 24) ++changed;
      }
    return changed;
  }, [a.toString('base64'), b.toString('base64'), x, y, radius]);
}

/// The data in the page: the samples of --out exactly, and the comparisons against hand-worked
/// values (independent of the viewer's C++ code).
function checkData(name, scene, text) {
  const m = text.match(/<script id="orient-scene-data" type="application\/json">([\s\S]*?)<\/script>/);
  check(m !== null, `${name}: the page holds the scene data`);
  if (!m) return;
  const data = JSON.parse(m[1]);
  const json = join(args.work, `${name}.samples.json`);
  const run = spawnSync(args.orient, ['animate', scene, '--out', json], { encoding: 'utf8' });
  const out = JSON.parse(readFileSync(json, 'utf8'));
  const same = out.samples.length === data.samples.time.length && out.samples.every((p, i) =>
    p.time === data.samples.time[i] &&
    p.position.every((x, k) => x === data.samples.position[3 * i + k]) &&
    p.quaternion_xyzw.every((x, k) => x === data.samples.quaternion_xyzw[4 * i + k]));
  check(run.status === 0 && same, `${name}: the page's ${data.samples.time.length} samples are those of --out, bit for bit`);
  const near = (a, b, tol = 1e-12) => a.length === b.length && a.every((x, k) => Math.abs(x - b[k]) <= tol);
  const q = (list, i) => list.slice(4 * i, 4 * i + 4);
  const h = Math.SQRT1_2;
  const e = data.euler_example;
  const mid = e.u.indexOf(0.5);
  // Intrinsic XYZ: (0, 90, 0) is 90° about y; (90, 0, 90) is Rx(90°) Rz(90°) = (½, −½, ½, ½).
  const sameRotation = (a, b) => near(a, b) || near(a, b.map((x) => -x));
  check(mid >= 0 && sameRotation(q(e.euler_direct_xyzw, mid), [0, h, 0, h]) &&
    sameRotation(q(e.euler_alias_xyzw, mid), [0.5, -0.5, 0.5, 0.5]) &&
    sameRotation(q(e.slerp_xyzw, mid), [0, h, 0, h]) &&
    Math.abs(e.halfway_difference_rad - Math.PI) < 1e-9 && Math.abs(e.end_difference_rad) < 1e-7,
    `${name}: Euler example: halfway (0, 90, 0), (90, 0, 90), slerp 90° about y; the two halfway points 180° apart`);
  const c = data.comparison;
  if (c.source === 'default') {
    // First interval, identity to 90° about y, at u = ½ (sample 24 of 48): the raw LERP is
    // (0, h/2, 0, (1 + h)/2), norm cos(22.5°); SLERP is 45° about y.
    const s8 = Math.sin(Math.PI / 8);
    const c8 = Math.cos(Math.PI / 8);
    check(c.time[24] === 0.5 && near(q(c.lerp_xyzw, 24), [0, h / 2, 0, (1 + h) / 2]) &&
      Math.abs(c.lerp_norm[24] - c8) < 1e-12 && near(q(c.slerp_xyzw, 24), [0, s8, 0, c8]) &&
      Math.abs(c.slerp_speed[24] - Math.PI / 2) < 1e-12,
      `${name}: default keys: LERP and SLERP halfway through the first interval as worked by hand`);
  } else {
    check(c.key_times.length >= 2 && c.time[0] === c.key_times[0] && c.time[c.time.length - 1] === c.key_times[c.key_times.length - 1],
      `${name}: the comparison runs over the scene's ${c.key_times.length} key times`);
  }
}

async function testScene(browser, scene, first) {
  const name = basename(scene).replace(/\.json$/, '');
  const html = join(args.work, `${name}.html`);
  const run = spawnSync(args.orient, ['animate', scene, '--html', html], { encoding: 'utf8' });
  check(run.status === 0 && run.stderr === '',
    `${name}: orient animate --html exits 0 quietly (status ${run.status}${run.stderr ? ', stderr: ' + run.stderr.trim() : ''})`);
  if (run.status !== 0) return;
  const text = readFileSync(html, 'utf8');
  check(!/<script[^>]+src=|<link[^>]+href=|@import/i.test(text), `${name}: no external script, style sheet or import in the page`);
  console.log(`     ${name}: page ${statSync(html).size} bytes`);
  checkData(name, scene, text);

  const context = await browser.newContext({ viewport: { width: 1280, height: 1000 }, deviceScaleFactor: 1 });
  const page = await context.newPage();
  const consoleErrors = [];
  const warnings = [];
  const foreign = [];
  page.on('console', (m) => {
    if (m.type() === 'error') consoleErrors.push(m.text());
    if (m.type() === 'warning') warnings.push(m.text());
  });
  page.on('pageerror', (e) => consoleErrors.push('page error: ' + e.message));
  page.on('request', (r) => {
    const u = r.url();
    if (!/^(file|data|blob):/.test(u)) foreign.push(u);
  });
  await page.goto(pathToFileURL(html).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.orientViewer && (window.orientViewer.ready || window.orientViewer.errors.length > 0),
    null, { timeout: 60000 });
  const hook = await page.evaluate(() => ({ ready: window.orientViewer.ready, errors: window.orientViewer.errors,
    period: window.orientViewer.period, webgl: window.orientViewer.webgl, up: window.orientViewer.upAxis }));
  check(hook.ready && hook.errors.length === 0, `${name}: viewer ready, no errors (${hook.errors.join('; ') || hook.webgl})`);
  if (!hook.ready) {
    await context.close();
    return;
  }

  // Two times, the camera still: the object is elsewhere.
  const view = page.locator('#main-view');
  await page.evaluate(() => window.orientViewer.pause());
  const ta = 0;
  const tb = hook.period * 0.5;
  await page.evaluate((t) => window.orientViewer.setTime(t), ta);
  const pa = await page.evaluate(() => window.orientViewer.objectScreenPosition());
  const shotA = await view.screenshot();
  await page.evaluate((t) => window.orientViewer.setTime(t), tb);
  const pb = await page.evaluate(() => window.orientViewer.objectScreenPosition());
  const shotB = await view.screenshot();
  const { stats, diffs } = await analyse(page, [shotA, shotB]);
  const s = stats[0];
  check(s.ink > 0.02 * s.pixels && s.ink < 0.9 * s.pixels,
    `${name}: the 3D view at t = ${ta} is not blank (${s.ink} of ${s.pixels} pixels drawn)`);
  check(s.red > 30 && s.green > 30 && s.blue > 30,
    `${name}: body and world axes drawn in red, green, blue (${s.red}, ${s.green}, ${s.blue} pixels)`);
  check(diffs[0].changed > 200, `${name}: the picture changes from t = ${ta} to t = ${tb} (${diffs[0].changed} pixels)`);
  const moved = Math.hypot(pb.x - pa.x, pb.y - pa.y);
  const nearA = await changedNear(page, shotA, shotB, pa.x, pa.y, 30);
  const nearB = await changedNear(page, shotA, shotB, pb.x, pb.y, 30);
  check(moved > 20 && nearA > 100 && nearB > 100,
    `${name}: the object moved ${moved.toFixed(0)} px on screen, pixels changed where it was (${nearA}) and where it is (${nearB})`);

  // Playing moves the time and the picture.
  await page.evaluate(() => window.orientViewer.setTime(0));
  const shotC = await view.screenshot();
  const framesBefore = await page.evaluate(() => window.orientViewer.frames());
  await page.click('#play');
  await page.waitForTimeout(1500);
  const played = await page.evaluate(() => ({ t: window.orientViewer.time(), playing: window.orientViewer.isPlaying(), frames: window.orientViewer.frames() }));
  await page.click('#play'); // pause
  const shotD = await view.screenshot();
  const playDiff = (await analyse(page, [shotC, shotD])).diffs[0];
  check(played.playing && played.t > 0.2 && played.frames > framesBefore + 5 && playDiff.changed > 100,
    `${name}: Play runs (t = ${played.t.toFixed(2)} s after 1.5 s, ${played.frames - framesBefore} frames, ${playDiff.changed} pixels changed)`);
  const paused = await page.evaluate(() => window.orientViewer.isPlaying());
  check(!paused, `${name}: Pause stops it`);

  // LERP / SLERP / SQUAD, and the Euler example.
  const compare = page.locator('#compare-view');
  const range = await page.evaluate(() => window.orientViewer.compareRange);
  await page.evaluate((t) => window.orientViewer.setCompareTime(t), range[0]);
  const c0 = await compare.screenshot();
  await page.evaluate((t) => window.orientViewer.setCompareTime(t), range[0] + 0.37 * (range[1] - range[0]));
  const c1 = await compare.screenshot();
  const ca = await analyse(page, [c0, c1]);
  check(ca.stats[0].ink > 0.01 * ca.stats[0].pixels && ca.stats[0].red > 30 && ca.diffs[0].changed > 100,
    `${name}: LERP/SLERP/SQUAD view drawn (${ca.stats[0].ink} pixels) and turning (${ca.diffs[0].changed} pixels changed)`);
  const labels = await page.locator('#compare-view .label').allTextContents();
  check(labels.length === 3 && /LERP/.test(labels[0]) && /SLERP/.test(labels[1]) && /SQUAD/.test(labels[2]),
    `${name}: the three objects are labelled (${labels.map((l) => l.split('\n')[0]).join(' | ')})`);
  const euler = page.locator('#euler-view');
  await page.evaluate(() => window.orientViewer.setEulerU(0));
  const e0 = await euler.screenshot();
  await page.evaluate(() => window.orientViewer.setEulerU(0.5));
  const e1 = await euler.screenshot();
  const ea = await analyse(page, [e0, e1]);
  const eulerLabels = await page.locator('#euler-view .label').allTextContents();
  check(ea.stats[1].ink > 0.01 * ea.stats[1].pixels && ea.diffs[0].changed > 100 &&
    eulerLabels.length === 3 && /\(0\.0, 90\.0, 0\.0\)/.test(eulerLabels[0]) && /\(90\.0, 0\.0, 90\.0\)/.test(eulerLabels[1]),
    `${name}: Euler view drawn and turning (${ea.diffs[0].changed} pixels changed), halfway labels ${eulerLabels.map((l) => l.split('\n')[1]).join(' | ')}`);
  const axesNote = await page.locator('#axes-note').textContent();
  check(axesNote.includes(`+${hook.up} up`), `${name}: the page says which world axis is up (+${hook.up})`);
  // The scene's up axis points up the screen (three.js is y-up; a z-up scene is turned).
  const ax = await page.evaluate(() => window.orientViewer.axesScreenPositions());
  const rise = (k) => (ax.origin.y - ax[k].y) / Math.max(1e-9, Math.hypot(ax[k].x - ax.origin.x, ax[k].y - ax.origin.y));
  const others = ['x', 'y', 'z'].filter((k) => k !== hook.up);
  check(rise(hook.up) > 0.9 && others.every((k) => rise(k) < 0.7),
    `${name}: world ${hook.up} points up the screen (rise ${['x', 'y', 'z'].map((k) => k + ' ' + rise(k).toFixed(2)).join(', ')})`);

  if (first && args.screenshot) {
    await page.evaluate((t) => window.orientViewer.setTime(t), hook.period * 0.3);
    await page.evaluate((t) => window.orientViewer.setCompareTime(t), range[0] + 0.37 * (range[1] - range[0]));
    await page.evaluate(() => window.orientViewer.setEulerU(0.5));
    writeFileSync(args.screenshot, await page.screenshot({ fullPage: true }));
    console.log(`     ${name}: screenshot of the whole page in ${args.screenshot}`);
  }
  check(consoleErrors.length === 0, `${name}: no console error${consoleErrors.length ? ': ' + consoleErrors.join(' | ') : ''}`);
  check(foreign.length === 0, `${name}: no network request${foreign.length ? ': ' + foreign.join(' ') : ''}`);
  if (warnings.length) console.log(`     ${name}: console warnings (not failures): ${warnings.join(' | ')}`);
  await context.close();
}

async function main() {
  mkdirSync(args.work, { recursive: true });
  const flags = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'];
  if (process.getuid && process.getuid() === 0) flags.push('--no-sandbox'); // root: no sandbox
  const browser = await playwright.chromium.launch({ executablePath: args.chromium, headless: true, args: flags });
  console.log(`     browser: ${args.chromium} ${browser.version()}`);
  try {
    const scenes = args.scenes.split(',');
    for (let i = 0; i < scenes.length; ++i) await testScene(browser, scenes[i], i === 0);
  } finally {
    await browser.close();
  }
  console.log(failures ? `viewer_test: ${failures} check(s) failed` : 'viewer_test: all checks passed');
  process.exit(failures ? 1 : 0);
}

main().catch((e) => {
  console.error(`viewer_test: ${e && e.stack ? e.stack : e}`);
  process.exit(1);
});
