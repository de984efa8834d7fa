// The viewer's motion, without three.js (so that node's test runner checks it): where each
// placement is and how visible it is at a time of the disassembly, in the exploded view, and
// between two designs (which placement of a design goes where in the next).
//
// A design's disassembly (rif's DesignMotion, in data.js) is a list of steps; step k plays from
// k * STEP to k * STEP + MOVE: its placements travel `distance` mm along `vector`. A placement
// that is gone after step k fades out from the end of that move to the end of the step.

export const STEP = 1.4;  // seconds per step at speed 1
export const MOVE = 1.0;  // of which moving
export const FADE = STEP - MOVE;

const smooth = (x) => (x <= 0 ? 0 : x >= 1 ? 1 : x * x * (3 - 2 * x));

// The length of a design's disassembly, seconds at speed 1.
export function duration(design) {
  return design.steps.length * STEP;
}

// The step playing at time t (0-based; steps.length once all have played).
export function stepAt(design, t) {
  return Math.max(0, Math.min(design.steps.length, Math.floor(t / STEP + 1e-9)));
}

// Offsets (mm) and opacities of every placement at time t.
export function poseAt(design, t) {
  const n = design.placements.length;
  const offsets = Array.from({ length: n }, () => [0, 0, 0]);
  const opacity = new Array(n).fill(1);
  design.steps.forEach((s, k) => {
    const start = k * STEP;
    const f = smooth((t - start) / MOVE);
    if (f > 0) {
      for (const i of s.placements) for (let a = 0; a < 3; ++a) offsets[i][a] += s.vector[a] * s.distance * f;
    }
    const g = (t - start - MOVE) / FADE;
    if (g > 0) for (const i of s.gone) opacity[i] = Math.min(opacity[i], Math.max(0, 1 - g));
  });
  return { offsets, opacity };
}

// Offsets of the exploded view at share e (0 assembled, 1 exploded).
export function explodedAt(design, e) {
  return design.exploded.map((d) => [d[0] * e, d[1] * e, d[2] * e]);
}

// Which placement of design `from` becomes which of design `to`: placements of the same common
// part are paired nearest first (a part placed several times may take any of its places), the
// rest of `from` leaves and the rest of `to` comes. Returns {pairs: [[i, j]], leaving: [i],
// coming: [j]}.
export function reconfiguration(from, to) {
  const byPart = new Map();
  const add = (list, side) =>
    list.placements.forEach((p, i) => {
      if (!byPart.has(p.part)) byPart.set(p.part, { from: [], to: [] });
      byPart.get(p.part)[side].push(i);
    });
  add(from, 'from');
  add(to, 'to');
  const centre = (design, i) => {
    const p = design.placements[i];
    return p.centre;
  };
  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  const pairs = [];
  const leaving = [];
  const coming = [];
  for (const [, sides] of [...byPart.entries()].sort((a, b) => a[0] - b[0])) {
    const options = [];
    for (const i of sides.from) for (const j of sides.to) options.push([dist(centre(from, i), centre(to, j)), i, j]);
    options.sort((a, b) => a[0] - b[0] || a[1] - b[1] || a[2] - b[2]);
    const usedFrom = new Set();
    const usedTo = new Set();
    for (const [, i, j] of options) {
      if (usedFrom.has(i) || usedTo.has(j)) continue;
      usedFrom.add(i);
      usedTo.add(j);
      pairs.push([i, j]);
    }
    for (const i of sides.from) if (!usedFrom.has(i)) leaving.push(i);
    for (const j of sides.to) if (!usedTo.has(j)) coming.push(j);
  }
  pairs.sort((a, b) => a[1] - b[1]);
  return { pairs, leaving, coming };
}

// Words for one pair of a reconfiguration: how far the part travels and whether it turns.
export function moveWords(from, to, i, j) {
  const a = from.placements[i];
  const b = to.placements[j];
  const d = Math.hypot(b.centre[0] - a.centre[0], b.centre[1] - a.centre[1], b.centre[2] - a.centre[2]);
  const same = a.rotation.every((v, k) => v === b.rotation[k]);
  if (d < 0.5 && same) return 'stays';
  return `moves ${Math.round(d)} mm${same ? '' : ', turns'}`;
}
