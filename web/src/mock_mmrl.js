// A JS stand-in for the wasm API (wasm/API.md), used only with `?mock=1` while developing the scene:
// a procedural walker with the same calls. The shipped page always loads the real wasm.
const NAMES = ['root', 'hips', 'spine', 'chest', 'neck', 'head',
  'l_upleg', 'l_leg', 'l_foot', 'l_toe', 'r_upleg', 'r_leg', 'r_foot', 'r_toe',
  'l_shoulder', 'l_arm', 'l_forearm', 'l_hand', 'r_shoulder', 'r_arm', 'r_forearm', 'r_hand'];
const PARENTS = [-1, 0, 1, 2, 3, 4, 1, 6, 7, 8, 1, 10, 11, 12, 3, 14, 15, 16, 3, 18, 19, 20];
// Rest offsets in the parent's frame (x left, y up, z forward).
const OFFSETS = [[0, 0, 0], [0, 0.95, 0], [0, 0.12, 0], [0, 0.2, 0], [0, 0.2, 0], [0, 0.12, 0],
  [0.09, -0.05, 0], [0, -0.42, 0], [0, -0.42, 0], [0, -0.05, 0.13],
  [-0.09, -0.05, 0], [0, -0.42, 0], [0, -0.42, 0], [0, -0.05, 0.13],
  [0.07, 0.12, 0], [0.12, 0, 0], [0, -0.28, 0], [0, -0.25, 0],
  [-0.07, 0.12, 0], [-0.12, 0, 0], [0, -0.28, 0], [0, -0.25, 0]];

class MockDatabase {
  static synthesize() { return new MockDatabase(); }
  static fromBytes() { throw new Error('mmrl: mock database cannot load bytes'); }
  frames() { return 6000; }
  joints() { return NAMES.length; }
  id() { return 'mock'; }
  jointNames() { return NAMES.slice(); }
  jointParents() { return Int32Array.from(PARENTS); }
  delete() {}
}

class MockSearchIndex { constructor() {} delete() {} }

const rotY = (v, a) => [v[0] * Math.cos(a) + v[2] * Math.sin(a), v[1], -v[0] * Math.sin(a) + v[2] * Math.cos(a)];
const rotX = (v, a) => [v[0], v[1] * Math.cos(a) - v[2] * Math.sin(a), v[1] * Math.sin(a) + v[2] * Math.cos(a)];

class MockCharacter {
  constructor(db, index, mode, seed) {
    if (mode !== 'plane' && mode !== 'obstacles') throw new Error(`mmrl: unknown task '${mode}'`);
    this.mode = mode; this.reset(seed);
  }
  reset(seed = 1) {
    this.x = 0; this.z = 0; this.yaw = 0; this.v = 0; this.phase = 0; this.t = 0;
    this.g = [0, 3]; this.steps = 0; this.frameNo = 0; this.desired = [0, 0];
    this.obs = [[2, 2, 0.4], [-2, 4, 0.5], [1, 6, 0.4]];
    this.seed = seed;
  }
  setGoal(x, z) {
    if (!Number.isFinite(x) || !Number.isFinite(z)) throw new Error('mmrl: goal is not finite');
    this.g = [x, z];
  }
  setLevel() {}
  observationSize() { return 17; }
  observationLayout() { return JSON.stringify({ slices: [{ name: 'c', begin: 0, size: 15 }, { name: 'g', begin: 15, size: 2 }] }); }
  observe() {
    const o = new Float32Array(17);
    const dx = this.g[0] - this.x, dz = this.g[1] - this.z;
    const c = Math.cos(this.yaw), s = Math.sin(this.yaw);
    o[15] = (c * dx - s * dz) * 0.2; o[16] = (s * dx + c * dz) * 0.2;
    return o;
  }
  baselineAction() {
    const a = new Float32Array(12);
    const dx = this.g[0] - this.x, dz = this.g[1] - this.z, d = Math.hypot(dx, dz);
    const c = Math.cos(this.yaw), s = Math.sin(this.yaw);
    const lx = (c * dx - s * dz) / (d || 1), lz = (s * dx + c * dz) / (d || 1);
    const sp = Math.min(1.5, d);
    for (let k = 0; k < 3; k++) {
      a[2 * k] = lx * sp * (k + 1) / 3; a[2 * k + 1] = lz * sp * (k + 1) / 3;
      a[6 + 2 * k] = lx; a[6 + 2 * k + 1] = lz;
    }
    return a;
  }
  act(action) {
    // The last trajectory point, in the root frame, is where the walker heads (1 s ahead).
    const c = Math.cos(this.yaw), s = Math.sin(this.yaw);
    this.desired = [c * action[4] + s * action[5], -s * action[4] + c * action[5]];
    this.steps++; this.frameNo = (this.frameNo + 97) % 6000;
    return { frame: this.frameNo, cost: 0.5, rejected: false };
  }
  advance(dt) {
    const [dx, dz] = this.desired, d = Math.hypot(dx, dz);
    if (d > 0.05) {
      const want = Math.atan2(dx, dz);
      let e = want - this.yaw; e = Math.atan2(Math.sin(e), Math.cos(e));
      this.yaw += e * Math.min(1, dt * 4);
    }
    this.v += (Math.min(1.5, d) - this.v) * Math.min(1, dt * 3);
    this.x += Math.sin(this.yaw) * this.v * dt; this.z += Math.cos(this.yaw) * this.v * dt;
    this.phase += dt * this.v * 4.2; this.t += dt;
    for (const o of this.obs) o[0] += Math.sin(this.t + o[1]) * dt * 0.5;
  }
  positions() {
    const n = NAMES.length, out = new Float32Array(n * 3), sw = Math.sin(this.phase) * 0.5;
    const swing = { 6: sw, 10: -sw, 15: -sw * 0.6, 19: sw * 0.6, 7: -Math.max(0, -Math.cos(this.phase)) * 0.6,
      11: -Math.max(0, Math.cos(this.phase)) * 0.6 };
    const world = [], angle = [];
    for (let j = 0; j < n; j++) {
      const p = PARENTS[j];
      if (p < 0) { world.push([this.x, 0, this.z]); angle.push(0); continue; }
      // Pitch accumulates down each chain: thigh swing, then knee bend (enough for a mock).
      const a = angle[p] + (swing[p] || 0);
      angle.push(a);
      const local = rotY(rotX(OFFSETS[j], -a), this.yaw);
      world.push([world[p][0] + local[0], world[p][1] + local[1], world[p][2] + local[2]]);
    }
    world[1][1] += Math.abs(Math.cos(this.phase)) * 0.03;
    world.forEach((w, j) => out.set(w, j * 3));
    return out;
  }
  rotations() {
    const out = new Float32Array(NAMES.length * 4);
    for (let j = 0; j < NAMES.length; j++) out.set([0, Math.sin(this.yaw / 2), 0, Math.cos(this.yaw / 2)], j * 4);
    return out;
  }
  rootPosition() { return [this.x, 0, this.z]; }
  rootYaw() { return this.yaw; }
  frame() { return this.frameNo; }
  speed() { return this.v; }
  goalDistance() { return Math.hypot(this.g[0] - this.x, this.g[1] - this.z); }
  goal() { return [this.g[0], 0, this.g[1]]; }
  trajectoryWorld(action) {
    const out = new Float32Array(12), c = Math.cos(this.yaw), s = Math.sin(this.yaw);
    for (let k = 0; k < 3; k++) {
      const lx = action[2 * k], lz = action[2 * k + 1], ux = action[6 + 2 * k], uz = action[6 + 2 * k + 1];
      out[2 * k] = this.x + c * lx + s * lz; out[2 * k + 1] = this.z - s * lx + c * lz;
      out[6 + 2 * k] = c * ux + s * uz; out[6 + 2 * k + 1] = -s * ux + c * uz;
    }
    return out;
  }
  status() {
    const success = this.goalDistance() < 0.5;
    let collision = false;
    if (this.mode === 'obstacles') for (const o of this.obs) collision ||= Math.hypot(o[0] - this.x, o[1] - this.z) < o[2] + 0.2;
    return { success, collision, timeout: this.steps >= 200, steps: this.steps };
  }
  obstacles() { return this.mode === 'obstacles' ? Float32Array.from(this.obs.flat()) : new Float32Array(0); }
  lastSearchMicros() { return 42; }
  delete() {}
}

export default async function createMockMmrl() {
  return { Database: MockDatabase, SearchIndex: MockSearchIndex, Character: MockCharacter, mock: true };
}
