// Missing or corrupt files show a readable error panel over a drawn scene, never a blank canvas.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { launch, openPage, canvasVariance, screenshot, repo } from './helpers.mjs';
import { linearPolicyOnnx } from './onnx_writer.mjs';

// The shipped plane policy with one byte of its weights changed: still a valid model, but not its weights.
function damagedPolicy() {
  const b = fs.readFileSync(path.join(repo, 'web/public/policies/plane.onnx'));
  b[Math.floor(b.length / 2)] ^= 0x40;
  return b;
}

let env;
before(async () => {
  env = await launch({ routes: {
    '/test/corrupt.onnx': Buffer.from('this is not an onnx model'.repeat(10)),
    '/test/damaged.onnx': damagedPolicy(),
    '/test/unstamped.onnx': linearPolicyOnnx(17, new Float32Array(17 * 12), new Float32Array(12), {}, { checksum: 'omit' }),
    '/test/corrupt.mmrldb': Buffer.from('MMRL?'.repeat(40)),
    '/test/broken/mmrl.mjs': 'export default async function () { throw new Error("instantiate failed"); }',
    // The plane task's 17 observations, but trained on another database / for the other task.
    '/test/other-db.onnx': linearPolicyOnnx(17, new Float32Array(17 * 12), new Float32Array(12), { env: 'plane', database_id: 'ffffffffffffffff' }),
    '/test/other-task.onnx': linearPolicyOnnx(17, new Float32Array(17 * 12), new Float32Array(12), { env: 'obstacles' }),
  } });
});
after(async () => { await env?.close(); });

async function errorPanel(page) {
  await page.waitForSelector('#errors:not([hidden]) .error', { timeout: 30000 });
  return page.textContent('#errors');
}

const cases = [
  ['policy=missing.onnx', /missing\.onnx.*(404|could not)/s, true],
  ['policy=test/corrupt.onnx', /corrupt\.onnx.*not a valid ONNX/s, true],
  ['policy=test/damaged.onnx', /damaged\.onnx: the weights do not match their checksum/, true],
  ['policy=test/unstamped.onnx', /unstamped\.onnx: no weights_checksum/, true],
  ['policy=test/other-db.onnx', /other-db\.onnx was trained on database ffffffffffffffff; this page runs [0-9a-f]{16}/, true],
  ['policy=test/other-task.onnx', /other-task\.onnx was trained for the obstacles task, not plane/, true],
  ['db=test/corrupt.mmrldb', /corrupt\.mmrldb/, true],  // the page synthesizes its default set instead
  ['wasm=nowhere/mmrl.mjs', /WebAssembly core/, false],
  ['wasm=test/broken/mmrl.mjs', /failed to start.*instantiate failed/s, false],
];
for (const [query, pattern, keepsRunning] of cases) {
  test(`?${query} shows a readable error`, async () => {
    const { page } = await openPage(env, query);
    const text = await errorPanel(page);
    assert.match(text, pattern);
    await page.waitForTimeout(300);
    assert.ok(await canvasVariance(page) > 20, 'the scene is still drawn behind the error');
    if (keepsRunning) {
      // A bad policy is not fatal: the page runs with the baseline controller.
      await page.waitForFunction(() => window.__mmrl.ready, null, { timeout: 30000 });
      if (query.startsWith('policy')) assert.equal(await page.evaluate(() => window.__mmrl.controller), 'baseline');
    }
    if (query.startsWith('policy=missing')) await screenshot(page, 'error-missing-policy');
    await page.close();
  });
}
