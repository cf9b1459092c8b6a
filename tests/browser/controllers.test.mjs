// Controller switch: an ONNX policy served by the test (a small linear model written here) drives the
// character through onnxruntime-web; switching to the baseline and back keeps the character moving.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady } from './helpers.mjs';
import { linearPolicyOnnx } from './onnx_writer.mjs';

let env, obsSize = 0;
const routes = {};
before(async () => {
  env = await launch({ routes });
  // The observation size comes from the page itself (a page without a policy reports it).
  const { page } = await openPage(env);
  await waitReady(page);
  obsSize = await page.evaluate(() => window.__mmrl.observationSize());
  await page.close();
  // A deterministic small policy: a bias that asks for walking forward, plus a little of the observation.
  const W = Float32Array.from({ length: obsSize * 12 }, (_, i) => Math.sin(i * 1.7) * 0.05);
  const b = Float32Array.from([0, 0.3, 0, 0.6, 0, 0.9, 0, 1, 0, 1, 0, 1]);
  routes['/test/linear.onnx'] = linearPolicyOnnx(obsSize, W, b);  // the server reads routes per request
});
after(async () => { await env?.close(); });

const finite = (a) => a.every(Number.isFinite);

test('the RL controller runs the ONNX policy, and switching controllers works', async () => {
  const { page, problems } = await openPage(env, 'policy=test/linear.onnx&speed=4');
  await waitReady(page);
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'rl');
  await page.evaluate(() => window.__mmrl.simulate(2));
  const rl = await page.evaluate(() => window.__mmrl.stats());
  assert.ok(rl.policyRuns >= 10, `the policy ran at the RL step rate (${rl.policyRuns} runs in 2 s)`);
  assert.match(await page.textContent('#hud'), /policy\s*[\d.]+ ms/);

  await page.evaluate(() => window.__mmrl.setController('baseline'));
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'baseline');
  const p0 = await page.evaluate(() => window.__mmrl.rootPosition());
  await page.evaluate(() => { window.__mmrl.setTarget(window.__mmrl.rootPosition()[0] + 4, window.__mmrl.rootPosition()[2]); return window.__mmrl.simulate(3); });
  const p1 = await page.evaluate(() => window.__mmrl.rootPosition());
  assert.ok(Math.hypot(p1[0] - p0[0], p1[2] - p0[2]) > 0.5, 'the baseline moves the character');
  await page.waitForTimeout(200);
  assert.match(await page.textContent('#hud'), /policy\s*baseline/);

  await page.evaluate(() => window.__mmrl.setController('rl'));
  await page.evaluate(() => window.__mmrl.simulate(2));
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'rl');
  assert.ok(finite(await page.evaluate(() => window.__mmrl.joints())));
  assert.deepEqual(problems, []);
  await page.close();
});

test('without a policy the page uses the baseline and says so', async () => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  const policies = await page.evaluate(() => window.__mmrl.policies);
  if (policies.plane) {  // a trained policy ships: the RL controller is the default then
    assert.equal(await page.evaluate(() => window.__mmrl.controller), 'rl');
  } else {
    assert.equal(await page.evaluate(() => window.__mmrl.controller), 'baseline');
    assert.match(await page.textContent('#notices'), /policy/i);
    await assert.rejects(page.evaluate(() => window.__mmrl.setController('rl')), /no RL policy/);
  }
  assert.deepEqual(problems, []);
  await page.close();
});
