// web/viewer/src/viewer.js: the page of `orient animate --html` (three.js, bundled into one HTML
// file by ../build.mjs). It reads the scene data that the CLI put in <script id="orient-scene-data">
// (format "orient-viewer 1", src/cli/html_viewer.cpp) and shows:
//   1. the scene: the path, the object with its body axes moving along it, play/pause, a time
//      slider, playback speed, orbit; readouts of time, position, quaternion and |ω|;
//   2. LERP, SLERP and SQUAD through the same keys, side by side, with their angular speeds;
//   3. the lecture's Euler example: halfway between (0, 0, 0) and (0, 180, 0) by Euler angles, by
//      the alias (180, 0, 180), and by quaternion slerp.
// Every number is computed by orient in C++; this script only displays them (between two samples
// it interpolates position linearly and rotation by slerp, for smooth playback).
//
// Axes: the data are in orient's world coordinates (right-handed; the scene says which axis is up,
// output.up_axis). three.js draws y up. Each view puts the scene's objects in a group that maps
// scene coordinates to three.js ones: the identity for a y-up scene, a rotation by −90° about x
// for a z-up scene ((x, y, z) ↦ (x, z, −y): a proper rotation, nothing mirrored). Positions and
// quaternions are used inside that group exactly as orient wrote them.
//
// Test hook: window.orientViewer (see the end of this file).
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/examples/jsm/renderers/CSS2DRenderer.js';

const hook = { ready: false, errors: [] };
window.orientViewer = hook;
window.addEventListener('error', (e) => hook.errors.push(String(e.message || e)));
window.addEventListener('unhandledrejection', (e) => hook.errors.push(String(e.reason)));

const $ = (id) => document.getElementById(id);
const AXIS_COLORS = [0xd62728, 0x2ca02c, 0x1f77b4]; // body x, y, z
const DEG = 180 / Math.PI;

function fatal(message) {
  const p = $('fatal');
  p.hidden = false;
  p.textContent = message;
  hook.errors.push(message);
}

function fmt(x, digits = 3) {
  if (!Number.isFinite(x)) return String(x);
  const s = x.toFixed(digits);
  return s === '-' + (0).toFixed(digits) ? (0).toFixed(digits) : s;
}

// --- data -----------------------------------------------------------------------------------------

const vec = (a, i) => new THREE.Vector3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
const quat = (a, i) => new THREE.Quaternion(a[4 * i], a[4 * i + 1], a[4 * i + 2], a[4 * i + 3]);

/// The index i with times[i] ≤ t < times[i + 1] (clamped), and the fraction within.
function locate(times, t) {
  const n = times.length;
  if (n < 2 || t <= times[0]) return { i: 0, f: 0 };
  if (t >= times[n - 1]) return { i: n - 2, f: 1 };
  let lo = 0;
  let hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid;
  }
  const h = times[lo + 1] - times[lo];
  return { i: lo, f: h > 0 ? (t - times[lo]) / h : 0 };
}

/// Rotation between samples i and i + 1 of a flat x y z w list: slerp (three.js's, which takes
/// the shorter way; orient's samples have continuous signs).
function quatBetween(list, i, f) {
  const a = quat(list, i);
  if (f === 0 || list.length < 4 * (i + 2)) return a;
  return a.slerp(quat(list, i + 1), f);
}

function numberBetween(list, i, f) {
  return i + 1 < list.length ? list[i] + (list[i + 1] - list[i]) * f : list[i];
}

// --- drawing helpers --------------------------------------------------------------------------------

/// A group mapping the scene's world coordinates to three.js's (see the file comment).
function sceneFrame(upAxis) {
  const g = new THREE.Group();
  if (upAxis === 'z') g.rotation.x = -Math.PI / 2;
  return g;
}

/// A solid arrow from the origin along unit `dir`: cylinder and cone.
function arrow(dir, length, radius, color) {
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.5 });
  const head = Math.min(length * 0.3, radius * 6);
  const shaft = new THREE.Mesh(new THREE.CylinderGeometry(radius, radius, length - head, 12), material);
  shaft.position.y = (length - head) / 2;
  const cone = new THREE.Mesh(new THREE.ConeGeometry(radius * 2.4, head, 16), material);
  cone.position.y = length - head / 2;
  const g = new THREE.Group();
  g.add(shaft, cone);
  g.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0), dir.clone().normalize());
  return g;
}

/// The moving object: a grey box (body x longest, then z, then y) with its body axes x, y, z as
/// red, green, blue arrows.
function makeBody(size) {
  const g = new THREE.Group();
  const box = new THREE.Mesh(new THREE.BoxGeometry(size * 0.9, size * 0.32, size * 0.55),
    new THREE.MeshStandardMaterial({ color: 0x9aa0aa, roughness: 0.55, metalness: 0.1 }));
  g.add(box);
  const axes = [new THREE.Vector3(1, 0, 0), new THREE.Vector3(0, 1, 0), new THREE.Vector3(0, 0, 1)];
  axes.forEach((d, k) => g.add(arrow(d, size * 1.25, size * 0.045, AXIS_COLORS[k])));
  return g;
}

/// Thin lines of three axes at a pose (for the poses at evenly spaced times).
function ghostTriad(position, rotation, length) {
  const points = [];
  const colors = [];
  for (let k = 0; k < 3; ++k) {
    const d = new THREE.Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0);
    d.applyQuaternion(rotation).multiplyScalar(length);
    points.push(position.x, position.y, position.z, position.x + d.x, position.y + d.y, position.z + d.z);
    const c = new THREE.Color(AXIS_COLORS[k]);
    colors.push(c.r, c.g, c.b, c.r, c.g, c.b);
  }
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.Float32BufferAttribute(points, 3));
  geometry.setAttribute('color', new THREE.Float32BufferAttribute(colors, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, opacity: 0.6 }));
}

/// World axes x, y, z of the scene (thin lines with letters), at the origin of `frame`.
function worldAxes(length, labelled) {
  const g = new THREE.Group();
  for (let k = 0; k < 3; ++k) {
    const d = new THREE.Vector3(k === 0 ? 1 : 0, k === 1 ? 1 : 0, k === 2 ? 1 : 0).multiplyScalar(length);
    const geometry = new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), d]);
    g.add(new THREE.Line(geometry, new THREE.LineBasicMaterial({ color: AXIS_COLORS[k], transparent: true, opacity: 0.7 })));
    if (labelled) {
      const div = document.createElement('div');
      div.className = 'axis-label ' + 'xyz'[k];
      div.textContent = 'world ' + 'xyz'[k];
      const label = new CSS2DObject(div);
      label.position.copy(d.clone().multiplyScalar(1.08));
      g.add(label);
    }
  }
  return g;
}

function textLabel(text) {
  const div = document.createElement('div');
  div.className = 'label';
  div.textContent = text;
  const label = new CSS2DObject(div);
  label.center.set(0.5, 1);
  return { label, div };
}

/// One 3D view in a container: renderer, HTML labels, camera, orbit controls, lights.
class View {
  constructor(container, fov = 40) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, 2));
    container.appendChild(this.renderer.domElement);
    this.labels = new CSS2DRenderer();
    Object.assign(this.labels.domElement.style, { position: 'absolute', left: '0', top: '0', pointerEvents: 'none' });
    container.appendChild(this.labels.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xffffff);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x888888, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(3, 5, 4);
    this.scene.add(sun);
    this.camera = new THREE.PerspectiveCamera(fov, 1, 0.01, 1000);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => { this.dirty = true; });
    this.dirty = true;
    this.resize();
  }

  /// Camera looking at `center` from direction `dir` (three.js coordinates) at `distance`.
  frame(center, dir, distance) {
    this.camera.near = distance / 200;
    this.camera.far = distance * 200;
    this.camera.position.copy(center).addScaledVector(dir.clone().normalize(), distance);
    this.controls.target.copy(center);
    this.camera.updateProjectionMatrix();
    this.controls.update();
    this.dirty = true;
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h);
    this.labels.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }

  render() {
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
    this.dirty = false;
  }
}

// --- the page -----------------------------------------------------------------------------------

// Three objects in a row in `view`, one per item of `items` (each gets .body, the object, and .div,
// its label's element), each in the scene's world frame with `up` up the screen.
function placeSideBySide(view, items, up, spacing) {
  items.forEach((m, k) => {
    const holder = new THREE.Group();
    holder.position.x = (k - 1) * spacing;
    const frame = sceneFrame(up);
    m.body = makeBody(1);
    frame.add(m.body, worldAxes(0.9, false));
    holder.add(frame);
    const { label, div } = textLabel(m.name);
    label.position.set(0, -1.05, 0);
    holder.add(label);
    m.div = div;
    view.scene.add(holder);
  });
  view.frame(new THREE.Vector3(0, -0.15, 0), new THREE.Vector3(0, 0.32, 1), 13.5);
}

function main() {
  const element = $('orient-scene-data');
  let data;
  try {
    data = JSON.parse(element.textContent);
  } catch (e) {
    fatal('The scene data in this page is not valid JSON: ' + e.message);
    return;
  }
  if (!data || data.format !== 'orient-viewer 1') {
    fatal('This page holds no scene data of format "orient-viewer 1" (write it with orient animate SCENE.json --html FILE).');
    return;
  }
  const up = data.up_axis === 'z' ? 'z' : 'y';
  const samples = data.samples;
  const times = samples.time;
  const period = data.period;
  document.title = 'orient animate: ' + data.name;
  $('title').textContent = 'Scene "' + data.name + '"';
  $('subtitle').textContent = times.length + ' samples over ' + fmt(period, 3) + ' s (the samples of --out: ' +
    fmt(data.fps, 6).replace(/\.?0+$/, '') + ' per second), play mode ' + data.play + ', orientation ' + data.orientation_mode + '.';
  $('axes-note').textContent = up === 'z'
    ? 'Axes: the scene\'s world x, y, z (orient: right-handed), shown with +z up (the scene\'s output.up_axis is "z"). ' +
      'three.js draws +y up, so the page shows the scene\'s point (x, y, z) at three.js (x, z, −y): a rotation by −90° about x, nothing mirrored. ' +
      'The grid is the plane z = lowest point of the path.'
    : 'Axes: the scene\'s world x, y, z (orient: right-handed), shown with +y up (the scene\'s output.up_axis is "y", the same as three.js), ' +
      'so coordinates are drawn as they are. The grid is the plane y = lowest point of the path.';

  const views = [];

  // 1. The scene.
  const mainView = new View($('main-view'));
  views.push(mainView);
  const world = sceneFrame(up);
  mainView.scene.add(world);
  const curve = data.path.curve;
  const curvePoints = [];
  for (let i = 0; i < curve.length / 3; ++i) curvePoints.push(vec(curve, i));
  const bounds = new THREE.Box3().setFromPoints(curvePoints);
  const span = Math.max(bounds.getSize(new THREE.Vector3()).length(), 1e-9);
  const bodySize = span * 0.07;
  const tube = new THREE.CurvePath();
  for (let i = 0; i + 1 < curvePoints.length; ++i)
    if (curvePoints[i].distanceToSquared(curvePoints[i + 1]) > 0) tube.add(new THREE.LineCurve3(curvePoints[i], curvePoints[i + 1]));
  if (tube.curves.length > 0)
    world.add(new THREE.Mesh(new THREE.TubeGeometry(tube, Math.min(4000, tube.curves.length * 2), span * 0.004, 6, false),
      new THREE.MeshStandardMaterial({ color: 0x666666, roughness: 0.8 })));
  const pointMaterial = new THREE.MeshStandardMaterial({ color: 0x333333 });
  const pointGeometry = new THREE.SphereGeometry(span * 0.008, 12, 8);
  for (let i = 0; i < data.path.points.length / 3; ++i) {
    const m = new THREE.Mesh(pointGeometry, pointMaterial);
    m.position.copy(vec(data.path.points, i));
    world.add(m);
  }
  for (let g = 0; g < 12 && times.length > 1; ++g) {
    const i = Math.round(g * (times.length - 1) / 11);
    world.add(ghostTriad(vec(samples.position, i), quat(samples.quaternion_xyzw, i), bodySize * 0.8));
  }
  world.add(worldAxes(span * 0.18, true));
  const body = makeBody(bodySize);
  world.add(body);
  world.updateMatrixWorld(true);
  const threeBounds = new THREE.Box3();
  for (const p of curvePoints) threeBounds.expandByPoint(p.clone().applyMatrix4(world.matrixWorld));
  threeBounds.expandByPoint(new THREE.Vector3()); // the world axes at the origin
  const center = threeBounds.getCenter(new THREE.Vector3());
  const extent = threeBounds.getSize(new THREE.Vector3());
  const gridSize = Math.max(extent.x, extent.z, span * 0.3) * 1.3;
  const grid = new THREE.GridHelper(gridSize, 12, 0xbbbbbb, 0xe2e2e2);
  grid.position.set(center.x, threeBounds.min.y - bodySize * 0.8, center.z);
  mainView.scene.add(grid);
  mainView.frame(center, new THREE.Vector3(0.9, 0.75, 1.3), Math.max(extent.length(), span) * 1.25);

  const state = { t: 0, playing: false, speed: 1, compareT: 0, comparePlaying: false, eulerU: 0.5, eulerPlaying: false };
  const slider = $('time');
  slider.max = String(period);
  const compare = data.comparison;
  const keyTimes = compare.key_times;
  const t0 = keyTimes[0];
  const t1 = keyTimes[keyTimes.length - 1];
  state.compareT = t0;

  function showMain() {
    const { i, f } = locate(times, state.t);
    const p = vec(samples.position, i);
    if (f > 0 && i + 1 < times.length) p.lerp(vec(samples.position, i + 1), f);
    const q = quatBetween(samples.quaternion_xyzw, i, f);
    body.position.copy(p);
    body.quaternion.copy(q);
    const omega = numberBetween(samples.angular_speed, i, f);
    slider.value = String(state.t);
    $('time-readout').textContent = 't = ' + fmt(state.t, 3) + ' / ' + fmt(period, 3) + ' s';
    $('position-readout').textContent = '(' + [p.x, p.y, p.z].map((x) => fmt(x, 3)).join(', ') + ')';
    $('quat-readout').textContent = [q.x, q.y, q.z, q.w].map((x) => fmt(x, 4)).join(' ');
    $('omega-readout').textContent = fmt(omega, 3) + ' rad/s (' + fmt(omega * DEG, 1) + '°/s)';
    mainView.dirty = true;
  }

  // 2. LERP, SLERP, SQUAD.
  // A narrow field of view, so the three objects side by side are seen nearly alike.
  const compareView = new View($('compare-view'), 16);
  views.push(compareView);
  const methods = [
    { name: 'LERP', list: compare.lerp_xyzw, speed: compare.lerp_speed, color: '#d62728' },
    { name: 'SLERP', list: compare.slerp_xyzw, speed: compare.slerp_speed, color: '#2ca02c' },
    { name: 'SQUAD', list: compare.squad_xyzw, speed: compare.squad_speed, color: '#1f77b4' },
  ];
  const spacing = 4.2;
  placeSideBySide(compareView, methods, up, spacing);
  const compareSlider = $('compare-time');
  compareSlider.min = String(t0);
  compareSlider.max = String(t1);
  const speedPlot = document.createElement('canvas');
  speedPlot.id = 'speed-plot';
  speedPlot.height = 120;
  speedPlot.style.cssText = 'width:100%;height:120px;display:block;background:#fff;border:1px solid #ccc;border-radius:4px;margin-top:6px';
  $('compare-section').insertBefore(speedPlot, $('compare-note'));

  function drawSpeedPlot() {
    const w = speedPlot.clientWidth || 800;
    if (speedPlot.width !== w) speedPlot.width = w;
    const c = speedPlot.getContext('2d');
    const h = speedPlot.height;
    c.clearRect(0, 0, w, h);
    const left = 60;
    const right = w - 10;
    const top = 10;
    const bottom = h - 22;
    let top_speed = 0;
    for (const m of methods) for (const s of m.speed) top_speed = Math.max(top_speed, s);
    top_speed = top_speed > 0 ? top_speed * 1.1 : 1;
    const x = (t) => left + (right - left) * (t1 > t0 ? (t - t0) / (t1 - t0) : 0);
    const y = (s) => bottom - (bottom - top) * (s / top_speed);
    c.strokeStyle = '#999';
    c.lineWidth = 1;
    c.strokeRect(left, top, right - left, bottom - top);
    c.fillStyle = '#444';
    c.font = '12px system-ui, sans-serif';
    c.fillText('|ω| rad/s', 4, top + 10);
    c.fillText(fmt(top_speed, 2), 4, top + 26);
    c.fillText('0', 40, bottom);
    for (const kt of keyTimes) {
      c.strokeStyle = '#ddd';
      c.beginPath();
      c.moveTo(x(kt), top);
      c.lineTo(x(kt), bottom);
      c.stroke();
      c.fillText('key', x(kt) - 9, h - 6);
    }
    for (const m of methods) {
      c.strokeStyle = m.color;
      c.lineWidth = 2;
      c.beginPath();
      compare.time.forEach((t, i) => (i ? c.lineTo(x(t), y(m.speed[i])) : c.moveTo(x(t), y(m.speed[i]))));
      c.stroke();
    }
    c.strokeStyle = '#000';
    c.lineWidth = 1;
    c.beginPath();
    c.moveTo(x(state.compareT), top);
    c.lineTo(x(state.compareT), bottom);
    c.stroke();
    let lx = right - 200;
    for (const m of methods) {
      c.fillStyle = m.color;
      c.fillRect(lx, top + 6, 14, 4);
      c.fillStyle = '#222';
      c.fillText(m.name, lx + 18, top + 12);
      lx += 66;
    }
  }

  function showCompare() {
    const { i, f } = locate(compare.time, state.compareT);
    methods.forEach((m, k) => {
      const q = quatBetween(m.list, i, f);
      const n = q.length();
      m.body.quaternion.copy(q).normalize();
      const omega = numberBetween(m.speed, i, f);
      let text = m.name + '\n|ω| = ' + fmt(omega, 3) + ' rad/s';
      if (k === 0) text = 'LERP (drawn normalised)\nraw |q| = ' + fmt(numberBetween(compare.lerp_norm, i, f) || n, 3) + ', |ω| = ' + fmt(omega, 3) + ' rad/s';
      m.div.textContent = text;
    });
    compareSlider.value = String(state.compareT);
    $('compare-readout').textContent = 't = ' + fmt(state.compareT, 3) + ' (keys at ' + keyTimes.map((t) => fmt(t, 3).replace(/\.?0+$/, '')).join(', ') + ')';
    compareView.dirty = true;
    drawSpeedPlot();
  }
  $('compare-note').textContent = (compare.source === 'scene'
    ? 'The scene\'s ' + keyTimes.length + ' orientation keys, each put in the hemisphere of the one before. '
    : 'The scene\'s orientation is ' + data.orientation_mode + ' (no keys to compare), so these are ' + keyTimes.length +
      ' default keys: identity, 90° about y, 120° about (1, 1, 1), 180° about y. ') +
    'LERP is the lecture\'s raw (1 − u) q_i + u q_i+1, not a unit quaternion between keys: it is drawn normalised (as a renderer would), its raw norm shown; ' +
    'its speed peaks mid-interval. SLERP turns at constant speed on each interval, with jumps at the keys; SQUAD (time-corrected control points) is smooth through them. ' +
    'Each object turns in the scene\'s world axes (thin lines).';

  // 3. The lecture's Euler example.
  const euler = data.euler_example;
  const eulerView = new View($('euler-view'), 16);
  views.push(eulerView);
  const cases = [
    { name: 'Euler XYZ (0, 0, 0) → (0, 180, 0)', list: euler.euler_direct_xyzw, angles: (u) => [0, 180 * u, 0] },
    { name: 'Euler XYZ (0, 0, 0) → (180, 0, 180)', list: euler.euler_alias_xyzw, angles: (u) => [180 * u, 0, 180 * u] },
    { name: 'quaternion slerp (either triple)', list: euler.slerp_xyzw, angles: null },
  ];
  placeSideBySide(eulerView, cases, up, spacing);
  $('euler-note').textContent =
    '(0, 180, 0) and (180, 0, 180) are the same orientation (intrinsic XYZ, degrees; the two differ by ' +
    (euler.end_difference_rad * DEG < 1e-6 ? (euler.end_difference_rad * DEG).toExponential(1) : fmt(euler.end_difference_rad * DEG, 6)) + '°, rounding; true in every Tait–Bryan sequence). Interpolating the angles from (0, 0, 0) to each gives at u = 0.5 ' +
    '(0, 90, 0) and (90, 0, 90): orientations ' + fmt(euler.halfway_difference_rad * DEG, 1) +
    '° apart. Quaternion slerp between the two rotations does not depend on how the end was written (here it passes through (0, 90, 0)).';

  function showEuler() {
    const u = state.eulerU;
    const { i, f } = locate(euler.u, u);
    cases.forEach((m) => {
      m.body.quaternion.copy(quatBetween(m.list, i, f));
      m.div.textContent = m.name + '\n' + (m.angles ? 'angles (' + m.angles(u).map((a) => fmt(a, 1)).join(', ') + ')' : 'angle turned ' + fmt(180 * u, 1) + '° about y');
    });
    $('euler-u').value = String(u);
    $('euler-readout').textContent = 'u = ' + fmt(u, 2);
    eulerView.dirty = true;
  }

  // Controls.
  const playButton = $('play');
  const setPlaying = (on) => { state.playing = on; playButton.textContent = on ? 'Pause' : 'Play'; };
  playButton.addEventListener('click', () => setPlaying(!state.playing));
  slider.addEventListener('input', () => { state.t = Number(slider.value); showMain(); });
  $('speed').addEventListener('change', (e) => { state.speed = Number(e.target.value); });
  const comparePlay = $('compare-play');
  const setComparePlaying = (on) => { state.comparePlaying = on; comparePlay.textContent = on ? 'Pause' : 'Play'; };
  comparePlay.addEventListener('click', () => setComparePlaying(!state.comparePlaying));
  compareSlider.addEventListener('input', () => { state.compareT = Number(compareSlider.value); showCompare(); });
  const eulerPlay = $('euler-play');
  const setEulerPlaying = (on) => { state.eulerPlaying = on; eulerPlay.textContent = on ? 'Pause' : 'Play'; };
  eulerPlay.addEventListener('click', () => setEulerPlaying(!state.eulerPlaying));
  $('euler-u').addEventListener('input', (e) => { state.eulerU = Number(e.target.value); showEuler(); });
  $('euler-half').addEventListener('click', () => { setEulerPlaying(false); state.eulerU = 0.5; showEuler(); });
  window.addEventListener('resize', () => { views.forEach((v) => v.resize()); drawSpeedPlot(); });

  let frames = 0;
  function renderDirty() {
    for (const v of views) if (v.dirty) v.render();
    ++frames;
  }
  let last = performance.now();
  function tick(now) {
    const dt = Math.min(0.1, Math.max(0, (now - last) / 1000));
    last = now;
    if (state.playing && period > 0) {
      state.t += dt * state.speed;
      if (state.t > period) state.t %= period;
      showMain();
    }
    if (state.comparePlaying && t1 > t0) {
      state.compareT += dt * (t1 - t0) / 6;
      if (state.compareT > t1) state.compareT = t0;
      showCompare();
    }
    if (state.eulerPlaying) {
      state.eulerU += dt / 3;
      if (state.eulerU > 1) state.eulerU = 0;
      showEuler();
    }
    for (const v of views) v.controls.update();
    renderDirty();
    requestAnimationFrame(tick);
  }

  showMain();
  showCompare();
  showEuler();
  renderDirty();
  requestAnimationFrame(tick);

  // The test hook (tests/browser/viewer_test.mjs): deterministic control and inspection.
  Object.assign(hook, {
    name: data.name,
    period,
    upAxis: up,
    /// Show wall time t (clamped to [0, period]) and render every view at once.
    setTime(t) { state.t = Math.min(Math.max(Number(t), 0), period); showMain(); renderDirty(); return state.t; },
    time: () => state.t,
    play() { setPlaying(true); },
    pause() { setPlaying(false); },
    isPlaying: () => state.playing,
    /// Comparison views: key time (clamped to the keys) and the Euler example's u in [0, 1].
    setCompareTime(t) { state.compareT = Math.min(Math.max(Number(t), t0), t1); showCompare(); renderDirty(); return state.compareT; },
    compareRange: [t0, t1],
    setEulerU(u) { state.eulerU = Math.min(Math.max(Number(u), 0), 1); showEuler(); renderDirty(); return state.eulerU; },
    playComparisons() { setComparePlaying(true); setEulerPlaying(true); },
    /// The moving object's centre in CSS pixels relative to the main view's canvas.
    objectScreenPosition() {
      const p = body.getWorldPosition(new THREE.Vector3()).project(mainView.camera);
      const r = mainView.renderer.domElement.getBoundingClientRect();
      return { x: (p.x + 1) / 2 * r.width, y: (1 - p.y) / 2 * r.height };
    },
    frames: () => frames,
    /// The main view's world origin and the tips of the world x, y, z axes, in CSS pixels.
    axesScreenPositions() {
      const r = mainView.renderer.domElement.getBoundingClientRect();
      const at = (v) => {
        const p = v.applyMatrix4(world.matrixWorld).project(mainView.camera);
        return { x: (p.x + 1) / 2 * r.width, y: (1 - p.y) / 2 * r.height };
      };
      const l = span * 0.18;
      return { origin: at(new THREE.Vector3()), x: at(new THREE.Vector3(l, 0, 0)), y: at(new THREE.Vector3(0, l, 0)), z: at(new THREE.Vector3(0, 0, l)) };
    },
    webgl: mainView.renderer.getContext().getParameter(mainView.renderer.getContext().VERSION),
  });
  hook.ready = true;
}

try {
  main();
} catch (e) {
  fatal('The viewer failed: ' + (e && e.message ? e.message : String(e)) +
    ' (it needs WebGL: a browser with hardware or software WebGL enabled).');
}
