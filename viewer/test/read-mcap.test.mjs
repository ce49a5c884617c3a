// An independent reader: a run recorded by relact, read with @mcap/core (Foxglove's reader),
// both sequentially and through the summary's index; the records checked against the run's own
// --events log.
import fs from 'node:fs';
import path from 'node:path';
import { skip, check, finish, options, tempDir, recordRun, readEvents } from './harness.mjs';

let mcap;
try {
  mcap = await import('@mcap/core');
} catch {
  skip('@mcap/core is not installed (run `npm ci` in viewer/)');
}

const { relact, source } = options();
const out = tempDir('relact-mcap-');
const run = recordRun(relact, path.join(source, 'configs/experiment/normal.yaml'), out);
const bytes = new Uint8Array(fs.readFileSync(run.mcap));

// Sequential reading, every record.
const reader = new mcap.McapStreamReader({ validateCrcs: true });
reader.append(bytes);
const records = [];
for (let r; (r = reader.nextRecord()); ) records.push(r);
check(reader.done(), 'the stream reader reached the end of the file');
const header = records.find((r) => r.type === 'Header');
check(header && header.profile === 'relact' && header.library === 'relact', 'header names relact');
const schemas = new Map(records.filter((r) => r.type === 'Schema').map((s) => [s.id, s]));
const channels = new Map(records.filter((r) => r.type === 'Channel').map((c) => [c.id, c]));
const topics = [...channels.values()].map((c) => c.topic).sort();
check(JSON.stringify(topics) === JSON.stringify(['/relact/activity_states', '/relact/facts',
  '/relact/frames', '/relact/joints', '/relact/log', '/relact/objects', '/relact/scene',
  '/relact/trajectories']), 'the eight channels: ' + topics.join(' '));
for (const c of channels.values()) {
  const s = schemas.get(c.schemaId);
  check(c.messageEncoding === 'json', `${c.topic} is JSON-encoded`);
  check(s && s.encoding === 'jsonschema', `${c.topic} has a JSON schema`);
  if (s) JSON.parse(new TextDecoder().decode(s.data));  // the schema itself is JSON
}
const decoder = new TextDecoder();
const messages = records.filter((r) => r.type === 'Message').map((m) => ({
  topic: channels.get(m.channelId).topic, logTime: m.logTime, data: JSON.parse(decoder.decode(m.data)),
}));
const on = (topic) => messages.filter((m) => m.topic === topic);

// Facts: exactly the run's event log, in order, with the same times.
const events = readEvents(run.events);
const facts = on('/relact/facts').map((m) => m.data);
check(facts.length === events.length, `${facts.length} fact messages for ${events.length} events`);
events.forEach((e, i) => {
  const f = facts[i] || {};
  check(f.op === e.op && f.fact === e.fact && Math.abs(f.t - e.t) < 1e-9,
        `fact ${i}: ${JSON.stringify(f)} vs event ${JSON.stringify(e)}`);
});
for (const m of messages) check(m.logTime === BigInt(Math.round(m.data.t * 1e9)), 'log time is t in ns');

// Activity states: one message per state fact of an activity.
const states = on('/relact/activity_states').map((m) => m.data);
const stateEvents = events.filter((e) => /^\((configure|running|conv|abort|error|fileerr|moveerr) (KOMO|runTrajectory)\)/.test(e.fact));
check(states.length === stateEvents.length, `${states.length} state messages for ${stateEvents.length} state facts`);
check(states.some((s) => s.activity === 'KOMO' && s.state === 'conv' && s.op === 'add'), '(conv KOMO) is a state');

// Scene, joints at <= 100 Hz, frames, objects, a trajectory, log lines.
const scene = on('/relact/scene');
check(scene.length === 1, 'one scene message');
const s = scene[0].data;
check(s.urdf.includes('<robot') && s.joint_names.length === 7, 'the scene carries the URDF and 7 joints');
check(s.objects.map((o) => o.name).join() === 'table,objA,obstacle', 'the scene has the three objects');
const joints = on('/relact/joints').map((m) => m.data);
check(joints.length > 300, `${joints.length} joint samples over a 4 s run`);
check(joints.every((j) => j.q.length === 7 && j.qdot.length === 7), 'every sample has q and qdot');
check(joints.every((j, i) => i === 0 || j.t - joints[i - 1].t >= 0.01 - 1e-9), 'joint samples at most 100 Hz');
check(on('/relact/frames').every((m) => m.data.frames.some((f) => f.name === 'endeff')), 'endeff pose in every frame sample');
check(on('/relact/objects').length >= 1, 'object poses');
const traj = on('/relact/trajectories').map((m) => m.data);
check(traj.length === 1 && traj[0].file === 'trajectory.dat' && traj[0].q.length === 101 &&
      traj[0].q[0].length === 7, 'KOMO\'s trajectory (101 x 7) is recorded');
check(on('/relact/log').some((m) => m.data.who === '(KOMO)' && /converged/.test(m.data.message)), 'KOMO\'s log line');

// Indexed reading through the summary gives the same messages.
const readable = {
  size: async () => BigInt(bytes.length),
  read: async (offset, length) => bytes.slice(Number(offset), Number(offset + length)),
};
const indexed = await mcap.McapIndexedReader.Initialize({ readable });
let count = 0;
for await (const m of indexed.readMessages()) { void m; ++count; }
check(count === messages.length, `indexed reader: ${count} messages, stream reader: ${messages.length}`);
check(indexed.statistics && indexed.statistics.messageCount === BigInt(messages.length), 'statistics count the messages');
check(indexed.chunkIndexes.length >= 4, `${indexed.chunkIndexes.length} chunks (one per simulated second)`);

fs.rmSync(out, { recursive: true, force: true });
finish('read-mcap');
