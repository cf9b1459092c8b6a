// Seeing why a frame was chosen: pause and step (one frame, one RL step), the timeline scrubbing back,
// the inspector (query vs matched features, cost per block, ghost candidates) and the state in the URL
// replaying the same episode.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('pause, step a frame and an RL step, scrub back; the inspector shows costs and ghosts', async () => {
  const { page, problems } = await openPage(env);
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.evaluate(() => window.__mmrl.simulate(2));
  const f0 = await page.evaluate(() => window.__mmrl.frameCount());
  await page.evaluate(() => window.__mmrl.stepFrame());
  assert.equal(await page.evaluate(() => window.__mmrl.frameCount()), f0 + 1);
  const s0 = await page.evaluate(() => window.__mmrl.lastStep().steps);
  await page.evaluate(() => window.__mmrl.stepRl());
  assert.equal(await page.evaluate(() => window.__mmrl.lastStep().steps), s0 + 1, 'one RL step finished');
  await page.evaluate(() => window.__mmrl.setInspector(true));
  await page.evaluate(() => window.__mmrl.stepRl());
  await page.waitForTimeout(300);
  const info = await page.evaluate(() => window.__mmrl.inspection);
  assert.equal(info.candidates.length, 4);
  for (let k = 1; k < 4; k++) assert.ok(info.candidates[k].cost >= info.candidates[k - 1].cost);
  const text = await page.textContent('#inspector');
  for (const k of ['trajectory pos', 'hip vel', 'Next best']) assert.ok(text.includes(k), text);
  await page.waitForTimeout(800);
  await screenshot(page, 'inspector');
  // Scrub back 1 s: the frame box says so, the simulation stays where it is.
  const t = await page.evaluate(() => window.__mmrl.simTime());
  await page.evaluate(() => window.__mmrl.scrub(-1));
  await page.waitForTimeout(200);
  assert.match(await page.textContent('#frame'), /replay -1\.00 s/);
  assert.equal(await page.evaluate(() => window.__mmrl.simTime()), t);
  assert.deepEqual(problems, []);
  await page.close();
});

test('the URL holds seed, mode, controller and clicks: a shared link replays the same episode', async () => {
  const { page, problems } = await openPage(env, 'seed=3&controller=baseline');
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.evaluate(() => window.__mmrl.simulate(1));
  await page.evaluate(() => { const r = window.__mmrl.rootPosition(); window.__mmrl.setTarget(r[0] - 2, r[2] + 3); });
  await page.evaluate(() => window.__mmrl.simulate(3));
  const url = page.url(), frame = await page.evaluate(() => window.__mmrl.frameCount());
  const end = await page.evaluate(() => window.__mmrl.rootPosition());
  assert.match(url, /seed=3/); assert.match(url, /controller=baseline/); assert.match(decodeURIComponent(url), /clicks=\d+:/);
  const copy = await env.browser.newPage();
  await copy.goto(url);
  await waitReady(copy, 60000);
  await copy.evaluate(() => window.__mmrl.setPaused(true));
  const done = await copy.evaluate(() => window.__mmrl.frameCount());
  await copy.evaluate(async (n) => { for (let i = 0; i < n; i++) await window.__mmrl.stepFrame(); }, frame - done);
  const replay = await copy.evaluate(() => window.__mmrl.rootPosition());
  assert.ok(Math.hypot(replay[0] - end[0], replay[2] - end[2]) < 1e-4, `replayed ${replay} vs ${end}`);
  await copy.close();
  assert.deepEqual(problems, []);
  await page.close();
});
