// 3D replay (three.js): bodies as their shapes, wires as lines between their end points
// (computed here from the body poses), a time slider and a play button.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { SERIES_COLOURS, seconds } from './common.js';

const BODY_COLOURS = ['#90a4ae', '#ffb74d', '#64b5f6', '#81c784', '#e57373', '#ba68c8', '#4db6ac', '#f06292'];

function shapeGeometry(shape, marker) {
  const s = shape && shape.size ? shape.size : [0, 0, 0];
  switch (shape && shape.kind) {
    case 'box': return new THREE.BoxGeometry(s[0], s[1], s[2]);
    case 'cylinder': return new THREE.CylinderGeometry(s[0], s[0], s[2], 32).rotateX(Math.PI / 2);  // axis z
    case 'sphere': return new THREE.SphereGeometry(s[0], 32, 16);
    default: return new THREE.SphereGeometry(marker, 16, 8);
  }
}

export class Replay {
  constructor(root, data) {
    this.data = data;
    this.rep = data.replay;
    this.t = this.rep.t;
    const w = root.clientWidth || 600, h = root.clientHeight || 420;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.setSize(w, h);
    root.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color('#ffffff');
    this.camera = new THREE.PerspectiveCamera(40, w / h, 0.05, 1e5);
    this.camera.up.set(0, 0, 1);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);

    const model = data.model;
    const names = Object.keys(this.rep.bodies);
    this.bounds = new THREE.Box3();
    for (const n of names) {
      const f = this.rep.bodies[n];
      for (let i = 0; i < f.length; i += 6) this.bounds.expandByPoint(new THREE.Vector3(f[i], f[i + 1], f[i + 2]));
    }
    const bodies = model && Array.isArray(model.bodies) ? model.bodies : names.map(n => ({ name: n }));
    for (const b of bodies) {
      if (b.fixed && b.pose) this.bounds.expandByPoint(new THREE.Vector3(...b.pose.position));
      if (b.shape && b.shape.size) {
        const r = Math.max(...b.shape.size);
        if (r > 0 && this.rep.bodies[b.name]) {
          const f = this.rep.bodies[b.name];
          this.bounds.expandByPoint(new THREE.Vector3(f[0] + r, f[1] + r, f[2] + r));
          this.bounds.expandByPoint(new THREE.Vector3(f[0] - r, f[1] - r, f[2] - r));
        }
      }
    }
    if (this.bounds.isEmpty()) this.bounds.set(new THREE.Vector3(-1, -1, -1), new THREE.Vector3(1, 1, 1));
    const size = this.bounds.getSize(new THREE.Vector3()).length() || 1;
    const marker = size / 80;

    this.bodies = new Map();
    bodies.forEach((b, i) => {
      const group = new THREE.Group();
      group.name = b.name;
      const geo = shapeGeometry(b.shape, marker);
      const mat = new THREE.MeshStandardMaterial({ color: BODY_COLOURS[i % BODY_COLOURS.length], roughness: 0.7, metalness: 0.1 });
      const mesh = new THREE.Mesh(geo, mat);
      if (b.center) mesh.position.set(...b.center);
      group.add(mesh);
      const edges = new THREE.LineSegments(new THREE.EdgesGeometry(geo, 30), new THREE.LineBasicMaterial({ color: '#37474f' }));
      edges.position.copy(mesh.position);
      group.add(edges);
      group.rotation.order = 'ZYX';  // R = Rz(yaw)·Ry(pitch)·Rx(roll)
      if (b.fixed && b.pose) {
        group.position.set(...b.pose.position);
        group.rotation.set(b.pose.rpy[0], b.pose.rpy[1], b.pose.rpy[2]);
      }
      this.scene.add(group);
      this.bodies.set(b.name, { group, frames: this.rep.bodies[b.name] || null, def: b });
    });

    this.wires = [];
    if (model && Array.isArray(model.wires)) {
      for (const [i, wdef] of model.wires.entries()) {
        const geo = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3()]);
        const line = new THREE.Line(geo, new THREE.LineBasicMaterial({ color: SERIES_COLOURS[i % SERIES_COLOURS.length] }));
        line.name = wdef.name;
        line.frustumCulled = false;
        this.scene.add(line);
        this.wires.push({ def: wdef, line, state: this.rep.wires[wdef.name] });
      }
    }

    const grid = new THREE.GridHelper(Math.pow(10, Math.ceil(Math.log10(size))), 20, '#b0bec5', '#eceff1');
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid);
    this.scene.add(new THREE.AxesHelper(size / 10));

    const centre = this.bounds.getCenter(new THREE.Vector3());
    const dir = new THREE.Vector3(0.9, -1.6, 0.8).normalize();
    this.camera.position.copy(centre).addScaledVector(dir, size * 1.25);
    this.camera.lookAt(centre);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.time = this.t.length ? this.t[0] : 0;
    this.setTime(this.time);
  }

  // Pose arrays of frame interpolation at time t: index k and weight a in [0, 1].
  locate(t) {
    const ts = this.t;
    if (!ts.length) return [0, 0];
    if (t <= ts[0]) return [0, 0];
    if (t >= ts[ts.length - 1]) return [ts.length - 1, 0];
    let lo = 0, hi = ts.length - 1;
    while (hi - lo > 1) { const m = (lo + hi) >> 1; if (ts[m] <= t) lo = m; else hi = m; }
    return [lo, (t - ts[lo]) / (ts[hi] - ts[lo])];
  }

  setTime(t) {
    this.time = t;
    const [k, a] = this.locate(t);
    for (const { group, frames } of this.bodies.values()) {
      if (!frames) continue;
      const i = 6 * k, j = frames.length > i + 6 ? i + 6 : i;
      const q = [0, 1, 2, 3, 4, 5].map(c => frames[i + c] + a * (frames[j + c] - frames[i + c]));
      group.position.set(q[0], q[1], q[2]);
      group.rotation.set(q[3], q[4], q[5]);
      group.updateMatrixWorld(true);
    }
    for (const w of this.wires) {
      const pa = this.worldPoint(w.def.a), pb = this.worldPoint(w.def.b);
      const pos = w.line.geometry.attributes.position;
      pos.setXYZ(0, pa.x, pa.y, pa.z);
      pos.setXYZ(1, pb.x, pb.y, pb.z);
      pos.needsUpdate = true;
      const slack = w.state && w.state.slack[k];
      w.line.material.color.set(slack ? '#e53935' : '#263238');
    }
    this.render();
  }

  worldPoint(end) {
    const p = new THREE.Vector3(...(end.position || [0, 0, 0]));
    const b = this.bodies.get(end.body);
    return b ? p.applyMatrix4(b.group.matrixWorld) : p;
  }

  bodyPosition(name) {
    const b = this.bodies.get(name);
    return b ? b.group.position.toArray() : null;
  }

  render() { this.renderer.render(this.scene, this.camera); }
}

export function wireControls(replay, data, charts = [], cursor = null) {
  // The charts show the replay's time; redrawn at most every 100 ms while playing.
  let lastRedraw = 0;
  const follow = (t, force) => {
    if (!cursor) return;
    cursor.t = t;
    const now = performance.now();
    if (!force && now - lastRedraw < 100) return;
    lastRedraw = now;
    for (const c of charts) c.redraw(false, false);
  };
  const slider = document.getElementById('slider'), play = document.getElementById('play');
  const label = document.getElementById('time'), speed = document.getElementById('speed');
  const t0 = data.t0, t1 = data.t1, span = Math.max(t1 - t0, 1e-9);
  const show = (t) => { label.textContent = `t = ${seconds(t)}`; };
  slider.addEventListener('input', () => {
    const t = t0 + span * (Number(slider.value) / Number(slider.max));
    replay.setTime(t);
    show(t);
    follow(t, true);
  });
  let playing = false, last = 0;
  const step = (now) => {
    if (!playing) return;
    const dt = (now - last) / 1000;
    last = now;
    const s = speed.value;
    const rate = s.startsWith('x') ? Number(s.slice(1)) : span / Number(s);
    let t = replay.time + dt * rate;
    if (t >= t1) { t = t1; playing = false; play.innerHTML = '&#9654; play'; }
    replay.setTime(t);
    slider.value = String(Math.round(Number(slider.max) * (t - t0) / span));
    show(t);
    follow(t, !playing);
    if (playing) requestAnimationFrame(step);
  };
  play.addEventListener('click', () => {
    playing = !playing;
    play.innerHTML = playing ? '&#10074;&#10074; pause' : '&#9654; play';
    if (playing) {
      if (replay.time >= t1) replay.setTime(t0);
      last = performance.now();
      requestAnimationFrame(step);
    }
  });
  show(replay.time);
}
