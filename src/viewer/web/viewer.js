// The trajectory viewer: reads the page's embedded JSON (one or more corvid-trajectory/1
// documents), draws the frames with three.js, plays/pauses/scrubs the motion and shows the
// skeleton as a timeline. `#t=F` opens paused at fraction F of the motion, `#s=K` selects
// solution K of a gallery. When the first picture is drawn, <body data-ready="1"> is set;
// an error sets data-error and is shown on the page.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { RoundedBoxGeometry } from 'three/examples/jsm/geometries/RoundedBoxGeometry.js';
import { ConvexGeometry } from 'three/examples/jsm/geometries/ConvexGeometry.js';

const $ = (id) => document.getElementById(id);

function fail(message) {
  document.body.dataset.error = message;
  const box = $('error');
  box.textContent = message;
  box.hidden = false;
}
window.addEventListener('error', (e) => fail(String(e.message || e)));

function parseHash() {
  const out = {};
  for (const part of location.hash.replace(/^#/, '').split('&')) {
    const [k, v] = part.split('=');
    if (k) out[k] = decodeURIComponent(v || '');
  }
  return out;
}

function colourOf(c) {
  if (typeof c === 'string') return { colour: new THREE.Color(c), opacity: 1 };
  if (!Array.isArray(c) || c.length < 3) return { colour: new THREE.Color(0.6, 0.6, 0.6), opacity: 1 };
  const scale = c.slice(0, 3).some((x) => x > 1) ? 1 / 255 : 1;
  const opacity = c.length > 3 ? Math.min(1, c[3] * (c[3] > 1 ? 1 / 255 : 1)) : 1;
  return { colour: new THREE.Color(c[0] * scale, c[1] * scale, c[2] * scale), opacity };
}

// A gripper frame is a grasp centre, a point: a small marker, so that it does not hide
// what it holds.
const GRIPPER_MARKER_RADIUS = 0.015;

// Shapes are centred on their frame; capsules and cylinders run along z; `size` is the full
// outer extent, radius included (geometry/shape.hpp): capsule (2r, 2r, L + 2r).
function geometryOf(frame) {
  const s = frame.size || [];
  const r = frame.radius || 0;
  if (frame.role === 'gripper' && !(r > 0) && !s.some((x) => x > 0))
    return new THREE.SphereGeometry(GRIPPER_MARKER_RADIUS, 16, 8);
  switch (frame.shape) {
    case 'sphere':
      return new THREE.SphereGeometry(r || (s[0] || 0.1) / 2, 32, 16);
    case 'capsule': {
      const rr = r || (s.length >= 3 ? s[0] / 2 : 0.05);
      const len = s.length >= 3 ? Math.max(s[2] - 2 * rr, 0) : (s[0] || 0);
      return new THREE.CapsuleGeometry(rr, len, 8, 24).rotateX(Math.PI / 2);
    }
    case 'cylinder': {
      // size (2R, 2R, h); `radius` is only the rounding of the rims.
      const rr = s.length >= 3 ? s[0] / 2 : (r || 0.05);
      const h = s.length >= 3 ? s[2] : (s[0] || 0.1);
      return new THREE.CylinderGeometry(rr, rr, h, 32).rotateX(Math.PI / 2);
    }
    case 'mesh': {
      const v = frame.vertices || [];
      const pts = [];
      if (Array.isArray(v[0])) for (const p of v) pts.push(new THREE.Vector3(p[0], p[1], p[2]));
      else for (let i = 0; i + 2 < v.length; i += 3) pts.push(new THREE.Vector3(v[i], v[i + 1], v[i + 2]));
      if (pts.length >= 4) return new ConvexGeometry(pts);
      return new THREE.BoxGeometry(s[0] || 0.1, s[1] || 0.1, s[2] || 0.1);
    }
    case 'ssBox': {
      const [x, y, z] = [s[0] || 0.1, s[1] || 0.1, s[2] || 0.1];
      const rr = Math.min(r, x / 2, y / 2, z / 2);
      return rr > 1e-6 ? new RoundedBoxGeometry(x, y, z, 4, rr) : new THREE.BoxGeometry(x, y, z);
    }
    default:
      return new THREE.BoxGeometry(s[0] || 0.05, s[1] || 0.05, s[2] || 0.05);
  }
}

const scratch = { a: new THREE.Quaternion(), b: new THREE.Quaternion() };

function applyPose(object, poses, u) {
  const n = poses.length;
  const i = Math.max(0, Math.min(n - 1, Math.floor(u)));
  const j = Math.min(n - 1, i + 1);
  const f = Math.max(0, Math.min(1, u - i));
  const p = poses[i];
  const q = poses[j];
  object.position.set(p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2]));
  scratch.a.set(p[4], p[5], p[6], p[3]).normalize();
  scratch.b.set(q[4], q[5], q[6], q[3]).normalize();
  object.quaternion.slerpQuaternions(scratch.a, scratch.b, f);
}

class Viewer {
  constructor(container) {
    this.container = container;
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (e) {
      throw new Error('WebGL is not available in this browser: ' + e.message);
    }
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    container.appendChild(this.renderer.domElement);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 200);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f5f7);
    this.playing = false;
    this.speed = 1;
    this.u = 0;
    this.resize();
    window.addEventListener('resize', () => { this.resize(); this.render(); });
  }

  resize() {
    const w = this.container.clientWidth || 800;
    const h = this.container.clientHeight || 600;
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
  }

  load(traj) {
    if (traj.format !== 'corvid-trajectory/1') throw new Error('not a corvid-trajectory/1 document');
    this.traj = traj;
    this.resize();  // the gallery list may have narrowed the view since the last call
    this.scene.clear();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.5));
    this.slices = Math.max(1, traj.slices || 1);
    // A keyframe path (a P1 or P2 bound, `corvid solve --bound-paths`) gives each slice's
    // time; its slices are not evenly spaced.
    this.times = Array.isArray(traj.times) && traj.times.length === this.slices ? traj.times : null;
    this.duration = this.times ? this.times[this.slices - 1] : (this.slices - 1) * (traj.dt || 0.1);
    this.objects = [];
    for (const frame of traj.frames || []) {
      if (!frame.poses || !frame.poses.length) continue;
      const { colour, opacity } = colourOf(frame.color);
      const material = new THREE.MeshStandardMaterial({
        color: colour, roughness: 0.55, metalness: 0.05, transparent: opacity < 1, opacity,
      });
      const mesh = new THREE.Mesh(geometryOf(frame), material);
      mesh.name = frame.name;
      mesh.castShadow = frame.role !== 'gripper';
      mesh.receiveShadow = true;
      this.scene.add(mesh);
      this.objects.push({ mesh, frame });
    }
    const focus = this.focusBox();
    this.addTrails();
    const centre = focus.getCenter(new THREE.Vector3());
    const radius = Math.max(focus.getBoundingSphere(new THREE.Sphere()).radius, 0.3);
    const everything = this.sceneBox();
    const floor = Math.min(0, everything.min.z);
    const extent = Math.max(everything.getSize(new THREE.Vector3()).length(), 2 * radius);
    const cells = Math.ceil(extent * 1.5);
    const grid = new THREE.GridHelper(cells, cells * 4, 0xa0a4aa, 0xd0d3d8);
    grid.rotateX(Math.PI / 2);
    grid.position.set(centre.x, centre.y, floor - 0.001);
    this.scene.add(grid);
    this.addSun(centre, extent);
    this.frameCamera(focus, radius, extent);
    this.buildTimeline();
  }

  // From the front right, a little above: centred on what matters and as close as keeps it
  // inside 90 % of the picture (the corners of each shape's box over the motion, which fit
  // much tighter than one box or sphere around everything).
  frameCamera(focus, radius, extent) {
    const points = this.focusPoints;
    const centre = focus.getCenter(new THREE.Vector3());
    const direction = new THREE.Vector3(1.0, -0.9, 0.75).normalize();
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const tan = Math.tan(fov / 2);
    let distance = radius / Math.sin(fov / 2);
    const ndc = new THREE.Vector3();
    const right = new THREE.Vector3();
    const up = new THREE.Vector3();
    for (let iteration = 0; iteration < 8; ++iteration) {
      this.camera.position.copy(centre).addScaledVector(direction, distance);
      this.camera.lookAt(centre);
      this.camera.near = distance / 100;
      this.camera.far = distance * 20 + extent * 4;
      this.camera.updateProjectionMatrix();
      this.camera.updateMatrixWorld(true);
      let [x0, x1, y0, y1] = [Infinity, -Infinity, Infinity, -Infinity];
      for (const p of points) {
        ndc.copy(p).project(this.camera);
        x0 = Math.min(x0, ndc.x); x1 = Math.max(x1, ndc.x);
        y0 = Math.min(y0, ndc.y); y1 = Math.max(y1, ndc.y);
      }
      if (!(x1 > x0) || !(y1 > y0)) break;
      right.setFromMatrixColumn(this.camera.matrixWorld, 0);
      up.setFromMatrixColumn(this.camera.matrixWorld, 1);
      centre.addScaledVector(right, 0.5 * (x0 + x1) * distance * tan * this.camera.aspect);
      centre.addScaledVector(up, 0.5 * (y0 + y1) * distance * tan);
      const worst = Math.max((x1 - x0) / 2, (y1 - y0) / 2);
      distance *= Math.max(0.5, Math.min(2, worst / 0.9));
    }
    this.camera.position.copy(centre).addScaledVector(direction, distance);
    this.controls.target.copy(centre);
    this.controls.update();
  }

  // The bounding box of every shape over the motion (sampled slices), for the floor and the
  // shadow camera.
  sceneBox() {
    const box = new THREE.Box3();
    for (const u of this.sampleSlices()) {
      for (const { mesh, frame } of this.objects) {
        applyPose(mesh, frame.poses, u);
        mesh.updateMatrixWorld(true);
        box.expandByObject(mesh);
      }
    }
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    return box;
  }

  // What the camera frames: the shapes of everything that moves (robot, grippers, objects)
  // over the motion and of small fixed frames (targets such as a bucket), and where large
  // fixed frames are (their origins, not their extents: a 2 m x 3 m table would otherwise
  // shrink the robot and the objects to a corner).
  focusBox() {
    const box = new THREE.Box3();
    const part = new THREE.Box3();
    this.focusPoints = [];
    for (const u of this.sampleSlices()) {
      for (const { mesh, frame } of this.objects) {
        const size = frame.size || [];
        const large = Math.hypot(size[0] || 0, size[1] || 0, size[2] || 0) > 1;
        if (frame.role === 'fixed' && large) {
          const p = frame.poses[Math.min(frame.poses.length - 1, Math.round(u))];
          const point = new THREE.Vector3(p[0], p[1], p[2]);
          box.expandByPoint(point);
          this.focusPoints.push(point);
          continue;
        }
        applyPose(mesh, frame.poses, u);
        mesh.updateMatrixWorld(true);
        part.setFromObject(mesh);
        box.union(part);
        for (const x of [part.min.x, part.max.x])
          for (const y of [part.min.y, part.max.y])
            for (const z of [part.min.z, part.max.z]) this.focusPoints.push(new THREE.Vector3(x, y, z));
      }
    }
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    return box;
  }

  sampleSlices() {
    const n = Math.min(this.slices, 24);
    const out = [];
    for (let k = 0; k < n; ++k) out.push(n > 1 ? (k * (this.slices - 1)) / (n - 1) : 0);
    return out;
  }

  // The path of every object that moves, as a dashed line in its colour: where a thrown
  // ball flies, whatever the moment shown.
  addTrails() {
    for (const { frame } of this.objects) {
      if (frame.role !== 'object') continue;
      const pts = frame.poses.map((p) => new THREE.Vector3(p[0], p[1], p[2]));
      let travel = 0;
      for (let k = 1; k < pts.length; ++k) travel += pts[k].distanceTo(pts[k - 1]);
      if (travel < 0.01) continue;
      const { colour } = colourOf(frame.color);
      const line = new THREE.Line(new THREE.BufferGeometry().setFromPoints(pts),
        new THREE.LineDashedMaterial({ color: colour, dashSize: 0.03, gapSize: 0.02,
                                       transparent: true, opacity: 0.7 }));
      line.computeLineDistances();
      line.name = frame.name + ' path';
      this.scene.add(line);
    }
  }

  addSun(centre, extent) {
    const sun = new THREE.DirectionalLight(0xffffff, 1.7);
    sun.position.set(centre.x + 0.3 * extent, centre.y - 0.5 * extent, centre.z + 1.2 * extent);
    sun.target.position.copy(centre);
    sun.castShadow = true;
    sun.shadow.mapSize.set(2048, 2048);
    const cam = sun.shadow.camera;
    cam.left = cam.bottom = -extent / 2;
    cam.right = cam.top = extent / 2;
    cam.near = 0.01;
    cam.far = 3 * extent;
    sun.shadow.bias = -0.0005;
    this.scene.add(sun);
    this.scene.add(sun.target);
  }

  // Action k is the motion from the previous switch (or the start) up to its own switch, at
  // which its kinematic change happens: (grasp ...) is the approach ending in the grasp,
  // (throw ...) the swing ending in the release, (sit ...) the flight ending on the support.
  // After the last switch the motion rests: a grey block, no action.
  buildTimeline() {
    const bar = $('timeline');
    bar.textContent = '';
    this.steps = [...(this.traj.skeleton || [])].sort((a, b) => a.slice - b.slice);
    const last = Math.max(1, this.slices - 1);
    const block = (from, to, text, cls) => {
      const el = document.createElement('div');
      el.className = cls;
      el.style.left = (100 * from / last) + '%';
      el.style.width = Math.max(0.5, 100 * (to - from) / last) + '%';
      el.textContent = text;
      bar.appendChild(el);
      return el;
    };
    this.stepEls = this.steps.map((step, k) => {
      const from = k > 0 ? this.steps[k - 1].slice : 0;
      const text = '(' + [step.action, ...(step.args || [])].join(' ') + ')';
      const el = block(from, step.slice, text, 'step');
      el.title = `${text}: slices ${from} to ${step.slice} (its switch)`;
      el.addEventListener('click', () => { this.pause(); this.seek(step.slice); });
      return el;
    });
    const end = this.steps.length ? this.steps[this.steps.length - 1].slice : 0;
    if (end < last) block(end, last, 'after the last action', 'step rest');
    const cursor = document.createElement('div');
    cursor.id = 'cursor';
    bar.appendChild(cursor);
  }

  // The action whose motion is under way: the first whose switch is not yet past.
  currentStep() {
    for (let k = 0; k < this.steps.length; ++k)
      if (this.u <= this.steps[k].slice + 1e-9) return k;
    return -1;
  }

  seek(u) {
    this.u = Math.max(0, Math.min(this.slices - 1, u));
    for (const { mesh, frame } of this.objects) applyPose(mesh, frame.poses, this.u);
    const last = Math.max(1, this.slices - 1);
    const fraction = this.u / last;
    $('slider').value = String(Math.round(fraction * 1000));
    let t = fraction * this.duration;
    if (this.times) {
      const i = Math.min(Math.floor(this.u), this.slices - 1), j = Math.min(i + 1, this.slices - 1);
      t = this.times[i] + (this.u - i) * (this.times[j] - this.times[i]);
    }
    const unit = this.times ? 'keyframe' : 'slice';
    $('clock').textContent = `t = ${t.toFixed(2)} / ${this.duration.toFixed(2)} s · ${unit} ${Math.round(this.u)} / ${last}`;
    $('cursor').style.left = (100 * fraction) + '%';
    const k = this.currentStep();
    this.stepEls.forEach((el, i) => el.classList.toggle('current', i === k));
    $('action').textContent = k >= 0 ? this.stepEls[k].textContent
      : (this.steps.length ? 'after the last action' : '(no skeleton)');
    const slice = Math.round(this.u);
    $('modes').textContent = this.objects
      .filter(({ frame }) => frame.modes && frame.modes.length)
      .map(({ frame }) => `${frame.name}: ${frame.modes[Math.min(slice, frame.modes.length - 1)]}`)
      .join('\n');
    document.body.dataset.time = fraction.toFixed(4);
    this.render();
  }

  render() { this.renderer.render(this.scene, this.camera); }

  play() {
    if (this.u >= this.slices - 1) this.seek(0);
    this.playing = true;
    $('play').textContent = 'Pause';
    this.lastTick = performance.now();
    requestAnimationFrame((t) => this.tick(t));
  }

  pause() { this.playing = false; $('play').textContent = 'Play'; }

  tick(now) {
    if (!this.playing) return;
    const dt = (now - this.lastTick) / 1000;
    this.lastTick = now;
    // Keyframes play at half a second each: they are poses, not a motion.
    const step = this.times ? 0.5 : (this.traj.dt || 0.1);
    let u = this.u + dt * this.speed / step;
    if (u >= this.slices - 1) { u = this.slices - 1; this.pause(); }
    this.seek(u);
    if (this.playing) requestAnimationFrame((t) => this.tick(t));
  }
}

function describe(traj) {
  const parts = [];
  if (typeof traj.cost === 'number') parts.push('cost ' + traj.cost.toFixed(3));
  const v = traj.violation || {};
  if (typeof v.eq === 'number') parts.push(`violation eq ${v.eq.toExponential(1)} ineq ${(v.ineq || 0).toExponential(1)}`);
  const goal = (traj.goal || []).map((g) => g.literal).filter(Boolean);
  if (goal.length) parts.push('goal ' + goal.join(' '));
  if (Array.isArray(traj.times) && traj.times.length === traj.slices) parts.push(`${traj.slices} keyframes`);
  else parts.push(`${traj.slices} slices of ${traj.dt} s`);
  return parts.join(' · ');
}

function main() {
  const data = JSON.parse($('corvid-data').textContent);
  const solutions = data.solutions || [];
  if (!solutions.length) throw new Error('the page holds no trajectory');
  const viewer = new Viewer($('view'));
  const list = $('gallery');
  const items = [];
  if (solutions.length > 1) {
    list.hidden = false;
    const costs = solutions.map((s) => (typeof s.cost === 'number' ? s.cost : Infinity));
    const best = costs.indexOf(Math.min(...costs));
    solutions.forEach((s, k) => {
      const li = document.createElement('li');
      const cost = typeof s.cost === 'number' ? s.cost.toFixed(3) : '?';
      li.innerHTML = '<b></b><span class="cost"></span><div class="skel"></div>';
      li.querySelector('b').textContent = s.label || `solution ${k + 1}`;
      li.querySelector('.cost').textContent = ' cost ' + cost;
      li.querySelector('.skel').textContent = s.skeleton || '';
      if (k === best) li.querySelector('.cost').insertAdjacentHTML('afterend', ' <span class="best">best</span>');
      li.addEventListener('click', () => { location.hash = 's=' + k; });
      list.appendChild(li);
      items.push(li);
    });
  }
  let shown = -1;
  const apply = () => {
    const h = parseHash();
    const k = Math.max(0, Math.min(solutions.length - 1, parseInt(h.s || '0', 10) || 0));
    if (k !== shown) {
      viewer.pause();
      viewer.load(solutions[k].trajectory);
      shown = k;
      items.forEach((li, i) => li.classList.toggle('current', i === k));
      $('title').textContent = solutions[k].label || data.title || 'corvid trajectory';
      $('info').textContent = describe(solutions[k].trajectory);
    }
    if (h.t !== undefined && h.t !== '') {
      const f = Math.max(0, Math.min(1, parseFloat(h.t) || 0));
      viewer.pause();
      viewer.seek(f * (viewer.slices - 1));
    } else {
      viewer.seek(0);
      viewer.play();
    }
  };
  window.addEventListener('hashchange', apply);
  $('play').addEventListener('click', () => (viewer.playing ? viewer.pause() : viewer.play()));
  $('slider').addEventListener('input', (e) => {
    viewer.pause();
    viewer.seek((parseInt(e.target.value, 10) / 1000) * (viewer.slices - 1));
  });
  $('speed').addEventListener('change', (e) => { viewer.speed = parseFloat(e.target.value); });
  document.addEventListener('keydown', (e) => {
    if (e.key === ' ') { e.preventDefault(); viewer.playing ? viewer.pause() : viewer.play(); }
    if (e.key === 'ArrowRight') { viewer.pause(); viewer.seek(Math.floor(viewer.u) + 1); }
    if (e.key === 'ArrowLeft') { viewer.pause(); viewer.seek(Math.ceil(viewer.u) - 1); }
  });
  apply();
  document.body.dataset.ready = '1';
}

try {
  main();
} catch (e) {
  fail(e.message || String(e));
}
