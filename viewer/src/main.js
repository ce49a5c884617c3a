// The relact viewer page: the recording from `relact view` (or its live stream), the robot and
// the objects in 3D, play/pause/seek/speed, activity lanes, the facts at the cursor, the log.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { RobotModel, shapeMesh } from './robot.js';
import { Timeline, STATES, toNs } from './timeline.js';

const $ = (id) => document.getElementById(id);
const timeline = new Timeline();
const ui = { time: 0, playing: false, speed: 1, follow: false, live: false, attachments: new Set() };
let robot = null;
const objectMeshes = new Map();
let trajectoryLine = null, shownTrajectory = null;

// --- 3D ------------------------------------------------------------------------------------
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
$('view3d').appendChild(renderer.domElement);
const scene3d = new THREE.Scene();
scene3d.background = new THREE.Color(0x1c1f26);
const camera = new THREE.PerspectiveCamera(45, 1, 0.01, 100);
camera.up.set(0, 0, 1);
camera.position.set(1.5, -1.25, 0.95);
const controls = new OrbitControls(camera, renderer.domElement);
controls.target.set(0.3, 0, 0.35);
controls.update();
scene3d.add(new THREE.HemisphereLight(0xffffff, 0x334455, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(2, -1, 3);
scene3d.add(sun);
const grid = new THREE.GridHelper(4, 40, 0x3a4150, 0x2a2f39);
grid.rotateX(Math.PI / 2);
scene3d.add(grid);

function resize() {
  const box = $('view3d').getBoundingClientRect();
  renderer.setSize(Math.max(1, box.width), Math.max(1, box.height));
  camera.aspect = Math.max(1, box.width) / Math.max(1, box.height);
  camera.updateProjectionMatrix();
}
new ResizeObserver(resize).observe($('view3d'));  // the lanes below grow as activities appear

function objectMaterial(o) {
  return new THREE.MeshStandardMaterial({ color: o.fixed ? 0x8b6f47 : 0xe0533b, roughness: 0.7,
                                          transparent: !o.fixed ? false : true, opacity: o.fixed ? 0.85 : 1 });
}

async function meshData(name) {
  if (!ui.attachments.has(name)) return null;
  const r = await fetch('/api/attachment?name=' + encodeURIComponent(name));
  return r.ok ? r.arrayBuffer() : null;
}

async function buildScene(scene) {
  $('title').textContent = 'relact: ' + (scene.name || scene.scenario);
  for (const o of scene.objects) {
    const mesh = shapeMesh({ type: o.shape, size: o.size, radius: o.radius, length: o.length }, objectMaterial(o));
    if (!mesh) continue;
    mesh.name = 'object:' + o.name;
    mesh.position.fromArray(o.pos);
    mesh.quaternion.fromArray(o.quat);
    scene3d.add(mesh);
    objectMeshes.set(o.name, mesh);
  }
  if (scene.urdf) {
    robot = new RobotModel(scene);
    await robot.addGeometry(meshData);
    scene3d.add(robot.root);
  }
}

function showTrajectory(traj) {
  if (!robot || traj === shownTrajectory) return;
  shownTrajectory = traj;
  if (trajectoryLine) scene3d.remove(trajectoryLine);
  trajectoryLine = null;
  if (!traj) return;
  const frame = [...robot.frames.keys()][0];
  const order = robot.jointNames.map((n) => traj.joints.indexOf(n));
  const points = traj.q.map((row) => {
    robot.setJoints(order.map((i) => (i < 0 ? 0 : row[i])));
    return new THREE.Vector3(...robot.framePosition(frame));
  });
  trajectoryLine = new THREE.Line(new THREE.BufferGeometry().setFromPoints(points),
                                  new THREE.LineBasicMaterial({ color: 0x38bdf8 }));
  trajectoryLine.name = 'trajectory:' + traj.file;
  scene3d.add(trajectoryLine);
}

function applyPoses(t) {
  showTrajectory(timeline.trajectoryAt(t));
  const joints = timeline.jointsAt(t);
  if (robot && joints) robot.setJoints(joints.q);
  const objects = timeline.objectsAt(t);
  if (objects) for (const o of objects.objects) {
    const mesh = objectMeshes.get(o.name);
    if (mesh) { mesh.position.fromArray(o.pos); mesh.quaternion.fromArray(o.quat); }
  }
}

// --- facts, lanes, log -----------------------------------------------------------------------
let shownFactsKey = '';
function renderFacts(t) {
  const facts = timeline.factsAt(t);
  const key = facts.join('\n');
  if (key !== shownFactsKey) {
    shownFactsKey = key;
    const list = $('facts');
    list.replaceChildren(...facts.map((f) => {
      const li = document.createElement('li');
      li.textContent = f;
      return li;
    }));
  }
  filterFacts();
  $('fact-count').textContent = '(' + facts.length + ')';
}

function filterFacts() {
  const needle = $('fact-search').value.trim().toLowerCase();
  for (const li of $('facts').children)
    li.classList.toggle('hidden', needle !== '' && !li.textContent.toLowerCase().includes(needle));
}

function stateClass(state) {
  return STATES.includes(state) ? 'state-' + state : 'state-user';
}

let shownLanes = '';
function renderLanes() {
  const lanes = timeline.lanes();
  const key = JSON.stringify(lanes) + timeline.end;
  if (key === shownLanes) return;
  shownLanes = key;
  const end = Math.max(timeline.end, 1e-9);
  const box = $('lanes');
  box.replaceChildren(...lanes.map((lane) => {
    const row = document.createElement('div');
    row.className = 'lane';
    row.dataset.activity = lane.activity;
    const name = document.createElement('div');
    name.className = 'lane-name';
    name.textContent = lane.activity;
    name.title = lane.activity;
    const track = document.createElement('div');
    track.className = 'lane-track';
    for (const s of lane.segments) {
      const seg = document.createElement('div');
      seg.className = 'segment ' + stateClass(s.state);
      seg.dataset.state = s.state;
      seg.dataset.start = s.start;
      seg.dataset.end = s.end;
      seg.dataset.fact = s.fact;
      seg.style.left = (100 * s.start / end) + '%';
      seg.style.width = Math.max(0.15, 100 * (s.end - s.start) / end) + '%';
      track.appendChild(seg);
    }
    const cursor = document.createElement('div');
    cursor.className = 'cursor';
    track.appendChild(cursor);
    row.append(name, track);
    return row;
  }));
}

function renderLegend() {
  const legend = document.createElement('div');
  legend.id = 'legend';
  for (const state of [...STATES, 'user']) {
    const swatch = document.createElement('span');
    swatch.className = 'legend state-' + state;
    legend.append(swatch, state === 'user' ? 's<N>' : state);
  }
  $('lanes-box').prepend(legend);
}

function placeLaneCursors(t) {
  const end = Math.max(timeline.end, 1e-9);
  for (const c of document.querySelectorAll('.lane .cursor')) c.style.left = (100 * t / end) + '%';
}

$('lanes').addEventListener('mousemove', (e) => {
  const tip = $('lane-tip');
  const seg = e.target.closest('.segment');
  if (!seg) { tip.hidden = true; return; }
  const d = seg.dataset;
  tip.textContent = `${d.state}  ${(+d.start).toFixed(3)} s – ${(+d.end).toFixed(3)} s  ` +
                    `(${(d.end - d.start).toFixed(3)} s)  ${d.fact}`;
  const box = $('lanes-box').getBoundingClientRect();
  tip.style.left = (e.clientX - box.left + 12) + 'px';
  tip.style.top = (e.clientY - box.top + 12) + 'px';
  tip.hidden = false;
});
$('lanes').addEventListener('mouseleave', () => { $('lane-tip').hidden = true; });
$('lanes').addEventListener('click', (e) => {
  const track = e.target.closest('.lane-track');
  if (!track) return;
  const r = track.getBoundingClientRect();
  seek(timeline.end * (e.clientX - r.left) / r.width);
});

let shownLogCount = -1;
function renderLog(t) {
  const list = $('log');
  if (shownLogCount !== timeline.log.length) {
    shownLogCount = timeline.log.length;
    list.replaceChildren(...timeline.log.map((l) => {
      const li = document.createElement('li');
      li.className = l.level;
      li.dataset.ns = l.ns;
      li.textContent = `[${l.t.toFixed(3)}] ${l.level} ${l.who}: ${l.message}`;
      return li;
    }));
  }
  const limit = toNs(t);
  let last = null;
  for (const li of list.children) {
    const future = +li.dataset.ns > limit;
    li.classList.toggle('future', future);
    if (!future) last = li;
  }
  if (last && ui.playing) last.scrollIntoView({ block: 'nearest' });
}

// --- time ------------------------------------------------------------------------------------
function render() {
  const t = ui.time;
  applyPoses(t);
  renderFacts(t);
  renderLanes();
  placeLaneCursors(t);
  renderLog(t);
  $('clock').textContent = `t = ${t.toFixed(3)} s / ${timeline.end.toFixed(3)} s`;
  $('seek').max = timeline.end;
  $('seek').value = t;
  $('play').innerHTML = ui.playing ? '&#10074;&#10074;' : '&#9654;';
}

function seek(t) {
  ui.time = Math.min(Math.max(0, t), timeline.end);
  ui.follow = ui.live && ui.time >= timeline.end;
  render();
}

$('seek').addEventListener('input', () => { ui.playing = false; seek(+$('seek').value); });
$('play').addEventListener('click', () => {
  if (!ui.playing && ui.time >= timeline.end) ui.time = 0;
  ui.playing = !ui.playing;
  render();
});
$('speed').addEventListener('change', () => { ui.speed = +$('speed').value; });
$('fact-search').addEventListener('input', filterFacts);
window.addEventListener('keydown', (e) => {
  if (e.code === 'Space' && e.target.tagName !== 'INPUT') { e.preventDefault(); $('play').click(); }
});

let lastFrame = performance.now();
function animate(now) {
  const dt = (now - lastFrame) / 1000;
  lastFrame = now;
  if (ui.follow) {
    ui.time = timeline.end;
    render();
  } else if (ui.playing) {
    ui.time = Math.min(timeline.end, ui.time + dt * ui.speed);
    if (ui.time >= timeline.end && !ui.live) ui.playing = false;
    render();
  }
  controls.update();
  renderer.render(scene3d, camera);
  requestAnimationFrame(animate);
}

// --- loading ---------------------------------------------------------------------------------
async function ingest(messages) {
  for (const m of messages) {
    timeline.add(m);
    if (m.topic === '/relact/scene') await buildScene(m.data);
  }
}

function followStream(from) {
  const source = new EventSource('/api/stream?from=' + from);
  let queue = Promise.resolve();
  source.onmessage = (e) => {
    const message = JSON.parse(e.data);
    ++window.relactViewer.streamed;
    queue = queue.then(() => ingest([message])).then(() => { if (!ui.playing && !ui.follow) render(); });
  };
  source.addEventListener('end', () => {
    source.close();
    queue.then(() => {
      if (ui.follow) ui.time = timeline.end;
      ui.follow = false;
      $('status').textContent = 'run finished';
      window.relactViewer.liveDone = true;
      render();
    });
  });
}

async function start() {
  renderLegend();
  resize();
  const response = await fetch('/api/recording');
  const recording = await response.json();
  ui.live = recording.live;
  recording.attachments.forEach((a) => ui.attachments.add(a));
  await ingest(recording.messages);
  $('status').textContent = recording.live ? (recording.done ? 'run finished' : 'live') : recording.source.split('/').pop();
  if (recording.live && !recording.done) {
    ui.follow = true;
    followStream(recording.messages.length);
  } else if (recording.live) {
    ui.time = timeline.end;  // a live run that has ended already: show where it ended
    window.relactViewer.liveDone = true;
  }
  render();
  window.relactViewer.ready = true;
  requestAnimationFrame(animate);
}

// What the browser test (and a curious user at the console) can ask the page.
window.relactViewer = {
  ready: false,
  liveDone: false,
  streamed: 0,
  timeline,
  seek: (t) => { ui.playing = false; ui.follow = false; seek(t); renderer.render(scene3d, camera); },
  time: () => ui.time,
  end: () => timeline.end,
  linkNames: () => (robot ? [...robot.links.keys()] : []),
  sceneObjectNames: () => { const names = []; scene3d.traverse((o) => o.name && names.push(o.name)); return names; },
  framePosition: (name) => (robot ? robot.framePosition(name) : null),
  jointsAt: (t) => { const j = timeline.jointsAt(t); return j ? j.q : null; },
  meshCounts: () => {
    const counts = { stl: 0, approximated: 0 };
    if (robot) robot.root.traverse((o) => {
      if (o.isMesh && o.userData.approximated) ++counts.approximated;
      else if (o.isMesh && o.userData.stl) ++counts.stl;
    });
    return counts;
  },
  /** Share of canvas pixels that differ from the background, and how many colours it has. */
  canvasContent: async () => {
    renderer.render(scene3d, camera);
    const source = renderer.domElement;
    const probe = document.createElement('canvas');
    probe.width = source.width; probe.height = source.height;
    const ctx = probe.getContext('2d');
    ctx.drawImage(source, 0, 0);
    const px = ctx.getImageData(0, 0, probe.width, probe.height).data;
    const bg = scene3d.background;
    const [r0, g0, b0] = [bg.r, bg.g, bg.b].map((c) => Math.round(c * 255));
    let differing = 0;
    const colours = new Set();
    for (let i = 0; i < px.length; i += 4) {
      if (Math.abs(px[i] - r0) + Math.abs(px[i + 1] - g0) + Math.abs(px[i + 2] - b0) > 24) ++differing;
      if (i % 64 === 0) colours.add((px[i] >> 4) << 8 | (px[i + 1] >> 4) << 4 | (px[i + 2] >> 4));
    }
    return { share: differing / (px.length / 4), colours: colours.size };
  },
  frameNames: () => (robot ? [...robot.frames.keys()] : []),
};

start().catch((e) => {
  $('status').textContent = 'cannot load the recording: ' + e.message;
  throw e;
});
