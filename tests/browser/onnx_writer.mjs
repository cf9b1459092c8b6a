// Writes a tiny ONNX model (protobuf, by hand: no extra dependency) for tests: a linear policy
// action = obs · W + b, input "obs" [batch, obsSize], output "action" [batch, 12], stamped with its
// weights checksum as the exporter does (checksum: 'omit' leaves it out, for the error tests).
import { fnv1a64Hex, WEIGHTS_CHECKSUM_KEY } from '../../web/src/onnx_checksum.js';

const varint = (n) => { const out = []; let v = BigInt(n); do { let b = Number(v & 0x7fn); v >>= 7n; if (v) b |= 0x80; out.push(b); } while (v); return out; };
const key = (field, wire) => varint((field << 3) | wire);
const bytesField = (field, bytes) => [...key(field, 2), ...varint(bytes.length), ...bytes];
const strField = (field, s) => bytesField(field, [...new TextEncoder().encode(s)]);
const intField = (field, n) => [...key(field, 0), ...varint(n)];

function tensor(name, dims, values) {
  const raw = new Uint8Array(new Float32Array(values).buffer);
  return [...dims.flatMap((d) => intField(1, d)), ...intField(2, 1), ...strField(8, name), ...bytesField(9, [...raw])];
}
function valueInfo(name, dims) {
  const shape = dims.flatMap((d) => bytesField(1, typeof d === 'string' ? strField(2, d) : intField(1, d)));
  const tensorType = [...intField(1, 1), ...bytesField(2, shape)];
  return [...strField(1, name), ...bytesField(2, bytesField(1, tensorType))];
}
function node(op, inputs, outputs, name) {
  return [...inputs.flatMap((i) => strField(1, i)), ...outputs.flatMap((o) => strField(2, o)), ...strField(3, name), ...strField(4, op)];
}

// weights: Float32 obsSize*12 (row-major [obs][action]); bias: 12; metadata: ModelProto.metadata_props.
export function linearPolicyOnnx(obsSize, weights, bias, metadata = {}, { checksum = 'stamp' } = {}) {
  const graph = [
    ...bytesField(1, node('Gemm', ['obs', 'W', 'b'], ['action'], 'policy')),
    ...strField(2, 'test_policy'),
    ...bytesField(5, tensor('W', [obsSize, 12], weights)),
    ...bytesField(5, tensor('b', [12], bias)),
    ...bytesField(11, valueInfo('obs', ['batch', obsSize])),
    ...bytesField(12, valueInfo('action', ['batch', 12])),
  ];
  const model = [...intField(1, 8), ...strField(2, 'mmrl-tests'), ...bytesField(7, graph),
    ...bytesField(8, [...strField(1, ''), ...intField(2, 13)]),
    ...Object.entries(metadata).flatMap(([k, v]) => bytesField(14, [...strField(1, k), ...strField(2, v)]))];
  if (checksum === 'stamp') {
    const sum = `fnv1a64:${fnv1a64Hex(Uint8Array.from(graph))}`;
    model.push(...bytesField(14, [...strField(1, WEIGHTS_CHECKSUM_KEY), ...strField(2, sum)]));
  }
  return Buffer.from(model);
}
