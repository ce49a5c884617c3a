// The robot as a three.js scene graph built from the URDF: one Group per link, joints as
// origin + motion groups, so that setting q moves the links (forward kinematics by the graph).
import * as THREE from 'three';
import { STLLoader } from 'three/addons/loaders/STLLoader.js';
import { parseUrdf } from './urdf.js';

const LINK_COLOUR = 0xb8bec9;

export function poseFromXyzRpy(object, xyz, rpy) {
  object.position.set(xyz[0], xyz[1], xyz[2]);
  // URDF: R = Rz(yaw) Ry(pitch) Rx(roll), which is three.js's 'ZYX' order.
  object.quaternion.setFromEuler(new THREE.Euler(rpy[0], rpy[1], rpy[2], 'ZYX'));
}

/** A shape with its axis along z, as URDF and relact define cylinders and capsules. */
export function shapeMesh(shape, material) {
  let geometry;
  switch (shape.type) {
    case 'box': geometry = new THREE.BoxGeometry(...shape.size); break;
    case 'sphere': geometry = new THREE.SphereGeometry(shape.radius, 24, 16); break;
    case 'cylinder':
      geometry = new THREE.CylinderGeometry(shape.radius, shape.radius, shape.length, 24);
      geometry.rotateX(Math.PI / 2);
      break;
    case 'capsule':
      geometry = new THREE.CapsuleGeometry(shape.radius, Math.max(shape.length, 1e-6), 8, 16);
      geometry.rotateX(Math.PI / 2);
      break;
    default: return null;
  }
  return new THREE.Mesh(geometry, material);
}

/** A capsule from p to q (the approximation of a link whose mesh is not in the recording). */
function segmentCapsule(p, q, radius, material) {
  const a = new THREE.Vector3(...p), b = new THREE.Vector3(...q);
  const length = a.distanceTo(b);
  const mesh = shapeMesh({ type: 'capsule', radius, length }, material);
  mesh.position.copy(a).add(b).multiplyScalar(0.5);
  if (length > 1e-9)
    mesh.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), b.clone().sub(a).normalize());
  mesh.userData.approximated = true;
  return mesh;
}

export class RobotModel {
  /** scene: the recording's scene message; meshData(name) -> Promise<ArrayBuffer|null>. */
  constructor(scene) {
    this.urdf = parseUrdf(scene.urdf);
    this.root = new THREE.Group();
    this.root.name = 'robot';
    poseFromXyzRpy(this.root, [0, 0, 0], [0, 0, 0]);
    this.root.position.fromArray(scene.base.pos);
    this.root.quaternion.fromArray(scene.base.quat);
    this.links = new Map();
    this.motions = new Map();  // joint name -> {group, joint}
    this.material = new THREE.MeshStandardMaterial({ color: LINK_COLOUR, metalness: 0.2, roughness: 0.6 });
    for (const link of this.urdf.links) {
      const group = new THREE.Group();
      group.name = link.name;
      group.userData.link = link.name;
      this.links.set(link.name, group);
    }
    const children = new Set();
    for (const joint of this.urdf.joints) {
      const parent = this.links.get(joint.parent), child = this.links.get(joint.child);
      if (!parent || !child) continue;
      const at = new THREE.Group();
      poseFromXyzRpy(at, joint.origin.xyz, joint.origin.rpy);
      const motion = new THREE.Group();
      at.add(motion);
      motion.add(child);
      parent.add(at);
      children.add(joint.child);
      this.motions.set(joint.name, { group: motion, joint });
    }
    for (const [name, group] of this.links) if (!children.has(name)) this.root.add(group);
    this.jointNames = scene.joint_names;
    this.frames = new Map();
    for (const f of scene.frames || []) {
      const link = this.links.get(f.link);
      if (!link) continue;
      const marker = new THREE.Group();
      marker.name = 'frame:' + f.name;
      marker.position.fromArray(f.pos);
      marker.quaternion.fromArray(f.quat);
      marker.add(new THREE.AxesHelper(0.06));
      link.add(marker);
      this.frames.set(f.name, marker);
    }
    const tipName = scene.link_names && scene.link_names[scene.link_names.length - 1];
    if (tipName && this.links.has(tipName) && !this.frames.has(tipName)) this.frames.set(tipName, this.links.get(tipName));
  }

  /** Adds the link geometry: visuals, else collisions; meshes from the recording's attachments. */
  async addGeometry(meshData) {
    const loader = new STLLoader();
    for (const link of this.urdf.links) {
      const group = this.links.get(link.name);
      const shapes = link.visuals.length ? link.visuals : link.collisions;
      let drawn = 0;
      for (const s of shapes) {
        let mesh = null;
        const material = this.materialFor(s.rgba);
        if (s.geometry.type === 'mesh') {
          const data = await meshData(s.geometry.filename);
          if (!data) continue;
          const geometry = loader.parse(data);
          geometry.computeVertexNormals();
          mesh = new THREE.Mesh(geometry, material);
          mesh.scale.fromArray(s.geometry.scale);
          mesh.userData.stl = s.geometry.filename;
        } else {
          mesh = shapeMesh(s.geometry, material);
        }
        if (!mesh) continue;
        const holder = new THREE.Group();
        poseFromXyzRpy(holder, s.origin.xyz, s.origin.rpy);
        holder.add(mesh);
        group.add(holder);
        ++drawn;
      }
      if (drawn === 0) this.approximate(link.name, group);
    }
  }

  /** The URDF's colour, lifted a little so that dark greys stay visible on the dark page. */
  materialFor(rgba) {
    if (!rgba) return this.material;
    const key = rgba.join();
    this.materials = this.materials || new Map();
    if (!this.materials.has(key)) {
      const c = new THREE.Color(rgba[0], rgba[1], rgba[2]);
      c.lerp(new THREE.Color(1, 1, 1), 0.25);
      this.materials.set(key, new THREE.MeshStandardMaterial({ color: c, metalness: 0.2, roughness: 0.6 }));
    }
    return this.materials.get(key);
  }

  /** Capsules from the link's origin to each child joint's origin (a leaf: a small sphere). */
  approximate(name, group) {
    const out = this.urdf.joints.filter((j) => j.parent === name);
    for (const j of out) {
      const end = j.origin.xyz;
      const length = Math.hypot(...end);
      group.add(segmentCapsule([0, 0, 0], end, Math.min(Math.max(0.3 * length, 0.04), 0.08), this.material));
    }
    if (!out.length) group.add(segmentCapsule([0, 0, 0], [0, 0, 0], 0.04, this.material));
  }

  setJoints(q) {
    if (!q) return;
    this.jointNames.forEach((name, i) => {
      const m = this.motions.get(name);
      if (!m) return;
      const axis = new THREE.Vector3(...m.joint.axis).normalize();
      if (m.joint.type === 'prismatic') {
        m.group.position.copy(axis.multiplyScalar(q[i]));
      } else {
        m.group.quaternion.setFromAxisAngle(axis, q[i]);
      }
    });
    this.root.updateMatrixWorld(true);
  }

  /** World position of a frame alias or the last link, after setJoints. */
  framePosition(name) {
    const f = this.frames.get(name);
    if (!f) return null;
    f.updateWorldMatrix(true, false);
    return new THREE.Vector3().setFromMatrixPosition(f.matrixWorld).toArray();
  }
}
