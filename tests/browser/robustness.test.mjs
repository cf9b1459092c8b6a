// Window resize, hidden tab (pause) and WebGL context loss/restore.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, canvasVariance } from './helpers.mjs';

// One page for the three checks (each page load is the slow part under SwiftShader).
let env, page, problems;
before(async () => { env = await launch(); ({ page, problems } = await openPage(env)); await waitReady(page); });
after(async () => { await env?.close(); });

test('the canvas follows the window size', async () => {
  await page.setViewportSize({ width: 640, height: 480 });
  await page.waitForTimeout(300);
  const size = await page.evaluate(() => { const c = document.querySelector('#app canvas'); return [c.clientWidth, c.clientHeight]; });
  assert.deepEqual(size, [640, 480]);
  assert.ok(await canvasVariance(page) > 20);
});

test('the simulation pauses while the tab is hidden', async () => {
  await page.evaluate(() => {
    Object.defineProperty(document, 'hidden', { configurable: true, get: () => true });
    document.dispatchEvent(new Event('visibilitychange'));
  });
  await page.waitForTimeout(200);
  const t0 = await page.evaluate(() => window.__mmrl.simTime());
  await page.waitForTimeout(700);
  assert.equal(await page.evaluate(() => window.__mmrl.simTime()), t0);
  await page.evaluate(() => { delete document.hidden; document.dispatchEvent(new Event('visibilitychange')); });
  await page.waitForFunction((t) => window.__mmrl.simTime() > t + 0.1, t0, { timeout: 10000 });
});

test('the page recovers from a lost WebGL context', async () => {
  await page.evaluate(() => { window.__lose = window.__mmrl.loseContext(); });
  await page.waitForSelector('#notices:not([hidden])');
  assert.match(await page.textContent('#notices'), /context/i);
  await page.evaluate(() => window.__lose.restoreContext());
  await page.waitForFunction(() => window.__mmrl.contextRestored === 1, null, { timeout: 10000 });
  const t0 = await page.evaluate(() => window.__mmrl.simTime());
  await page.waitForFunction((t) => window.__mmrl.simTime() > t + 0.2, t0, { timeout: 10000 });
  await page.waitForTimeout(300);
  assert.ok(await canvasVariance(page) > 20, 'drawing again after the restore');
  assert.deepEqual(problems.filter((p) => !/context lost|CONTEXT_LOST/i.test(p)), []);
});
