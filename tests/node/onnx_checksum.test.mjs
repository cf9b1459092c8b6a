// The page's check of a policy file's weights checksum (web/src/onnx_checksum.js) agrees with the native
// exporter's stamp, and refuses damaged or unstamped files before onnxruntime-web sees them.
import test from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import { root } from './mmrl_module.mjs';
import { fnv1a64Hex, graphChecksum, storedChecksum, verifyWeightsChecksum } from '../../web/src/onnx_checksum.js';

// Every policy the page ships.
const dir = path.join(root, 'web/public/policies');
const shipped = fs.readdirSync(dir).filter((f) => f.endsWith('.onnx')).map((f) => path.join(dir, f));

test('FNV-1a 64 in 32-bit halves matches the reference values', () => {
  const bytes = (s) => new TextEncoder().encode(s);
  assert.equal(fnv1a64Hex(bytes('')), 'cbf29ce484222325');
  assert.equal(fnv1a64Hex(bytes('a')), 'af63dc4c8601ec8c');
  assert.equal(fnv1a64Hex(bytes('foobar')), '85944171f73967e8');
});

for (const file of shipped) {
  test(`the shipped ${path.basename(file)} carries the checksum of its graph, computed the same way here`, () => {
    const bytes = new Uint8Array(fs.readFileSync(file));
    assert.match(storedChecksum(bytes), /^fnv1a64:[0-9a-f]{16}$/);
    assert.equal(graphChecksum(bytes), storedChecksum(bytes));
    verifyWeightsChecksum(bytes, file);
  });
}

test('a damaged weight, a missing checksum and a truncated file are refused with a reason', () => {
  const good = new Uint8Array(fs.readFileSync(path.join(dir, 'plane.onnx')));
  const damaged = good.slice();
  damaged[Math.floor(good.length / 2)] ^= 0x40;  // the middle of the file lies in the weights
  assert.throws(() => verifyWeightsChecksum(damaged, 'p.onnx'), /p\.onnx: the weights do not match their checksum/);
  // The stamp is the file's last field (appended by the exporter): without it the file is unstamped.
  const entry = 2 + 2 + 'weights_checksum'.length + 2 + 'fnv1a64:'.length + 16;
  const unstamped = good.slice(0, good.length - entry);
  assert.equal(storedChecksum(unstamped), '');
  assert.throws(() => verifyWeightsChecksum(unstamped, 'old.onnx'), /old\.onnx: no weights_checksum/);
  assert.throws(() => verifyWeightsChecksum(good.slice(0, 1000), 't.onnx'), /t\.onnx: not a valid ONNX file/);
  assert.throws(() => verifyWeightsChecksum(new TextEncoder().encode('not an onnx model at all'), 'x'), /not a valid ONNX/);
});
