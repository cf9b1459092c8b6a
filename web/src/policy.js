// The RL policy: an ONNX model (obs -> 12 trajectory numbers) run by onnxruntime-web's plain wasm
// backend, from local files only. Single-threaded: a static server sends no COOP/COEP headers.
import * as ort from 'onnxruntime-web/wasm';
import ortMjs from 'onnxruntime-web/ort-wasm-simd-threaded.mjs?url';
import ortWasm from 'onnxruntime-web/ort-wasm-simd-threaded.wasm?url';
import { onnxMetadata } from './onnx_metadata.js';
import { fetchBytes } from './fetch_bytes.js';
import { verifyWeightsChecksum } from './onnx_checksum.js';

let configured = null;
// compressedWasm: the build's gzipped copy of onnxruntime's wasm (manifest.json), else the plain file.
export function configure(base, compressedWasm) {
  if (configured) return configured;
  // Local copies emitted by the build, never a CDN.
  ort.env.wasm.wasmPaths = { mjs: new URL(ortMjs, base).href, wasm: new URL(ortWasm, base).href };
  ort.env.wasm.numThreads = 1;
  ort.env.wasm.proxy = false;
  ort.env.logLevel = 'error';
  configured = (async () => {
    if (!compressedWasm) return;
    try {
      ort.env.wasm.wasmBinary = await fetchBytes(new URL(compressedWasm, base));
    } catch (e) {
      throw new Error(`onnxruntime's ${compressedWasm} could not be downloaded (${e.message})`);
    }
  })();
  return configured;
}

export class Policy {
  constructor(session, url, obsSize) {
    this.session = session; this.url = url; this.obsSize = obsSize;
    this.input = session.inputNames[0];
    // The exporter may add outputs (value, log-std): prefer the one that is the action.
    const outs = session.outputNames;
    this.output = outs.find((n) => /^(action|actions|mean|mu)$/i.test(n)) || outs[0];
    this.lastMs = 0; this.avgMs = 0; this.runs = 0;
  }

  // obs: Float32Array(batch * obsSize) -> Float32Array(batch * 12)
  async run(obs, batch = 1) {
    const t0 = performance.now();
    const feeds = { [this.input]: new ort.Tensor('float32', obs, [batch, this.obsSize]) };
    const out = await this.session.run(feeds, [this.output]);
    this.lastMs = performance.now() - t0;
    // Timers are coarse (0.1 ms) without cross-origin isolation: an average tells more than one run.
    this.runs++; this.avgMs += (this.lastMs - this.avgMs) / Math.min(this.runs, 50);
    const data = out[this.output].data;
    if (data.length !== batch * 12) throw new Error(`policy ${this.url}: output has ${data.length} numbers, expected ${batch * 12}`);
    return data;
  }
}

// Loads and checks a policy. Throws an Error with a readable message on a missing or corrupt file, or
// on a policy trained for another task or database (`expect`: { task, databaseId }).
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
  if (expect.databaseId && meta.database_id && meta.database_id !== expect.databaseId)
    throw new Error(`policy ${url} was trained on database ${meta.database_id}; this page runs ${expect.databaseId}`);
  await runtime;
  let session;
  try {
    session = await ort.InferenceSession.create(bytes, { executionProviders: ['wasm'], graphOptimizationLevel: 'all' });
  } catch (e) {
    throw new Error(`policy ${url} is not a valid ONNX model (${String(e.message || e).split('\n')[0]})`);
  }
  const policy = new Policy(session, url, obsSize);
  // One trial run: a wrong observation size shows here, not in the middle of the loop.
  try {
    await policy.run(new Float32Array(obsSize), 1);
  } catch (e) {
    throw new Error(`policy ${url} does not take this page's ${obsSize} observations (${String(e.message || e).split('\n')[0]})`);
  }
  return policy;
}
