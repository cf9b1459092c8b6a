// The crowd: members sense each other as moving obstacles and the obstacle policy steers them apart
// (fewer collisions with avoidance than without), the HUD shows the crowd's figures, and the benchmark
// prints simulation and drawing per frame at 50 / 200 / 500 / 1000 members (figures, not asserted).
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

test('crowd benchmark: simulation + drawing per frame at 50 / 200 / 500 / 1000 members (prints)', async (t) => {
  // A small viewport: software GL spends seconds filling a big one with 1000 people.
  const { page, problems } = await openPage(env, 'mode=crowd', { width: 640, height: 360 });
  await waitReady(page, 60000);
  const rows = [];
  for (const n of [50, 200, 500, 1000]) {
    await page.evaluate((n) => window.__mmrl.setCrowdSize(n), n);
    await page.evaluate(() => window.__mmrl.simulate(1));  // past the stagger of the first steps
    const r = await page.evaluate((k) => window.__mmrl.benchFrames(k), n >= 500 ? 10 : 30);
    assert.equal(await page.evaluate(() => window.__mmrl.stats().agents), n);
    rows.push(`${n}: sim ${r.simMs.toFixed(2)} + scene update ${r.updateMs.toFixed(2)} + render call ${r.renderMs.toFixed(2)} = ${(r.simMs + r.updateMs + r.renderMs).toFixed(2)} ms/frame`);
  }
  t.diagnostic(`crowd benchmark (30 frames each, 10 at 500 and 1000, 640 x 360, obstacle policy, foot lock on): ${rows.join('; ')}`);
  assert.ok((await page.evaluate(() => window.__mmrl.allJoints())).every(Number.isFinite));
  assert.deepEqual(problems, []);
  await page.close();
});
