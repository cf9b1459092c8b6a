// Obstacle and crowd modes: long simulated runs stay finite; screenshots of each mode.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

// Whether the panel shows the control named `name`.
const panelShows = (page, name) => page.evaluate((n) => [...document.querySelectorAll('.lil-gui .lil-controller')]
  .some((c) => c.querySelector('.lil-name')?.textContent === n && c.offsetParent !== null), name);

// Simulates `seconds` in 1 s pieces and checks every joint of every character after each.
async function runFinite(page, seconds) {
  for (let s = 0; s < seconds; s++) {
    const bad = await page.evaluate(async () => {
      await window.__mmrl.simulate(1);
      return window.__mmrl.allJoints().filter((v) => !Number.isFinite(v)).length;
    });
    assert.equal(bad, 0, `non-finite joint values after ${s + 1} s`);
  }
}

test('obstacle mode runs 60 s simulated with no NaN in any joint', async (t) => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  assert.equal(await panelShows(page, 'playback speed'), true);
  assert.equal(await panelShows(page, 'obstacle level'), false, 'the obstacle settings are hidden in the plane mode');
  await page.evaluate(async () => { window.__mmrl.setPaused(true); await window.__mmrl.setMode('obstacles'); window.__mmrl.setLevel(3); });
  assert.equal(await page.evaluate(() => window.__mmrl.mode), 'obstacles');
  assert.equal(await panelShows(page, 'obstacle level'), true);
  assert.equal(await panelShows(page, 'look-ahead search'), true);
  // The marker stands on the env's own goal, from the first episode on and after every reset.
  const markerOnGoal = async (when) => {
    // A few drawn frames, then paused: the marker is where the last frame drew it.
    await page.evaluate(() => window.__mmrl.setPaused(false));
    await page.waitForTimeout(300);
    await page.evaluate(() => window.__mmrl.setPaused(true));
    await page.waitForTimeout(100);
    const [m, g] = await page.evaluate(() => [window.__mmrl.markerPosition(), window.__mmrl.goal()]);
    assert.ok(Math.hypot(m[0] - g[0], m[1] - g[2]) < 1e-4, `${when}: marker ${m} vs goal ${g}`);
  };
  await markerOnGoal('first episode');
  await runFinite(page, 60);
  await markerOnGoal('after 60 s');
  const counts = await page.evaluate(() => window.__mmrl.counts());
  t.diagnostic(`episodes ended in 60 s: ${JSON.stringify(counts)}`);
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.waitForTimeout(800);
  await screenshot(page, 'obstacles');
  assert.deepEqual(problems, []);
  await page.close();
});

test('obstacle mode: the run-time search plays a sample only when the action would collide; it switches off', async (t) => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  await page.evaluate(async () => {
    const h = window.__mmrl;
    h.setPaused(true); await h.setMode('obstacles'); h.setLevel(10); h.setController('rl');
  });
  await page.evaluate(() => window.__mmrl.simulate(20));
  const on = await page.evaluate(() => window.__mmrl.searchStats());
  assert.equal(on.on, true, 'on by default with the RL policy');
  assert.ok(on.steps >= 90, `${on.steps} searched steps in 20 s`);  // one per 0.2 s step
  assert.ok(on.sampled > 0 && on.sampled < on.steps, `a sample in ${on.sampled} of ${on.steps} steps`);
  assert.ok(Number.isFinite(on.ms) && on.ms > 0);
  t.diagnostic(`search: a sample in ${on.sampled} of ${on.steps} steps, look-ahead ${(on.totalMs / on.steps).toFixed(2)} ms per step on average, ${on.worstMs.toFixed(1)} ms at worst`);
  await page.evaluate(() => { window.__mmrl.setSearch(false); });
  await page.evaluate(() => window.__mmrl.simulate(5));
  const off = await page.evaluate(() => window.__mmrl.searchStats());
  assert.equal(off.on, false);
  assert.equal(off.steps, on.steps, 'no search while it is off');
  assert.equal(off.declined, false, 'no declined trajectory is shown');
  await page.evaluate(() => { window.__mmrl.setController('baseline'); window.__mmrl.setSearch(true); });
  assert.equal(await page.evaluate(() => window.__mmrl.searchStats().on), false, 'the baseline is never searched');
  assert.deepEqual(problems, []);
  await page.close();
});

test('crowd mode: 50 characters with their own targets stay finite and spread out', async (t) => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  await page.evaluate(async () => { window.__mmrl.setPaused(true); await window.__mmrl.setMode('crowd'); });
  assert.equal(await page.evaluate(() => window.__mmrl.stats().agents), 50);
  await runFinite(page, 10);
  const roots = await page.evaluate(() => {
    const r = window.__mmrl.crowdRoots(), n = window.__mmrl.stats().agents;
    return Array.from({ length: n }, (_, i) => [r[4 * i], r[4 * i + 1]]);
  });
  const xs = roots.map((r) => r[0]), zs = roots.map((r) => r[1]);
  assert.ok(Math.max(...xs) - Math.min(...xs) > 2 && Math.max(...zs) - Math.min(...zs) > 2, 'the crowd walks apart');
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.waitForTimeout(800);
  t.diagnostic(`crowd: ${JSON.stringify(await page.evaluate(() => window.__mmrl.stats()))}`);
  await screenshot(page, 'crowd');
  assert.deepEqual(problems, []);
  await page.close();
});
