// The viewer in a real browser: Debian's Chromium, headless, driven by puppeteer-core. A run is
// recorded, served by `relact view`, and the page checked against `relact replay --at`, the
// recorded frame poses (the kernel's forward kinematics) and the run's own event log; then the
// STL meshes of a third-party arm (when its folder is there) and the live mode.
import fs from 'node:fs';
import http from 'node:http';
import path from 'node:path';
import { skip, check, finish, options, tempDir, recordRun, readEvents, replayAt,
         startViewer, stopViewer } from './harness.mjs';

const CHROMIUM = process.env.RELACT_CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(CHROMIUM)) skip(`no Chromium at ${CHROMIUM} (apt-get install chromium)`);
let puppeteer, mcap;
try {
  puppeteer = (await import('puppeteer-core')).default;
  mcap = await import('@mcap/core');
} catch {
  skip('puppeteer-core or @mcap/core is not installed (run `npm ci` in viewer/)');
}
const opts = options();
const relact = path.resolve(opts.relact), source = path.resolve(opts.source), robots = opts.robots && path.resolve(opts.robots);
const screenshotArg = process.argv.indexOf('--screenshot');
const screenshotFile = screenshotArg > 0 ? process.argv[screenshotArg + 1] : null;
const partsArg = process.argv.indexOf('--parts');
const parts = (partsArg > 0 ? process.argv[partsArg + 1] : 'recorded,meshes,live').split(',');
if (parts.includes('meshes') && (!robots || !fs.existsSync(path.join(robots, 'kuka_iiwa_meshes/model.urdf')))) {
  if (parts.length === 1) skip(`the third-party robots folder (${robots}) is absent`);
  parts.splice(parts.indexOf('meshes'), 1);
  console.log('mesh checks left out: the third-party robots folder is absent');
}
const work = tempDir('relact-browser-');

const browser = await puppeteer.launch({
  executablePath: CHROMIUM,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
         '--window-size=1280,800'],
});

/** Opens url; returns the page and the console errors it logs. */
async function open(url) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 800 });
  const errors = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('requestfailed', (r) => {
    // The page closes its event stream itself once the run has ended.
    if (r.url().includes('/api/stream') && r.failure() && r.failure().errorText === 'net::ERR_ABORTED') return;
    errors.push('request failed: ' + r.url() + ' ' + (r.failure() && r.failure().errorText));
  });
  await page.goto(url, { waitUntil: 'load' });
  await page.waitForFunction('window.relactViewer && window.relactViewer.ready', { timeout: 20000 });
  return { page, errors };
}

function recordedMessages(file) {
  const reader = new mcap.McapStreamReader();
  reader.append(new Uint8Array(fs.readFileSync(file)));
  const channels = new Map(), out = [];
  for (let r; (r = reader.nextRecord()); ) {
    if (r.type === 'Channel') channels.set(r.id, r.topic);
    if (r.type === 'Message')
      out.push({ topic: channels.get(r.channelId), ns: r.logTime,
                 data: JSON.parse(new TextDecoder().decode(r.data)) });
  }
  return out;
}

/** Activity lanes as the event log has them: segments from a state fact's add to the next. */
function lanesFromEvents(events, end) {
  const lanes = new Map();
  const stateFact = /^\((configure|running|conv|abort|error|fileerr|moveerr|s\d+) ([^(){}]+)\)/;
  for (const e of events) {
    const m = e.fact.match(stateFact);
    if (!m || m[2] === 'world' || m[2].startsWith('plugin ')) continue;
    const [, state, activity] = m;
    if (!lanes.has(activity)) lanes.set(activity, []);
    const segs = lanes.get(activity), open = segs.find((s) => s.end === null);
    if (e.op === 'add') { if (open) open.end = e.t; segs.push({ state, start: e.t, end: null }); }
    else if (open && open.state === state) open.end = e.t;
  }
  for (const segs of lanes.values()) for (const s of segs) if (s.end === null) s.end = end;
  return lanes;
}

async function checkRecordedRun() {
  const out = path.join(work, 'normal');
  const run = recordRun(relact, path.join(source, 'configs/experiment/normal.yaml'), out);
  const viewer = await startViewer(relact, [run.mcap]);
  check(viewer.url.startsWith('http://127.0.0.1:'), 'served on 127.0.0.1: ' + viewer.url);
  const { port } = new URL(viewer.url);
  for (const [where, status] of [['node_modules/three/../../../CMakeLists.txt', 404], ['src/%2e%2e/%2e%2e/README.md', 404],
                                 ['api/attachment?name=nothing.stl', 404], ['node_modules/puppeteer-core/package.json', 404],
                                 ['node_modules/three/build/three.module.js', 200], ['api/recording', 200]]) {
    const got = await new Promise((resolve) =>  // the path as written, not normalised by a URL
      http.get({ host: '127.0.0.1', port, path: '/' + where }, (r) => { r.resume(); resolve(r.statusCode); }));
    check(got === status, `GET /${where}: ${got}, expected ${status}`);
  }
  const { page, errors } = await open(viewer.url);
  const urdf = fs.readFileSync(path.join(source, 'configs/robots/arm7.urdf'), 'utf8');
  const links = [...urdf.matchAll(/<link name="([^"]+)"/g)].map((m) => m[1]);
  const shown = await page.evaluate(() => window.relactViewer.linkNames());
  check(links.length === 8 && links.every((l) => shown.includes(l)), `the scene has the URDF's links: ${shown}`);
  const objects = await page.evaluate(() => window.relactViewer.sceneObjectNames());
  check(['object:table', 'object:objA', 'object:obstacle'].every((o) => objects.includes(o)), 'the objects are drawn');

  const recorded = recordedMessages(run.mcap);
  const frameSamples = recorded.filter((m) => m.topic === '/relact/frames');
  for (const t of [0.005, 1.237, 3.5]) {
    await page.evaluate((t) => window.relactViewer.seek(t), t);
    const facts = await page.$$eval('#facts li', (items) => items.map((li) => li.textContent));
    const replay = replayAt(relact, run.mcap, t);
    check(JSON.stringify(facts) === JSON.stringify(replay.facts),
          `t = ${t}: the page shows ${JSON.stringify(facts)}, relact replay prints ${JSON.stringify(replay.facts)}`);
    const q = await page.evaluate((t) => window.relactViewer.jointsAt(t), t);
    check(JSON.stringify(q) === JSON.stringify(replay.q), `t = ${t}: the page's joints are replay's`);
    const limit = BigInt(Math.round(t * 1e9));
    const sample = frameSamples.filter((m) => m.ns <= limit).pop();
    const expected = sample.data.frames.find((f) => f.name === 'endeff').pos;
    const drawn = await page.evaluate(() => window.relactViewer.framePosition('endeff'));
    const error = Math.hypot(...drawn.map((v, i) => v - expected[i]));
    check(error < 1e-6, `t = ${t}: endeff drawn at ${drawn}, the kernel's kinematics put it at ${expected} (${error} m)`);
  }
  const moved = await page.evaluate(() => { window.relactViewer.seek(3.5); return window.relactViewer.framePosition('endeff'); });
  const start = await page.evaluate(() => { window.relactViewer.seek(0); return window.relactViewer.framePosition('endeff'); });
  check(Math.hypot(...moved.map((v, i) => v - start[i])) > 0.1, 'the end effector moves over the run');
  const drawnNow = await page.evaluate(() => { window.relactViewer.seek(1.0); return window.relactViewer.sceneObjectNames(); });
  check(drawnNow.includes('trajectory:trajectory.dat'), 'the planned trajectory is drawn once KOMO wrote it');

  const search = await page.evaluate(() => {
    window.relactViewer.seek(window.relactViewer.end());
    const input = document.getElementById('fact-search');
    input.value = 'conv';
    input.dispatchEvent(new Event('input'));
    return [...document.querySelectorAll('#facts li')].filter((li) => !li.classList.contains('hidden')).map((li) => li.textContent);
  });
  check(JSON.stringify(search) === JSON.stringify(['(conv runTrajectory)']), `searching 'conv' leaves ${search}`);

  const end = await page.evaluate(() => window.relactViewer.end());
  const expectedLanes = lanesFromEvents(readEvents(run.events), end);
  const lanes = await page.$$eval('.lane', (rows) => rows.map((r) => ({
    activity: r.dataset.activity,
    segments: [...r.querySelectorAll('.segment')].map((s) => ({
      state: s.dataset.state, start: +s.dataset.start, end: +s.dataset.end, colour: getComputedStyle(s).backgroundColor })),
  })));
  check(lanes.map((l) => l.activity).join() === [...expectedLanes.keys()].join(), `lanes ${lanes.map((l) => l.activity)}`);
  for (const lane of lanes) {
    const want = expectedLanes.get(lane.activity) || [];
    check(lane.segments.length === want.length &&
          lane.segments.every((s, i) => s.state === want[i].state && Math.abs(s.start - want[i].start) < 1e-6 &&
                                         Math.abs(s.end - want[i].end) < 1e-6),
          `${lane.activity}: lane ${JSON.stringify(lane.segments)} vs event log ${JSON.stringify(want)}`);
  }
  const colours = new Set(lanes.flatMap((l) => l.segments.map((s) => s.state + s.colour)));
  const byState = new Map([...colours].map((c) => [c.replace(/rgb.*/, ''), c]));
  check(new Set([...byState.values()].map((c) => c.replace(/^[a-z]+/, ''))).size === byState.size, 'each state has its own colour');
  const tip = await page.evaluate(() => {
    const seg = document.querySelector('.lane[data-activity="KOMO"] .segment[data-state="conv"]');
    const r = seg.getBoundingClientRect();
    seg.dispatchEvent(new MouseEvent('mousemove', { bubbles: true, clientX: r.left + 1, clientY: r.top + 1 }));
    const t = document.getElementById('lane-tip');
    return t.hidden ? '' : t.textContent;
  });
  check(tip.includes('conv') && tip.includes('(conv KOMO)'), `hovering KOMO's conv segment shows '${tip}'`);
  const logLines = await page.$$eval('#log li', (items) => items.map((li) => li.textContent));
  check(logLines.some((l) => /KOMO: converged/.test(l)), 'the log shows KOMO\'s line');

  const content = await page.evaluate(() => window.relactViewer.canvasContent());
  check(content.share > 0.03 && content.colours > 8, `the 3D view is not blank: ${JSON.stringify(content)}`);
  const png = await page.screenshot();
  check(png.length > 20000, `a screenshot of ${png.length} bytes`);
  check(errors.length === 0, 'no console error: ' + errors.join(' | '));
  await page.close();
  await stopViewer(viewer);
}

async function checkMeshes() {
  for (const [folder, meshes] of [['kuka_iiwa_meshes', true], ['kuka_iiwa', false]]) {
    const dir = path.join(work, folder);
    fs.cpSync(path.join(robots, folder), path.join(dir, 'robot'), { recursive: true });
    const scenario = path.join(dir, 'reach.yaml');
    fs.writeFileSync(scenario, [
      `name: ${folder}_joint_move`,
      'world:',
      '  robot:',
      '    urdf: robot/model.urdf',
      '    q0: [0, 0.3, 0, -1.2, 0, 0.8, 0]',
      '    frames: { endeff: { link: lbr_iiwa_link_7, pos: [0, 0, 0.05] } }',
      '  objects:',
      '    - { name: table, shape: box, size: [0.6, 0.8, 0.05], pos: [0.75, 0, 0.3], fixed: true }',
      '    - { name: objA, shape: sphere, radius: 0.04, pos: [0.65, 0.2, 0.365] }',
      'kernel: { rate_hz: 100, clock: lockstep, timeout: 10 }',
      "facts: ['(Control qItself){ target=[0.4, 0.7, 0, -1.0, 0, 1.2, 0] }', '(Timer){ duration=0.8 }']",
      'goal: "(conv Control qItself)"', ''].join('\n'));
    const run = recordRun(relact, scenario, path.join(dir, 'out'));
    const viewer = await startViewer(relact, [run.mcap]);
    const { page, errors } = await open(viewer.url);
    await page.evaluate(() => window.relactViewer.seek(window.relactViewer.end()));
    const counts = await page.evaluate(() => window.relactViewer.meshCounts());
    if (meshes) check(counts.stl === 8 && counts.approximated === 0, `${folder}: 8 STL meshes drawn: ${JSON.stringify(counts)}`);
    else check(counts.stl === 0 && counts.approximated >= 7, `${folder}: links approximated by capsules: ${JSON.stringify(counts)}`);
    const content = await page.evaluate(() => window.relactViewer.canvasContent());
    check(content.share > 0.03, `${folder}: the 3D view is not blank: ${JSON.stringify(content)}`);
    if (meshes && screenshotFile) {
      await page.evaluate(() => window.relactViewer.seek(window.relactViewer.end() * 0.6));
      await page.screenshot({ path: screenshotFile });
      console.log('screenshot written to ' + screenshotFile);
    }
    check(errors.length === 0, `${folder}: no console error: ` + errors.join(' | '));
    await page.close();
    await stopViewer(viewer);
  }
}

/** Reads server-sent events until 'end': how many, the last t, and the wall seconds between
 * the first and the last message (a run streamed as it runs spreads over its duration). */
function followStream(url) {
  return new Promise((resolve, reject) => {
    http.get(url, (res) => {
      let buffer = '', count = 0, last = 0, first = null, lastWall = 0;
      res.setEncoding('utf8');
      res.on('data', (chunk) => {
        buffer += chunk;
        let cut;
        while ((cut = buffer.indexOf('\n\n')) >= 0) {
          const event = buffer.slice(0, cut);
          buffer = buffer.slice(cut + 2);
          if (event.startsWith('event: end')) {
            res.destroy();
            resolve({ count, last, spread: (lastWall - first) / 1000 });
            return;
          }
          const data = event.replace(/^data: /, '');
          const m = JSON.parse(data);
          ++count;
          last = Math.max(last, m.t);
          const now = Date.now();
          if (first === null) first = now;
          lastWall = now;
        }
      });
      res.on('error', reject);
    }).on('error', reject);
  });
}

async function checkLive() {
  const dir = path.join(work, 'live');
  fs.mkdirSync(dir, { recursive: true });
  const scenario = path.join(dir, 'live.yaml');
  fs.writeFileSync(scenario, [
    'name: live_joint_move',
    'world:',
    '  robot:',
    `    urdf: ${path.join(source, 'configs/robots/arm7.urdf')}`,
    '    q0: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]',
    '    frames: { endeff: { link: link7, pos: [0, 0, 0.1] } }',
    'kernel: { rate_hz: 100, timeout: 10 }',
    "facts: ['(Timer){ duration=3 }', '(Control qItself){ target=[0.6, -0.2, 0, -1.6, 0, 1.4, 0.8] }']",
    'rules: [{ name: done, if: ["(conv Timer)"], then: ["(finished)"] }]',
    'goal: "(finished)"', ''].join('\n'));
  const mcapFile = path.join(dir, 'live.mcap');
  const viewer = await startViewer(relact, ['--live', scenario, '--record', mcapFile, '--out', dir, '--no-watch']);
  const stream = followStream(viewer.url + 'api/stream?from=0');
  const { page, errors } = await open(viewer.url);
  const early = await page.evaluate(() => ({ end: window.relactViewer.end(), done: window.relactViewer.liveDone,
                                             status: document.getElementById('status').textContent }));
  if (!early.done) check(early.status === 'live' && early.end < 3, `the page is live while the run runs: ${JSON.stringify(early)}`);
  else console.log('the page loaded after the live run ended (a loaded machine): its follow mode is not checked');
  const streamed = await stream;
  check(streamed.spread > 2.0 && streamed.last >= 3, `messages streamed as the run ran: ${JSON.stringify(streamed)}`);
  await page.waitForFunction('window.relactViewer.liveDone', { timeout: 20000 });
  const end = await page.evaluate(() => window.relactViewer.end());
  check(end >= 3, `the page has the whole run (${end} s)`);
  const shownAt = await page.evaluate(() => window.relactViewer.time());
  check(Math.abs(shownAt - end) < 1e-9, `the page followed the run to its end (${shownAt} s)`);
  const facts = await page.$$eval('#facts li', (items) => items.map((li) => li.textContent));
  const replay = replayAt(relact, mcapFile, 'end');
  check(JSON.stringify(facts) === JSON.stringify(replay.facts), `live end: ${JSON.stringify(facts)} vs replay ${JSON.stringify(replay.facts)}`);
  check(facts.includes('(finished)'), 'the goal fact streamed in');
  const lanes = await page.$$eval('.lane', (rows) => rows.map((r) => r.dataset.activity + ':' +
    [...r.querySelectorAll('.segment')].map((s) => s.dataset.state).join('>')));
  check(lanes.includes('Timer:configure>running>conv'), `live lanes: ${lanes}`);
  check(errors.length === 0, 'live: no console error: ' + errors.join(' | '));
  await page.close();
  await stopViewer(viewer);
}

try {
  if (parts.includes('recorded')) await checkRecordedRun();
  if (parts.includes('meshes')) await checkMeshes();
  if (parts.includes('live')) await checkLive();
} finally {
  await browser.close();
  fs.rmSync(work, { recursive: true, force: true });
}
finish('browser');
