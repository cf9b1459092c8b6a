// The obstacle task as the page plays it: the next episode continues from where the character stands
// (Character.continueEpisode), and the sensor the policy is fed is reported for the overlay
// (Character.stepSensor / stepObservation).
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadMmrl } from './mmrl_module.mjs';

const M = await loadMmrl();
const db = M.Database.synthesize(11, 1, true);
const index = new M.SearchIndex(db);
const START_CLEARANCE = 1.5, CHARACTER_RADIUS = 0.3;  // ObstacleFieldConfig / ObstacleEnvConfig defaults

function step(ch, action) {
  ch.act(action);
  while (!ch.playFrame());
  return ch.lastStep();
}
// The baseline until the episode ends (mostly a collision at level 10), at most n steps.
function playEpisode(ch, n) {
  let s = ch.lastStep();
  for (let t = 0; t < n && !s.done; t++) s = step(ch, ch.baselineAction());
  return s;
}
const discs = (ch) => {
  const o = Array.from(ch.obstacles()), out = [];
  for (let i = 0; i < o.length; i += 3) out.push({ x: o[i], z: o[i + 1], r: o[i + 2] });
  return out;
};
const sensorSlice = (ch) => JSON.parse(ch.observationLayout()).slices.find((s) => s.name === 'sensor');

test('an obstacle episode continues from where the character stands, with the discs around it', () => {
  let away = 0;
  for (let seed = 30; seed < 34; seed++) {
    const ch = new M.Character(db, index, 'obstacles', seed);
    const ended = playEpisode(ch, 60);
    const root = Array.from(ch.rootPosition()), yaw = ch.rootYaw(), frame = ch.frame(), pose = Array.from(ch.positions());
    away += Math.hypot(root[0], root[2]) > 1 ? 1 : 0;
    ch.continueEpisode(seed + 100);
    assert.deepEqual(Array.from(ch.rootPosition()), root, `seed ${seed}: no teleport (ended ${JSON.stringify(ended)})`);
    assert.equal(ch.rootYaw(), yaw);
    assert.equal(ch.frame(), frame);
    assert.deepEqual(Array.from(ch.positions()), pose, 'the pose is kept');
    assert.equal(ch.lastStep().steps, 0, 'a new episode');
    assert.equal(ch.stepSensor(), null, 'nothing sensed yet in the new episode');
    assert.equal(ch.stepObservation().length, 0);
    const d = discs(ch);
    assert.equal(d.length, 100);
    for (const o of d) {
      const dist = Math.hypot(o.x - root[0], o.z - root[2]);
      assert.ok(dist >= o.r + START_CLEARANCE - 1e-4, `a disc ${dist.toFixed(2)} m from the character (radius ${o.r.toFixed(2)})`);
      assert.ok(Math.abs(o.x - root[0]) <= 8 && Math.abs(o.z - root[2]) <= 8, 'inside the 16 m arena around the character');
    }
    const g = ch.goal();
    assert.ok(Math.abs(g[0] - root[0]) <= 5 && Math.abs(g[2] - root[2]) <= 5, 'the goal in the level 10 square around the character');
    assert.ok(Math.hypot(g[0] - root[0], g[2] - root[2]) >= 1);
    const first = step(ch, ch.baselineAction());
    assert.equal(first.collision, false, 'the first step of the new episode starts clear');
    ch.delete();
  }
  assert.ok(away >= 3, `${away} of 4 episodes ended away from the origin`);
});

test('a click continues towards it; continuing refuses the plane task, a playing step and a NaN target', () => {
  const ch = new M.Character(db, index, 'obstacles', 40);
  playEpisode(ch, 20);
  const r = ch.rootPosition();
  ch.continueEpisodeTo(41, r[0] + 3, r[2] - 2);
  const g = ch.goal();
  assert.deepEqual([g[0], g[1], g[2]], [Math.fround(r[0] + 3), 0, Math.fround(r[2] - 2)]);
  for (const o of discs(ch)) assert.ok(Math.hypot(o.x - g[0], o.z - g[2]) >= o.r + 1.0 - 1e-4, 'clear of the clicked goal');
  ch.act(ch.baselineAction());
  assert.throws(() => ch.continueEpisode(1), /a step is playing/);
  while (!ch.playFrame());
  assert.throws(() => ch.continueEpisodeTo(1, NaN, 0), /must be finite/);
  ch.delete();
  const plane = new M.Character(db, index, 'plane', 3);
  assert.throws(() => plane.continueEpisode(1), /only the obstacle task/);
  assert.equal(plane.stepSensor(), null);
  plane.delete();
});

test('reset after a continued episode is the reset of a new Character', () => {
  const a = new M.Character(db, index, 'obstacles', 50);
  playEpisode(a, 15);
  a.continueEpisode(51);
  playEpisode(a, 5);
  a.reset(7);
  const b = new M.Character(db, index, 'obstacles', 7);
  assert.equal(a.frame(), b.frame());
  assert.deepEqual(Array.from(a.rootPosition()), Array.from(b.rootPosition()));
  assert.deepEqual(Array.from(a.goal()), Array.from(b.goal()));
  assert.deepEqual(Array.from(a.obstacles()), Array.from(b.obstacles()));
  a.delete(); b.delete();
});

test('stepSensor reports the sensor planes the policy was fed, laid where they were sensed', () => {
  const ch = new M.Character(db, index, 'obstacles', 60);
  const slice = sensorSlice(ch);
  let full = 0, empty = 0;
  for (let t = 0; t < 40 && !(t > 0 && ch.lastStep().done); t++) {
    const fed = Array.from(ch.observe());  // what the page hands the policy
    const before = discs(ch), r = Array.from(ch.rootPosition());
    ch.act(ch.baselineAction());
    const s = ch.stepSensor();
    assert.deepEqual(Array.from(ch.stepObservation()), fed, `step ${t}: the step's observation is the policy's input`);
    assert.equal(s.planes.length, slice.size);
    assert.equal(s.offset, slice.begin);
    assert.deepEqual(Array.from(s.planes), fed.slice(slice.begin, slice.begin + slice.size));
    assert.equal(s.planes.length, 4 * s.cells * s.cells, 'now and 3 predicted planes');
    assert.deepEqual(Array.from(s.lookahead), [0.5, 1, 1.5]);
    assert.equal(s.centres.length, 2 * s.cells * s.cells);
    // Plane 0 against the discs as they stood when sensed: a full cell's centre lies inside a disc, an
    // empty cell's centre (one of its subsamples) inside none.
    const mid = (s.cells - 1) / 2;
    for (let k = 0; k < s.cells * s.cells; k++) {
      const row = Math.floor(k / s.cells), col = k % s.cells;
      const x = (col - mid) * s.cellSize, z = (row - mid) * s.cellSize + s.forwardOffset;  // docs/OBSTACLES.md
      assert.ok(Math.abs(s.centres[2 * k] - x) < 1e-6 && Math.abs(s.centres[2 * k + 1] - z) < 1e-6, `cell ${k}: centre`);
      const wx = s.root[0] + s.left[0] * x + s.forward[0] * z, wz = s.root[1] + s.left[1] * x + s.forward[1] * z;
      const inside = before.some((o) => Math.hypot(o.x - wx, o.z - wz) < o.r);
      if (s.planes[k] === 1) { full++; assert.ok(inside, `step ${t} cell ${k}: full, its centre in no disc`); }
      if (s.planes[k] === 0) { empty++; assert.ok(!inside, `step ${t} cell ${k}: empty, its centre inside a disc`); }
    }
    assert.ok(Math.hypot(s.root[0] - r[0], s.root[1] - r[2]) < 1e-6, 'the grid lies at the root the step started from');
    while (!ch.playFrame());
  }
  assert.ok(full > 0 && empty > 0, `full cells ${full}, empty ${empty}`);
  ch.delete();
});
