// The skeleton and roles a character's body is built on, read through the wasm Database: the CMU set's
// (subject 16's rig, built by scripts/make-demo-data.sh) and the synthesized default's.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { loadMmrl, root } from './mmrl_module.mjs';

for (const [name, hand] of [['cmu', 'lhand'], ['default', 'LeftHand']]) {
  test(`${name} database: joint offsets and upper-body roles`, async () => {
    const file = path.join(root, 'web/public/data', `${name}.mmrldb`);
    assert.ok(fs.existsSync(file), `${file} is missing: run scripts/make-demo-data.sh`);
    const m = await loadMmrl();
    const db = m.Database.fromBytes(new Uint8Array(fs.readFileSync(file)));
    try {
      const names = db.jointNames();
      const offsets = db.jointOffsets();
      assert.equal(offsets.length, 3 * names.length);
      const roles = db.roles();
      for (const r of ['hips', 'left_foot', 'right_foot', 'head', 'chest', 'left_arm', 'left_forearm', 'left_hand', 'right_hand'])
        assert.ok(Number.isInteger(roles[r]) && roles[r] > 0 && roles[r] < names.length, `role ${r}`);
      assert.equal(names[roles.left_hand], hand);
      // Bones have lengths a person has: a forearm (elbow to wrist) of 20-35 cm.
      const j = roles.left_hand;
      const len = Math.hypot(offsets[3 * j], offsets[3 * j + 1], offsets[3 * j + 2]);
      assert.ok(len > 0.2 && len < 0.35, `forearm ${len} m`);
    } finally {
      db.delete();
    }
  });
}
