// What the viewer's node tests share: the relact binary, a recorded run, skip and check helpers.
import { spawnSync, spawn } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

export const SKIP = 77;  // ctest's SKIP_RETURN_CODE for these tests

export function skip(reason) {
  console.log('SKIPPED: ' + reason);
  process.exit(SKIP);
}

let failures = 0;
export function check(ok, what) {
  if (ok) return true;
  ++failures;
  console.error('FAILED: ' + what);
  return false;
}
export function finish(name) {
  if (failures) {
    console.error(`${name}: ${failures} check(s) failed`);
    process.exit(1);
  }
  console.log(`${name}: all checks passed`);
}

/** --relact BIN --source DIR [--robots DIR] from the command line (ctest passes them). */
export function options() {
  const args = process.argv.slice(2);
  const get = (name) => { const i = args.indexOf('--' + name); return i >= 0 ? args[i + 1] : undefined; };
  const relact = get('relact'), source = get('source');
  if (!relact || !source) throw new Error('usage: --relact BIN --source DIR [--robots DIR]');
  return { relact, source, robots: get('robots') };
}

export function tempDir(prefix) {
  return fs.mkdtempSync(path.join(os.tmpdir(), prefix));
}

/** relact run SCENARIO --out OUT --events --final-state --quiet; the files it wrote. */
export function recordRun(relact, scenario, out, extra = []) {
  const events = path.join(out, 'events.jsonl'), finalState = path.join(out, 'final-state.txt');
  const r = spawnSync(relact, ['run', scenario, '--out', out, '--events', events,
                               '--final-state', finalState, '--quiet', '--no-watch', ...extra],
                      { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`relact run ${scenario} exited ${r.status}: ${r.stderr}`);
  return { mcap: path.join(out, 'run.mcap'), events, finalState, stderr: r.stderr };
}

export function readEvents(file) {
  return fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.trim()).map((l) => JSON.parse(l));
}

export function replayAt(relact, mcap, t) {
  const r = spawnSync(relact, ['replay', mcap, '--at', String(t), '--json'], { encoding: 'utf8' });
  if (r.status !== 0) throw new Error(`relact replay exited ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

/** Starts `relact view ARGS`; resolves with {url, child} once it printed its URL. */
export function startViewer(relact, args, env = {}) {
  return new Promise((resolve, reject) => {
    const child = spawn(relact, ['view', ...args], { env: { ...process.env, ...env } });
    let out = '', err = '';
    const timer = setTimeout(() => reject(new Error('relact view printed no URL: ' + err)), 20000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
      if (m) { clearTimeout(timer); resolve({ url: m[0], child, stderr: () => err }); }
    });
    child.stderr.on('data', (d) => { err += d; });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`relact view exited ${code}: ${err}`)); });
  });
}

export function stopViewer(viewer) {
  return new Promise((resolve) => {
    viewer.child.removeAllListeners('exit');
    viewer.child.on('exit', resolve);
    viewer.child.kill('SIGINT');
  });
}
