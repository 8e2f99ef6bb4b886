// The replay player: decodes the data blob, builds the terrain and the robots from the exported
// model's geoms, and plays the recorded body poses (interpolated between control steps).
// World frame as in MuJoCo: x forward, y left, z up [m].
'use strict';
THREE.Object3D.DEFAULT_UP.set(0, 0, 1);
const D = JSON.parse(document.getElementById('replay-data').textContent);
const TRAIL_COLOURS = ['#e07020', '#8040c0', '#20a060', '#d03050'];

function bytes(s) {
  const bin = atob(s);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}
const f32 = (s) => { const b = bytes(s); return new Float32Array(b.buffer, 0, b.length / 4); };
const u16 = (s) => { const b = bytes(s); return new Uint16Array(b.buffer, 0, b.length / 2); };

const view = document.getElementById('view');
const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
renderer.setScissorTest(true);
view.appendChild(renderer.domElement);
const scene = new THREE.Scene();
scene.background = new THREE.Color(0xe6e6e2);
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8070, 2.2));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-1.5, -2.5, 5);
scene.add(sun);

// Terrain: a vertex per height sample, two triangles per cell, coloured by height with 0.5-m grid lines.
function terrainMesh(T) {
  const q = u16(T.heights);
  const n = T.rows * T.cols;
  const pos = new Float32Array(n * 3);
  const col = new Float32Array(n * 3);
  const lo = [0.42, 0.34, 0.26], mid = [0.74, 0.69, 0.56], hi = [0.62, 0.72, 0.52];
  const span = Math.max(65535 * T.zscale, 1e-6);
  for (let r = 0; r < T.rows; r++) {
    for (let c = 0; c < T.cols; c++) {
      const i = r * T.cols + c;
      const x = T.x0 + c * T.dx, y = T.y0 + r * T.dy, z = T.z0 + q[i] * T.zscale;
      pos.set([x, y, z], 3 * i);
      const a = (z - T.z0) / span;
      const [p, w] = a < 0.5 ? [[lo, mid], a * 2] : [[mid, hi], a * 2 - 1];
      const grid = Math.abs(x - Math.round(x * 2) / 2) < T.dx * 0.5 || Math.abs(y - Math.round(y * 2) / 2) < T.dy * 0.5;
      const k = grid ? 0.9 : 1.0;
      for (let j = 0; j < 3; j++) col[3 * i + j] = k * (p[0][j] + w * (p[1][j] - p[0][j]));
    }
  }
  const idx = new Uint32Array((T.rows - 1) * (T.cols - 1) * 6);
  let k = 0;
  for (let r = 0; r + 1 < T.rows; r++) {
    for (let c = 0; c + 1 < T.cols; c++) {
      const a = r * T.cols + c, b = a + 1, d = a + T.cols, e = d + 1;
      idx.set([a, b, e, a, e, d], k);
      k += 6;
    }
  }
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  g.setAttribute('color', new THREE.BufferAttribute(col, 3));
  g.setIndex(new THREE.BufferAttribute(idx, 1));
  g.computeVertexNormals();
  return new THREE.Mesh(g, new THREE.MeshLambertMaterial({ vertexColors: true }));
}

// One geom's shape in its own frame (MuJoCo capsules and cylinders lie along local z).
function geomShape(g) {
  const s = g.size;
  switch (g.kind) {
    case 'box': return new THREE.BoxGeometry(2 * s[0], 2 * s[1], 2 * s[2]);
    case 'sphere': return new THREE.SphereGeometry(s[0], 16, 12);
    case 'ellipsoid': return new THREE.SphereGeometry(1, 16, 12).scale(s[0], s[1], s[2]);
    case 'capsule': return new THREE.CapsuleGeometry(s[0], 2 * s[1], 6, 14).rotateX(Math.PI / 2);
    case 'cylinder': return new THREE.CylinderGeometry(s[0], s[0], 2 * s[1], 16).rotateX(Math.PI / 2);
  }
  throw new Error('unknown geom kind ' + g.kind);
}

function makeRobot(run, k) {
  const bodies = D.model.bodies.map(() => new THREE.Group());
  const feet = [];
  for (const g of D.model.geoms) {
    const colour = new THREE.Color().setRGB(g.rgba[0], g.rgba[1], g.rgba[2], THREE.SRGBColorSpace);
    const m = new THREE.Mesh(geomShape(g), new THREE.MeshLambertMaterial({ color: colour }));
    m.position.set(g.pos[0], g.pos[1], g.pos[2]);
    m.quaternion.set(g.quat[1], g.quat[2], g.quat[3], g.quat[0]);
    bodies[g.body].add(m);
    if (g.foot !== null) feet[g.foot] = { mesh: m, radius: g.size[0] };
  }
  const root = new THREE.Group();
  bodies.forEach((b) => root.add(b));
  scene.add(root);
  const trailColour = TRAIL_COLOURS[k % TRAIL_COLOURS.length];
  const marks = feet.map(() => {
    const disc = new THREE.Mesh(new THREE.CircleGeometry(0.018, 20),
      new THREE.MeshBasicMaterial({ color: 0xff8c00, transparent: true, opacity: 0.9, depthWrite: false }));
    scene.add(disc);
    return disc;
  });
  const t = f32(run.t), poses = f32(run.poses);
  const nb = D.model.bodies.length;
  const path = new Float32Array(run.frames * 3);
  for (let f = 0; f < run.frames; f++) path.set(poses.subarray(f * nb * 7, f * nb * 7 + 3), 3 * f);
  const trailGeom = new THREE.BufferGeometry();
  trailGeom.setAttribute('position', new THREE.BufferAttribute(path, 3));
  const trail = new THREE.Line(trailGeom, new THREE.LineBasicMaterial({ color: trailColour }));
  scene.add(trail);
  const label = document.createElement('div');
  label.className = 'label';
  label.style.background = trailColour;
  label.textContent = run.name;
  view.appendChild(label);
  return {
    run, root, bodies, feet, marks, trail, label, t, poses, nb,
    contacts: bytes(run.contacts), traceT: f32(run.trace_t),
    speed: f32(run.speed), roll: f32(run.roll), pitch: f32(run.pitch),
  };
}

// Index i and weight a with t[i] <= tau <= t[i+1] (clamped to the ends).
function locate(t, tau) {
  if (tau <= t[0]) return [0, 0];
  const n = t.length;
  if (tau >= t[n - 1]) return [n - 1, 0];
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) { const m = (lo + hi) >> 1; if (t[m] <= tau) lo = m; else hi = m; }
  return [lo, (tau - t[lo]) / (t[hi] - t[lo])];
}

const qa = new THREE.Quaternion(), qb = new THREE.Quaternion(), tmp = new THREE.Vector3();
function poseRobot(R, tau) {
  const [i, a] = locate(R.t, tau);
  const j = Math.min(i + 1, R.t.length - 1);
  for (let b = 0; b < R.nb; b++) {
    const p = R.poses, u = (i * R.nb + b) * 7, v = (j * R.nb + b) * 7;
    R.bodies[b].position.set(p[u] + a * (p[v] - p[u]), p[u + 1] + a * (p[v + 1] - p[u + 1]), p[u + 2] + a * (p[v + 2] - p[u + 2]));
    qa.set(p[u + 4], p[u + 5], p[u + 6], p[u + 3]);
    qb.set(p[v + 4], p[v + 5], p[v + 6], p[v + 3]);
    R.bodies[b].quaternion.slerpQuaternions(qa, qb, a);
  }
  R.root.updateMatrixWorld(true);
  const mask = R.contacts[a < 0.5 ? i : j];
  R.feet.forEach((f, k) => {
    f.mesh.getWorldPosition(tmp);
    R.marks[k].position.set(tmp.x, tmp.y, tmp.z - f.radius + 0.002);
    R.marks[k].visible = R.root.visible && ((mask >> k) & 1) === 1;
  });
  R.trail.geometry.setDrawRange(0, Math.max(2, (a > 0 ? j : i) + 1));
}

function traceValue(R, arr, tau) {
  const [i, a] = locate(R.traceT, tau);
  const j = Math.min(i + 1, arr.length - 1);
  return arr[i] + a * (arr[j] - arr[i]);
}

const terrains = D.terrains.map((T) => { const m = terrainMesh(T); scene.add(m); return m; });
const robots = D.runs.map(makeRobot);
const viewports = D.layout === 'side' ? robots.map((r) => [r]) : [robots];
const cameras = viewports.map((group) => {
  const hud = document.createElement('div');
  hud.className = 'hud';
  view.appendChild(hud);
  return { cam: new THREE.PerspectiveCamera(45, 1, 0.02, 60), group, hud, target: new THREE.Vector3(), az: -2.2, el: 0.45, dist: 1.3 };
});

const ui = {
  play: document.getElementById('play'), slider: document.getElementById('slider'), time: document.getElementById('time'),
  speed: document.getElementById('speed'), camera: document.getElementById('camera'),
};
const state = { tau: 0, playing: true, renders: 0, followInit: false };
ui.slider.max = String(D.duration);

function centre(group, out) {
  out.set(0, 0, 0);
  for (const R of group) { R.bodies[0].getWorldPosition(tmp); out.add(tmp); }
  return out.multiplyScalar(1 / group.length);
}

function hudText(group, tau) {
  const lines = [`t = ${tau.toFixed(2)} s / ${D.duration.toFixed(2)} s`];
  for (const R of group) {
    const deg = 180 / Math.PI;
    const end = R.t[R.t.length - 1];
    const tail = R.run.fell && tau >= end ? '  (fell)' : '';
    lines.push(`${R.run.name}: speed ${traceValue(R, R.speed, tau).toFixed(2)} m/s  roll ${(traceValue(R, R.roll, tau) * deg).toFixed(1)}°` +
      `  pitch ${(traceValue(R, R.pitch, tau) * deg).toFixed(1)}°${tail}`);
  }
  return lines.join('\n');
}

function layoutView(k) {
  const w = view.clientWidth / viewports.length, h = view.clientHeight;
  return { x: Math.round(k * w), w: Math.round(w), h };
}

function render() {
  const follow = ui.camera.value === 'follow';
  robots.forEach((R) => poseRobot(R, state.tau));
  cameras.forEach((C, k) => {
    const vp = layoutView(k);
    const c = centre(C.group, new THREE.Vector3());
    if (follow || !state.followInit) C.target.lerp(c, state.playing && state.followInit ? 0.2 : 1);
    const ce = Math.cos(C.el);
    C.cam.position.set(C.target.x + C.dist * ce * Math.cos(C.az), C.target.y + C.dist * ce * Math.sin(C.az), C.target.z + C.dist * Math.sin(C.el));
    C.cam.lookAt(C.target);
    C.cam.aspect = vp.w / Math.max(vp.h, 1);
    C.cam.updateProjectionMatrix();
    terrains.forEach((m, i) => { m.visible = C.group.some((R) => R.run.terrain === i); });
    robots.forEach((R) => {
      const on = C.group.includes(R);
      R.root.visible = on; R.trail.visible = on;
      R.marks.forEach((m) => { m.visible = m.visible && on; });
    });
    robots.forEach((R) => poseRobot(R, state.tau));
    renderer.setViewport(vp.x, 0, vp.w, vp.h);
    renderer.setScissor(vp.x, 0, vp.w, vp.h);
    renderer.render(scene, C.cam);
    C.hud.style.left = `${vp.x + 8}px`;
    C.hud.style.top = '8px';
    C.hud.textContent = hudText(C.group, state.tau);
    for (const R of C.group) {
      R.bodies[0].getWorldPosition(tmp);
      tmp.z += 0.12;
      tmp.project(C.cam);
      R.label.style.left = `${vp.x + (tmp.x + 1) / 2 * vp.w}px`;
      R.label.style.top = `${(1 - tmp.y) / 2 * vp.h}px`;
    }
  });
  state.followInit = true;
  state.renders += 1;
}

function resize() {
  renderer.setSize(view.clientWidth, view.clientHeight);
}

function setTime(t) {
  state.tau = Math.min(Math.max(t, 0), D.duration);
  ui.slider.value = String(state.tau);
  ui.time.textContent = `${state.tau.toFixed(2)} s`;
}

function setPlaying(p) {
  state.playing = p;
  ui.play.textContent = p ? '❚❚' : '▶';
}

let last = null;
function frame(now) {
  if (last !== null && state.playing) {
    setTime(state.tau + (now - last) / 1000 * Number(ui.speed.value));
    if (state.tau >= D.duration) setPlaying(false);
  }
  last = now;
  render();
  requestAnimationFrame(frame);
}

function fromHash() {
  const m = /(?:^#|&)t=([0-9]*\.?[0-9]+)/.exec(location.hash);
  if (!m) return false;
  setTime(Number(m[1]));
  setPlaying(false);
  return true;
}

ui.play.addEventListener('click', () => {
  if (!state.playing && state.tau >= D.duration) setTime(0);
  setPlaying(!state.playing);
});
ui.slider.addEventListener('input', () => { setTime(Number(ui.slider.value)); setPlaying(false); });
window.addEventListener('hashchange', fromHash);
window.addEventListener('resize', resize);
window.addEventListener('keydown', (e) => {
  const speeds = [...ui.speed.options].map((o) => o.value);
  const s = speeds.indexOf(ui.speed.value);
  if (e.key === ' ') { ui.play.click(); }
  else if (e.key === 'ArrowRight') { setPlaying(false); setTime(state.tau + (e.shiftKey ? 1 : D.dt)); }
  else if (e.key === 'ArrowLeft') { setPlaying(false); setTime(state.tau - (e.shiftKey ? 1 : D.dt)); }
  else if (e.key === 'ArrowUp') { ui.speed.value = speeds[Math.min(s + 1, speeds.length - 1)]; }
  else if (e.key === 'ArrowDown') { ui.speed.value = speeds[Math.max(s - 1, 0)]; }
  else if (e.key === 'c') { ui.camera.value = ui.camera.value === 'follow' ? 'orbit' : 'follow'; }
  else if (e.key === 'Home') { setTime(0); }
  else return;
  e.preventDefault();
});

// Orbit: drag rotates, shift-drag (or right-drag) pans the target, wheel zooms.
let drag = null;
renderer.domElement.addEventListener('contextmenu', (e) => e.preventDefault());
renderer.domElement.addEventListener('pointerdown', (e) => { drag = { x: e.clientX, y: e.clientY, pan: e.shiftKey || e.button === 2 }; });
window.addEventListener('pointerup', () => { drag = null; });
window.addEventListener('pointermove', (e) => {
  if (!drag) return;
  const dx = e.clientX - drag.x, dy = e.clientY - drag.y;
  drag.x = e.clientX; drag.y = e.clientY;
  for (const C of cameras) {
    if (drag.pan) {
      ui.camera.value = 'orbit';
      const s = C.dist * 0.002;
      C.target.x += s * (dx * Math.sin(C.az) + dy * Math.cos(C.az));
      C.target.y += s * (-dx * Math.cos(C.az) + dy * Math.sin(C.az));
    } else {
      C.az -= dx * 0.008;
      C.el = Math.min(1.5, Math.max(0.05, C.el + dy * 0.006));
    }
  }
});
renderer.domElement.addEventListener('wheel', (e) => {
  e.preventDefault();
  for (const C of cameras) C.dist = Math.min(20, Math.max(0.25, C.dist * Math.exp(e.deltaY * 0.001)));
}, { passive: false });

// For tests and links: seek, read the state, and where each shown robot lies on screen [CSS px].
window.hexapodReplay = {
  duration: D.duration,
  runs: D.runs.map((r) => r.name),
  colours: [...new Set(D.model.geoms.map((g) => g.rgba.slice(0, 3).map((v) => Math.round(v * 255)).join(',')))].map((s) => s.split(',').map(Number)),
  get time() { return state.tau; },
  get playing() { return state.playing; },
  get renders() { return state.renders; },
  seek(t) { setPlaying(false); setTime(t); },
  robotBoxes() {
    const out = [];
    cameras.forEach((C, k) => {
      const vp = layoutView(k);
      for (const R of C.group) {
        const box = new THREE.Box3().setFromObject(R.root);
        let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
        for (let m = 0; m < 8; m++) {
          tmp.set(m & 1 ? box.max.x : box.min.x, m & 2 ? box.max.y : box.min.y, m & 4 ? box.max.z : box.min.z).project(C.cam);
          const px = vp.x + (tmp.x + 1) / 2 * vp.w, py = (1 - tmp.y) / 2 * vp.h;
          x0 = Math.min(x0, px); x1 = Math.max(x1, px); y0 = Math.min(y0, py); y1 = Math.max(y1, py);
        }
        out.push({ run: R.run.name, x0, y0, x1, y1 });
      }
    });
    return out;
  },
};

resize();
if (!fromHash()) setPlaying(true);
requestAnimationFrame(frame);
