// The crowd: members sense each other as moving obstacles and the obstacle policy steers them apart
// (fewer collisions with avoidance than without), the HUD shows the crowd's figures, a shared link
// replays the same crowd (it runs in a Worker), and the benchmark prints, at 50 / 200 / 500 / 1000
// members, the main thread's ms per frame and the worker's simulation ms per frame (figures, not asserted).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('crowd: avoidance with the obstacle policy cuts collisions between members; the HUD shows crowd figures', async (t) => {
  const { page, problems } = await openPage(env, 'mode=crowd');
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  assert.equal(await page.evaluate(() => window.__mmrl.policies.obstacles), true, 'the crowd runs the obstacle policy');
  const run = (on) => page.evaluate(async (on) => {
    const h = window.__mmrl;
    await h.setMode('crowd');  // the same start for both
    h.setAvoidance(on);
    await h.simulate(20, 0.1);
    return h.crowdStats ?? null;
  }, on);
  const read = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => r(window.__mmrl.crowdStats)))));
  await run(true);
  const on = await read();
  await run(false);
  const off = await read();
  t.diagnostic(`50 members, 20 s, obstacle policy: avoidance on ${on.collisionsPerMinute.toFixed(1)} collisions/min, ${on.arrivals} arrivals, ${on.timeToTarget.toFixed(1)} s to target; off ${off.collisionsPerMinute.toFixed(1)}/min, ${off.arrivals} arrivals, ${off.timeToTarget.toFixed(1)} s; foot skate ${on.footSkatePlayed.toFixed(2)} -> ${on.footSkateShown.toFixed(2)} cm/frame`);
  assert.ok(on.collisions < 0.7 * off.collisions, `on ${on.collisions} vs off ${off.collisions}`);
  assert.ok(on.arrivals > 20);
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.waitForTimeout(2500);
  await screenshot(page, 'crowd');
  const hud = await page.textContent('#hud');
  for (const k of ['members', 'collisions', 'to target', 'sim / member']) assert.ok(hud.includes(k), hud);
  assert.deepEqual(problems, []);
  await page.close();
});

test('crowd: a shared link (seed, clicks) replays the same crowd; pause and step play one frame', async () => {
  const url = 'mode=crowd&seed=4&clicks=30:2:3';
  const run = async () => {
    const { page, problems } = await openPage(env, url);
    await waitReady(page, 60000);
    await page.evaluate(() => window.__mmrl.setPaused(true));
    const f0 = await page.evaluate(() => window.__mmrl.frameCount());
    await page.evaluate(() => window.__mmrl.stepFrame());
    assert.equal(await page.evaluate(() => window.__mmrl.frameCount()), f0 + 1, 'a step plays one frame');
    await page.evaluate(() => window.__mmrl.simulate(2));
    const r = await page.evaluate(() => ({ roots: window.__mmrl.crowdRoots(), goals: window.__mmrl.crowdGoals(), frame: window.__mmrl.frameCount(), url: location.search }));
    assert.deepEqual(problems, []);
    await page.close();
    return r;
  };
  const a = await run(), b = await run();
  // Member 0's spot is the click itself (the others spiral around it), set at frame 30.
  assert.ok(Math.hypot(a.goals[0] - 2, a.goals[1] - 3) < 1e-5, `goal ${a.goals.slice(0, 2)}`);
  assert.match(decodeURIComponent(a.url), /clicks=30:2:3/);
  assert.match(a.url, /seed=4/);
  assert.equal(a.frame, b.frame);
  assert.deepEqual(a.roots, b.roots, 'the same link, the same crowd');
});

test('crowd benchmark: main thread and worker ms per frame at 50 / 200 / 500 / 1000 members (prints)', async (t) => {
  // A small viewport: software GL spends seconds filling a big one with 1000 people.
  const { page, problems } = await openPage(env, 'mode=crowd', { width: 640, height: 360 });
  await waitReady(page, 60000);
  const rows = [];
  for (const n of [50, 200, 500, 1000]) {
    await page.evaluate((n) => window.__mmrl.setCrowdSize(n), n);
    await page.evaluate(() => window.__mmrl.simulate(1));  // past the stagger of the first steps
    const r = await page.evaluate((k) => window.__mmrl.benchFrames(k), 10);
    assert.equal(await page.evaluate(() => window.__mmrl.stats().agents), n);
    rows.push(`${n}: main thread ${r.mainMs.toFixed(2)} ms/frame (scene update ${r.updateMs.toFixed(2)} + render call ${r.renderMs.toFixed(2)} + asking and taking the frame in), ` +
      `worker ${r.workerMs.toFixed(2)} ms/frame simulated, wall ${r.wallMs.toFixed(2)} ms/frame`);
  }
  t.diagnostic(`crowd benchmark (the worker plays frame k+1 while the main thread draws frame k; 10 frames each, 640 x 360, obstacle policy, foot lock on): ${rows.join('; ')}`);
  assert.ok((await page.evaluate(() => window.__mmrl.allJoints())).every(Number.isFinite));
  assert.deepEqual(problems, []);
  await page.close();
});
