// The .glb files rif wrote, read without rif: every designs/<name>/<name>.glb of each OUT is
// validated by the Khronos glTF validator (no error, no warning), and its JSON chunk is read
// here: the root holds one node per placement of result.json, named as there, with the part's
// mesh and material; the "disassembly" animation moves the nodes result.json names at each
// step along its direction and ends with every node scaled to nothing.
//   node check_gltf.mjs OUT...
// Prints one line per check and "N passed, N failed"; exits 1 on any failure.

import validator from 'gltf-validator';
import { readFileSync } from 'node:fs';
import { join, basename, resolve } from 'node:path';

let passed = 0;
let failed = 0;
function check(ok, what) {
  if (ok) passed += 1;
  else failed += 1;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
}

// The JSON and BIN chunks of a GLB, by the container's definition.
function readGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67 || view.getUint32(4, true) !== 2) throw new Error('not a glTF 2 binary');
  let at = 12;
  let json = null;
  let bin = null;
  while (at < bytes.length) {
    const length = view.getUint32(at, true);
    const type = view.getUint32(at + 4, true);
    const chunk = bytes.subarray(at + 8, at + 8 + length);
    if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(chunk));
    if (type === 0x004e4942) bin = chunk;
    at += 8 + length;
  }
  return { json, bin };
}

function floats(gltf, bin, index) {
  const a = gltf.accessors[index];
  const v = gltf.bufferViews[a.bufferView];
  const n = { SCALAR: 1, VEC3: 3, VEC4: 4 }[a.type];
  const start = bin.byteOffset + (v.byteOffset || 0) + (a.byteOffset || 0);
  return new Float32Array(bin.buffer.slice(start, start + a.count * n * 4));
}

const directions = { '+x': [1, 0, 0], '-x': [-1, 0, 0], '+y': [0, 1, 0], '-y': [0, -1, 0], '+z': [0, 0, 1], '-z': [0, 0, -1] };

for (const out of process.argv.slice(2).map((o) => resolve(o))) {
  const result = JSON.parse(readFileSync(join(out, 'result.json'), 'utf8'));
  for (const d of result.designs) {
    const file = join(out, 'designs', d.name, `${d.name}.glb`);
    const label = `${basename(out)}/${d.name}.glb`;
    const bytes = new Uint8Array(readFileSync(file));
    const report = await validator.validateBytes(bytes);
    check(report.issues.numErrors === 0 && report.issues.numWarnings === 0,
      `${label}: the Khronos validator finds ${report.issues.numErrors} errors, ${report.issues.numWarnings} warnings` +
      (report.issues.messages.length ? ` (${report.issues.messages.slice(0, 3).map((m) => `${m.code} ${m.pointer}`).join('; ')})` : ''));
    const { json, bin } = readGlb(bytes);
    const root = json.nodes[json.scenes[json.scene ?? 0].nodes[0]];
    const nodes = root.children.map((i) => json.nodes[i]);
    check(JSON.stringify(nodes.map((n) => n.name)) === JSON.stringify(d.placements.map((p) => p.name)),
      `${label}: one node per placement, named as in result.json (${nodes.length})`);
    check(nodes.every((n, i) => json.meshes[n.mesh].name === d.placements[i].part &&
      json.materials[json.meshes[n.mesh].primitives[0].material].name === `part_${d.placements[i].part}`),
      `${label}: each node has its part's mesh and material`);
    check(nodes.every((n, i) => n.translation.every((v, a) => Math.abs(v - d.placements[i].translation[a]) < 1e-6)),
      `${label}: nodes stand where result.json places them`);
    const anim = (json.animations || []).find((a) => a.name === 'disassembly');
    if (d.disassembly.length === 0) continue;
    if (!anim) {
      check(false, `${label}: has a "disassembly" animation`);
      continue;
    }
    const nodeIndex = new Map(root.children.map((n, i) => [n, i]));
    const translation = new Map();
    const scale = new Map();
    for (const c of anim.channels) {
      const s = anim.samplers[c.sampler];
      (c.target.path === 'translation' ? translation : scale).set(nodeIndex.get(c.target.node), floats(json, bin, s.output));
    }
    let along = true;
    d.disassembly.forEach((m, k) => {
      const u = directions[m.direction];
      const moving = new Set(m.parts);
      d.placements.forEach((p, i) => {
        const t = translation.get(i);
        const delta = [0, 1, 2].map((a) => t[(2 + 2 * k) * 3 + a] - t[(1 + 2 * k) * 3 + a]);
        const travel = delta[0] * u[0] + delta[1] * u[1] + delta[2] * u[2];
        if (moving.has(p.name)) along = along && travel > 1 && Math.hypot(...delta) - travel < 1e-3;
        else along = along && Math.hypot(...delta) < 1e-6;
      });
    });
    check(along, `${label}: the animation makes result.json's ${d.disassembly.length} moves, each along its direction`);
    const gone = d.placements.every((p, i) => { const s = scale.get(i); return s && s[s.length - 1] === 0 && s[0] === 1; });
    check(d.disassembly_status !== 'disassembled' || gone, `${label}: every part is gone at the end`);
  }
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
