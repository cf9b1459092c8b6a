// Obstacle mode as a person sees it: the policy's sensor drawn on the ground (the observation's planes,
// switchable, off by default), and episodes that follow one another from where the character stands,
// with the discs laid out around it and the old episode's overlays gone.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const CHARACTER_RADIUS = 0.3, START_CLEARANCE = 1.5, GOAL_CLEARANCE = 1.0;  // the env's defaults (docs/OBSTACLES.md)

const panelShows = (page, name) => page.evaluate((n) => [...document.querySelectorAll('.lil-gui .lil-controller')]
  .some((c) => c.querySelector('.lil-name')?.textContent === n && c.offsetParent !== null), name);

async function obstacleMode(page, controller, level = 10) {
  await page.evaluate(async ([c, l]) => {
    const h = window.__mmrl;
    h.setPaused(true); await h.setMode('obstacles'); h.setLevel(l); h.setController(c);
  }, [controller, level]);
}

// Discs as {x, z, r}, now.
const discsOf = (flat) => Array.from({ length: flat.length / 3 }, (_, i) => ({ x: flat[3 * i], z: flat[3 * i + 1], r: flat[3 * i + 2] }));

// The drawn cells against the wasm's step sensor and the policy's input, and where they lie: the
// now-plane's full cells on discs, its empty cells off them (the discs have moved one frame since).
function checkDrawn(s, label) {
  const { drawn, sensor, input } = s, discs = discsOf(s.discs);
  assert.ok(drawn, `${label}: the overlay is drawn`);
  assert.deepEqual(drawn.planes, sensor.planes, `${label}: the drawn cells are the wasm's sensor planes`);
  if (input) assert.deepEqual(sensor.planes, input.slice(sensor.offset, sensor.offset + sensor.planes.length), `${label}: ... which the policy was fed`);
  const n = sensor.cells * sensor.cells;
  assert.equal(drawn.planes.length, 4 * n);
  let full = 0, empty = 0;
  for (let k = 0; k < n; k++) {
    const x = drawn.centres[2 * k], z = drawn.centres[2 * k + 1];
    const depth = Math.max(...discs.map((o) => o.r - Math.hypot(o.x - x, o.z - z)));  // > 0: inside a disc
    if (drawn.planes[k] === 1) { full++; assert.ok(depth > -0.02, `${label}: full cell ${k} drawn off the discs (${depth.toFixed(3)})`); }
    if (drawn.planes[k] === 0) { empty++; assert.ok(depth < 0.02, `${label}: empty cell ${k} drawn inside a disc (${depth.toFixed(3)})`); }
    // Every plane's cell k is drawn at the same place (the same grid, later obstacles).
    for (let p = 1; p < 4; p++) assert.ok(Math.hypot(drawn.centres[2 * (p * n + k)] - x, drawn.centres[2 * (p * n + k) + 1] - z) < 1e-5);
  }
  return { full, empty };
}

const sample = () => {
  const h = window.__mmrl;
  return { drawn: h.sensorDrawn(), sensor: h.stepSensor(), input: h.policyInput(), discs: h.obstacles(), overlays: h.overlays() };
};

test('the sensor overlay draws the planes the policy is fed; off by default, a panel switch and sensor=1', async (t) => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  await obstacleMode(page, 'rl');
  assert.equal(await page.evaluate(() => window.__mmrl.policies.obstacles), true, 'the obstacle policy is loaded');
  assert.equal(await panelShows(page, 'policy sensor'), true);
  assert.equal(await page.evaluate(() => window.__mmrl.sensorOn()), false, 'off by default');
  await page.evaluate(() => window.__mmrl.stepFrame());
  assert.equal((await page.evaluate(() => window.__mmrl.overlays())).sensor, false, 'nothing drawn while off');
  // The panel's switch turns it on.
  await page.evaluate(() => [...document.querySelectorAll('.lil-gui .lil-controller')]
    .find((c) => c.querySelector('.lil-name')?.textContent === 'policy sensor').querySelector('input').click());
  assert.equal(await page.evaluate(() => window.__mmrl.sensorOn()), true);
  assert.match(await page.evaluate(() => location.search), /sensor=1/);
  let full = 0, empty = 0, steps = 0;
  for (let k = 0; k < 25; k++) {
    // The step's first frame: the planes were sensed one frame ago.
    const s = await page.evaluate(async (fn) => {
      const h = window.__mmrl;
      await h.stepRl();  // to the end of the step playing
      await h.stepFrame();  // the next step starts: the policy runs, the overlay is renewed
      return (0, eval)(fn)();
    }, `(${sample})`);
    if (!s.sensor) continue;  // an episode just ended: nothing sensed yet in the new one
    assert.ok(s.input, 'the RL policy ran');
    const c = checkDrawn(s, `step ${k}`);
    full += c.full; empty += c.empty; steps++;
  }
  t.diagnostic(`${steps} steps checked: ${full} full and ${empty} empty now-plane cells where the discs are / are not`);
  assert.ok(steps >= 20 && full > 0 && empty > 0);
  // Unpaused for a moment and zoomed out a little (the wheel, as a person would), for the screenshot.
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.mouse.move(400, 380);
  await page.mouse.wheel(0, 300);
  await page.waitForTimeout(1500);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.evaluate(() => window.__mmrl.drawNow());
  await screenshot(page, 'sensor-overlay');
  await page.evaluate(() => window.__mmrl.setSensor(false));
  assert.equal((await page.evaluate(() => window.__mmrl.overlays())).sensor, false, 'switched off');
  assert.doesNotMatch(await page.evaluate(() => location.search), /sensor=1/);
  assert.deepEqual(problems, []);
  await page.close();

  // The URL parameter turns it on from the start.
  const second = await openPage(env, 'mode=obstacles&sensor=1');
  await waitReady(second.page);
  assert.equal(await second.page.evaluate(() => window.__mmrl.sensorOn()), true);
  const s = await second.page.evaluate(async (fn) => { window.__mmrl.setPaused(true); await window.__mmrl.stepFrame(); return (0, eval)(fn)(); }, `(${sample})`);
  checkDrawn(s, 'sensor=1');
  assert.deepEqual(second.problems, []);
  await second.page.close();
});

// Steps frame by frame until the world starts another episode; what the page shows then and one frame later.
async function untilNextEpisode(page, maxFrames) {
  return page.evaluate(async ([max, fn]) => {
    const h = window.__mmrl, sampleNow = (0, eval)(fn);
    const episode = h.episode();
    let prev = null;
    for (let f = 0; f < max && h.episode() === episode; f++) {
      prev = h.rootPosition();
      await h.simulateFrames(1);
    }
    if (h.episode() === episode) return null;
    h.drawNow();
    const at = { ...sampleNow(), root: h.rootPosition(), prev, end: h.lastEpisodeEnd(), goal: h.goal(), steps: h.lastStep().steps, stepping: h.stepSensor() };
    await h.stepFrame();
    const next = { ...sampleNow(), root: h.rootPosition() };
    return { at, next };
  }, [maxFrames, `(${sample})`]);
}

function checkContinued(at, next, label) {
  const [x, , z] = at.root;
  // No teleport: where the last frame of the old episode left the character (one frame's walk from the frame before).
  assert.ok(Math.hypot(x - at.prev[0], z - at.prev[2]) < 0.05, `${label}: root moved ${Math.hypot(x - at.prev[0], z - at.prev[2])} m in the frame the episode changed`);
  if (at.end) assert.ok(Math.hypot(x - at.end.root[0], z - at.end.root[2]) < 1e-6, `${label}: starts where the old one ended`);
  const discs = discsOf(at.discs);
  assert.equal(discs.length, 100);
  for (const o of discs) {
    const d = Math.hypot(o.x - x, o.z - z);
    assert.ok(d > o.r + CHARACTER_RADIUS, `${label}: a disc overlaps the character`);
    assert.ok(d >= o.r + START_CLEARANCE - 1e-4, `${label}: a disc inside the clear zone (${d.toFixed(2)} m, radius ${o.r.toFixed(2)})`);
    assert.ok(Math.abs(o.x - x) <= 8 && Math.abs(o.z - z) <= 8, `${label}: the arena is centred on the character`);
  }
  assert.equal(at.steps, 0, `${label}: a new episode`);
  // The old episode's overlays are gone: no trajectory, no declined proposal, no sensor; the marker on the new goal.
  assert.deepEqual({ trajectory: at.overlays.trajectory, declined: at.overlays.declined, sensor: at.overlays.sensor }, { trajectory: false, declined: false, sensor: false }, label);
  assert.equal(at.stepping, null, `${label}: the wasm has nothing sensed yet in the new episode`);
  assert.ok(Math.hypot(at.overlays.marker[0] - at.goal[0], at.overlays.marker[1] - at.goal[2]) < 1e-5, `${label}: the marker on the new goal`);
  // One frame later the first step of the new episode is drawn: trajectory and a renewed sensor, sensed where the episode began.
  assert.equal(next.overlays.trajectory, true);
  checkDrawn(next, `${label}, first step`);
  assert.ok(Math.hypot(next.sensor.root[0] - x, next.sensor.root[1] - z) < 1e-5, `${label}: the new sensor lies at the episode's start`);
}

test('obstacle mode: each episode starts where the character stands, discs around it, old overlays gone', async (t) => {
  const { page, problems } = await openPage(env);
  await waitReady(page);
  await obstacleMode(page, 'baseline');  // the obstacle-blind baseline ends episodes within seconds
  await page.evaluate(() => window.__mmrl.setSensor(true));
  const kinds = [];
  let farthest = 0;
  for (let e = 0; e < 3; e++) {
    const r = await untilNextEpisode(page, 60 * 60);
    assert.ok(r, `episode ${e} ended within 60 s`);
    kinds.push(r.at.end.kind);
    farthest = Math.max(farthest, Math.hypot(r.at.root[0], r.at.root[2]));
    checkContinued(r.at, r.next, `episode ${e + 1} (after a ${r.at.end.kind})`);
  }
  t.diagnostic(`episodes ended by ${kinds.join(', ')}; the farthest new start ${farthest.toFixed(2)} m from the origin`);
  assert.ok(farthest > 1, 'the episodes did not start at the origin');

  // A click: a new episode towards it when the step playing ends, from where the character stands.
  const [before, endBefore] = await page.evaluate(() => [window.__mmrl.rootPosition(), window.__mmrl.lastEpisodeEnd()]);
  const click = [before[0] + 2.5, before[2] - 2];
  await page.evaluate(([x, z]) => window.__mmrl.setTarget(x, z), click);
  assert.deepEqual(await page.evaluate(() => window.__mmrl.markerPosition()), click, 'the marker shows the click at once');
  const r = await untilNextEpisode(page, 30);
  assert.ok(r, 'the click started a new episode when the step playing ended');
  assert.deepEqual(r.at.end, endBefore, 'the episode did not end by itself: the click started the next one');
  assert.ok(Math.abs(r.at.goal[0] - click[0]) < 1e-5 && Math.abs(r.at.goal[2] - click[1]) < 1e-5, 'the goal is the click');
  for (const o of discsOf(r.at.discs)) assert.ok(Math.hypot(o.x - click[0], o.z - click[1]) >= o.r + GOAL_CLEARANCE - 1e-4, 'a disc on the clicked target');
  checkContinued({ ...r.at, end: null }, r.next, 'after a click');
  assert.deepEqual(problems, []);
  await page.close();
});
