// The wasm Crowd and the Character's display, steering and inspector bindings: what the page draws and
// drives. The crowd driven by the shipped obstacle policy (onnxruntime-web, as the page runs it)
// collides less with avoidance on than off; the figures print.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as ort from 'onnxruntime-web';
import { loadMmrl, root } from './mmrl_module.mjs';

const M = await loadMmrl();
const db = M.Database.synthesize(11, 1, true);
const index = new M.SearchIndex(db);
const J = db.joints();

function step(ch, action) {
  ch.act(action);
  while (!ch.playFrame());
}

test('Character: skin and foot lock, steering, inspector', () => {
  const ch = new M.Character(db, index, 'plane', 3);
  assert.equal(ch.footLock(), true, 'on by default');
  assert.equal(ch.skin().length, J * 12);
  assert.throws(() => ch.inspect(4, 10), /nothing has been searched/);
  const r = ch.rootPosition();
  ch.setGoal(r[0] + 4, r[2] + 3);
  for (let s = 0; s < 20; ++s) step(ch, ch.baselineAction());
  assert.ok(ch.skin().every(Number.isFinite));
  const skate = ch.footSkate();
  assert.ok(skate.samples > 50);
  assert.ok(skate.shown < 0.5 * skate.played, `foot lock: ${skate.shown} vs ${skate.played} cm/frame`);
  ch.setFootLock(false);
  ch.clearFootSkate();
  for (let s = 0; s < 10; ++s) step(ch, ch.baselineAction());
  const off = ch.footSkate();
  assert.ok(Math.abs(off.shown - off.played) < 1e-9, 'off: the pose shown is the animation');
  assert.deepEqual(Array.from(ch.shownPositions()), Array.from(ch.positions()));

  // Inspector: the first candidate is what the search chose (brute force's best), costs ascend.
  const info = ch.inspect(5, 20);
  assert.equal(info.query.length, 27);
  assert.equal(info.candidates.length, 5);
  assert.equal(info.ghosts.length, 5 * J * 12);
  const best = M.searchBruteForce(db, info.query);
  assert.equal(info.candidates[0].frame, best.frame);
  for (let k = 1; k < 5; ++k) assert.ok(info.candidates[k].cost >= info.candidates[k - 1].cost);
  const sum = info.candidates[0].blocks.reduce((a, b) => a + b, 0);
  assert.ok(Math.abs(sum - info.candidates[0].cost) < 1e-3 * Math.max(1, sum));
  assert.deepEqual(Array.from(ch.frameBlocks(info.candidates[0].frame)), Array.from(info.candidates[0].blocks));
  assert.throws(() => ch.frameBlocks(-1), /out of range/);

  // Steering: pushing along world +X moves the character along +X.
  const x0 = ch.rootPosition()[0];
  for (let s = 0; s < 15; ++s) step(ch, ch.steeringAction(1.5, 0, 1, 0));
  assert.ok(ch.rootPosition()[0] - x0 > 2, `moved ${ch.rootPosition()[0] - x0} m along +X`);
  assert.throws(() => ch.steeringAction(NaN, 0, 0, 1), /finite/);
  ch.delete();
});

// Plays `seconds` of a crowd, the obstacle policy (or the baseline) acting for idle members.
async function playCrowd(crowd, seconds, session) {
  const frames = Math.round(seconds / crowd.frameSeconds()), n = crowd.observationSize();
  for (let f = 0; f < frames; ++f) {
    const k = crowd.idleCount();
    if (k) {
      if (session) {
        const obs = Float32Array.from(crowd.observeIdle());
        const out = await session.run({ [session.inputNames[0]]: new ort.Tensor('float32', obs, [k, n]) });
        const name = session.outputNames.find((o) => /^(action|actions|mean|mu)$/i.test(o)) || session.outputNames[0];
        crowd.actIdle(out[name].data);
      } else {
        crowd.actIdle(Float32Array.from(crowd.baselineIdle()));
      }
    }
    crowd.playFrame();
  }
  return crowd.stats();
}

test('Crowd: the obstacle policy avoids other members (fewer collisions than without the sensor)', async () => {
  const bytes = fs.readFileSync(path.join(root, 'web/public/policies/obstacles.onnx'));
  ort.env.wasm.numThreads = 1;
  const session = await ort.InferenceSession.create(bytes);
  const shipped = M.Database.fromBytes(new Uint8Array(fs.readFileSync(path.join(root, 'web/public/data/default.mmrldb'))));
  const idx = new M.SearchIndex(shipped);
  const figures = {};
  for (const avoidance of [true, false]) {
    const crowd = new M.Crowd(shipped, idx, 40, 5, { avoidance, spacing: 2.0 });
    const s = await playCrowd(crowd, 40, session);
    assert.ok(crowd.roots().every(Number.isFinite));
    figures[avoidance ? 'on' : 'off'] = s;
    crowd.delete();
  }
  console.log(`crowd of 40, obstacle policy, 40 s: avoidance on ${figures.on.collisionsPerMinute.toFixed(1)} collisions/min ` +
    `(${figures.on.arrivals} arrivals, ${figures.on.timeToTarget.toFixed(1)} s to target), off ${figures.off.collisionsPerMinute.toFixed(1)}/min ` +
    `(${figures.off.arrivals} arrivals, ${figures.off.timeToTarget.toFixed(1)} s); foot skate ${figures.on.footSkatePlayed.toFixed(2)} -> ${figures.on.footSkateShown.toFixed(2)} cm/frame`);
  assert.ok(figures.on.collisions < 0.7 * figures.off.collisions, 'avoidance cuts collisions');
  assert.ok(figures.on.arrivals > 20, 'and members still reach their goals');
  assert.ok(figures.on.footSkateShown < figures.on.footSkatePlayed);
  idx.delete(); shipped.delete();
});

test('Crowd: bad input is refused, the crowd stays usable', () => {
  const crowd = new M.Crowd(db, index, 6, 1, {});
  assert.throws(() => crowd.playFrame(), /act_idle first|waiting/);
  assert.throws(() => crowd.actIdle(new Float32Array(3)), /actions/);
  assert.throws(() => crowd.setGoal(99, 0, 0), /out of range/);
  assert.throws(() => crowd.setGoal(0, NaN, 0), /finite/);
  assert.throws(() => new M.Crowd(db, index, 0, 1, {}), /members/);
  crowd.actIdle(Float32Array.from(crowd.baselineIdle()));
  crowd.playFrame();
  assert.equal(crowd.skin().length, 6 * J * 12);
  crowd.delete();
});

// Plays frames (the baseline acting for idle members) until member i is idle again; returns the frames played.
function playUntilIdle(crowd, i) {
  for (let f = 1; f < 1000; ++f) {
    crowd.playFrame();
    if (Array.from(crowd.idle()).includes(i)) return f;
    if (crowd.idleCount()) crowd.actIdle(Float32Array.from(crowd.baselineIdle()));
  }
  throw new Error(`member ${i} never finished its step`);
}

test('Crowd.inspect: a member\'s last search - the query it searched, the frame it matched, candidates posed where it stands', () => {
  const crowd = new M.Crowd(db, index, 9, 4, {});
  assert.throws(() => crowd.inspect(0, 4, 20), /not searched/);
  assert.equal(crowd.searchSteps(0), 0);
  assert.throws(() => crowd.inspect(9, 4, 20), /out of range/);
  const i = crowd.idle()[0];
  crowd.actIdle(Float32Array.from(crowd.baselineIdle()));
  const first = crowd.inspect(i, 4, 20);
  assert.equal(first.member, i);
  assert.equal(first.steps, 1);
  assert.equal(crowd.searchSteps(i), 1);
  assert.equal(first.playing, first.frame, 'no frame played since the step started');

  // Its next step searches a trajectory we choose: the query is [c of the frame playing, that trajectory].
  const played = playUntilIdle(crowd, i);
  const before = crowd.inspect(i, 4, 20);
  assert.deepEqual(Array.from(before.query), Array.from(first.query), 'unchanged until the member searches again');
  assert.ok(before.playing !== before.frame && played > 0);
  const idle = Array.from(crowd.idle()), actions = Float32Array.from(crowd.baselineIdle());
  const wanted = Array.from(db.feature(before.frame)).slice(15);
  actions.set(wanted, 12 * idle.indexOf(i));
  crowd.actIdle(actions);
  const info = crowd.inspect(i, 4, 20);
  assert.equal(info.steps, 2);
  assert.deepEqual(Array.from(info.query).slice(0, 15), Array.from(db.feature(before.playing)).slice(0, 15));
  assert.deepEqual(Array.from(info.query).slice(15), wanted);
  // Matched frame, its features and cost per block; the candidates are brute force's best, ascending.
  assert.equal(info.frame, info.playing);
  assert.deepEqual(Array.from(info.feature), Array.from(db.feature(info.frame)));
  const matched = info.blocks.reduce((a, b) => a + b, 0);
  assert.equal(info.candidates[0].frame, M.searchBruteForce(db, info.query).frame);
  assert.ok(matched >= info.candidates[0].cost - 1e-4, `the matched frame costs ${matched}, the best ${info.candidates[0].cost}`);
  for (let k = 1; k < 4; ++k) assert.ok(info.candidates[k].cost >= info.candidates[k - 1].cost);
  // Ghosts: each candidate's root joint stands where the member stands.
  const roots = crowd.roots();
  assert.deepEqual(Array.from(info.root), [roots[4 * i], roots[4 * i + 1], roots[4 * i + 2]]);
  assert.equal(info.ghosts.length, 4 * J * 12);
  for (let k = 0; k < 4; ++k) {
    const g = info.ghosts.subarray(k * J * 12);
    assert.ok(Math.hypot(g[3] - info.root[0], g[11] - info.root[1]) < 1e-4, `ghost ${k} at ${g[3]}, ${g[11]}`);
  }
  crowd.delete();
});
