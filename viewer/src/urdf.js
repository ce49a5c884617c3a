// URDF text -> links and joints (the subset relact's world reads: box, cylinder, sphere, mesh
// geometry; revolute, continuous, prismatic, fixed joints). Uses the browser's DOMParser.

function numbers(text, fallback) {
  if (!text) return fallback;
  const v = text.trim().split(/\s+/).map(Number);
  return v.length === fallback.length && v.every(Number.isFinite) ? v : fallback;
}

function origin(element) {
  const o = element && [...element.children].find((c) => c.tagName === 'origin');
  return { xyz: numbers(o && o.getAttribute('xyz'), [0, 0, 0]),
           rpy: numbers(o && o.getAttribute('rpy'), [0, 0, 0]) };
}

function geometry(element) {
  const g = [...element.children].find((c) => c.tagName === 'geometry');
  const shape = g && [...g.children][0];
  if (!shape) return null;
  switch (shape.tagName) {
    case 'box': return { type: 'box', size: numbers(shape.getAttribute('size'), [0.1, 0.1, 0.1]) };
    case 'cylinder': return { type: 'cylinder', radius: +shape.getAttribute('radius'),
                              length: +shape.getAttribute('length') };
    case 'sphere': return { type: 'sphere', radius: +shape.getAttribute('radius') };
    case 'mesh': return { type: 'mesh', filename: shape.getAttribute('filename'),
                          scale: numbers(shape.getAttribute('scale'), [1, 1, 1]) };
    default: return null;
  }
}

/** rgba of a <material>: its own <color>, else the robot-level material of that name. */
function colour(element, named) {
  const m = element && [...element.children].find((c) => c.tagName === 'material');
  if (!m) return null;
  const c = [...m.children].find((x) => x.tagName === 'color');
  if (c) return numbers(c.getAttribute('rgba'), [0.7, 0.7, 0.7, 1]);
  return named.get(m.getAttribute('name')) || null;
}

function shapes(link, tag, named) {
  return [...link.children].filter((c) => c.tagName === tag)
    .map((e) => ({ origin: origin(e), geometry: geometry(e), rgba: colour(e, named) }))
    .filter((s) => s.geometry);
}

export function parseUrdf(text) {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  const robot = doc.querySelector('robot');
  if (!robot) throw new Error('the scene\'s URDF has no <robot> element');
  const named = new Map();
  for (const m of [...robot.children].filter((c) => c.tagName === 'material')) {
    const c = [...m.children].find((x) => x.tagName === 'color');
    if (c) named.set(m.getAttribute('name'), numbers(c.getAttribute('rgba'), [0.7, 0.7, 0.7, 1]));
  }
  const links = [...robot.children].filter((c) => c.tagName === 'link').map((l) => ({
    name: l.getAttribute('name'),
    visuals: shapes(l, 'visual', named),
    collisions: shapes(l, 'collision', named),
  }));
  const joints = [...robot.children].filter((c) => c.tagName === 'joint').map((j) => {
    const child = (tag) => [...j.children].find((c) => c.tagName === tag);
    return {
      name: j.getAttribute('name'),
      type: j.getAttribute('type'),
      parent: child('parent').getAttribute('link'),
      child: child('child').getAttribute('link'),
      origin: origin(j),
      axis: numbers(child('axis') && child('axis').getAttribute('xyz'), [1, 0, 0]),
    };
  });
  return { name: robot.getAttribute('name'), links, joints };
}
