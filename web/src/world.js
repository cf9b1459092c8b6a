// The simulation behind the page, free of three.js: characters (wasm), the controller that writes
// their trajectory queries (RL policy or baseline), and the time stepping. Time advances one
// database frame at a time through the env's own step (Character.act, then Character.playFrame
// until the step is over), so the page plays exactly what training and evaluation play; the
// policy runs whenever a step ends.

const xyz = (p) => (p && p.length !== undefined ? [p[0], p[1], p[2]] : [p.x, p.y, p.z]);

function mulberry32(seed) {  // small seeded RNG for crowd targets
  let a = seed >>> 0;
  return () => { a = (a + 0x6d2b79f5) >>> 0; let t = a; t = Math.imul(t ^ (t >>> 15), t | 1); t ^= t + Math.imul(t ^ (t >>> 7), t | 61); return ((t ^ (t >>> 14)) >>> 0) / 4294967296; };
}

export class World {
  // policies: { plane: Policy|null, obstacles: Policy|null }
  constructor(M, db, index, policies, { seed = 1, crowdSize = 50 } = {}) {
    this.M = M; this.db = db; this.index = index; this.policies = policies;
    this.seed = seed; this.crowdSize = crowdSize; this.rng = mulberry32(seed);
    this.mode = 'plane'; this.controller = policies.plane ? 'rl' : 'baseline';
    this.level = 0; this.agents = []; this.simTime = 0; this.clock = 0;
    this.searchMicros = 0; this.policyMs = 0; this.policyRuns = 0; this.episode = 0;
    // Obstacle task, RL policy: the run-time search among the policy's own proposals
    // (shared/env/proposal_search.h): its action while a 2 s look-ahead survives it, else the best of
    // `proposals - 1` samples around it. 21 (not the eval's 41) keeps a step that needs the samples
    // inside one 60 fps frame (docs/OBSTACLES.md).
    this.search = { on: true, proposals: 21, std: 0.45 };
    this.searchStats = { steps: 0, sampled: 0, ms: 0, totalMs: 0, worstMs: 0 };  // ms: running mean (HUD)
    this.events = [];  // 'collision' | 'success' | 'timeout', read and cleared by the view
    this.counts = { collision: 0, success: 0, timeout: 0 };
    this.setMode('plane');
  }

  _envOf(mode) { return mode === 'obstacles' ? 'obstacles' : 'plane'; }
  policy() { return this.controller === 'rl' ? this.policies[this._envOf(this.mode)] || null : null; }

  setMode(mode) {
    if (!['plane', 'obstacles', 'crowd'].includes(mode)) throw new Error(`unknown mode '${mode}'`);
    for (const a of this.agents) a.ch.delete();
    this.agents = [];
    this.mode = mode;
    const n = mode === 'crowd' ? this.crowdSize : 1;
    for (let i = 0; i < n; i++) {
      const ch = new this.M.Character(this.db, this.index, this._envOf(mode), this.seed + i);
      if (mode === 'obstacles') ch.setLevel(this.level);  // a level applies from the next reset
      ch.reset(this.seed + i);
      const agent = { ch, action: new Float32Array(12), traj: new Float32Array(12), target: [0, 0], frame: 0, rejected: false };
      this.agents.push(agent);
      if (mode === 'crowd') {
        // Spread the crowd out: each starts on its own reset pose, targets are drawn around the origin.
        this._retargetCrowd(agent, 12);
      } else if (mode === 'plane') {
        const r = xyz(ch.rootPosition());
        this.setTarget(r[0] + 0.5, r[2] + 4);
      }
    }
    if (mode === 'obstacles') this._readGoal(this.agents[0]);
    this.frameSeconds = this.agents[0].ch.frameSeconds();
  }

  setController(c) {
    if (c !== 'rl' && c !== 'baseline') throw new Error(`unknown controller '${c}'`);
    if (c === 'rl' && !this.policies[this._envOf(this.mode)]) throw new Error(`no RL policy loaded for the ${this._envOf(this.mode)} task`);
    this.controller = c;
  }

  setSearch(on) { this.search.on = !!on; }
  searching() { return this.search.on && this.mode === 'obstacles' && !!this.policy(); }

  // A new level starts a new episode at once (the env applies a level from its next reset), so what
  // the panel says is what is on screen.
  setLevel(level) {
    if (this.mode === 'obstacles') this.agents[0].ch.setLevel(level);  // throws outside 0..10: level kept
    this.level = level;
    if (this.mode === 'obstacles') this._newEpisode(this.agents[0]);
  }
  _newEpisode(a) {
    this.episode++;
    a.ch.reset(this.seed + 1000 + this.episode);
    this._readGoal(a);
  }
  // The obstacle env draws its own goal at every reset: the marker follows it.
  _readGoal(a) { const g = xyz(a.ch.goal()); a.target = [g[0], g[2]]; }

  setTarget(x, z) {
    if (!Number.isFinite(x) || !Number.isFinite(z)) throw new Error('target must be finite');
    const a = this.agents[0];
    a.ch.setGoal(x, z);
    a.target = [x, z];  // the policy sees it when the step playing ends (within 0.2 s)
  }

  _retargetCrowd(agent, radius) {
    const r = xyz(agent.ch.rootPosition());
    const ang = this.rng() * Math.PI * 2, d = 2 + this.rng() * radius;
    let x = r[0] + Math.cos(ang) * d, z = r[2] + Math.sin(ang) * d;
    // Keep the crowd near the origin so it stays on screen.
    if (Math.hypot(x, z) > 14) { x *= 0.4; z *= 0.4; }
    agent.ch.setGoal(x, z);
    agent.target = [x, z];
  }

  // Advances simulated time by `dt` seconds, one database frame at a time; characters whose step
  // is over act first (one batched policy call).
  async advance(dt) {
    this.clock += dt;
    while (this.clock >= this.frameSeconds - 1e-9) {
      const idle = this.agents.filter((a) => !a.ch.stepping());
      if (idle.length) await this._rlStep(idle);
      for (const a of this.agents) if (a.ch.playFrame()) this._afterStep(a);
      this.clock -= this.frameSeconds;
      this.simTime += this.frameSeconds;
    }
  }

  async _rlStep(agents) {
    const policy = this.policy();
    const n = agents.length;
    let actions = null;
    if (policy) {
      const size = policy.obsSize, batch = new Float32Array(n * size);
      agents.forEach((a, i) => batch.set(a.ch.observe().subarray(0, size), i * size));
      actions = await policy.run(batch, n);  // one batched call for the whole crowd
      this.policyMs = policy.avgMs; this.policyRuns = policy.runs;
    }
    let us = 0;
    agents.forEach((a, i) => {
      a.action = actions ? Float32Array.from(actions.subarray(i * 12, i * 12 + 12)) : Float32Array.from(a.ch.baselineAction());
      a.proposal = null;  // the policy's own action, when the search played a sample instead
      if (policy && this.search.on && this.mode === 'obstacles' && a.action.every(Number.isFinite)) {
        const s = a.ch.searchProposals(a.action, this.search.proposals, this.search.std);
        const st = this.searchStats;
        st.steps++; st.sampled += s.proposal > 0 ? 1 : 0;
        const ms = s.micros / 1000;
        st.ms += (ms - st.ms) * (st.steps > 1 ? 0.1 : 1);
        st.totalMs += ms; st.worstMs = Math.max(st.worstMs, ms);
        if (s.proposal > 0) { a.proposal = Float32Array.from(a.ch.trajectoryWorld(a.action)); a.action = Float32Array.from(s.action); }
      }
      const r = a.ch.act(a.action);
      a.frame = r.frame; a.rejected = r.rejected;
      us += a.ch.lastSearchMicros();
      a.traj = Float32Array.from(a.ch.trajectoryWorld(a.action));
    });
    // Timers are coarse in browsers (often 0.1 ms): show a running average.
    this.searchMicros += (us / n - this.searchMicros) * (this.searchMicros ? 0.1 : 1);
  }

  // A step is over: the env says how (Character.lastStep).
  _afterStep(a) {
    if (this.mode === 'obstacles') {
      const s = a.ch.lastStep();
      if (s.done) {
        const ev = s.collision ? 'collision' : s.success ? 'success' : 'timeout';
        this.events.push(ev); this.counts[ev]++;
        this._newEpisode(a);
      }
    } else if (this.mode === 'crowd') {
      if (a.ch.goalDistance() < 0.5) this._retargetCrowd(a, 10);
    }
  }

  rootPosition(i = 0) { return xyz(this.agents[i].ch.rootPosition()); }
  obstacles() { return this.mode === 'obstacles' ? Float32Array.from(this.agents[0].ch.obstacles()) : new Float32Array(0); }

  dispose() { for (const a of this.agents) a.ch.delete(); this.agents = []; }
}
