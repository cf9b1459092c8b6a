// Bad input from JS must come back as a JS Error with a readable message, never an abort.
import test from 'node:test';
import assert from 'node:assert/strict';
import { loadMmrl } from './mmrl_module.mjs';

const M = await loadMmrl();

function throwsMmrl(fn, pattern) {
  assert.throws(fn, (e) => e instanceof Error && /^mmrl: /.test(e.message) && (!pattern || pattern.test(e.message)));
}

test('garbage, empty and truncated database bytes throw an Error', () => {
  throwsMmrl(() => M.Database.fromBytes(new Uint8Array(0)));
  throwsMmrl(() => M.Database.fromBytes(new Uint8Array([1, 2, 3, 4, 5, 6, 7, 8, 9, 10])));
  const db = M.Database.synthesize(3, 0.25, false);
  const bytes = db.bytes();
  db.delete();
  throwsMmrl(() => M.Database.fromBytes(bytes.subarray(0, bytes.length >> 1)));
  const flipped = bytes.slice();
  flipped[flipped.length >> 1] ^= 0xff;  // the checksum must catch a changed payload byte
  throwsMmrl(() => M.Database.fromBytes(flipped));
  throwsMmrl(() => M.Database.fromBytes(undefined));
  // The module still works after all those errors.
  const again = M.Database.fromBytes(bytes);
  assert.ok(again.frames() > 0);
  again.delete();
});

test('bad synthesize arguments throw an Error', () => {
  throwsMmrl(() => M.Database.synthesize(-1, 1, true), /seed/);
  throwsMmrl(() => M.Database.synthesize(1.5, 1, true), /seed/);
  throwsMmrl(() => M.Database.synthesize(1, 0, true), /minutes/);
  throwsMmrl(() => M.Database.synthesize(1, NaN, true), /minutes/);
});

test('bad queries, frames and actions throw an Error', () => {
  const db = M.Database.synthesize(3, 0.25, false);
  const index = new M.SearchIndex(db);
  throwsMmrl(() => index.search(new Float32Array(5)), /27/);
  throwsMmrl(() => index.searchBatch(new Float32Array(28)), /n\*27/);
  throwsMmrl(() => M.searchBruteForce(db, [1, 2]), /27/);
  throwsMmrl(() => db.feature(db.frames()), /range/);
  throwsMmrl(() => db.feature(-1), /range/);
  const ch = new M.Character(db, index, 'plane', 1);
  throwsMmrl(() => ch.setGoal(NaN, 0), /finite/);
  throwsMmrl(() => ch.act(new Float32Array(11)), /12/);
  throwsMmrl(() => ch.playFrame(), /no step is playing/);
  throwsMmrl(() => ch.trajectoryWorld(new Float32Array(12).fill(NaN)), /NaN/);
  throwsMmrl(() => new M.Character(db, index, 'swimming', 1), /mode/);
  const other = M.Database.synthesize(4, 0.25, false);
  throwsMmrl(() => new M.Character(other, index, 'plane', 1), /another database/);
  for (const o of [ch, index, db, other]) o.delete();
});
