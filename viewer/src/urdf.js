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

function shapes(link, tag) {
  return [...link.children].filter((c) => c.tagName === tag)
    .map((e) => ({ origin: origin(e), geometry: geometry(e) }))
    .filter((s) => s.geometry);
}

export function parseUrdf(text) {
  const doc = new DOMParser().parseFromString(text, 'application/xml');
  const robot = doc.querySelector('robot');
  if (!robot) throw new Error('the scene\'s URDF has no <robot> element');
  const links = [...robot.children].filter((c) => c.tagName === 'link').map((l) => ({
    name: l.getAttribute('name'),
    visuals: shapes(l, 'visual'),
    collisions: shapes(l, 'collision'),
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
