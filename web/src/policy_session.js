// An ONNX policy session on onnxruntime-web's plain wasm backend (single-threaded: a static server sends no
// COOP/COEP headers), shared by the page and the crowd's worker (src/crowd_worker.js), which gets the
// page's runtime settings (local file URLs, the gunzipped wasm) instead of finding them itself.
import * as ort from 'onnxruntime-web/wasm';

export function setRuntime({ wasmPaths, wasmBinary }) {
  ort.env.wasm.wasmPaths = wasmPaths;
  if (wasmBinary) ort.env.wasm.wasmBinary = wasmBinary;
  ort.env.wasm.numThreads = 1;
  ort.env.wasm.proxy = false;
  ort.env.logLevel = 'error';
}
export function runtimeSettings() { return { wasmPaths: ort.env.wasm.wasmPaths, wasmBinary: ort.env.wasm.wasmBinary }; }

export class Policy {
  constructor(session, url, obsSize, bytes) {
    this.session = session; this.url = url; this.obsSize = obsSize; this.bytes = bytes;
    this.input = session.inputNames[0];
    // The exporter may add outputs (value, log-std): prefer the one that is the action.
    const outs = session.outputNames;
    this.output = outs.find((n) => /^(action|actions|mean|mu)$/i.test(n)) || outs[0];
    this.lastMs = 0; this.avgMs = 0; this.runs = 0;
  }

  release() { return this.session.release(); }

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

// A session on model bytes (what compiles onnxruntime's wasm, the first time).
export async function createSession(bytes, url) {
  try {
    return await ort.InferenceSession.create(bytes, { executionProviders: ['wasm'], graphOptimizationLevel: 'all' });
  } catch (e) {
    throw new Error(`policy ${url} is not a valid ONNX model (${String(e.message || e).split('\n')[0]})`);
  }
}

// A policy on a session, with one trial run: a wrong observation size shows here, not in the loop.
export async function checkedPolicy(session, bytes, url, obsSize) {
  const policy = new Policy(session, url, obsSize, bytes);
  try {
    await policy.run(new Float32Array(obsSize), 1);
  } catch (e) {
    session.release().catch(() => {});
    throw new Error(`policy ${url} does not take this page's ${obsSize} observations (${String(e.message || e).split('\n')[0]})`);
  }
  return policy;
}

// A session on checked model bytes, with its trial run.
export async function sessionPolicy(bytes, url, obsSize) {
  return checkedPolicy(await createSession(bytes, url), bytes, url, obsSize);
}
