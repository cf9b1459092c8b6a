// The character a person recognises and drives: the skinned mannequin with foot lock on by default (foot
// skate shown below the animation's, and equal to it when switched off), the CMU data set loaded when
// picked (its own policy, nothing of it in the default download), and the keyboard / stick controller.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('foot lock: on by default, switchable, skate measured before and after it', async (t) => {
  const { page, problems } = await openPage(env, 'controller=baseline');
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  const walk = (lock) => page.evaluate(async (lock) => {
    const h = window.__mmrl;
    h.setFootLock(lock);
    h.clearFootSkate();
    for (let i = 0; i < 4; i++) { const r = h.rootPosition(); h.setTarget(r[0] + (i % 2 ? -4 : 4), r[2] + 3); await h.simulate(3); }
    return h.footSkate();
  }, lock);
  const on = await walk(true), off = await walk(false);
  t.diagnostic(`page foot skate (synthesized set, baseline, 12 s): played ${on.played.toFixed(3)} cm/frame, shown with foot lock ${on.shown.toFixed(3)}; lock off: shown ${off.shown.toFixed(3)} = played ${off.played.toFixed(3)}`);
  assert.ok(on.samples > 100);
  assert.ok(on.shown < 0.5 * on.played, JSON.stringify(on));
  assert.ok(Math.abs(off.shown - off.played) < 1e-9, JSON.stringify(off));
  assert.match(await page.textContent('#hud'), /foot skate/);
  assert.deepEqual(problems, []);
  await page.close();
});

test('data set switch: CMU motion capture loads on demand with its own plane and obstacle policies', async (t) => {
  const { page, problems, requests } = await openPage(env);
  await waitReady(page, 60000);
  assert.ok(!requests.some((u) => /cmu/.test(u)), 'nothing of the CMU set in the default page');
  const before = await page.evaluate(() => window.__mmrl.database);
  await page.evaluate(() => window.__mmrl.setDataset('cmu'));
  const after = await page.evaluate(() => window.__mmrl.database);
  const ms = await page.evaluate(() => window.__mmrl.timings.datasetSwitchMs);
  t.diagnostic(`switch to CMU: ${Math.round(ms)} ms (download, gunzip, index, policy); ${after.frames} frames, ${after.joints} joints, id ${after.id}`);
  assert.notEqual(after.id, before.id);
  assert.equal(after.name, 'cmu');
  assert.equal(await page.evaluate(() => window.__mmrl.policies.plane), true, 'the CMU plane policy');
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'rl');
  assert.match(page.url(), /dataset=cmu/);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  const r = await page.evaluate(() => window.__mmrl.rootPosition());
  await page.evaluate(([x, z]) => window.__mmrl.setTarget(x + 3, z + 3), r);
  await page.evaluate(() => window.__mmrl.simulate(6));
  assert.ok(await page.evaluate(() => window.__mmrl.goalDistance()) < 1.0, 'the CMU policy walks to the target');
  assert.ok((await page.evaluate(() => window.__mmrl.joints())).every(Number.isFinite));
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.waitForTimeout(2500);
  await screenshot(page, 'cmu-closeup');
  await page.evaluate(() => window.__mmrl.setMode('crowd'));
  assert.equal(await page.evaluate(() => window.__mmrl.policies.obstacles), true, 'the CMU obstacle policy drives its crowd');
  await page.waitForTimeout(3000);
  await screenshot(page, 'cmu-crowd');
  assert.deepEqual(problems, []);
  await page.close();
});

test('keyboard: a key takes the character over and walks it the way the camera looks', async () => {
  const { page, problems } = await openPage(env);
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.keyboard.down('KeyW');
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'steer');
  await page.waitForTimeout(200);  // a drawn frame reads the keys
  const c = await page.evaluate(() => window.__mmrl.camera());
  const p0 = await page.evaluate(() => window.__mmrl.rootPosition());
  // 4 s from standing: the data's start-up steps come first (no clip is skipped into mid-stride).
  await page.evaluate(() => window.__mmrl.simulate(4));
  await page.keyboard.up('KeyW');
  const p1 = await page.evaluate(() => window.__mmrl.rootPosition());
  // Forward: from the camera towards its target, on the ground.
  const fx = c.target[0] - c.position[0], fz = c.target[2] - c.position[2], fl = Math.hypot(fx, fz);
  const along = ((p1[0] - p0[0]) * fx + (p1[2] - p0[2]) * fz) / fl;
  assert.ok(along > 2, `walked ${along.toFixed(2)} m forward`);
  assert.equal(await page.isVisible('#stick'), true, 'the touch stick shows with the steering controller');
  // The stick (the test drives it like a touch would): right on the screen.
  await page.evaluate(() => window.__mmrl.steer(1, 0));
  await page.waitForTimeout(200);
  const q0 = await page.evaluate(() => window.__mmrl.rootPosition());
  await page.evaluate(() => window.__mmrl.simulate(3));
  await page.evaluate(() => window.__mmrl.steer(null));
  const q1 = await page.evaluate(() => window.__mmrl.rootPosition());
  const rx = -fz / fl, rz = fx / fl;
  const right = (q1[0] - q0[0]) * rx + (q1[2] - q0[2]) * rz;
  assert.ok(right > 2, `walked ${right.toFixed(2)} m to the right`);
  assert.deepEqual(problems, []);
  await page.close();
});
