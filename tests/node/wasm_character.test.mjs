// The Character the page animates: plane task, observation layout, baseline reaching the goal,
// views of the pose.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadMmrl } from './mmrl_module.mjs';

const M = await loadMmrl();
const db = M.Database.synthesize(11, 1, true);
const index = new M.SearchIndex(db);

// One RL step as the page plays it: the action, then the step's frames; the env's StepInfo.
function step(ch, action) {
  const r = ch.act(action);
  let frames = 1;
  while (!ch.playFrame()) ++frames;
  return { ...r, frames, info: ch.lastStep() };
}

test('observation matches its layout and sees the goal', () => {
  const ch = new M.Character(db, index, 'plane', 5);
  const layout = JSON.parse(ch.observationLayout());
  const slices = layout.slices ?? layout;
  const last = slices[slices.length - 1];
  assert.equal(ch.observationSize(), last.begin + last.size);
  const obs = ch.observe();
  assert.ok(obs instanceof Float32Array);
  assert.equal(obs.length, ch.observationSize());
  assert.ok(obs.every(Number.isFinite));
  const before = Array.from(ch.observe());
  const root = ch.rootPosition();
  ch.setGoal(root[0] + 3, root[2] - 2);
  assert.notDeepEqual(Array.from(ch.observe()), before, 'moving the goal changes the observation');
  assert.ok(Math.abs(ch.goalDistance() - Math.hypot(3, 2)) < 1e-4);
  ch.delete();
});

test('the baseline controller walks the character to a goal', () => {
  const ch = new M.Character(db, index, 'plane', 9);
  const root = ch.rootPosition();
  ch.setGoal(root[0] + 2.5, root[2] + 1.5);
  const start = ch.goalDistance();
  let steps = 0;
  while (!ch.lastStep().success && steps < 150) {
    const r = step(ch, ch.baselineAction());
    assert.equal(r.rejected, false);
    assert.ok(r.frame >= 0 && r.frame < db.frames());
    assert.equal(r.frames, 12, '0.2 s of database frames per step');
    ++steps;
  }
  assert.ok(ch.lastStep().success, `not reached: ${ch.goalDistance().toFixed(2)} m left of ${start.toFixed(2)} m after ${steps} steps`);
  assert.equal(ch.lastStep().steps, steps);
  assert.equal(ch.lastStep().done, true);
  assert.ok(ch.lastSearchMicros() > 0);
  ch.delete();
});

test('pose views have one entry per joint and follow the root', () => {
  const ch = new M.Character(db, index, 'plane', 2);
  const J = db.joints();
  assert.equal(db.jointNames()[0], 'root');
  assert.equal(db.jointParents()[0], -1);
  const p = ch.positions(), r = ch.rotations();
  assert.equal(p.length, J * 3);
  assert.equal(r.length, J * 4);
  assert.ok(p.every(Number.isFinite) && r.every(Number.isFinite));
  const root = ch.rootPosition();
  assert.ok(Math.hypot(p[0] - root[0], p[1] - root[1], p[2] - root[2]) < 1e-5, 'joint 0 is the root');
  for (let j = 0; j < J; ++j) {
    const n = Math.hypot(r[4 * j], r[4 * j + 1], r[4 * j + 2], r[4 * j + 3]);
    assert.ok(Math.abs(n - 1) < 1e-3, `joint ${j} rotation is a unit quaternion`);
  }
  assert.ok(p[4] > 0.5, 'hips above the ground');
  ch.delete();
});

test('a NaN action is rejected and the frame keeps playing', () => {
  const ch = new M.Character(db, index, 'plane', 3);
  const f = ch.frame();
  const r = step(ch, new Float32Array(12).fill(NaN));
  assert.equal(r.rejected, true);
  assert.equal(r.frame, f);
  assert.equal(r.info.rejected, true);
  assert.equal(r.info.reward, 0, 'a rejected action earns nothing');
  assert.ok(ch.frame() !== f || ch.speed() === 0);
  ch.delete();
});

test('the overlay trajectory of the baseline action leads towards the goal', () => {
  const ch = new M.Character(db, index, 'plane', 4);
  const root = ch.rootPosition();
  const goal = [root[0] - 3, root[2] + 0.5];
  ch.setGoal(goal[0], goal[1]);
  const t = ch.trajectoryWorld(ch.baselineAction());
  assert.equal(t.length, 12);
  const d0 = Math.hypot(goal[0] - root[0], goal[1] - root[2]);
  const d3 = Math.hypot(goal[0] - t[4], goal[1] - t[5]);
  assert.ok(d3 < d0, `the +60 frame point (${d3.toFixed(2)} m) is closer to the goal than the root (${d0.toFixed(2)} m)`);
  ch.delete();
});

test('reset with the same seed restarts the same episode', () => {
  const a = new M.Character(db, index, 'plane', 21), b = new M.Character(db, index, 'plane', 21);
  step(a, a.baselineAction());
  a.reset(21);
  assert.equal(a.frame(), b.frame());
  assert.deepEqual(Array.from(a.observe()), Array.from(b.observe()));
  a.delete(); b.delete();
});

test('the obstacle task shows drifting discs and its sensor in the observation', () => {
  const ch = new M.Character(db, index, 'obstacles', 6);
  assert.equal(ch.mode(), 'obstacles');
  const discs = Array.from(ch.obstacles());
  assert.ok(discs.length > 0 && discs.length % 3 === 0);
  for (let i = 0; i < discs.length; i += 3) assert.ok(discs[i + 2] > 0 && Number.isFinite(discs[i] + discs[i + 1]));
  assert.ok(ch.observationSize() > 17, 'c + g + the occupancy sensor');
  assert.ok(ch.observe().every(Number.isFinite));
  const first = step(ch, ch.baselineAction());
  assert.equal(first.info.collision, false, 'nothing spawns on the start');
  const moved = Array.from(ch.obstacles());
  assert.equal(moved.length, discs.length);
  assert.ok(moved.some((v, i) => v !== discs[i]), 'obstacles drift with time');
  assert.throws(() => ch.setLevel(99), (e) => e instanceof Error && /^mmrl: /.test(e.message));
  ch.setLevel(0);
  ch.reset(6);
  assert.ok(ch.obstacles().length > 0);
  ch.delete();
});

test('the run-time search plays the action while it is safe and a sample when it is not', () => {
  const K = 21;
  let steps = 0, replaced = 0, episodes = 0, micros = 0;
  for (let seed = 20; seed < 24; ++seed) {  // level 10 scenes, the obstacle-blind baseline proposing
    const ch = new M.Character(db, index, 'obstacles', seed);
    for (let t = 0; t < 60; ++t) {
      if (ch.lastStep().done) break;
      const proposed = ch.baselineAction();
      const alone = ch.searchProposals(proposed, 1, 0.45).action;  // one proposal: the action as the env plays it
      const r = ch.searchProposals(proposed, K, 0.45);
      assert.ok(r.action instanceof Float32Array && r.action.length === 12 && r.action.every(Number.isFinite));
      assert.ok(Number.isInteger(r.proposal) && r.proposal >= 0 && r.proposal < K);
      if (r.proposal === 0) assert.deepEqual(Array.from(r.action), Array.from(alone));
      replaced += r.proposal > 0 ? 1 : 0;
      micros += r.micros;
      step(ch, r.action);
      ++steps;
    }
    ++episodes;
    ch.delete();
  }
  assert.ok(replaced > 0 && replaced < steps, `samples played in ${replaced} of ${steps} steps`);
  console.log(`# search of ${K}: a sample in ${replaced} of ${steps} steps, ${(micros / steps / 1000).toFixed(2)} ms per step (mean)`);
});

test('the run-time search refuses the plane task, a NaN action and 0 proposals', () => {
  const plane = new M.Character(db, index, 'plane', 3);
  assert.throws(() => plane.searchProposals(plane.baselineAction(), 8, 0.45), /only the obstacle task/);
  plane.delete();
  const ch = new M.Character(db, index, 'obstacles', 3);
  assert.throws(() => ch.searchProposals(new Float32Array(12).fill(NaN), 8, 0.45), /not finite/);
  assert.throws(() => ch.searchProposals(ch.baselineAction(), 0, 0.45), /proposals must be in 1\.\.1000/);
  assert.throws(() => ch.searchProposals(new Float32Array(3), 8, 0.45), /action/);
  ch.delete();
});

test('a step is played to its end before the next action', () => {
  const ch = new M.Character(db, index, 'plane', 8);
  assert.equal(ch.stepping(), false);
  assert.throws(() => ch.playFrame(), /no step is playing/);
  ch.act(ch.baselineAction());
  assert.equal(ch.stepping(), true);
  assert.throws(() => ch.act(ch.baselineAction()), /still playing/);
  assert.ok(Math.abs(ch.frameSeconds() - 1 / 60) < 1e-7);
  let frames = 1;
  while (!ch.playFrame()) ++frames;
  assert.equal(frames, 12);
  assert.equal(ch.stepping(), false);
  assert.equal(ch.lastStep().steps, 1);
  ch.delete();
});

test('plane click rules: a far goal is observed at the training distance, arrival stops the baseline at the goal', () => {
  const ch = new M.Character(db, index, 'plane', 9);
  const rule = ch.clickRule();
  assert.ok(Math.abs(rule.present - 2.5 * Math.SQRT2) < 1e-5, JSON.stringify(rule));
  const layout = JSON.parse(ch.observationLayout());
  const goal = layout.slices.find((s) => s.name === 'goal');
  const scale = layout.params.goal_obs_scale;
  const r = ch.rootPosition();
  ch.setGoal(r[0] + 18, r[2] + 24);  // 30 m away
  const o = ch.observe();
  const seen = Math.hypot(o[goal.begin], o[goal.begin + 1]) / scale;
  assert.ok(Math.abs(seen - rule.present) < 1e-4, `observed ${seen} m`);
  assert.equal(ch.arrived(), false);
  ch.setGoal(r[0] + 1.5, r[2] + 2);
  let steps = 0;
  while (!ch.arrived() && steps < 100) { step(ch, ch.baselineAction()); ++steps; }
  assert.ok(ch.arrived() && ch.stopping(), `arrived after ${steps} steps`);
  for (let i = 0; i < 15; i++) step(ch, ch.arrivalAction());  // 3 s at the target
  const { quality, arrival } = ch.quality();
  assert.equal(arrival.success, true);
  assert.equal(arrival.settled, true, JSON.stringify(arrival));
  assert.ok(arrival.final_distance < 0.5 && arrival.final_speed < 0.2, JSON.stringify(arrival));
  assert.equal(quality.frozen_frames, 0);
  assert.ok(quality.frames > 15 * 12, `${quality.frames} frames measured`);
  ch.setGoal(r[0] + 5, r[2]);
  assert.equal(ch.arrived(), false, 'a new target: the controller acts again');
  const obstacles = new M.Character(db, index, 'obstacles', 1);
  assert.throws(() => obstacles.arrivalAction(), /only the plane task/);
  obstacles.delete();
  ch.delete();
});
