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

// Shapes are centred on their frame; capsules and cylinders run along z; `size` is the full
// outer extent, radius included (geometry/shape.hpp): capsule (2r, 2r, L + 2r).
function geometryOf(frame) {
  const s = frame.size || [];
  const r = frame.radius || 0;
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
    this.scene.clear();
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8090a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -3, 5);
    this.scene.add(sun);
    this.slices = Math.max(1, traj.slices || 1);
    this.duration = (this.slices - 1) * (traj.dt || 0.1);
    this.objects = [];
    const box = new THREE.Box3();
    for (const frame of traj.frames || []) {
      if (!frame.poses || !frame.poses.length) continue;
      const { colour, opacity } = colourOf(frame.color);
      const material = new THREE.MeshStandardMaterial({
        color: colour, roughness: 0.55, metalness: 0.05, transparent: opacity < 1, opacity,
      });
      const mesh = new THREE.Mesh(geometryOf(frame), material);
      mesh.name = frame.name;
      this.scene.add(mesh);
      this.objects.push({ mesh, frame });
      for (const p of frame.poses) box.expandByPoint(new THREE.Vector3(p[0], p[1], p[2]));
    }
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, -1, 0), new THREE.Vector3(1, 1, 1));
    const centre = box.getCenter(new THREE.Vector3());
    const size = Math.max(box.getSize(new THREE.Vector3()).length(), 0.5);
    const grid = new THREE.GridHelper(Math.ceil(size * 2), Math.ceil(size * 2) * 4, 0xa0a4aa, 0xd0d3d8);
    grid.rotateX(Math.PI / 2);
    grid.position.set(centre.x, centre.y, box.min.z - 0.001);
    this.scene.add(grid);
    this.camera.near = size / 200;
    this.camera.far = size * 50;
    this.camera.position.set(centre.x + 0.7 * size, centre.y - 1.05 * size, centre.z + 0.65 * size);
    this.controls.target.copy(centre);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.buildTimeline();
  }

  buildTimeline() {
    const bar = $('timeline');
    bar.textContent = '';
    this.steps = [...(this.traj.skeleton || [])].sort((a, b) => a.slice - b.slice);
    const last = Math.max(1, this.slices - 1);
    this.stepEls = this.steps.map((step, k) => {
      const el = document.createElement('div');
      el.className = 'step';
      const end = k + 1 < this.steps.length ? this.steps[k + 1].slice : last;
      el.style.left = (100 * step.slice / last) + '%';
      el.style.width = Math.max(0.5, 100 * (end - step.slice) / last) + '%';
      el.textContent = '(' + [step.action, ...(step.args || [])].join(' ') + ')';
      el.title = el.textContent + ' at slice ' + step.slice;
      el.addEventListener('click', () => { this.pause(); this.seek(step.slice); });
      bar.appendChild(el);
      return el;
    });
    const cursor = document.createElement('div');
    cursor.id = 'cursor';
    bar.appendChild(cursor);
  }

  currentStep() {
    let current = -1;
    this.steps.forEach((s, k) => { if (s.slice <= this.u + 1e-9) current = k; });
    return current;
  }

  seek(u) {
    this.u = Math.max(0, Math.min(this.slices - 1, u));
    for (const { mesh, frame } of this.objects) applyPose(mesh, frame.poses, this.u);
    const last = Math.max(1, this.slices - 1);
    const fraction = this.u / last;
    $('slider').value = String(Math.round(fraction * 1000));
    const t = fraction * this.duration;
    $('clock').textContent = `t = ${t.toFixed(2)} / ${this.duration.toFixed(2)} s · slice ${Math.round(this.u)} / ${last}`;
    $('cursor').style.left = (100 * fraction) + '%';
    const k = this.currentStep();
    this.stepEls.forEach((el, i) => el.classList.toggle('current', i === k));
    $('action').textContent = k >= 0 ? this.stepEls[k].textContent : '(start)';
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
    const step = (this.traj.dt || 0.1);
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
  parts.push(`${traj.slices} slices of ${traj.dt} s`);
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
    solutions.forEach((s, k) => {
      const li = document.createElement('li');
      const cost = typeof s.cost === 'number' ? s.cost.toFixed(3) : '?';
      li.innerHTML = '<b></b><span class="cost"></span><div class="skel"></div>';
      li.querySelector('b').textContent = s.label || `solution ${k + 1}`;
      li.querySelector('.cost').textContent = ' cost ' + cost;
      li.querySelector('.skel').textContent = s.skeleton || '';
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
