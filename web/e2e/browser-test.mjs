// The browser app, end to end: serves web/dist on 127.0.0.1, opens it in Debian's headless
// Chromium (WebGL2 through SwiftShader) driven by playwright-core, and checks that it
//   - names an unknown URL option in its panel,
//   - draws its first frame and simulates at least --cycles decision cycles at "max" (the
//     app's progress marker: data-aspl-* on <body>, see src/app/web.rs),
//   - shows the pitch, both teams, the ball and the egui panel (screenshot pixels),
//   - downloads the config and a policy, loads a config and a policy back (the exported
//     functions and the real file picker), and names a broken file and an unknown kind,
//   - opens the demo replay from ?replay=URL, plays it, pauses, steps and jumps to a goal
//     with the keys, and refuses a broken replay by name,
//   - re-simulates a game from a link to its config and policies (?config=&blue=&yellow=
//     &seed=&game=) into the replay the native `eval --record all` writes, and refuses a
//     broken link by name,
//   - plays seeded matches headless in the page (window.aspl.fingerprint) with the same bits
//     as the native binary (`aspl-soccer fingerprint`, --native BIN),
//   - shows its own message, not a blank page, without WebGL2 or without the module,
//   - never logs a console error, a Rust panic or an uncaught exception.
// It prints the measured figures (first frame, cycles/s, frames/s, module size) as JSON.
//
//   node web/e2e/browser-test.mjs [--dist web/dist] [--cycles 1500] [--measure 10]
//       [--screenshot out.png] [--report out.json] [--chromium /usr/bin/chromium]
//       [--native target/debug/aspl-soccer]
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import http from 'node:http';
import os from 'node:os';
import path from 'node:path';
import zlib from 'node:zlib';
import { chromium } from 'playwright-core';
import { PNG } from 'pngjs';

const opts = {
  dist: 'web/dist', cycles: 1500, measure: 10, screenshot: '', report: '',
  chromium: '/usr/bin/chromium', size: 5, native: '',
};
for (let i = 2; i < process.argv.length; i += 2) {
  const key = process.argv[i].replace(/^--/, '');
  if (!(key in opts) || process.argv[i + 1] === undefined) {
    console.error(`browser-test: unknown or incomplete option ${process.argv[i]}`);
    process.exit(2);
  }
  opts[key] = typeof opts[key] === 'number' ? Number(process.argv[i + 1]) : process.argv[i + 1];
}

// The native binary for the fingerprints: --native, or the newest of the usual builds.
function nativeBinary() {
  if (opts.native) return opts.native;
  const found = ['target/debug/aspl-soccer', 'target/release/aspl-soccer']
    .filter((f) => fs.existsSync(f))
    .sort((a, b) => fs.statSync(b).mtimeMs - fs.statSync(a).mtimeMs);
  if (!found.length) throw new Error('no native aspl-soccer binary to compare with: build one or pass --native BIN');
  return found[0];
}

// The seeded matches both builds play: [team size, games, cycles per game, seed]. Both teams
// learn from empty tables, so the hash also covers the learner's maths.
const FINGERPRINTS = [[3, 3, 400, 2026], [5, 2, 3000, 7], [11, 1, 1000, 11]];

// The app's colours (src/app/view.rs) as 8-bit sRGB, and egui's panel fill.
const PITCH_GREEN = [33, 115, 51];
const BLUE = [38, 89, 242];
const YELLOW = [250, 217, 26];
const BALL_ORANGE = [255, 115, 0];
const PANEL = [27, 27, 27];

const problems = [];
const log = (...a) => console.log('browser-test:', ...a);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const controlFlow = (text) => text.includes('Using exceptions for control flow');

const TYPES = { '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.wasm': 'application/wasm' };

// A static server for the site on 127.0.0.1 (a free port), in this process; paths under
// `extra.prefix` are served from `extra.dir` (the test's own files).
async function serve(dir, extra) {
  for (const f of ['index.html', 'aspl_soccer.js', 'aspl_soccer_bg.wasm']) {
    if (!fs.existsSync(path.join(dir, f))) throw new Error(`${dir}/${f} is missing: run web/build.sh`);
  }
  const server = http.createServer((req, res) => {
    let rel = decodeURIComponent(new URL(req.url, 'http://x').pathname).replace(/^\/+/, '') || 'index.html';
    let root = path.resolve(dir);
    if (rel.startsWith(extra.prefix)) {
      root = path.resolve(extra.dir);
      rel = rel.slice(extra.prefix.length);
    }
    const file = path.resolve(root, rel);
    if (!file.startsWith(root + path.sep) || !fs.existsSync(file) || !fs.statSync(file).isFile()) {
      res.writeHead(404, { 'content-type': 'text/plain' });
      res.end('not found');
      return;
    }
    const body = fs.readFileSync(file);
    res.writeHead(200, {
      'content-type': TYPES[path.extname(file)] || 'application/octet-stream',
      'content-length': body.length,
      // One response per connection, as python3's http.server does.
      connection: 'close',
    });
    res.end(body);
  });
  await new Promise((resolve, reject) => { server.once('error', reject); server.listen(0, '127.0.0.1', resolve); });
  return { server, url: `http://127.0.0.1:${server.address().port}/` };
}

function count(png, rgb, tol, x0 = 0) {
  let n = 0;
  for (let y = 0; y < png.height; y++) {
    for (let x = x0; x < png.width; x++) {
      const i = (y * png.width + x) * 4;
      if (Math.abs(png.data[i] - rgb[0]) <= tol && Math.abs(png.data[i + 1] - rgb[1]) <= tol
        && Math.abs(png.data[i + 2] - rgb[2]) <= tol) n++;
    }
  }
  return n;
}

function writeAtomic(file, data) {
  const tmp = `${file}.tmp-${process.pid}`;
  fs.writeFileSync(tmp, data);
  fs.renameSync(tmp, file);
}

function check(ok, what) {
  if (!ok) problems.push(what);
  log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

async function main() {
  const work = fs.mkdtempSync(path.join(os.tmpdir(), 'aspl-e2e-'));
  const linked = path.join(work, 'linked');
  fs.mkdirSync(linked);
  const { server, url } = await serve(opts.dist, { prefix: 'linked/', dir: linked });
  const figures = {};
  let browser;
  let started = Date.now();
  try {
    browser = await chromium.launch({
      executablePath: opts.chromium,
      headless: true,
      args: ['--no-sandbox', '--disable-gpu', '--enable-unsafe-swiftshader', '--no-first-run',
        '--disable-background-networking', '--disable-component-update', '--disable-sync',
        '--disable-quic'],
    }); // playwright starts it with a fresh, empty user-data-dir of its own
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
    const page = await context.newPage();
    const errors = [];
    page.on('console', (m) => {
      const text = m.text();
      if (m.type() === 'error' && !controlFlow(text)) errors.push(`console.error: ${text}`);
      if (text.includes('panicked at')) errors.push(`panic: ${text}`);
      if (text.startsWith('aspl-soccer') || /aspl-soccer: /.test(text)) log(`page: ${text.slice(0, 200)}`);
    });
    page.on('pageerror', (e) => { if (!controlFlow(String(e))) errors.push(`uncaught: ${e}`); });
    page.on('response', (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()}: ${r.url()}`); });
    // What the page asked for, so that a failed request says whether it was the first of
    // its URL and whether its response had come.
    const requests = new Map();
    page.on('request', (r) => requests.set(r.url(), (requests.get(r.url()) || 0) + 1));
    page.on('requestfailed', async (r) => {
      const response = await r.response().catch(() => null);
      errors.push(`request failed: ${r.url()} ${r.failure()?.errorText} (request ${requests.get(r.url())} `
        + `of this URL, ${response ? `response ${response.status()} had come` : 'no response'}, `
        + `${Date.now() - started} ms after navigation)`);
    });

    const body = (name) => page.evaluate((n) => document.body.getAttribute(n), name);
    const waitFor = async (what, fn, timeoutMs) => {
      const end = Date.now() + timeoutMs;
      while (Date.now() < end) {
        const pageError = await body('data-aspl-error');
        if (pageError) throw new Error(`the page shows an error: ${pageError}`);
        if (errors.length) throw new Error(`while waiting for ${what}: ${errors.join('\n')}`);
        if (await fn()) return;
        await sleep(200);
      }
      const message = await body('data-aspl-message');
      throw new Error(`timed out after ${timeoutMs / 1000} s waiting for ${what} (the panel's message: "${message}")`);
    };

    started = Date.now();
    // `colour=red` is not an option: the panel must say so, and the rest still apply.
    await page.goto(`${url}?speed=max&team-size=${opts.size}&colour=red`);
    await waitFor('the first frame', async () => (await body('data-aspl-frames')) !== null, 90_000);
    const urlMessage = await body('data-aspl-message');
    check((urlMessage || '').includes('`colour=red` in the URL is not understood'),
      `the panel names what the URL got wrong: "${urlMessage}"`);
    // The trained policies are fetched from beside the page (policies/), not compiled in.
    check(!(urlMessage || '').includes('did not load'), `the site's trained policies loaded: "${urlMessage}"`);
    figures.first_frame_ms = Number(await body('data-aspl-first-frame-ms'));
    figures.first_frame_wall_ms = Date.now() - started;
    log(`first frame ${figures.first_frame_ms} ms after navigation (${figures.first_frame_wall_ms} ms by the test's clock)`);

    await waitFor(`${opts.cycles} cycles`, async () => Number(await body('data-aspl-cycles')) >= opts.cycles, 300_000);
    check(await body('data-aspl-team-size') === String(opts.size), `team size ${opts.size} from the URL`);

    // Live training speed at "max": cycles and frames over --measure seconds.
    const sample = () => page.evaluate(() => ({
      t: performance.now(),
      cycles: Number(document.body.getAttribute('data-aspl-cycles')),
      frames: Number(document.body.getAttribute('data-aspl-frames')),
      sim: Number(document.body.getAttribute('data-aspl-sim-ms')),
    }));
    const a = await sample();
    await sleep(opts.measure * 1000);
    const b = await sample();
    const secs = (b.t - a.t) / 1000;
    figures.cycles_per_second = Math.round((b.cycles - a.cycles) / secs);
    figures.frames_per_second = Number(((b.frames - a.frames) / secs).toFixed(1));
    // The simulation's own speed: cycles per second of the time spent simulating.
    figures.sim_cycles_per_second = Math.round((b.cycles - a.cycles) / ((b.sim - a.sim) / 1000));
    figures.sim_share = Number(((b.sim - a.sim) / (b.t - a.t)).toFixed(2));
    log(`${figures.cycles_per_second} cycles/s, ${figures.frames_per_second} frames/s at ${opts.size} v ${opts.size}, speed max; `
      + `the simulation took ${100 * figures.sim_share} % of the time, at ${figures.sim_cycles_per_second} cycles/s of its own`);
    check(figures.cycles_per_second > 0, 'the match advances');

    const shot = await page.screenshot();
    if (opts.screenshot) writeAtomic(opts.screenshot, shot);
    const png = PNG.sync.read(shot);
    const total = png.width * png.height;
    const green = count(png, PITCH_GREEN, 12);
    const blue = count(png, BLUE, 20);
    const yellow = count(png, YELLOW, 20);
    const ball = count(png, BALL_ORANGE, 20);
    const stripX = png.width - 250;
    const panel = count(png, PANEL, 6, stripX);
    log(`pixels: green ${green}, blue ${blue}, yellow ${yellow}, ball ${ball}, panel ${panel} of ${total}`);
    check(green * 3 > total, `pitch green covers a third of the page (${green} of ${total})`);
    check(blue > 100, `blue robots drawn (${blue} pixels)`);
    check(yellow > 100, `yellow robots drawn (${yellow} pixels)`);
    check(ball > 10, `ball drawn (${ball} pixels)`);
    check(panel * 3 > 250 * png.height, `egui panel fills the right strip (${panel} pixels)`);

    // Files: download the config, load a 3 v 3 version of it.
    const download = async (kind) => {
      const event = page.waitForEvent('download');
      await page.evaluate((k) => window.aspl.save(k), kind);
      const d = await event;
      const file = path.join(work, d.suggestedFilename());
      await d.saveAs(file);
      return { name: d.suggestedFilename(), file, text: fs.readFileSync(file, 'utf8') };
    };
    const config = await download('config');
    check(config.name === 'aspl-soccer.ron' && config.text.includes('potentials'),
      `config downloads as RON (${config.name}, ${config.text.length} bytes)`);
    const three = config.text.replace(/size: \d+/g, 'size: 3');
    await page.evaluate((t) => window.aspl.load('config', 'three.ron', Array.from(new TextEncoder().encode(t))), three);
    await waitFor('the 3 v 3 config', async () => (await body('data-aspl-team-size')) === '3', 20_000);
    check(true, 'a loaded config rebuilds the match (3 v 3)');

    // A policy: download blue's, open it again through the real file picker.
    const policy = await download('blue');
    check(policy.name === 'blue.policy.json' && JSON.parse(policy.text).kind !== undefined,
      `blue's policy downloads as JSON (${policy.text.length} bytes)`);
    const pick = async (kind, files) => {
      const chooser = page.waitForEvent('filechooser', { timeout: 20_000 });
      await page.evaluate((k) => window.aspl.open(k), kind);
      await (await chooser).setFiles(files);
    };
    await pick('blue', policy.file);
    await waitFor('the picked policy to load', async () =>
      ((await body('data-aspl-message')) || '').startsWith('loaded blue.policy.json into blue'), 20_000);
    check(true, `the file picker loads a policy: "${await body('data-aspl-message')}"`);

    await pick('yellow', { name: 'broken.json', mimeType: 'application/json', buffer: Buffer.from('{"kind": "q", "tab') });
    await waitFor('the broken file to be named', async () =>
      ((await body('data-aspl-message')) || '').includes('broken.json'), 20_000);
    check(true, `a broken policy is refused by name: "${await body('data-aspl-message')}"`);

    const refused = await page.evaluate(() => { try { window.aspl.save('red'); return ''; } catch (e) { return String(e.message); } });
    check(refused.includes('unknown file kind `red`'), `an unknown kind throws: "${refused}"`);

    // A replay: the demo the page links to, fetched through ?replay=URL, plays; the keys
    // pause it, step it a frame on and back, and jump to the next goal; a broken replay
    // picked from the file picker is refused by name.
    const replayAt = async () => {
      const [frame, cycle] = ((await body('data-aspl-replay')) || '').split(' ');
      return { frame: frame ? Number(frame.split('/')[0]) : -1, cycle: Number(cycle) };
    };
    await page.goto(`${url}?replay=replays/demo.replay.gz`);
    await waitFor('the demo replay to open', async () => !!(await body('data-aspl-replay')), 90_000);
    check(((await body('data-aspl-message')) || '').startsWith('opened replays/demo.replay.gz'),
      `the demo replay opens: "${await body('data-aspl-message')}"`);
    const r0 = await replayAt();
    await sleep(1500);
    const r1 = await replayAt();
    check(r1.cycle > r0.cycle, `the replay plays (cycle ${r0.cycle} -> ${r1.cycle})`);
    await page.mouse.click(300, 400);
    const press = async (key) => { await page.keyboard.press(key); await sleep(300); };
    await press('KeyP');
    const paused = await replayAt();
    await sleep(700);
    check((await replayAt()).frame === paused.frame, `P pauses the replay at frame ${paused.frame}`);
    await press('Period');
    const on = await replayAt();
    await press('Comma');
    await press('Comma');
    const back = await replayAt();
    check(on.frame === paused.frame + 1 && back.frame === paused.frame - 1,
      `. and , step a frame (${paused.frame} -> ${on.frame} -> ${back.frame})`);
    await press('KeyG');
    const goal = await replayAt();
    // The demo's first goal is long after the first seconds the test watched.
    check(goal.frame > back.frame + 1, `G jumps to the next goal (frame ${back.frame} -> ${goal.frame})`);
    figures.replay_goal_cycle = goal.cycle;
    await pick('replay', { name: 'broken.replay.gz', mimeType: 'application/gzip', buffer: Buffer.from('not a replay') });
    await waitFor('the broken replay to be named', async () =>
      ((await body('data-aspl-message')) || '').includes('broken.replay.gz'), 20_000);
    check((await replayAt()).frame === goal.frame,
      `a broken replay is refused by name and the open one stays: "${await body('data-aspl-message')}"`);

    // A replay as a link: the page fetches a config and the policies (`embedded`: its own),
    // re-simulates game 1 of their frozen match and opens it; its digest is the one of the
    // replay the native `eval --record all` writes for the same seed and files.
    const native = nativeBinary();
    const run = (...args) => execFileSync(native, args.map(String), { encoding: 'utf8' });
    const defaults = run('config');
    const short = defaults.replace('cycles_per_game: 3000,', 'cycles_per_game: 600,');
    check(short !== defaults, 'the linked config plays games of 600 cycles');
    fs.writeFileSync(path.join(linked, 'aspl-soccer.ron'), short);
    const assets = path.resolve(path.dirname(new URL(import.meta.url).pathname), '../../assets/policies');
    fs.copyFileSync(path.join(assets, 'yellow.policy.json.gz'), path.join(linked, 'yellow.policy.json.gz'));
    run('eval', '--config', path.join(linked, 'aspl-soccer.ron'), '--seed', 31, '--games', 2,
      '--load-blue', path.join(assets, 'blue.policy.json.gz'),
      '--load-yellow', path.join(linked, 'yellow.policy.json.gz'),
      '--record', 'all', '--quiet', '--out', path.join(work, 'eval'));
    const info = JSON.parse(run('replay', path.join(work, 'eval/replays/game-000001.replay.gz'), '--info'));
    const t0 = Date.now();
    await page.goto(`${url}?config=linked/aspl-soccer.ron&blue=embedded&yellow=linked/yellow.policy.json.gz&seed=31&game=1`);
    await waitFor('the re-simulated game to open', async () => !!(await body('data-aspl-replay-digest')), 120_000);
    figures.rerun_ms = Date.now() - t0;
    const digest = await body('data-aspl-replay-digest');
    const opened = (await body('data-aspl-message')) || '';
    check(digest === info.digest && opened.startsWith('opened the re-simulation: game 2 of seed 31, 5 v 5, 600 frames'),
      `the linked game re-simulates to the native replay: digest ${digest} (native ${info.digest}), "${opened}"`);
    check(/^\d+\/600 /.test(await body('data-aspl-replay')), `it plays as a replay of 600 frames: ${await body('data-aspl-replay')}`);
    // A broken link is a message and opens nothing (a page of its own: its 404 is expected).
    const broken = await context.newPage();
    for (const [query, expected] of [
      ['config=linked/missing.ron&game=0', 'cannot fetch linked/missing.ron: HTTP 404'],
      ['blue=linked/yellow.policy.json.gz&game=0', 'linked/yellow.policy.json.gz: '],
      ['config=linked/yellow.policy.json.gz', 'linked/yellow.policy.json.gz: invalid config'],
    ]) {
      await broken.goto(`${url}?${query}`);
      await broken.waitForFunction((e) => (document.body.getAttribute('data-aspl-message') || '').includes(e),
        expected, { timeout: 60_000 }).catch(() => {});
      const said = await broken.evaluate(() => [document.body.getAttribute('data-aspl-message'),
        document.body.getAttribute('data-aspl-replay')]);
      check((said[0] || '').includes(expected) && !said[1], `the link ?${query} is refused by name: "${said[0]}"`);
    }
    await broken.close();
    // A trained policy the site cannot serve leaves its team untrained, and the panel says so.
    const untrained = await context.newPage();
    await untrained.route('**/policies/yellow.policy.json.gz', (r) => r.fulfill({ status: 404, body: 'gone' }));
    await untrained.goto(url);
    const lost = 'the trained policies did not load, starting untrained (yellow: cannot fetch policies/yellow.policy.json.gz: HTTP 404)';
    await untrained.waitForFunction((e) => (document.body.getAttribute('data-aspl-message') || '').includes(e),
      lost, { timeout: 60_000 }).catch(() => {});
    const said = await untrained.evaluate(() => [document.body.getAttribute('data-aspl-message'),
      document.body.getAttribute('data-aspl-frames')]);
    check((said[0] || '').includes(lost) && Number(said[1]) > 0,
      `without the site's yellow policy the page starts, untrained: "${said[0]}"`);
    await untrained.close();

    // Native and browser agree bit for bit: the same seeded matches, played headless in the
    // page and by the native binary; on a difference, the first checkpoint where they part.
    figures.fingerprint_ms = [];
    for (const [size, games, cycles, seed] of FINGERPRINTS) {
      const args = [size, games, cycles, seed, 100];
      const there = JSON.parse(execFileSync(native, ['fingerprint', '--team-size', size, '--games', games,
        '--cycles', cycles, '--seed', seed, '--every', 100].map(String), { encoding: 'utf8' }));
      const t0 = Date.now();
      const here = JSON.parse(await page.evaluate((a) => window.aspl.fingerprint(...a), args));
      figures.fingerprint_ms.push(Date.now() - t0);
      const parted = there.checkpoints.find((c, i) => !here.checkpoints[i] || here.checkpoints[i].hash !== c.hash);
      check(here.hash === there.hash && here.cycles === cycles * games,
        `${size} v ${size}, seed ${seed}, ${here.cycles} cycles: the page's fingerprint ${here.hash} ` +
        (here.hash === there.hash ? `is the native one (goals ${here.goals.join(':')})`
          : `is not the native ${there.hash} (${native}); they part by cycle ${parted ? parted.cycle : '(end: the tables)'}`));
    }

    // The page's own messages instead of a blank page: no WebGL2, and a module that
    // cannot be fetched (fresh pages of their own; their console errors are expected).
    const failing = async (what, setup, expected) => {
      const p = await context.newPage();
      await setup(p);
      await p.goto(url);
      await p.waitForFunction(() => document.body.hasAttribute('data-aspl-error'), null, { timeout: 30_000 });
      const text = await p.evaluate(() => document.body.getAttribute('data-aspl-error'));
      const shown = await p.evaluate(() => getComputedStyle(document.getElementById('overlay')).display !== 'none'
        && document.getElementById('status').textContent);
      check(text.includes(expected) && shown === text, `${what}: the page says "${text.split('\n')[0]}"`);
      await p.close();
    };
    await failing('without WebGL2', (p) => p.addInitScript(() => {
      const getContext = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (kind, ...rest) {
        return kind === 'webgl2' ? null : getContext.call(this, kind, ...rest);
      };
    }), 'cannot draw with WebGL2');
    await failing('without the module', (p) => p.route('**/aspl_soccer_bg.wasm',
      (r) => r.fulfill({ status: 404, body: 'gone' })), 'HTTP 404');

    await sleep(1000);
    check(errors.length === 0, `no console errors, panics or uncaught exceptions${errors.length ? ':\n  ' + errors.join('\n  ') : ''}`);
    check(!(await body('data-aspl-error')), 'the page shows no error');
  } catch (e) {
    problems.push(String(e.stack || e));
    log(`FAIL ${e.message || e}`);
  } finally {
    if (browser) await browser.close();
    server.close();
    fs.rmSync(work, { recursive: true, force: true });
  }
  const wasm = fs.readFileSync(path.join(opts.dist, 'aspl_soccer_bg.wasm'));
  figures.wasm_bytes = wasm.length;
  figures.wasm_gzip_bytes = zlib.gzipSync(wasm, { level: 9 }).length;
  console.log(JSON.stringify(figures));
  if (opts.report) writeAtomic(opts.report, JSON.stringify(figures, null, 2) + '\n');
  if (problems.length) {
    console.error(`browser-test: ${problems.length} problem(s):\n- ${problems.join('\n- ')}`);
    process.exit(1);
  }
  log('passed');
}

main().catch((e) => { console.error(e); process.exit(1); });
