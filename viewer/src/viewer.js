// The plan viewer that `atamp run --render FILE.html` inlines: it reads the plan the page holds
// (`<script type="application/json" id="atamp-plan">`), draws the robot from its URDF with
// urdf-loader and every body from its primitives, and plays the timed motions with a scrubber.
// Everything is in ROS's frame, z up. `window.atampViewer` lets a test seek and read the
// gripper's position as the page's own kinematics place it.

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';
import URDFLoader from 'urdf-loader';

const plan = JSON.parse(document.getElementById('atamp-plan').textContent);

// ---- the scene -------------------------------------------------------------------------

const canvas = document.getElementById('atamp-canvas');
const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xf4f4f0);
const camera = new THREE.PerspectiveCamera(45, 1, 0.05, 100);
camera.up.set(0, 0, 1);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8c8c8c, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-3, -4, 6);
scene.add(sun);

/** A pose `[x, y, z, qx, qy, qz, qw]` as a matrix. */
function matrixOf(pose) {
  const m = new THREE.Matrix4();
  m.compose(
    new THREE.Vector3(pose[0], pose[1], pose[2]),
    new THREE.Quaternion(pose[3], pose[4], pose[5], pose[6]),
    new THREE.Vector3(1, 1, 1),
  );
  return m;
}

/** One primitive as a three.js geometry in its own frame (cylinders and capsules along z). */
function geometryOf(shape) {
  if (shape.box) return new THREE.BoxGeometry(shape.box[0], shape.box[1], shape.box[2]);
  if (shape.sphere) return new THREE.SphereGeometry(shape.sphere.radius, 24, 16);
  if (shape.cylinder) {
    const g = new THREE.CylinderGeometry(shape.cylinder.radius, shape.cylinder.radius, shape.cylinder.length, 32);
    return g.rotateX(Math.PI / 2);
  }
  if (shape.capsule) {
    const g = new THREE.CapsuleGeometry(shape.capsule.radius, shape.capsule.length, 8, 24);
    return g.rotateX(Math.PI / 2);
  }
  if (shape.hull) return new ConvexGeometry(shape.hull.map(([x, y, z]) => new THREE.Vector3(x, y, z)));
  throw new Error(`unknown shape ${JSON.stringify(shape)}`);
}

/** A body: a group holding its parts, each placed in the body's frame. */
function bodyObject(body) {
  const group = new THREE.Group();
  group.name = body.name;
  const material = new THREE.MeshStandardMaterial({
    color: new THREE.Color(body.colour),
    roughness: 0.7,
    metalness: 0.0,
    transparent: !body.movable,
    opacity: body.movable ? 1.0 : 0.35,
    depthWrite: body.movable,
  });
  for (const part of body.parts) {
    const mesh = new THREE.Mesh(geometryOf(part.shape), material);
    mesh.matrixAutoUpdate = false;
    mesh.matrix.copy(matrixOf(part.pose));
    group.add(mesh);
  }
  group.matrixAutoUpdate = false;
  return group;
}

const bodies = plan.bodies.map((body) => {
  const object = bodyObject(body);
  scene.add(object);
  return { body, object };
});

const floor = new THREE.GridHelper(plan.floor.size, Math.round(plan.floor.size * 4), 0xb0b0a8, 0xd6d6d0);
floor.rotateX(Math.PI / 2);
floor.position.set(plan.floor.centre[0], plan.floor.centre[1], 0);
scene.add(floor);

const loader = new URDFLoader();
const robots = plan.robots.map((spec) => {
  const robot = loader.parse(spec.urdf);
  robot.traverse((o) => {
    if (o.isMesh) o.material = new THREE.MeshStandardMaterial({ color: 0xd8dadc, roughness: 0.5 });
  });
  scene.add(robot);
  return { spec, robot };
});

// ---- time ------------------------------------------------------------------------------

/** The index of the last entry whose `t` is at most `t` (0 before the first). */
function lastAtOrBefore(entries, t) {
  let lo = 0;
  let hi = entries.length - 1;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (entries[mid].t <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

/** Linear interpolation of the values of timed `entries` (`{t, q}`) at `t`; `wraps[i]` marks
 * an angle, interpolated the short way round. */
function sample(entries, t, wraps) {
  const i = lastAtOrBefore(entries, t);
  const a = entries[i];
  const b = entries[Math.min(i + 1, entries.length - 1)];
  if (b === a || t <= a.t) return a.q;
  if (t >= b.t) return b.q;
  const s = (t - a.t) / (b.t - a.t);
  return a.q.map((v, k) => {
    let d = b.q[k] - v;
    if (wraps && wraps[k]) d = Math.atan2(Math.sin(d), Math.cos(d));
    return v + s * d;
  });
}

/** Each robot's base and joints at `t`: from the last motion that began by then. */
function poseRobots(t) {
  for (const { spec, robot } of robots) {
    let base = spec.base;
    let joints = spec.joints;
    for (const action of plan.actions) {
      if (action.robot !== spec.name || action.start > t) continue;
      if (action.base) base = sample(action.base, t - action.start, [false, false, true]);
      if (action.arm) {
        const q = sample(action.arm.points, t - action.start, null);
        joints = Object.assign({}, joints);
        action.arm.joint_names.forEach((name, k) => {
          joints[name] = q[k];
        });
      }
    }
    robot.position.set(base[0], base[1], 0);
    robot.rotation.set(0, 0, base[2]);
    for (const [name, value] of Object.entries(joints)) robot.setJointValue(name, value);
    robot.updateMatrixWorld(true);
  }
}

function robotNamed(name) {
  return robots.find((r) => r.spec.name === name);
}

/** Every body where it is at `t`: in a gripper while held, else where it was last set down. */
function poseBodies(t) {
  for (const { body, object } of bodies) {
    let matrix = matrixOf(body.pose);
    for (const hold of body.held) {
      if (hold.from > t) break;
      if (t <= hold.to) {
        const { robot, spec } = robotNamed(hold.robot);
        matrix = robot.links[spec.tip].matrixWorld.clone().multiply(matrixOf(hold.grip));
      } else {
        matrix = matrixOf(hold.rest);
      }
    }
    object.matrix.copy(matrix);
    object.matrixWorldNeedsUpdate = true;
  }
}

/** The action under way at `t` (the last one begun), and the cost spent once it is done. */
function actionAt(t) {
  let current = null;
  let spent = 0;
  for (const action of plan.actions) {
    if (action.start > t && current) break;
    current = action;
    spent += action.cost;
  }
  return { current, spent };
}

// ---- the controls ----------------------------------------------------------------------

const controls = new OrbitControls(camera, canvas);
const [cx, cy, cz] = plan.view.target;
controls.target.set(cx, cy, cz);
camera.position.set(cx - plan.view.distance * 0.25, cy - plan.view.distance * 0.85, cz + plan.view.distance * 0.6);
controls.update();

const play = document.getElementById('atamp-play');
const scrubber = document.getElementById('atamp-time');
const clock = document.getElementById('atamp-clock');
const label = document.getElementById('atamp-action');
scrubber.max = String(plan.duration);
document.getElementById('atamp-title').textContent = plan.title;

let now = 0;
let playing = false;
let last = null;

function show(t) {
  now = Math.min(Math.max(t, 0), plan.duration);
  poseRobots(now);
  poseBodies(now);
  scrubber.value = String(now);
  clock.textContent = `${now.toFixed(1)} / ${plan.duration.toFixed(1)} s`;
  const { current, spent } = actionAt(now);
  label.textContent = current
    ? `${current.task} · ${current.action} · cost ${current.cost.toFixed(2)} (plan so far ${spent.toFixed(2)})`
    : '';
  renderer.render(scene, camera);
}

function resize() {
  const { clientWidth: w, clientHeight: h } = canvas;
  renderer.setSize(w, h, false);
  camera.aspect = w / Math.max(h, 1);
  camera.updateProjectionMatrix();
  renderer.render(scene, camera);
}

play.addEventListener('click', () => {
  playing = !playing;
  if (playing && now >= plan.duration) now = 0;
  play.textContent = playing ? 'pause' : 'play';
  last = null;
});
scrubber.addEventListener('input', () => show(Number(scrubber.value)));
controls.addEventListener('change', () => renderer.render(scene, camera));
window.addEventListener('resize', resize);

function frame(stamp) {
  if (playing) {
    if (last !== null) show(now + (stamp - last) / 1000);
    last = stamp;
    if (now >= plan.duration) {
      playing = false;
      play.textContent = 'play';
    }
  }
  requestAnimationFrame(frame);
}

resize();
show(0);
requestAnimationFrame(frame);

window.atampViewer = {
  ready: true,
  duration: plan.duration,
  /** Shows the plan at `t` seconds and renders it. */
  seek: (t) => show(t),
  /** Where the robot's gripper frame (the arm's tip) is in the world now, in metres. */
  tip: (name) => {
    const { robot, spec } = robotNamed(name || plan.robots[0].name);
    const p = new THREE.Vector3().setFromMatrixPosition(robot.links[spec.tip].matrixWorld);
    return [p.x, p.y, p.z];
  },
  action: () => actionAt(now).current,
};
document.body.dataset.ready = 'true';
