// Seeing why a frame was chosen: pause and step (one frame, one RL step), the timeline scrubbing back,
// the inspector (query vs matched features, cost per block, ghost candidates) for the character and for
// a crowd member picked with a click, and the state in the URL replaying the same episode.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot, quickClick } from './helpers.mjs';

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

test('the crowd: a click on a member inspects it - its last search as the worker reports it, ghosts at its feet, the HUD on it', async () => {
  const { page, problems } = await openPage(env, 'mode=crowd&seed=2');
  await waitReady(page, 60000);
  const h = (fn, arg) => page.evaluate(fn, arg);
  await h(() => window.__mmrl.setPaused(true));
  await h(() => window.__mmrl.simulate(1.5));  // every member has searched (the first steps are staggered)
  await h(() => window.__mmrl.setInspector(true));
  // Zoom in as a person would to pick someone: for 4 s after it the camera keeps the user's distance (it
  // would otherwise still be easing out onto the whole crowd, moving the people on screen).
  await page.mouse.move(550, 350);
  await page.mouse.wheel(0, -300);
  await page.waitForTimeout(2000);
  // The member farthest on screen from any other, where nothing covers the canvas: a click on it can only
  // mean it (clicked at once: the camera still eases onto the crowd).
  const screen = await h(() => Array.from({ length: window.__mmrl.stats().agents }, (_, i) => {
    const p = window.__mmrl.memberScreen(i);
    return { ...p, free: p.visible && document.elementFromPoint(p.x, p.y) === document.querySelector('#app canvas') };
  }));
  const alone = screen.map((p, i) => ({ i, p, d: Math.min(...screen.map((q, k) => (k === i || !q.visible ? Infinity : Math.hypot(p.x - q.x, p.y - q.y)))) }))
    .filter((m) => m.p.free).sort((a, b) => b.d - a.d)[0];
  await quickClick(page, alone.p.x, alone.p.y);
  const i = alone.i;
  await page.waitForFunction((i) => window.__mmrl.inspection?.member === i, i, { timeout: 10000 });

  // What the page shows is what the worker reports for that member now (asked again, directly).
  const check = async () => {
    const shown = await h(() => window.__mmrl.inspection);
    const worker = await h(() => window.__mmrl.workerInspection());
    assert.equal(worker.member, i);
    assert.equal(shown.frame, worker.frame, 'the matched frame');
    assert.equal(shown.steps, worker.steps);
    assert.deepEqual(shown.query, worker.query);
    assert.deepEqual(shown.candidates.map((c) => c.frame), worker.candidates.map((c) => c.frame));
    for (let k = 1; k < 4; k++) assert.ok(shown.candidates[k].cost >= shown.candidates[k - 1].cost);
    await page.waitForTimeout(300);  // the paused page's next draw writes the panel and HUD
    const text = await page.textContent('#inspector');
    assert.ok(text.includes(`member ${i}, frame ${worker.frame}`), text);
    for (const c of worker.candidates) assert.ok(text.includes(`frame ${c.frame}: cost ${c.cost.toFixed(3)}`), text);
    const hud = await page.textContent('#hud');
    assert.ok(hud.includes(`member${i} of `) && hud.includes(`its matchframe ${worker.frame}`), hud);
    assert.match(await page.textContent('#frame'), new RegExp(`member ${i}: matched frame ${worker.frame}`));
    // Three ghosts (candidates 2..4), their roots where the member stands now.
    const roots = await h(() => window.__mmrl.crowdRoots());
    const ghosts = await h(() => window.__mmrl.ghostRoots());
    assert.equal(ghosts.length, 3);
    for (const g of ghosts) assert.ok(Math.hypot(g[0] - roots[4 * i], g[2] - roots[4 * i + 1]) < 1e-3, `ghost at ${g}, member at ${roots[4 * i]}, ${roots[4 * i + 1]}`);
    return worker;
  };
  const a = await check();
  // Half a second on (a step is 0.2 s): the member's new searches reach the inspector.
  await h(() => window.__mmrl.simulate(0.5));
  const b = await check();
  assert.ok(b.steps > a.steps, `steps ${a.steps} -> ${b.steps}`);
  // The panel's selector picks another member: the one nearest the middle of the screen, where the
  // camera then zooms in for the screenshot (its ghosts beside it).
  const middle = await h(() => {
    const d = (i) => { const p = window.__mmrl.memberScreen(i); return Math.hypot(p.x - 550, p.y - 350); };
    return Array.from({ length: window.__mmrl.stats().agents }, (_, i) => i).sort((a, b) => d(a) - d(b))[0];
  });
  const j = middle === i ? (i + 1) % 50 : middle;
  await h((j) => window.__mmrl.selectMember(j), j);
  await page.waitForFunction((j) => window.__mmrl.inspection?.member === j, j, { timeout: 10000 });
  assert.equal((await h(() => window.__mmrl.workerInspection())).frame, await h(() => window.__mmrl.inspection.frame));
  await page.mouse.move(550, 350);
  for (let k = 0; k < 4; k++) { await page.mouse.wheel(0, -800); await page.waitForTimeout(300); }
  await page.waitForTimeout(2000);
  await screenshot(page, 'crowd-inspector');
  assert.deepEqual(problems, []);
  await page.close();
});
