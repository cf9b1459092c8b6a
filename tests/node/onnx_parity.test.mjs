// The exported policy under onnxruntime-web (what the page runs) against the native evaluator
// (native/onnx, Eigen) on the fixture `mmrl parity-fixture` writes: same actions within 1e-5.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { execFileSync } from 'node:child_process';
import * as ort from 'onnxruntime-web';
import { root, nativeCli, fixturesDir } from './mmrl_module.mjs';

const TOL = 1e-5;

// The policies checked: $MMRL_POLICY alone, or the two the page ships (they are in the repository,
// so a missing one is a failure, not a skip).
function shippedPolicies() {
  if (process.env.MMRL_POLICY) return [path.resolve(process.env.MMRL_POLICY)];
  return ['plane', 'obstacles'].map((task) => path.join(root, `web/public/policies/${task}.onnx`));
}

function parityFixture(policy) {
  const out = path.join(fixturesDir, `parity_${path.basename(path.dirname(policy))}_${path.basename(policy, '.onnx')}.json`);
  const newest = Math.max(fs.statSync(policy).mtimeMs, fs.existsSync(nativeCli) ? fs.statSync(nativeCli).mtimeMs : 0);
  if (!fs.existsSync(out) || fs.statSync(out).mtimeMs < newest) {
    fs.mkdirSync(fixturesDir, { recursive: true });
    execFileSync(nativeCli, ['parity-fixture', '--policy', policy, '--out', out], { stdio: ['ignore', 'ignore', 'inherit'] });
  }
  return JSON.parse(fs.readFileSync(out, 'utf8'));
}

async function checkParity(policy) {
  const fx = parityFixture(policy);
  ort.env.wasm.numThreads = 1;  // no worker threads under node
  const session = await ort.InferenceSession.create(new Uint8Array(fs.readFileSync(policy)));
  const input = fx.input ?? session.inputNames[0], output = fx.output ?? session.outputNames[0];
  const obs = new ort.Tensor('float32', Float32Array.from(fx.observations), [fx.count, fx.observation_size]);
  const result = await session.run({ [input]: obs });
  const actions = result[output];
  assert.deepEqual(actions.dims.map(Number), [fx.count, fx.action_size]);
  let worst = 0, at = -1;
  for (let i = 0; i < fx.actions.length; ++i) {
    const e = Math.abs(actions.data[i] - fx.actions[i]) / Math.max(1, Math.abs(fx.actions[i]));
    if (!(e <= worst)) { worst = e; at = i; }
  }
  assert.ok(worst <= TOL, `action ${at}: ${actions.data[at]} vs native ${fx.actions[at]} (error ${worst})`);
  await session.release();
}

for (const policy of shippedPolicies()) {
  test(`onnxruntime-web gives the native evaluator's actions for ${path.relative(root, policy)}`, () => {
    assert.ok(fs.existsSync(policy), `${policy} is missing`);
    return checkParity(policy);
  });
}

