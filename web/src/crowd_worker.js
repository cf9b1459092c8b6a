// The crowd's simulation off the page's main thread (a module Worker, one per data set): the same wasm
// core (the page's compiled module, instantiated here), the data set's database and index, the wasm
// Crowd and the obstacle policy (onnxruntime-web) that steers its members. The page sends the frames
// to play (with the targets set between them) and draws what comes back: every member's skinning
// matrices and roots in buffers that travel back and forth (transferred, not copied), so the main
// thread pays only for drawing. Messages are handled one at a time, in the order sent.
import { setRuntime, sessionPolicy } from './policy_session.js';
import { instantiateWith } from './boot.js';

let M = null, db = null, index = null, crowd = null, policy = null, rl = false;
let obs = new Float32Array(0), actions = new Float32Array(0), lastGoals = null;
let inspected = -1, inspectedSteps = 0;  // the member the page inspects (-1: none), its search last sent
const pool = [];  // buffers the page gave back, reused for the next frames
const stepMs = { sum: 0, n: 0 };

async function loadCore({ mjsUrl, wasmModule }) {
  const { default: createMmrl } = await import(/* @vite-ignore */ mjsUrl);
  const options = { locateFile: (f) => new URL(f, mjsUrl).href };
  // The page compiled the core already: its module is instantiated here (no second download or compile).
  return wasmModule ? instantiateWith(createMmrl, wasmModule, options) : createMmrl(options);
}

function take(n) {
  const k = pool.findIndex((b) => b.byteLength === 4 * n);
  return k >= 0 ? new Float32Array(pool.splice(k, 1)[0]) : new Float32Array(n);
}

// The whole crowd heads for a click, each to its own spot around it (a sunflower spiral).
function target(x, z) {
  for (let i = 0; i < crowd.size(); i++) {
    const ang = i * 2.39996, r = 0.9 * Math.sqrt(i);
    crowd.setGoal(i, x + Math.cos(ang) * r, z + Math.sin(ang) * r);
  }
}

// One database frame: members whose step ended act (one batched policy call), then everybody plays.
async function playFrame() {
  const k = crowd.idleCount();
  if (k) {
    if (rl && policy) {
      const n = k * crowd.observationSize();
      if (obs.length < n) obs = new Float32Array(2 * n);
      const batch = obs.subarray(0, n);
      batch.set(crowd.observeIdle());  // a view into wasm memory: copied before anything else runs
      crowd.actIdle(await policy.run(batch, k));
    } else {
      if (actions.length < 12 * k) actions = new Float32Array(24 * k);
      const batch = actions.subarray(0, 12 * k);
      batch.set(crowd.baselineIdle());  // a view into wasm memory: actIdle's own allocation may move it
      crowd.actIdle(batch);
    }
  }
  crowd.playFrame();
}

// The inspected member's last search (query, matched frame, costs, candidates and their poses), only
// when it is new: a new step searched or a new selection (`always`). The other members cost nothing.
function inspection(always = false) {
  if (!crowd || inspected < 0 || inspected >= crowd.size()) return null;
  const steps = crowd.searchSteps(inspected);
  if (!steps || (steps === inspectedSteps && !always)) return null;
  inspectedSteps = steps;
  return crowd.inspect(inspected, 4, 20);
}

// What the page draws: skinning matrices, roots, and the goals when they changed.
function frameMessage(id, simMs, frames) {
  const s = crowd.skin(), r = crowd.roots();
  const skin = take(s.length), roots = take(r.length);
  skin.set(s); roots.set(r);
  const g = crowd.goals();  // an owned copy
  const changed = !lastGoals || g.length !== lastGoals.length || g.some((v, i) => v !== lastGoals[i]);
  if (changed) lastGoals = g.slice();
  const transfer = [skin.buffer, roots.buffer, ...(changed ? [g.buffer] : [])];
  self.postMessage({
    type: 'frame', id, frames, skin, roots, goals: changed ? g : null, inspection: inspection(), stats: crowd.stats(), simMs, frameSeconds: crowd.frameSeconds(),
    stepMs: stepMs.n ? stepMs.sum / stepMs.n : 0, policyMs: policy?.avgMs ?? 0, memoryBytes: M.HEAPU8.buffer.byteLength,
  }, transfer);
}

async function handle(m) {
  switch (m.type) {
    case 'init':
      M = await loadCore(m);
      db = M.Database.fromBytes(m.dbBytes);
      index = new M.SearchIndex(db);
      if (m.runtime) setRuntime(m.runtime);
      self.postMessage({ type: 'done', id: m.id });
      return;
    case 'policy':
      policy = await sessionPolicy(m.bytes, m.url, m.obsSize);
      self.postMessage({ type: 'done', id: m.id });
      return;
    case 'crowd':
      crowd?.delete();
      crowd = new M.Crowd(db, index, m.size, m.seed, { avoidance: m.avoidance, footLock: m.footLock });
      lastGoals = null; stepMs.sum = stepMs.n = 0; inspectedSteps = 0;
      frameMessage(m.id, 0, 0);
      return;
    case 'run': {
      // ops: [frames, n] plays n frames; [target, x, z] sets the crowd's target before the next frame.
      for (const b of m.buffers || []) pool.push(b);
      let frames = 0;
      const t0 = performance.now();
      for (const op of m.ops) {
        if (op[0] === 'target') { target(op[1], op[2]); continue; }
        for (let i = 0; i < op[1]; i++, frames++) {
          const s = performance.now();
          await playFrame();
          stepMs.sum += performance.now() - s; stepMs.n++;
          if (stepMs.n > 600) { stepMs.sum /= 2; stepMs.n /= 2; }  // a running mean over the last seconds
        }
      }
      frameMessage(m.id, frames ? (performance.now() - t0) / frames : 0, frames);
      return;
    }
    case 'inspect':  // member (-1: none); answered with its last search now (the page may be paused)
      inspected = m.member; inspectedSteps = 0;
      self.postMessage({ type: 'inspection', id: m.id, inspection: inspection(true) });
      return;
    case 'controller': rl = !!m.rl; break;
    // Settings for a crowd closed meanwhile (the page left the mode) have nothing to act on.
    case 'target': if (crowd) target(m.x, m.z); break;
    case 'avoidance': if (crowd) { crowd.setAvoidance(m.on); crowd.clearStats(); } break;
    case 'footLock': crowd?.setFootLock(m.on); break;
    case 'clearStats': crowd?.clearStats(); break;
    case 'close': crowd?.delete(); crowd = null; break;
    default: throw new Error(`crowd worker: unknown message '${m.type}'`);
  }
  if (m.id) self.postMessage({ type: 'done', id: m.id });
}

let queue = Promise.resolve();
self.onmessage = (e) => {
  queue = queue.then(() => handle(e.data)).catch((err) => {
    self.postMessage({ type: 'error', id: e.data.id, message: String(err?.message || err) });
  });
};
