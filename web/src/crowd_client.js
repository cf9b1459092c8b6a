// The page's side of the crowd's worker (src/crowd_worker.js): one CrowdWorker per data set, and a
// RemoteCrowd per crowd it runs. A RemoteCrowd keeps the latest frame the worker sent (skinning
// matrices, roots, goals, figures) for the page to draw, and gives the frame's buffers back with its
// next request, so a frame costs the main thread no allocation and no copy of the crowd's state.
export class CrowdWorker {
  // core: { mjsUrl, wasmModule } (boot.js); runtime: onnxruntime's settings (policy_session.js runtimeSettings()).
  constructor(core, db, runtime) {
    this.worker = new Worker(new URL('./crowd_worker.js', import.meta.url), { type: 'module' });
    this.calls = new Map(); this.nextId = 1; this.failure = null; this.memoryBytes = 0;
    this.worker.onmessage = (e) => this._receive(e.data);
    this.worker.onerror = (e) => { e.preventDefault?.(); this._fail(new Error(`crowd worker: ${e.message || 'failed to start'}`)); };
    const dbBytes = db.bytes();
    this.ready = this.call({ type: 'init', ...core, dbBytes, runtime }, [dbBytes.buffer]);
    this.sentPolicy = null;
  }

  call(message, transfer = []) {
    if (this.failure) return Promise.reject(this.failure);
    const id = this.nextId++;
    return new Promise((resolve, reject) => {
      this.calls.set(id, { resolve, reject });
      this.worker.postMessage({ ...message, id }, transfer);
    });
  }
  post(message) { if (!this.failure) this.worker.postMessage(message); }

  _receive(m) {
    if (m.memoryBytes) this.memoryBytes = m.memoryBytes;
    const call = this.calls.get(m.id);
    if (m.type === 'error') {
      const e = new Error(m.message);
      if (call) { this.calls.delete(m.id); call.reject(e); } else this._fail(e);
      return;
    }
    if (call) { this.calls.delete(m.id); call.resolve(m); }
  }
  _fail(e) {
    this.failure = e;
    for (const c of this.calls.values()) c.reject(e);
    this.calls.clear();
  }

  // The policy the crowd runs (null: the baseline); its bytes cross once.
  async usePolicy(policy) {
    if (policy && policy !== this.sentPolicy) {
      this.sentPolicy = policy;
      await this.call({ type: 'policy', bytes: policy.bytes, url: policy.url, obsSize: policy.obsSize });
    }
    this.post({ type: 'controller', rl: !!policy });
  }

  open(size, seed, options) { return new RemoteCrowd(this, size, seed, options); }
  terminate() { this.worker.terminate(); this._fail(new Error('crowd worker closed')); }
}

export class RemoteCrowd {
  constructor(host, size, seed, { avoidance = true, footLock = true } = {}) {
    this.host = host; this.n = size; this.closed = false; this.pending = null; this.held = null;
    this.version = 0; this.goalsVersion = 0; this.spare = [];
    this.latest = null; this.goalsArray = new Float32Array(2 * size);
    this.receiveMs = 0;  // main-thread ms taking the last frame in
    // The inspected member (-1: none) and its last search, as the worker sent it (a new one per step).
    this.inspecting = -1; this.inspection = null; this.inspectionVersion = 0;
    // Settings and targets given before the worker has the crowd wait for it, in order.
    this.early = [];
    this.ready = host.ready.then(() => {
      const made = host.call({ type: 'crowd', size, seed, avoidance, footLock });
      for (const m of this.early.splice(0)) host.post(m);
      this.early = null;
      return made;
    }).then((f) => this._take(f));
  }

  _take(f) {
    if (this.closed) return;
    const t0 = performance.now();
    const prev = this.latest;
    if (prev) {
      this.spare.push(prev.roots.buffer);
      if (prev.skin !== this.held) this.spare.push(prev.skin.buffer);
    }
    this.latest = f;
    if (f.goals) { this.goalsArray = f.goals; this.goalsVersion++; }
    if (f.inspection) this._inspected(f.inspection);
    this.version++;
    this.receiveMs = performance.now() - t0;
  }

  // Plays ops in the worker ([frames, n] and [target, x, z], in order); resolves when the frame is back.
  run(ops) {
    const buffers = this.spare.splice(0);
    const p = this.host.call({ type: 'run', ops, buffers }, buffers).then((f) => this._take(f));
    const tracked = p.catch(() => {}).then(() => { if (this.pending === tracked) this.pending = null; });
    this.pending = tracked;  // settles (never rejects) when the frame is back
    return p;
  }

  // The page draws from `skin` (a frame's matrices, kept by its texture) until it says otherwise: the
  // one it held before goes back to the worker with the next request.
  holding(skin) {
    const old = this.held;
    this.held = skin;
    if (old && old !== skin && old !== this.latest?.skin) this.spare.push(old.buffer);
  }

  _inspected(info) {
    if (info && info.member !== this.inspecting) return;  // sent for the member inspected before
    this.inspection = info; this.inspectionVersion++;
  }
  // Inspects `member` (-1: none): the worker answers with its last search (null before its first), then
  // sends it again with each frame on which the member searched anew; nobody else's is computed.
  inspect(member) {
    if (member === this.inspecting) return this.ready;
    this.inspecting = member;
    this._inspected(null);
    return this.ready.then(() => this.host.call({ type: 'inspect', member })).then((m) => { if (!this.closed) this._inspected(m.inspection); });
  }

  size() { return this.n; }
  frameSeconds() { return this.latest.frameSeconds; }
  skin() { return this.latest.skin; }
  roots() { return this.latest.roots; }
  goals() { return this.goalsArray; }
  stats() { return this.latest.stats; }
  stepMs() { return this.latest.stepMs; }  // the worker's running mean of one simulated frame
  policyMs() { return this.latest.policyMs; }
  _post(m) { if (this.early) this.early.push(m); else this.host.post(m); }
  setTarget(x, z) { this._post({ type: 'target', x, z }); }
  setAvoidance(on) { this._post({ type: 'avoidance', on }); }
  setFootLock(on) { this._post({ type: 'footLock', on }); }
  clearStats() { this._post({ type: 'clearStats' }); }
  delete() { if (!this.closed) { this.closed = true; this._post({ type: 'close' }); } }
}
