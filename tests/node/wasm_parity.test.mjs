// The wasm build against the native one, on the fixture `mmrl fixture` writes
// (build/fixtures/core.json + core.mmrldb): same database from the synthesizer and from the
// bytes, same features, same search results, same matcher run, within 1e-5.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadMmrl, coreFixture, maxError } from './mmrl_module.mjs';

const TOL = 1e-5;
const M = await loadMmrl();
// Read inside the tests, so a missing fixture fails them with its message.
let fx = null;
const fixture = () => (fx ??= coreFixture());

function checkDatabase(db, label) {
  assert.equal(db.frames(), fx.frames, `${label}: frames`);
  assert.equal(db.joints(), fx.joints, `${label}: joints`);
  assert.deepEqual(db.jointNames(), fx.joint_names, `${label}: joint names`);
  assert.ok(maxError(db.featureMean(), fx.feature_mean) <= TOL, `${label}: feature mean`);
  assert.ok(maxError(db.featureScale(), fx.feature_scale) <= TOL, `${label}: feature scale`);
  let worst = 0;
  fx.feature_frames.forEach((f, i) => { worst = Math.max(worst, maxError(db.feature(f), fx.features[i])); });
  assert.ok(worst <= TOL, `${label}: features differ by ${worst}`);
}

function checkSearch(db) {
  const index = new M.SearchIndex(db);
  const flat = new Float32Array(fx.queries.flat());
  const batch = index.searchBatch(flat);
  fx.queries.forEach((q, i) => {
    const a = index.search(q), b = M.searchBruteForce(db, q);
    for (const [got, want, what] of [[a, fx.index_results[i], 'index'], [b, fx.brute_results[i], 'brute force'],
                                     [{ frame: batch.frames[i], cost: batch.costs[i] }, fx.index_results[i], 'batch']]) {
      assert.ok(Math.abs(got.cost - want.cost) <= TOL * Math.max(1, want.cost), `query ${i} ${what}: cost ${got.cost} vs ${want.cost}`);
      // Equal frames unless another frame ties within the tolerance.
      if (got.frame !== want.frame) {
        const other = M.searchBruteForce(db, q);
        assert.ok(Math.abs(other.cost - want.cost) <= TOL, `query ${i} ${what}: frame ${got.frame} vs ${want.frame}`);
      }
    }
  });
  return index;
}

test('the database from the native bytes equals the native one', () => {
  fixture();
  const db = M.Database.fromBytes(fx.dbBytes);
  assert.equal(db.id(), fx.db_id);
  checkDatabase(db, 'fromBytes');
  assert.deepEqual(db.bytes(), fx.dbBytes, 'serializing again gives the same bytes');
  checkSearch(db).delete();
  db.delete();
});

// The synthesizer's decisions run through libm (sin, cos, exp, atan2), whose last bits differ between
// glibc and Emscripten's musl, so the wasm synthesis is not bit-identical to the native one and its
// content hash differs. That is why the page and the policies use the native database file's bytes
// (checked exactly above). Here: the wasm synthesis is deterministic, has the native structure,
// and the same statistics to a loose tolerance.
test('Database.synthesize in wasm is deterministic and matches the native database in structure and statistics', () => {
  fixture();
  const a = M.Database.synthesize(fx.seed, fx.minutes, fx.mirror);
  const b = M.Database.synthesize(fx.seed, fx.minutes, fx.mirror);
  assert.equal(a.id(), b.id(), 'same seed, same wasm database');
  assert.equal(a.frames(), fx.frames, 'frames');
  assert.equal(a.joints(), fx.joints, 'joints');
  assert.deepEqual(a.jointNames(), fx.joint_names, 'joint names');
  const meanErr = maxError(a.featureMean(), fx.feature_mean);
  assert.ok(meanErr <= 0.1, `feature means differ by ${meanErr}`);
  const scaleErr = maxError(a.featureScale(), fx.feature_scale);
  assert.ok(scaleErr <= 0.1, `feature scales differ by ${scaleErr}`);
  a.delete(); b.delete();
});

test('a matcher run follows the native root path', () => {
  fixture();
  const db = M.Database.fromBytes(fx.dbBytes);
  const index = new M.SearchIndex(db);
  const run = fx.matcher;
  const m = new M.Matcher(index, true);
  m.reset(run.start_frame, ...run.start_position, run.start_yaw);
  run.trajectories.forEach((t, s) => {
    assert.equal(m.searchAndTransition(t).frame, run.searched_frames[s], `step ${s}: searched frame`);
    for (let k = 0; k < run.advances_per_step; ++k) m.advance(run.dt);
    assert.equal(m.frame(), run.frames[s], `step ${s}: frame`);
    const e = maxError(m.rootPosition(), run.root_positions[s]);
    assert.ok(e <= TOL, `step ${s}: root position off by ${e}`);
    assert.ok(maxError([m.rootYaw()], [run.root_yaws[s]]) <= TOL, `step ${s}: yaw`);
    const hips = m.positions().slice(3, 6);
    assert.ok(maxError(hips, run.hip_positions[s]) <= TOL, `step ${s}: hips`);
  });
  m.delete(); index.delete(); db.delete();
});

// One step function: the native env as the trainer steps it and the page's Character, replaying the
// same actions from the same seed, play the same frames, the same events and the same outcome.
test('the page\'s Character plays the native env\'s episodes frame for frame', () => {
  fixture();
  const db = M.Database.fromBytes(fx.dbBytes);
  const index = new M.SearchIndex(db);
  assert.equal(fx.episodes.length, 3, 'a plane episode, an obstacle episode, one that ends in a collision');
  assert.ok(fx.episodes[2].steps.at(-1).collision);
  for (const ep of fx.episodes) {
    const ch = new M.Character(db, index, ep.task, ep.seed);
    assert.equal(ch.frame(), ep.start_frame, `${ep.task}: start frame`);
    assert.ok(maxError([ch.rootYaw()], [ep.start_yaw]) <= 1e-6, `${ep.task}: start heading`);
    const g = ch.goal();
    assert.ok(maxError([g[0], g[2]], ep.goal) <= 1e-6, `${ep.task}: goal ${g[0]}, ${g[2]} vs ${ep.goal}`);
    ep.steps.forEach((want, s) => {
      const action = ep.actions[s].map((v) => v ?? NaN);  // JSON null: the NaN the native run sent
      ch.act(action);
      const frames = [];
      let worst = 0;
      for (let over = false; !over;) {
        over = ch.playFrame();
        frames.push(ch.frame());
        const r = ch.rootPosition(), w = want.roots[frames.length - 1];
        if (w) worst = Math.max(worst, maxError([r[0], r[2]], w));
      }
      assert.deepEqual(frames, want.frames, `${ep.task} step ${s}: frames`);
      assert.ok(worst <= 1e-4, `${ep.task} step ${s}: root off by ${worst}`);
      const got = ch.lastStep();
      for (const k of ['done', 'success', 'collision', 'timeout', 'hits', 'rejected'])
        assert.equal(got[k], want[k], `${ep.task} step ${s}: ${k}`);
      assert.ok(Math.abs(got.reward - want.reward) <= 1e-4 * Math.max(1, Math.abs(want.reward)), `${ep.task} step ${s}: reward`);
    });
    const last = ep.steps[ep.steps.length - 1];
    console.log(`# ${ep.task}: ${ep.steps.length} steps, ${last.success ? 'success' : last.collision ? 'collision' : last.timeout ? 'timeout' : 'running'}`);
    ch.delete();
  }
  index.delete(); db.delete();
});
