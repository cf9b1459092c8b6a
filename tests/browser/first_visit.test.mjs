// What a first visit meets: a clean load (no console warnings), the download and start-up figures, an
// orbit that turns as far as the drag and glides, a camera that frames the character and its target,
// dismissable error and fallback cards, and a phone-sized screen.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, waitReady, screenshot } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

// Chromium's software compositor (--disable-gpu) reads every WebGL frame back and its GL driver says
// so; that message comes from the test browser, not from the page, so it alone is let through.
const BROWSER_NOISE = /GL Driver Message .*GPU stall due to ReadPixels/;

test('a clean load: no console warnings or errors, at most 12 MB, nothing of other modes or data sets', async (t) => {
  const page = await env.browser.newPage({ viewport: { width: 1100, height: 700 } });
  const messages = [];
  page.on('console', (m) => { if (['warning', 'error'].includes(m.type()) && !BROWSER_NOISE.test(m.text())) messages.push(`${m.type()}: ${m.text()}`); });
  page.on('pageerror', (e) => messages.push(`pageerror: ${e.message}`));
  // What the server sent (the page's and its workers' requests alike), as a plain static server sends it.
  env.server.served.length = 0;
  await page.goto(env.server.url);
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.simulate(1));
  await page.waitForTimeout(1000);
  const timings = await page.evaluate(() => window.__mmrl.timings);
  const sizes = new Map(env.server.served.map(([u, b]) => [new URL(u, env.server.url).href, b]));
  // Start-up's marks (boot.js), in ms after navigation start (performance.timeOrigin).
  const marks = await page.evaluate(() => performance.getEntriesByType('mark').filter((m) => m.name.startsWith('mmrl:')).map((m) => `${m.name.slice(5)} ${Math.round(m.startTime)}`));
  const ms = (k) => Math.round(timings[k]);
  const total = [...sizes.values()].reduce((a, b) => a + b, 0);
  const biggest = [...sizes.entries()].sort((a, b) => b[1] - a[1]).slice(0, 5).map(([u, b]) => `${new URL(u).pathname} ${(b / 1e6).toFixed(2)} MB`);
  t.diagnostic(`download ${(total / 1e6).toFixed(2)} MB in ${sizes.size} files (${biggest.join(', ')})`);
  t.diagnostic(`interactive ${ms('interactiveMs')} ms after the page's script started, ${ms('interactiveAtMs')} ms after navigation (script started at ${ms('scriptStartMs')} ms); ` +
    `after the script started: manifest ${ms('manifestMs')}, onnxruntime's wasm downloaded ${ms('ortDownloadMs')}, database downloaded ${ms('databaseDownloadMs')}, core ${ms('coreMs')}, plane policy ready ${ms('policyReadyMs')} ms; ` +
    `then database ${ms('databaseMs')}, policy wait ${ms('policyMs')}, views ${ms('viewsMs')} ms; marks after navigation: ${marks.join(', ')}`);
  assert.deepEqual(messages, []);
  assert.ok(total <= 12e6, `downloaded ${total} bytes`);
  const urls = [...sizes.keys()].map((u) => new URL(u).pathname);
  assert.ok(!urls.some((u) => /obstacles\.onnx|cmu\.mmrldb/.test(u)), `plane mode fetched ${urls.join(' ')}`);
  assert.ok(urls.some((u) => u.endsWith('.gz')), 'the big binaries come compressed');
  await page.close();
});

test('orbit: a 300 px drag turns the view ~154 degrees, and it glides (damping)', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1100, height: 700 } });
  await page.goto(env.server.url);
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.waitForTimeout(300);
  const a0 = (await page.evaluate(() => window.__mmrl.camera())).azimuth;
  await page.mouse.move(400, 500);
  await page.mouse.down();
  for (let i = 1; i <= 10; i++) { await page.mouse.move(400 + 30 * i, 500); await page.waitForTimeout(30); }
  await page.mouse.up();
  const released = (await page.evaluate(() => window.__mmrl.camera())).azimuth;
  await page.waitForTimeout(2500);
  const a1 = (await page.evaluate(() => window.__mmrl.camera())).azimuth;
  const turn = (x, y) => { let d = (x - y) * 180 / Math.PI; while (d > 180) d -= 360; while (d < -180) d += 360; return Math.abs(d); };
  // OrbitControls turns 2*pi * dx / height: 300 / 700 of a turn.
  const expected = 360 * 300 / 700;
  assert.ok(Math.abs(turn(a1, a0) - expected) < 20, `turned ${turn(a1, a0).toFixed(1)} deg, expected ~${expected.toFixed(0)}`);
  assert.ok(turn(a1, released) > 1, 'the view kept turning after the release (damping)');
  await page.close();
});

test('the camera frames the character and a far target together, and follows', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1100, height: 700 } });
  await page.goto(env.server.url);
  await waitReady(page, 60000);
  const root = await page.evaluate(() => window.__mmrl.rootPosition());
  await page.evaluate(([x, z]) => window.__mmrl.setTarget(x + 7, z + 5), root);
  await page.waitForTimeout(4000);  // real frames: the camera eases
  const onScreen = async (x, z) => page.evaluate(([x, z]) => window.__mmrl.groundToScreen(x, z), [x, z]);
  const r = await page.evaluate(() => window.__mmrl.rootPosition());
  for (const [x, z, what] of [[r[0], r[2], 'character'], [root[0] + 7, root[2] + 5, 'target']]) {
    const p = await onScreen(x, z);
    assert.ok(p.visible && p.x > 0 && p.x < 1100 && p.y > 0 && p.y < 700, `${what} at ${JSON.stringify(p)}`);
  }
  await page.close();
});

test('a missing policy and a missing database: dismissable cards, a notice of each fallback, a walking character', async () => {
  const page = await env.browser.newPage({ viewport: { width: 1100, height: 700 } });
  await page.goto(`${env.server.url}?policy=missing.onnx&db=missing.mmrldb`);
  await waitReady(page, 60000);
  const notices = await page.evaluate(() => window.__mmrl.notices());
  assert.ok(notices.some((n) => /baseline/i.test(n.text)), JSON.stringify(notices));
  assert.ok(notices.some((n) => /synthesized/i.test(n.text)), JSON.stringify(notices));
  assert.equal(await page.evaluate(() => window.__mmrl.controller), 'baseline');
  const p0 = await page.evaluate(() => window.__mmrl.rootPosition());
  await page.evaluate(() => window.__mmrl.simulate(3));
  const p1 = await page.evaluate(() => window.__mmrl.rootPosition());
  assert.ok(Math.hypot(p1[0] - p0[0], p1[2] - p0[2]) > 1, 'the fallback character walks');
  const cards = await page.locator('#errors .error').count();
  assert.ok(cards >= 2, `${cards} error cards`);
  await screenshot(page, 'fallbacks');
  for (let i = 0; i < cards; i++) await page.locator('#errors .error .close').first().click();
  assert.equal(await page.locator('#errors .error').count(), 0);
  assert.equal(await page.isHidden('#errors'), true);
  await page.locator('#notices .notice .close').first().click();
  assert.equal(await page.locator('#notices .notice').count(), notices.length - 1);
  await page.close();
});

test('a phone (320 x 480): the panel starts collapsed, covers neither title nor HUD, a tap sets the target', async () => {
  const context = await env.browser.newContext({ viewport: { width: 320, height: 480 }, hasTouch: true, isMobile: true });
  const page = await context.newPage();
  await page.goto(env.server.url);
  await waitReady(page, 60000);
  await page.evaluate(() => window.__mmrl.setPaused(true));
  await page.waitForTimeout(500);
  const box = (sel) => page.evaluate((s) => { const r = document.querySelector(s).getBoundingClientRect(); return { l: r.left, t: r.top, r: r.right, b: r.bottom }; }, sel);
  const overlap = (a, b) => a.l < b.r && b.l < a.r && a.t < b.b && b.t < a.b;
  const gui = await box('.lil-gui.lil-root'), title = await box('#title h1'), hud = await box('#hud');
  assert.equal(await page.evaluate(() => document.querySelector('.lil-gui.lil-root').classList.contains('lil-closed')), true, 'collapsed');
  assert.ok(!overlap(gui, title) && !overlap(gui, hud), `panel ${JSON.stringify(gui)} title ${JSON.stringify(title)} hud ${JSON.stringify(hud)}`);
  assert.ok(gui.r <= 320 && hud.r <= 320);
  // A tap on the ground in front of the character sets the target there.
  const r = await page.evaluate(() => window.__mmrl.rootPosition());
  const p = await page.evaluate(([x, z]) => window.__mmrl.groundToScreen(x, z), [r[0] + 1, r[2] + 1]);
  await page.touchscreen.tap(p.x, p.y);
  await page.waitForTimeout(300);
  const m = await page.evaluate(() => window.__mmrl.markerPosition());
  assert.ok(Math.hypot(m[0] - r[0] - 1, m[1] - r[2] - 1) < 0.15, `marker at ${m}, tapped ${r[0] + 1}, ${r[2] + 1}`);
  await page.evaluate(() => window.__mmrl.setPaused(false));
  await page.waitForTimeout(800);
  await screenshot(page, 'phone');
  await context.close();
});
