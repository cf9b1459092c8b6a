// The RL policy: an ONNX model (obs -> 12 trajectory numbers) run by onnxruntime-web's plain wasm
// backend (src/policy_session.js), from local files only.
import ortMjs from 'onnxruntime-web/ort-wasm-simd-threaded.mjs?url';
import ortWasm from 'onnxruntime-web/ort-wasm-simd-threaded.wasm?url';
import { onnxMetadata } from './onnx_metadata.js';
import { fetchBytes } from './fetch_bytes.js';
import { verifyWeightsChecksum } from './onnx_checksum.js';
import { setRuntime, createSession, checkedPolicy } from './policy_session.js';

export { Policy, runtimeSettings } from './policy_session.js';

let configured = null;
// compressedWasm: the build's gzipped copy of onnxruntime's wasm (manifest.json), else the plain file.
export function configure(base, compressedWasm) {
  if (configured) return configured;
  // Local copies emitted by the build, never a CDN.
  const wasmPaths = { mjs: new URL(ortMjs, base).href, wasm: new URL(ortWasm, base).href };
  setRuntime({ wasmPaths });
  configured = (async () => {
    if (!compressedWasm) return;
    try {
      setRuntime({ wasmPaths, wasmBinary: await fetchBytes(new URL(compressedWasm, base)) });
    } catch (e) {
      throw new Error(`onnxruntime's ${compressedWasm} could not be downloaded (${e.message})`);
    }
  })();
  return configured;
}

// Loads and checks a policy. Throws an Error with a readable message on a missing or corrupt file, or
// on a policy trained for another task or database (`expect`: { task, databaseId }).
// obsSize and expect.databaseId may be promises: start-up downloads the policy and creates its session
// (onnxruntime compiles its wasm) while the core and the database load; the checks that need the
// database wait for it, and a policy that fails them is released and refused as before.
export async function loadPolicy(url, obsSize, base = document.baseURI, expect = {}, compressedWasm = null) {
  const runtime = configure(base, compressedWasm);
  let bytes;
  try {
    bytes = await fetchBytes(new URL(url, base));
  } catch (e) {
    throw new Error(`policy ${url} could not be downloaded (${e.message})`);
  }
  let meta;
  try { meta = onnxMetadata(bytes); } catch (e) { throw new Error(`policy ${url} is not a valid ONNX model (${e.message})`); }
  // Damaged weights are often still a valid model: only their checksum tells.
  try {
    verifyWeightsChecksum(bytes, `policy ${url}`);
  } catch (e) {
    throw new Error(`${e.message}; not loaded`);
  }
  if (expect.task && meta.env && meta.env !== expect.task)
    throw new Error(`policy ${url} was trained for the ${meta.env} task, not ${expect.task}`);
  await runtime;
  const session = createSession(bytes, url);
  session.catch(() => { /* reported below, after the database check */ });
  const [databaseId, size] = await Promise.all([expect.databaseId, obsSize]);
  if (databaseId && meta.database_id && meta.database_id !== databaseId) {
    session.then((s) => s.release(), () => {}).catch(() => {});
    throw new Error(`policy ${url} was trained on database ${meta.database_id}; this page runs ${databaseId}`);
  }
  return checkedPolicy(await session, bytes, url, size);
}
