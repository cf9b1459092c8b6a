// A real mouse click on the ground sets the target, and the character walks there.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

// Clicks the ground point (x, z) where it shows on screen; returns the target the page set.
async function clickGround(page, x, z) {
  const p = await page.evaluate(([x, z]) => window.__mmrl.groundToScreen(x, z), [x, z]);
  assert.ok(p.visible, 'target point is on screen');
  await page.mouse.click(p.x, p.y);
}

for (const controller of ['baseline', 'rl']) {
  test(`clicking the ground: the ${controller} controller reaches the target within 15 s simulated`, async (t) => {
    const { page, problems } = await openPage(env, 'speed=6');
    await waitReady(page);
    const hasPolicy = await page.evaluate(() => window.__mmrl.policies.plane);
    assert.ok(controller !== 'rl' || hasPolicy, 'the page loaded web/public/policies/plane.onnx');
    await page.evaluate((c) => { window.__mmrl.setController(c); window.__mmrl.setPaused(true); }, controller);
    await page.waitForTimeout(200);
    const root = await page.evaluate(() => window.__mmrl.rootPosition());
    const goal = [root[0] + 1.5, root[2] + 3.0];
    await clickGround(page, ...goal);
    // The target the click set (the picked ground point, a few cm from `goal`): the character stops at it.
    await page.waitForFunction((g) => Math.hypot(window.__mmrl.goal()[0] - g[0], window.__mmrl.goal()[2] - g[1]) < 0.5, goal, { timeout: 10000 });
    const set = await page.evaluate(() => window.__mmrl.goal());
    const target = [set[0], set[2]];
    const start = await page.evaluate(() => window.__mmrl.simTime());
    await page.evaluate(() => window.__mmrl.setPaused(false));
    // The page runs faster than real time (speed=6); poll the simulated state.
    let reached = null;
    const deadline = Date.now() + 60000;
    while (Date.now() < deadline) {
      const s = await page.evaluate(() => ({ t: window.__mmrl.simTime(), p: window.__mmrl.rootPosition() }));
      const d = Math.hypot(s.p[0] - target[0], s.p[2] - target[1]);
      if (d < 0.5) { reached = s.t - start; break; }
      if (s.t - start > 15) break;
      await page.waitForTimeout(50);
    }
    t.diagnostic(`reached in ${reached?.toFixed(2)} s simulated`);
    assert.ok(reached !== null && reached <= 15, 'root within 0.5 m of the clicked point within 15 s simulated');
    await screenshot(page, `target-${controller}`);
    assert.deepEqual(problems, []);
    await page.close();
  });
}

test('a click off the ground (the sky) changes nothing and shows a hint', async () => {
  const { page } = await openPage(env);
  await waitReady(page);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  const before = await page.evaluate(() => window.__mmrl.goalDistance());
  await page.mouse.click(400, 3);  // top edge: sky above the horizon
  await page.waitForSelector('#hint:not([hidden])', { timeout: 10000 });  // a loaded machine delays the click's handling
  assert.match(await page.textContent('#hint'), /ground/);
  const afterClick = await page.evaluate(() => window.__mmrl.goalDistance());
  assert.equal(afterClick, before);
  await page.close();
});
