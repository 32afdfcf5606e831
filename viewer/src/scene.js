// The 3-D world: bodies from the recording's scene description, posed frame by frame; the wrench at the
// sensor and the contact forces as arrows.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';
import { channel } from './recording.js';

const MATERIALS = {
  table: 0xc8b89a, ring: 0x8a9bb0, flange: 0x555a60, tool: 0xd08a3c, part: 0x4f9d69, link: 0x9aa3ad,
};
const MAX_CONTACTS = 32;
const FORCE_M_PER_N = 0.004, TORQUE_M_PER_NM = 0.2;

function ringGeometry(b) {
  const shape = new THREE.Shape();
  shape.absarc(0, 0, b.outer_diameter_m / 2, 0, Math.PI * 2, false);
  const hole = new THREE.Path();
  hole.absarc(0, 0, b.inner_diameter_m / 2, 0, Math.PI * 2, true);
  shape.holes.push(hole);
  const g = new THREE.ExtrudeGeometry(shape, { depth: b.height_m, bevelEnabled: false, curveSegments: 48 });
  g.translate(0, 0, -b.height_m);  // the pose is the hole's top-face centre
  return g;
}

function hullGeometry(flat) {
  const points = [];
  for (let i = 0; i + 2 < flat.length; i += 3) points.push(new THREE.Vector3(flat[i], flat[i + 1], flat[i + 2]));
  return new ConvexGeometry(points);
}

function bodyGeometry(b) {
  switch (b.shape) {
    case 'box': return new THREE.BoxGeometry(...b.size_m);
    // three's cylinders and capsules lie along y; ours along z.
    case 'cylinder': return new THREE.CylinderGeometry(b.diameter_m / 2, b.diameter_m / 2, b.length_m, 48).rotateX(Math.PI / 2);
    case 'capsule': return new THREE.CapsuleGeometry(b.diameter_m / 2, b.length_m, 8, 24).rotateX(Math.PI / 2);
    case 'sphere': return new THREE.SphereGeometry(b.diameter_m / 2, 32, 16);
    case 'ring': return ringGeometry(b);
    // A collision mesh's convex piece: the recording header holds a few of its hull's vertices.
    case 'hull': return hullGeometry(b.vertices_m);
    default: throw new Error('unknown shape ' + b.shape);
  }
}

/// A body's object: one mesh, or for a compound (an arm link) a group of meshes at their origins.
function bodyObject(b, material) {
  if (b.shape !== 'compound') return new THREE.Mesh(bodyGeometry(b), material);
  const group = new THREE.Group();
  for (const part of b.parts) {
    const mesh = new THREE.Mesh(bodyGeometry(part), material);
    setPose(mesh, part.origin);
    group.add(mesh);
  }
  return group;
}

function kindOf(name) {
  if (name.startsWith('part')) return 'part';
  if (name.startsWith('link:')) return 'link';
  return name;
}

function setPose(object, p) {
  object.position.set(p[0], p[1], p[2]);
  object.quaternion.set(p[3], p[4], p[5], p[6]);
}

export class SceneView {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: false });
    // A software renderer (SwiftShader: headless Chromium, machines without a GPU) keeps the frame rate at
    // half the resolution; a GPU gets the display's.
    const gl = this.renderer.getContext();
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    this.software = /SwiftShader|llvmpipe|software/i.test(info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : '');
    this.renderer.setPixelRatio(this.software ? 0.5 : window.devicePixelRatio || 1);
    container.appendChild(this.renderer.domElement);
    Object.assign(this.renderer.domElement.style, { display: 'block', width: '100%', height: '100%' });
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.005, 20);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(0.3, -0.5, 1.0);
    this.scene.add(sun);
    this.bodies = new THREE.Group();
    this.scene.add(this.bodies);
    this.force = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, 0xd62728, 0.006, 0.004);
    this.torque = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, 0x9467bd, 0.006, 0.004);
    this.force.name = 'wrench_force';
    this.torque.name = 'wrench_torque';
    this.scene.add(this.force, this.torque);
    this.setPoint = new THREE.Mesh(new THREE.SphereGeometry(0.0015, 12, 8), new THREE.MeshBasicMaterial({ color: 0x1f77b4 }));
    this.setPoint.name = 'dmp_set_point';
    this.scene.add(this.setPoint);
    this.contacts = [];
    for (let i = 0; i < MAX_CONTACTS; ++i) {
      const a = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(), 0.01, 0x2ca02c, 0.003, 0.002);
      a.visible = false;
      this.contacts.push(a);
      this.scene.add(a);
    }
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth), h = Math.max(1, this.container.clientHeight);
    if (w === this.width && h === this.height) return;  // a new drawing buffer only when the size changed
    this.width = w;
    this.height = h;
    this.resizes = (this.resizes ?? 0) + 1;
    this.renderer.setSize(w, h, false);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /// `module`: the trial's task module (tasks/*.js), which says where the camera looks.
  load(rec, module) {
    this.rec = rec;
    for (const child of [...this.bodies.children]) {
      child.traverse((o) => o.geometry?.dispose());
      this.bodies.remove(child);
    }
    this.meshes = {};
    this.sensor = rec.header.sensor_frame;
    for (const b of rec.header.bodies) {
      // Lambert shading: a software renderer (Chromium's SwiftShader, no GPU) keeps up with it.
      const object = bodyObject(b, new THREE.MeshLambertMaterial({ color: MATERIALS[kindOf(b.name)] ?? 0x999999 }));
      object.name = b.name;
      if (b.pose) setPose(object, b.pose);
      this.bodies.add(object);
      this.meshes[b.name] = object;
    }
    // Look from the front, above, at the points the task module names and at the arm's links at the first
    // frame, from far enough back to hold them all.
    const view = new THREE.Vector3(0.16, -0.30, 0.20);
    const box = new THREE.Box3();
    const at = (b) => b.pose ?? channel(rec, 0, 'pose:' + b.name, 3);
    for (const p of module.focusPoints(rec, at)) box.expandByPoint(new THREE.Vector3(...p));
    for (const b of rec.header.bodies) if (b.name.startsWith('link:')) box.expandByPoint(new THREE.Vector3(...at(b)));
    const sphere = box.getBoundingSphere(new THREE.Sphere());
    const target = sphere.center;
    if (sphere.radius > 0) view.setLength((1.1 * sphere.radius) / Math.sin(THREE.MathUtils.degToRad(this.camera.fov / 2)));
    this.camera.position.copy(target).add(view);
    this.controls.target.copy(target);
    this.controls.update();
  }

  show(k) {
    const rec = this.rec;
    for (const name of Object.keys(this.meshes)) {
      const key = 'pose:' + name;
      if (key in rec.offsets) setPose(this.meshes[name], channel(rec, k, key, 7));
    }
    // The sensor frame: a body's axes at an offset in that body (the free flange's mount face, or the arm's
    // flange link).
    const body = channel(rec, k, 'pose:' + this.sensor.body, 7);
    const q = new THREE.Quaternion(body[3], body[4], body[5], body[6]);
    const mount = new THREE.Vector3(...this.sensor.offset_m).applyQuaternion(q);
    const flange = [body[0] + mount.x, body[1] + mount.y, body[2] + mount.z];
    const w = channel(rec, k, 'wrench_measured', 6);
    this.arrow(this.force, flange, new THREE.Vector3(w[0], w[1], w[2]).applyQuaternion(q), FORCE_M_PER_N);
    this.arrow(this.torque, flange, new THREE.Vector3(w[3], w[4], w[5]).applyQuaternion(q), TORQUE_M_PER_NM);
    this.setPoint.visible = 'dmp_set_point' in rec.offsets && channel(rec, k, 'skill', 1)[0] > 0;
    if (this.setPoint.visible) this.setPoint.position.set(...channel(rec, k, 'dmp_set_point', 3));
    const c0 = rec.contactStart[k], c1 = rec.contactStart[k + 1];
    for (let i = 0; i < MAX_CONTACTS; ++i) {
      const a = this.contacts[i];
      a.visible = c0 + i < c1;
      if (!a.visible) continue;
      const c = rec.contacts.subarray(6 * (c0 + i), 6 * (c0 + i) + 6);
      this.arrow(a, c, new THREE.Vector3(c[3], c[4], c[5]), FORCE_M_PER_N);
    }
  }

  arrow(helper, origin, vector, scale) {
    const length = vector.length() * scale;
    helper.visible = length > 1e-4;
    if (!helper.visible) return;
    helper.position.set(origin[0], origin[1], origin[2]);
    helper.setDirection(vector.normalize());
    helper.setLength(length, Math.min(0.006, 0.4 * length), Math.min(0.004, 0.25 * length));
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  /// World pose of a body's object as drawn, or of its i-th mesh.
  pose(name, i) {
    let m = this.meshes[name];
    if (i !== undefined) {
      const meshes = [];
      m.traverse((o) => { if (o.isMesh) meshes.push(o); });
      m = meshes[i];
    }
    this.scene.updateMatrixWorld(true);
    const p = new THREE.Vector3(), q = new THREE.Quaternion(), s = new THREE.Vector3();
    m.matrixWorld.decompose(p, q, s);
    return { position: p.toArray(), quaternion: q.toArray() };
  }
}
