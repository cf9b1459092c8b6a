// The metadata of an ONNX model (ModelProto.metadata_props, field 14: key 1, value 2), read from the
// protobuf bytes: onnxruntime-web does not expose it, and the page must know which database and
// task a policy was trained for before it drives a character with it.
function readVarint(bytes, pos) {
  let value = 0, shift = 0, b;
  do {
    if (pos.i >= bytes.length) throw new Error('truncated varint');
    b = bytes[pos.i++];
    value += (b & 0x7f) * 2 ** shift;
    shift += 7;
  } while (b & 0x80 && shift < 64);
  return value;
}

// Calls field(number, start, end) for each length-delimited field of the message in bytes[start, end)
// (the other wire types are skipped). Also used by onnx_checksum.js.
export function forEachField(bytes, start, end, field) {
  const pos = { i: start };
  while (pos.i < end) {
    const key = readVarint(bytes, pos), number = Math.floor(key / 8), type = key & 7;
    if (type === 0) { readVarint(bytes, pos); continue; }
    let size;
    if (type === 1) size = 8;
    else if (type === 5) size = 4;
    else if (type === 2) size = readVarint(bytes, pos);
    else throw new Error(`unsupported protobuf wire type ${type}`);
    if (pos.i + size > end) throw new Error('truncated field');
    if (type === 2) field(number, pos.i, pos.i + size);
    pos.i += size;
  }
}

export function onnxMetadata(bytes) {
  const text = new TextDecoder();
  const props = {};
  forEachField(bytes, 0, bytes.length, (number, start, end) => {
    if (number !== 14) return;
    let key = '', value = '';
    forEachField(bytes, start, end, (n, s, e) => {
      if (n === 1) key = text.decode(bytes.subarray(s, e));
      else if (n === 2) value = text.decode(bytes.subarray(s, e));
    });
    props[key] = value;
  });
  return props;
}
