// The policy file's weights checksum, checked before onnxruntime sees the file: FNV-1a 64 over the bytes
// of the serialized graph (ModelProto field 7), against the metadata entry weights_checksum =
// "fnv1a64:<16 hex digits>" the exporter stamps (native/onnx/weights_checksum.h does the same scan).
// Damaged weights are often still a valid model; only this tells them apart.

const GRAPH = 7, METADATA = 14, KEY = 1, VALUE = 2;
export const WEIGHTS_CHECKSUM_KEY = 'weights_checksum';

function malformed(why) { throw new Error(`not a valid ONNX file (${why})`); }

function varint(b, pos) {
  let v = 0, scale = 1;
  for (let k = 0; k < 10; ++k) {
    if (pos.i >= b.length) malformed('truncated varint');
    const c = b[pos.i++];
    v += (c & 0x7f) * scale;  // lengths and tags stay far below 2^53
    if (!(c & 0x80)) return v;
    scale *= 128;
  }
  malformed('varint longer than 10 bytes');
}

// Top-level fields of a protobuf message: [{ number, wire, begin, end }] (begin/end: wire type 2 payload).
function fields(b, begin = 0, end = b.length) {
  const out = [], pos = { i: begin };
  const view = b.subarray(0, end);
  while (pos.i < end) {
    const tag = varint(view, pos);
    const f = { number: Math.floor(tag / 8), wire: tag % 8, begin: 0, end: 0 };
    if (f.number === 0) malformed('field number 0');
    if (f.wire === 0) varint(view, pos);
    else if (f.wire === 1 || f.wire === 5) {
      const n = f.wire === 1 ? 8 : 4;
      if (end - pos.i < n) malformed('truncated fixed-size field');
      pos.i += n;
    } else if (f.wire === 2) {
      const n = varint(view, pos);
      if (n > end - pos.i) malformed('a field runs past the end of the file');
      f.begin = pos.i; f.end = pos.i + n; pos.i = f.end;
    } else malformed(`wire type ${f.wire}`);
    out.push(f);
  }
  return out;
}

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

const utf8 = new TextDecoder();

export function graphChecksum(bytes) {
  const graphs = fields(bytes).filter((f) => f.number === GRAPH);
  if (graphs.length !== 1) malformed(graphs.length ? 'more than one graph' : 'no graph');
  if (graphs[0].wire !== 2) malformed('graph is not a message');
  return `fnv1a64:${fnv1a64Hex(bytes, graphs[0].begin, graphs[0].end)}`;
}

export function storedChecksum(bytes) {
  const found = [];
  for (const f of fields(bytes)) {
    if (f.number !== METADATA || f.wire !== 2) continue;
    let key = null, value = '';
    for (const e of fields(bytes, f.begin, f.end)) {
      if (e.wire !== 2) continue;
      if (e.number === KEY) key = utf8.decode(bytes.subarray(e.begin, e.end));
      if (e.number === VALUE) value = utf8.decode(bytes.subarray(e.begin, e.end));
    }
    if (key === WEIGHTS_CHECKSUM_KEY) found.push(value);
  }
  if (found.length > 1) throw new Error(`the metadata holds ${WEIGHTS_CHECKSUM_KEY} ${found.length} times`);
  return found[0] ?? '';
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
