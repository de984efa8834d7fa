// rif's browser viewer (OUT/viewer/index.html): a run's designs assembled, exploded and taken
// apart step by step, the common set of parts, and the switch from one design into another.
// The data comes from data.js (window.RIF_DATA, written by exporters.viewer); three.js is
// bundled in with this file, so the page works from the folder, offline.
//
// window.rifViewer is the page's handle for tests and scripts (see the bottom of this file).

import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { CSS2DRenderer, CSS2DObject } from 'three/examples/jsm/renderers/CSS2DRenderer.js';
import * as T from './timeline.js';
import { Panel } from './panel.js';

THREE.Object3D.DEFAULT_UP.set(0, 0, 1);  // rif's world: z up, mm

const data = window.RIF_DATA;
const view = document.getElementById('view');

// ---- renderer, camera, lights ---------------------------------------------------------------

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(window.devicePixelRatio || 1);
view.appendChild(renderer.domElement);
const labels = new CSS2DRenderer();
labels.domElement.style.position = 'absolute';
labels.domElement.style.top = '0';
labels.domElement.style.pointerEvents = 'none';
view.appendChild(labels.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0xeef1f4);
const camera = new THREE.PerspectiveCamera(35, 1, 1, 1e6);
const controls = new OrbitControls(camera, renderer.domElement);
controls.enableDamping = false;
// Frames are drawn when something changed, not sixty times a second for nothing.
let dirty = true;
controls.addEventListener('change', () => { dirty = true; });
scene.add(new THREE.HemisphereLight(0xffffff, 0x8a8f96, 1.6));
const sun = new THREE.DirectionalLight(0xffffff, 1.6);
sun.position.set(-0.6, -1.0, 1.6);
scene.add(sun);
const fill = new THREE.DirectionalLight(0xffffff, 0.5);
fill.position.set(1.2, 0.6, 0.4);
scene.add(fill);

// ---- part geometry, shared by every placement of a part ------------------------------------

const geometries = data.parts.map((p) => {
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.Float32BufferAttribute(p.vertices, 3));
  g.setIndex(p.triangles);
  const flat = g.toNonIndexed();  // one normal per face: boards have sharp edges
  flat.computeVertexNormals();
  flat.computeBoundingBox();
  return { mesh: flat, edges: new THREE.EdgesGeometry(flat, 25) };
});
const edgeMaterial = new THREE.LineBasicMaterial({ color: 0x20262c, transparent: true, opacity: 0.55 });
const keyEdgeMaterial = new THREE.LineBasicMaterial({ color: 0xc27c0e });

function partMesh(partIndex, key) {
  const part = data.parts[partIndex];
  const material = new THREE.MeshStandardMaterial({
    color: new THREE.Color(part.colour), roughness: 0.75, metalness: 0, transparent: true, opacity: 1,
    emissive: new THREE.Color(key ? 0x6b4100 : 0), emissiveIntensity: key ? 0.35 : 0,
    polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1,  // edges drawn over faces
  });
  const mesh = new THREE.Mesh(geometries[partIndex].mesh, material);
  const edges = new THREE.LineSegments(geometries[partIndex].edges, (key ? keyEdgeMaterial : edgeMaterial).clone());
  edges.material.transparent = true;
  edges.userData.opacity = key ? 1 : edgeMaterial.opacity;
  mesh.add(edges);
  return mesh;
}

function label(text, className, at) {
  const div = document.createElement('div');
  div.className = className;
  div.textContent = text;
  const o = new CSS2DObject(div);
  o.position.copy(at);
  return o;
}

// ---- a design's meshes: one per placement ---------------------------------------------------

function placementMatrix(p) {
  const r = p.rotation;
  return new THREE.Matrix4().set(r[0], r[1], r[2], p.translation[0], r[3], r[4], r[5], p.translation[1],
    r[6], r[7], r[8], p.translation[2], 0, 0, 0, 1);
}

function buildDesign(index) {
  const design = data.designs[index];
  const group = new THREE.Group();
  group.name = design.name;
  design.placements.forEach((p, i) => {
    const mesh = partMesh(p.part, p.key);
    placementMatrix(p).decompose(mesh.position, mesh.quaternion, mesh.scale);
    mesh.name = p.name;
    mesh.userData = { design: design.name, placement: p.name, index: i, part: p.part, base: mesh.position.clone(),
      baseQuaternion: mesh.quaternion.clone() };
    if (p.key) {
      const box = geometries[p.part].mesh.boundingBox;
      mesh.add(label(`key ${p.name}`, 'label key', box.getCenter(new THREE.Vector3())));
    }
    group.add(mesh);
  });
  return group;
}

function setOpacity(mesh, opacity) {
  mesh.material.opacity = opacity;
  mesh.material.depthWrite = opacity > 0.99;
  mesh.visible = opacity > 0.001;
  for (const child of mesh.children) {
    if (child.isLineSegments) child.material.opacity = opacity * child.userData.opacity;
    if (child.isCSS2DObject) child.visible = mesh.visible;
  }
}

// ---- the common set of parts, laid out side by side -----------------------------------------

function buildParts() {
  const group = new THREE.Group();
  group.name = 'common parts';
  let x = 0;
  let y = 0;
  let rowDepth = 0;
  const gap = 0.12 * Math.max(...data.parts.map((p) => Math.max(...p.size)));
  const rowWidth = 2.6 * Math.max(...data.parts.map((p) => Math.max(...p.size)));
  data.parts.forEach((part, i) => {
    const mesh = partMesh(i, false);
    // Lying flat: the thinnest extent up, the longest along x (a turn: the last row flips
    // when the axes' order is odd).
    const axes = [0, 1, 2].sort((a, b) => part.size[b] - part.size[a] || a - b);
    const rows = [[0, 0, 0], [0, 0, 0], [0, 0, 0]];
    axes.forEach((axis, k) => { rows[k][axis] = 1; });
    const m = new THREE.Matrix4().set(...rows[0], 0, ...rows[1], 0, ...rows[2], 0, 0, 0, 0, 1);
    if (m.determinant() < 0) rows[2][axes[2]] = -1;
    mesh.quaternion.setFromRotationMatrix(new THREE.Matrix4().set(...rows[0], 0, ...rows[1], 0, ...rows[2], 0, 0, 0, 0, 1));
    mesh.updateMatrixWorld(true);
    const box = new THREE.Box3().setFromObject(mesh);
    const w = box.max.x - box.min.x;
    const d = box.max.y - box.min.y;
    if (x > 0 && x + w > rowWidth) {
      x = 0;
      y -= rowDepth + gap;
      rowDepth = 0;
    }
    mesh.position.set(x - box.min.x, y - box.max.y, -box.min.z);
    mesh.name = part.id;
    mesh.userData = { part: i, common: true };
    group.add(mesh);
    mesh.updateMatrixWorld(true);
    mesh.add(label(part.id, 'label', mesh.worldToLocal(new THREE.Vector3(x + w / 2, y - d - gap * 0.35, 0))));
    x += w + gap;
    rowDepth = Math.max(rowDepth, d);
  });
  return group;
}

// ---- state -----------------------------------------------------------------------------------

const state = {
  design: 0, mode: 'assembled', time: 0, playing: false, speed: 1, explode: 1, picked: null,
  transition: null, ended: 0,
};
let designGroup = null;
const partsGroup = buildParts();
partsGroup.visible = false;
scene.add(partsGroup);
const grid = new THREE.GridHelper(1, 20, 0xc5ccd3, 0xdde2e6);
grid.rotation.x = Math.PI / 2;  // in the floor (xy) plane
scene.add(grid);

function designBounds(index) {
  const d = data.designs[index];
  return new THREE.Box3(new THREE.Vector3(...d.bounds[0]), new THREE.Vector3(...d.bounds[1]));
}

function frame(box, scale = 1) {
  const centre = box.getCenter(new THREE.Vector3());
  const radius = box.getSize(new THREE.Vector3()).length() / 2 * scale;
  const distance = radius / Math.sin(THREE.MathUtils.degToRad(camera.fov / 2)) * 1.05;
  const dir = new THREE.Vector3(0.57, -0.82, 0.47).normalize();
  camera.position.copy(centre).addScaledVector(dir, distance);
  camera.near = distance / 100;
  camera.far = distance * 100;
  camera.updateProjectionMatrix();
  controls.target.copy(centre);
  controls.update();
  dirty = true;
  const size = Math.max(box.max.x - box.min.x, box.max.y - box.min.y) * 3;
  grid.scale.set(size, 1, size);
  grid.position.set(centre.x, centre.y, Math.min(0, box.min.z));
}

// Takes a group out of the scene with its labels (three.js removes the element of a label only
// when the label itself is removed, not its group).
function removeGroup(group) {
  scene.remove(group);
  group.traverse((o) => { if (o.isCSS2DObject && o.element.parentNode) o.element.remove(); });
}

function showDesign(index) {
  if (designGroup) removeGroup(designGroup);
  state.design = index;
  designGroup = buildDesign(index);
  scene.add(designGroup);
}

// Applies the current mode and time to the meshes.
function apply() {
  const design = data.designs[state.design];
  const inParts = state.mode === 'parts';
  partsGroup.visible = inParts;
  designGroup.visible = !inParts;
  dirty = true;
  if (state.transition) return;
  let pose = null;
  if (state.mode === 'disassembly') pose = T.poseAt(design, state.time);
  const exploded = state.mode === 'exploded' ? T.explodedAt(design, state.explode) : null;
  designGroup.children.forEach((mesh) => {
    const i = mesh.userData.index;
    const offset = pose ? pose.offsets[i] : exploded ? exploded[i] : [0, 0, 0];
    mesh.position.copy(mesh.userData.base).add(new THREE.Vector3(...offset));
    setOpacity(mesh, pose ? pose.opacity[i] : 1);
  });
  highlight();
}

// The picked part is lit up and outlined in blue wherever it is; keys glow amber.
function highlight() {
  dirty = true;
  for (const g of [designGroup, partsGroup]) {
    if (!g) continue;
    for (const mesh of g.children) {
      const picked = state.picked !== null && mesh.userData.part === state.picked;
      const key = !mesh.userData.common && data.designs[state.design].placements[mesh.userData.index]?.key;
      mesh.material.emissive.set(picked ? 0xffffff : key ? 0x6b4100 : 0x000000);
      mesh.material.emissiveIntensity = picked ? 0.28 : key ? 0.35 : 0;
      const edges = mesh.children.find((c) => c.isLineSegments);
      edges.material.color.set(picked ? 0x1f6feb : key ? 0xc27c0e : 0x20262c);
    }
  }
}

// ---- switching designs: the reconfiguration -------------------------------------------------

const TRANSITION = 2.4;

function reconfigure(to) {
  if (to === state.design) return;
  const from = state.design;
  const plan = T.reconfiguration(data.designs[from], data.designs[to]);
  const old = designGroup;
  showDesign(to);
  state.mode = 'assembled';
  state.time = 0;
  state.playing = false;
  const starts = new Map();
  for (const [i, j] of plan.pairs) {
    const a = old.children[i];
    starts.set(j, { position: a.position.clone(), quaternion: a.quaternion.clone() });
  }
  scene.add(old);
  for (const mesh of old.children) setOpacity(mesh, plan.leaving.includes(mesh.userData.index) ? 1 : 0);
  state.transition = { from, to, plan, old, starts, t: 0 };
  frame(designBounds(from).union(designBounds(to)));
  panel.update();
  panel.showMoves(from, to, plan);
}

function stepTransition(dt) {
  const tr = state.transition;
  tr.t = Math.min(TRANSITION, tr.t + dt);
  const f = tr.t / TRANSITION;
  const e = f * f * (3 - 2 * f);
  const lift = Math.sin(Math.PI * e);
  const height = designBounds(tr.to).getSize(new THREE.Vector3()).z * 0.25;
  for (const mesh of designGroup.children) {
    const start = tr.starts.get(mesh.userData.index);
    if (start) {
      mesh.position.lerpVectors(start.position, mesh.userData.base, e);
      // Parts that change place rise on their way, over the parts that stay.
      const moves = start.position.distanceTo(mesh.userData.base) > 0.5 || start.quaternion.angleTo(mesh.userData.baseQuaternion) > 1e-3;
      if (moves) mesh.position.z += lift * height;
      mesh.quaternion.slerpQuaternions(start.quaternion, mesh.userData.baseQuaternion, e);
      setOpacity(mesh, 1);
    } else {
      setOpacity(mesh, Math.max(0, (e - 0.5) * 2));  // parts only this design uses come in
    }
  }
  for (const mesh of tr.old.children)
    if (tr.plan.leaving.includes(mesh.userData.index)) setOpacity(mesh, Math.max(0, 1 - e * 2));
  if (tr.t >= TRANSITION) {
    removeGroup(tr.old);
    state.transition = null;
    frame(designBounds(state.design));
    apply();
    panel.update();
  }
}

// ---- picking -----------------------------------------------------------------------------------

const raycaster = new THREE.Raycaster();
let downAt = null;
renderer.domElement.addEventListener('pointerdown', (e) => { downAt = [e.clientX, e.clientY]; });
renderer.domElement.addEventListener('pointerup', (e) => {
  if (!downAt || Math.hypot(e.clientX - downAt[0], e.clientY - downAt[1]) > 4) return;
  const r = renderer.domElement.getBoundingClientRect();
  const pointer = new THREE.Vector2(((e.clientX - r.left) / r.width) * 2 - 1, -((e.clientY - r.top) / r.height) * 2 + 1);
  raycaster.setFromCamera(pointer, camera);
  const group = state.mode === 'parts' ? partsGroup : designGroup;
  const hit = raycaster.intersectObjects(group.children.filter((m) => m.visible), false).find((h) => h.object.isMesh);
  pick(hit ? hit.object.userData.part : null);
});

function pick(part) {
  state.picked = part;
  highlight();
  panel.showPart(part);
}

// ---- the loop --------------------------------------------------------------------------------

function resize() {
  const w = view.clientWidth;
  const h = view.clientHeight;
  renderer.setSize(w, h);
  labels.setSize(w, h);
  camera.aspect = w / Math.max(1, h);
  camera.updateProjectionMatrix();
  dirty = true;
}
window.addEventListener('resize', resize);

let last = performance.now();
function loop(now) {
  const dt = Math.min(0.1, (now - last) / 1000);
  last = now;
  if (state.transition) stepTransition(dt);
  else if (state.playing) {
    const end = T.duration(data.designs[state.design]);
    state.time = Math.min(end, state.time + dt * state.speed);
    if (state.time >= end) {
      state.playing = false;
      state.ended += 1;
    }
    apply();
    panel.update();
  }
  if (dirty || state.transition || state.playing) {
    dirty = false;
    renderer.render(scene, camera);
    labels.render(scene, camera);
  }
  requestAnimationFrame(loop);
}

const panel = new Panel(data, {
  setDesign: (i) => { showDesign(i); setMode(state.mode === 'parts' ? 'parts' : 'assembled'); frame(designBounds(i)); },
  reconfigure,
  setMode: (m) => setMode(m),
  play: () => {
    if (state.mode !== 'disassembly') setMode('disassembly');
    const end = T.duration(data.designs[state.design]);
    if (state.time >= end) state.time = 0;
    state.playing = !state.playing;
    panel.update();
  },
  step: (k) => {
    if (state.mode !== 'disassembly') setMode('disassembly');
    const d = data.designs[state.design];
    const s = T.stepAt(d, state.time);
    const target = Math.max(0, Math.min(d.steps.length, k > 0 ? s + 1 : (Math.abs(state.time - s * T.STEP) < 1e-6 ? s - 1 : s)));
    state.playing = false;
    state.time = target * T.STEP;
    apply();
    panel.update();
  },
  seek: (t) => { state.playing = false; state.time = t; apply(); panel.update(); },
  speed: (v) => { state.speed = v; },
  explode: (v) => { state.explode = v; apply(); },
  pick,
}, state);

function setMode(mode) {
  state.mode = mode;
  state.playing = false;
  if (mode === 'parts') {
    partsGroup.updateMatrixWorld(true);
    frame(new THREE.Box3().setFromObject(partsGroup));
  } else if (mode === 'exploded') {
    const d = data.designs[state.design];
    const box = designBounds(state.design);
    for (const e of d.exploded) box.expandByPoint(new THREE.Vector3(...e).add(box.getCenter(new THREE.Vector3())));
    frame(box, 1.1);
  } else {
    frame(designBounds(state.design), mode === 'disassembly' ? 1.25 : 1);
  }
  apply();
  panel.update();
}

showDesign(0);
resize();
setMode('assembled');
requestAnimationFrame(loop);

// ---- the page's handle, for tests and scripts ------------------------------------------------

function renderNow() {
  controls.update();
  renderer.render(scene, camera);
  labels.render(scene, camera);
}

window.rifViewer = {
  ready: true,
  data,
  designs: () => data.designs.map((d) => d.name),
  // Shows design `name`; with {animate: true} the parts move from the design shown into it.
  setDesign(name, options = {}) {
    const i = data.designs.findIndex((d) => d.name === name);
    if (i < 0) throw new Error(`no design ${name}`);
    if (options.animate) reconfigure(i);
    else panel.actions.setDesign(i);
    panel.update();
    renderNow();
  },
  setMode(mode) { setMode(mode); renderNow(); },
  // The placed parts' meshes of the design shown: name, part, visible, opacity, position (mm).
  meshes: () => designGroup.children.filter((o) => o.isMesh).map((m) => ({
    name: m.userData.placement, part: data.parts[m.userData.part].id, visible: m.visible,
    opacity: m.material.opacity, position: m.position.toArray(),
  })),
  // Every mesh in the scene that stands for a placed part (for counting).
  placedMeshCount: () => {
    let n = 0;
    scene.traverse((o) => { if (o.isMesh && o.userData.placement && o.parent === designGroup) n += 1; });
    return n;
  },
  duration: () => T.duration(data.designs[state.design]),
  seek(t) { panel.actions.seek(t); renderNow(); },
  play() { if (!state.playing) panel.actions.play(); },
  pause() { state.playing = false; panel.update(); },
  step(k = 1) { panel.actions.step(k); },
  setSpeed(v) { state.speed = v; },
  pick(part) { pick(data.parts.findIndex((p) => p.id === part)); return document.getElementById('part-info').innerText; },
  state: () => ({ design: data.designs[state.design].name, mode: state.mode, time: state.time, playing: state.playing,
    step: T.stepAt(data.designs[state.design], state.time), ended: state.ended, transition: !!state.transition }),
  // Where a placement's centre lands on the canvas, in CSS pixels (to click it).
  screenPoint(name) {
    const mesh = designGroup.children.find((m) => m.userData.placement === name);
    const box = new THREE.Box3().setFromObject(mesh);
    const p = box.getCenter(new THREE.Vector3()).project(camera);
    const r = renderer.domElement.getBoundingClientRect();
    return [r.left + (p.x + 1) / 2 * r.width, r.top + (1 - p.y) / 2 * r.height];
  },
  renderNow,
};
