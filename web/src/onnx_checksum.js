// The policy file's weights checksum, checked before onnxruntime sees the file: FNV-1a 64 over the bytes
// of the serialized graph (ModelProto field 7), against the metadata entry weights_checksum =
// "fnv1a64:<16 hex digits>" the exporter stamps (native/onnx/weights_checksum.h does the same scan).
// Damaged weights are often still a valid model; only this tells them apart.

import { forEachField, onnxMetadata } from './onnx_metadata.js';

const GRAPH = 7;
export const WEIGHTS_CHECKSUM_KEY = 'weights_checksum';

function malformed(why) { throw new Error(`not a valid ONNX file (${why})`); }

// FNV-1a 64 with the 64-bit state as two 32-bit halves; the prime is 2^40 + 0x1b3.
export function fnv1a64Hex(b, begin = 0, end = b.length) {
  let hi = 0xcbf29ce4, lo = 0x84222325;
  for (let i = begin; i < end; ++i) {
    lo = (lo ^ b[i]) >>> 0;
    const low = lo * 0x1b3;  // < 2^41: exact
    const carry = Math.floor(low / 4294967296);
    hi = (hi * 0x1b3 + carry + ((lo << 8) >>> 0)) >>> 0;
    lo = low >>> 0;
  }
  return hi.toString(16).padStart(8, '0') + lo.toString(16).padStart(8, '0');
}

export function graphChecksum(bytes) {
  const graphs = [];
  try {
    forEachField(bytes, 0, bytes.length, (number, begin, end) => { if (number === GRAPH) graphs.push([begin, end]); });
  } catch (e) {
    malformed(e.message);
  }
  if (graphs.length !== 1) malformed(graphs.length ? 'more than one graph' : 'no graph');
  return `fnv1a64:${fnv1a64Hex(bytes, graphs[0][0], graphs[0][1])}`;
}

export function storedChecksum(bytes) {
  try {
    return onnxMetadata(bytes)[WEIGHTS_CHECKSUM_KEY] ?? '';
  } catch (e) {
    return malformed(e.message);
  }
}

// Throws an Error naming `what` when the checksum is missing or does not match the graph.
export function verifyWeightsChecksum(bytes, what) {
  let stored, actual;
  try {
    stored = storedChecksum(bytes);
    actual = graphChecksum(bytes);
  } catch (e) {
    throw new Error(`${what}: ${e.message}`);
  }
  if (!stored) throw new Error(`${what}: no ${WEIGHTS_CHECKSUM_KEY} in its metadata (exported before checksums?)`);
  if (stored !== actual) {
    throw new Error(`${what}: the weights do not match their checksum (the file is damaged): stored ${stored}, computed ${actual}`);
  }
}
