// The viewer's motion without a browser (node --test): poses along the steps, fading out,
// the exploded view, and which placement goes where between two designs.

import test from 'node:test';
import assert from 'node:assert/strict';
import * as T from '../src/timeline.js';

// Two parts side by side: B leaves along +x (and is gone), then A is gone too.
const design = {
  placements: [
    { name: 'A', part: 0, centre: [5, 5, 5], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'B', part: 1, centre: [15, 5, 5], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
  ],
  steps: [{ placements: [1], staying: [0], direction: '+x', vector: [1, 0, 0], distance: 30, gone: [0, 1] }],
  exploded: [[0, 0, 0], [12, 0, 0]],
};

test('a step moves its placements along its direction, then they fade', () => {
  assert.equal(T.duration(design), T.STEP);
  let p = T.poseAt(design, 0);
  assert.deepEqual(p.offsets, [[0, 0, 0], [0, 0, 0]]);
  assert.deepEqual(p.opacity, [1, 1]);
  p = T.poseAt(design, T.MOVE / 2);
  assert.ok(p.offsets[1][0] > 0 && p.offsets[1][0] < 30);
  assert.deepEqual(p.offsets[0], [0, 0, 0]);
  p = T.poseAt(design, T.MOVE);
  assert.equal(p.offsets[1][0], 30);
  assert.deepEqual(p.opacity, [1, 1]);
  p = T.poseAt(design, T.STEP);
  assert.deepEqual(p.opacity, [0, 0]);
  assert.equal(T.stepAt(design, 0), 0);
  assert.equal(T.stepAt(design, T.STEP), 1);
});

test('the exploded view scales with its share', () => {
  assert.deepEqual(T.explodedAt(design, 0.5), [[0, 0, 0], [6, 0, 0]]);
});

test('a part placed twice goes to its nearest places; the rest leave or come', () => {
  const bench = { placements: [
    { name: 'P1', part: 0, centre: [0, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'P1#2', part: 0, centre: [100, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'P2', part: 1, centre: [50, 0, 50], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] } ] };
  const table = { placements: [
    { name: 'P2', part: 1, centre: [50, 0, 50], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] },
    { name: 'P1', part: 0, centre: [90, 0, 0], rotation: [0, -1, 0, 1, 0, 0, 0, 0, 1] },
    { name: 'P3', part: 2, centre: [0, 0, 0], rotation: [1, 0, 0, 0, 1, 0, 0, 0, 1] } ] };
  const r = T.reconfiguration(bench, table);
  assert.deepEqual(r.pairs, [[2, 0], [1, 1]]);  // P1#2 is nearer table's P1
  assert.deepEqual(r.leaving, [0]);
  assert.deepEqual(r.coming, [2]);
  assert.equal(T.moveWords(bench, table, 2, 0), 'stays');
  assert.equal(T.moveWords(bench, table, 1, 1), 'moves 10 mm, turns');
});
