// The recording as timelines: fact changes, activity states, joint and pose samples, log lines.
// Pure (no DOM, no three.js) so that node can test it too. Times are compared in integer
// nanoseconds, as `relact replay --at` compares them.

export const STATES = ['configure', 'running', 'conv', 'error', 'fileerr', 'moveerr', 'abort'];

export function toNs(t) {
  return Math.round(t * 1e9);
}

/** "(on a b){ x=1 }" -> "(on a b)": one fact per tuple; its parameters may change. */
export function tupleOf(fact) {
  const close = fact.indexOf(')');
  return close < 0 ? fact : fact.slice(0, close + 1);
}

/** Index of the last sample with t <= limit (samples sorted by ns), or -1. */
function lastAtOrBefore(samples, limit) {
  let lo = 0, hi = samples.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (samples[mid].ns <= limit) lo = mid + 1; else hi = mid;
  }
  return lo - 1;
}

export class Timeline {
  constructor() {
    this.scene = null;
    this.facts = [];        // {ns, added, fact}
    this.states = [];       // {ns, added, activity, state, fact}
    this.joints = [];       // {ns, t, q, qdot}
    this.frames = [];       // {ns, t, frames: [{name, pos, quat}]}
    this.objects = [];      // {ns, t, objects: [...]}
    this.trajectories = []; // {ns, t, file, joints, times, q}
    this.log = [];          // {ns, t, level, who, message}
    this.end = 0;
  }

  /** One message as `relact view` serves it: {topic, t, data}. */
  add(message) {
    const { topic, t, data } = message;
    const ns = toNs(t);
    this.end = Math.max(this.end, t);
    switch (topic) {
      case '/relact/scene': this.scene = data; break;
      case '/relact/facts': this.facts.push({ ns, added: data.op === 'add', fact: data.fact }); break;
      case '/relact/activity_states':
        this.states.push({ ns, t, added: data.op === 'add', activity: data.activity,
                           state: data.state, fact: data.fact });
        break;
      case '/relact/joints': this.joints.push({ ns, t, q: data.q, qdot: data.qdot }); break;
      case '/relact/frames': this.frames.push({ ns, t, frames: data.frames }); break;
      case '/relact/objects': this.objects.push({ ns, t, objects: data.objects }); break;
      case '/relact/trajectories': this.trajectories.push({ ns, t, ...data }); break;
      case '/relact/log': this.log.push({ ns, t, ...data }); break;
      default: break;
    }
  }

  /** The facts that hold at t, sorted as `relact replay` prints them. */
  factsAt(t) {
    const limit = toNs(t);
    const holding = new Map();
    for (const c of this.facts) {
      if (c.ns > limit) break;
      if (c.added) holding.set(tupleOf(c.fact), c.fact); else holding.delete(tupleOf(c.fact));
    }
    return [...holding.values()].sort((a, b) => (a < b ? -1 : a > b ? 1 : 0));
  }

  jointsAt(t) { const i = lastAtOrBefore(this.joints, toNs(t)); return i < 0 ? null : this.joints[i]; }
  framesAt(t) { const i = lastAtOrBefore(this.frames, toNs(t)); return i < 0 ? null : this.frames[i]; }
  objectsAt(t) { const i = lastAtOrBefore(this.objects, toNs(t)); return i < 0 ? null : this.objects[i]; }

  /** The last trajectory recorded at or before t. */
  trajectoryAt(t) {
    const i = lastAtOrBefore(this.trajectories, toNs(t));
    return i < 0 ? null : this.trajectories[i];
  }

  /**
   * One lane per activity: [{activity, segments: [{state, start, end, fact}]}] in order of first
   * appearance. A segment runs from its state fact's addition to the next state of the same
   * activity or the state fact's removal; one still open ends at the end of the recording.
   */
  lanes() {
    const lanes = new Map();
    for (const s of this.states) {
      if (!lanes.has(s.activity)) lanes.set(s.activity, { activity: s.activity, segments: [], open: null });
      const lane = lanes.get(s.activity);
      if (s.added) {
        if (lane.open) lane.open.end = s.t;
        lane.open = { state: s.state, start: s.t, end: null, fact: s.fact };
        lane.segments.push(lane.open);
      } else if (lane.open && lane.open.state === s.state) {
        lane.open.end = s.t;
        lane.open = null;
      }
    }
    return [...lanes.values()].map(({ activity, segments }) => ({
      activity,
      segments: segments.map((s) => ({ ...s, end: s.end === null ? this.end : s.end })),
    }));
  }

  logUntil(t) {
    const limit = toNs(t);
    return this.log.filter((l) => l.ns <= limit);
  }
}
