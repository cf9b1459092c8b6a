// Soak: the page runs for a while in every mode as a visitor would use it (a mode switch, a playback
// speed change and a click every 10 s), with no error and no memory growth beyond a generous bound.
// Prints JS heap (after a forced GC) and wasm memory at the start and the end.
// MMRL_SOAK_SECONDS sets the length (default 60; `scripts/test.sh --long`: 600).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, canvasVariance } from './helpers.mjs';

const seconds = Number(process.env.MMRL_SOAK_SECONDS || 60);
let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

async function memory(page, cdp) {
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  const wasm = await page.evaluate(() => window.__mmrl.wasmMemoryBytes());
  return { js: usedSize, wasm };
}
const mb = (b) => (b / 1048576).toFixed(1);

test(`soak: ${seconds} s of mode switches, speed changes and clicks, no error, bounded memory`, { timeout: (seconds + 120) * 1000 }, async (t) => {
  const { page, problems } = await openPage(env, 'crowd=50');
  await waitReady(page);
  const cdp = await page.context().newCDPSession(page);
  const modes = ['crowd', 'plane', 'obstacles'];
  const speeds = [1, 4, 0.5, 8, 2];
  // A first segment warms up (every mode's buffers allocated once), then memory is measured.
  const segments = Math.max(2, Math.round(seconds / 10));
  let start = null, switches = 0;
  for (let k = 0; k < segments; ++k) {
    await page.evaluate(([mode, speed, k]) => {
      window.__mmrl.setMode(mode);
      window.__mmrl.setSpeed(speed);
      window.__mmrl.setTarget(3 * Math.cos(k), 3 * Math.sin(k));
    }, [modes[k % modes.length], speeds[k % speeds.length], k]);
    ++switches;
    await page.waitForTimeout((seconds * 1000) / segments);
    if (k === modes.length - 1 || (k === segments - 1 && !start)) start = await memory(page, cdp);
  }
  const end = await memory(page, cdp);
  const stats = await page.evaluate(() => window.__mmrl.stats());
  const bad = await page.evaluate(() => window.__mmrl.allJoints().filter((v) => !Number.isFinite(v)).length);
  const line = `soak ${seconds} s: JS heap ${mb(start.js)} -> ${mb(end.js)} MB (${end.js >= start.js ? '+' : ''}${mb(end.js - start.js)}), ` +
    `wasm memory ${mb(start.wasm)} -> ${mb(end.wasm)} MB (+${mb(end.wasm - start.wasm)}), ${switches} mode/speed switches, ` +
    `${stats.fps?.toFixed?.(0) ?? '?'} fps at the end, ${problems.length} errors`;
  t.diagnostic(line);
  console.log(line);
  assert.deepEqual(problems, []);
  assert.equal(bad, 0, 'non-finite joint values');
  assert.ok(await canvasVariance(page) > 20, 'the scene is still drawn');
  // Generous: a leak per frame or per switch would pass these within seconds.
  assert.ok(end.js - start.js < 32 * 1048576, `JS heap grew by ${mb(end.js - start.js)} MB`);
  assert.ok(end.wasm - start.wasm < 64 * 1048576, `wasm memory grew by ${mb(end.wasm - start.wasm)} MB`);
  await page.close();
});
