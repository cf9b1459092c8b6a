// The page loads from dist/ alone, with no console errors, draws a non-blank scene, fetches nothing
// from outside the server, and stays within the download budget.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, screenshot, canvasVariance } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

test('the page starts without console errors and draws the scene', async (t) => {
  const { page, problems, requests } = await openPage(env);
  const t0 = Date.now();
  await waitReady(page);
  t.diagnostic(`interactive after ${Date.now() - t0} ms wall (page: ${JSON.stringify(await page.evaluate(() => window.__mmrl.timings))})`);
  await page.evaluate(() => window.__mmrl.simulate(1));
  await page.waitForTimeout(500);
  assert.deepEqual(problems, []);
  assert.deepEqual(await page.evaluate(() => window.__mmrl.errors), []);
  const variance = await canvasVariance(page);
  assert.ok(variance > 20, `canvas looks blank (luminance variance ${variance.toFixed(1)})`);
  const hud = await page.textContent('#hud');
  assert.match(hud, /fps/); assert.match(hud, /to target/);
  assert.match(await page.textContent('#frame'), /matched frame \d+/);
  const origin = new URL(env.server.url).origin;
  assert.deepEqual(requests.filter((u) => !u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')), []);
  await screenshot(page, 'plane');
  await page.close();
});

test('the whole download is at most 25 MB', async (t) => {
  const page = await env.browser.newPage();
  let bytes = 0;
  page.on('response', async (r) => { try { bytes += (await r.body()).length; } catch { /* redirects */ } });
  await page.goto(env.server.url);
  await waitReady(page);
  await page.waitForTimeout(300);
  t.diagnostic(`downloaded ${(bytes / 1e6).toFixed(2)} MB`);
  assert.ok(bytes > 1e5 && bytes <= 25e6, `downloaded ${bytes} bytes`);
  await page.close();
});
