// The simulation behind the page, free of three.js: characters (wasm), the controller that writes
// their trajectory queries (RL policy, baseline, or the person's own steering), and the time stepping.
// Time advances one database frame at a time through the env's own step (Character.act, then
// Character.playFrame until the step is over), so the page plays exactly what training and
// evaluation play; the policy runs whenever a step ends. In obstacle mode an episode that ends (success,
// collision, timeout), a click or a new level starts the next one from where the character stands
// (Character.continueEpisode: pose and root kept, the discs laid out around it) when the step playing
// ends; the overlays of the old episode go with it. In plane mode a click follows the click rules
// of the wasm Character (shared/env/click_target.h): the policy observes a far target as training
// presents goals, and at the target the character comes to rest on either controller until the next
// click. The crowd is one wasm Crowd (shared/crowd/crowd.h: members are obstacle tasks that sense each
// other) run with its obstacle policy in a Worker (src/crowd_worker.js): the world decides which frames
// play and when targets are set, the worker plays them, and the page draws the latest frame that came
// back (src/crowd_client.js).

const xyz = (p) => (p && p.length !== undefined ? [p[0], p[1], p[2]] : [p.x, p.y, p.z]);
export const CONTROLLERS = ['rl', 'baseline', 'steer'];

export class World {
  // policies: { plane: Policy|null, obstacles: Policy|null } (obstacles may arrive later: setPolicy)
  // crowdHost: () => the data set's CrowdWorker (made when the crowd is first entered).
  constructor(M, db, index, policies, { seed = 1, crowdSize = 50, crowdHost = null } = {}) {
    this.M = M; this.db = db; this.index = index; this.policies = policies; this.crowdHost = crowdHost;
    this.live = false;  // the frame loop drives the crowd (advanceLive), not an awaited advance
    this.seed = seed; this.crowdSize = crowdSize;
    this.mode = 'plane'; this.controller = policies.plane ? 'rl' : 'baseline';
    this.level = 0; this.agents = []; this.crowd = null; this.simTime = 0; this.clock = 0; this.frameCount = 0;
    this.searchMicros = 0; this.policyMs = 0; this.policyRuns = 0; this.episode = 0;
    this.footLock = true; this.avoidance = true;
    this.steer = { vx: 0, vz: 0, fx: 0, fz: 0 };  // the person's desired world velocity and facing
    // Obstacle task, RL policy: the run-time search among the policy's own proposals
    // (shared/env/proposal_search.h): its action while a 2 s look-ahead survives it, else the best of
    // `proposals - 1` samples around it. 21 (not the eval's 41) keeps a step that needs the samples
    // inside one 60 fps frame (docs/OBSTACLES.md).
    this.search = { on: true, proposals: 21, std: 0.45 };
    this.searchStats = { steps: 0, sampled: 0, ms: 0, totalMs: 0, worstMs: 0 };  // ms: running mean (HUD)
    this.events = [];  // 'collision' | 'success' | 'timeout', read and cleared by the view
    this.lastEpisodeEnd = null;  // obstacle mode: { kind, root, frame } of the episode that ended last
    this.counts = { collision: 0, success: 0, timeout: 0 };
    this.scheduled = [];  // [frame, x, z]: targets set at a given simulated frame (replayed links)
    this.setMode('plane');
  }

  _envOf(mode) { return mode === 'plane' ? 'plane' : 'obstacles'; }
  // Which policy a mode runs: the crowd runs the obstacle policy (its members sense each other).
  policyFor(mode) { return this.policies[this._envOf(mode)] || null; }
  policy() { return this.controller === 'rl' ? this.policyFor(this.mode) : null; }
  setPolicy(task, p) { this.policies[task] = p; if (this.crowd) this._crowdPolicy(); }
  // The crowd's worker runs the policy of the controller chosen (none: the baseline).
  _crowdPolicy() {
    const host = this.crowd.host;
    return host.usePolicy(this.policy()).catch((e) => host._fail(e));
  }

  setMode(mode) {
    if (!['plane', 'obstacles', 'crowd'].includes(mode)) throw new Error(`unknown mode '${mode}'`);
    this._free();
    this.mode = mode;
    this.simTime = 0; this.clock = 0; this.frameCount = 0;
    if (mode === 'crowd') {
      if (this.controller === 'steer') this.controller = this.policyFor('crowd') ? 'rl' : 'baseline';
      const crowd = this.crowdHost().open(this.crowdSize, this.seed, { avoidance: this.avoidance, footLock: this.footLock });
      this.crowd = crowd;
      this._crowdPolicy();
      // Resolves when the worker has the crowd's first frame (what the page draws).
      return crowd.ready.then(() => { this.frameSeconds = crowd.frameSeconds(); });
    }
    const ch = new this.M.Character(this.db, this.index, this._envOf(mode), this.seed);
    if (mode === 'obstacles') ch.setLevel(this.level);  // a level applies from the next episode
    ch.reset(this.seed);
    ch.setFootLock(this.footLock);
    // traj: the trajectory of the step playing (null: none yet this episode); restart: a new episode
    // asked for while a step plays ({ target: [x, z] | null }), started when the step ends.
    this.agents.push({ ch, action: new Float32Array(12), traj: null, proposal: null, policyInput: null, target: [0, 0], frame: 0, rejected: false, restart: null });
    if (mode === 'plane') {
      const r = xyz(ch.rootPosition());
      this.setTarget(r[0] + 0.5, r[2] + 4);
    } else {
      this._readGoal(this.agents[0]);
    }
    this.frameSeconds = ch.frameSeconds();
  }

  setController(c) {
    if (!CONTROLLERS.includes(c)) throw new Error(`unknown controller '${c}'`);
    if (c === 'rl' && !this.policyFor(this.mode)) throw new Error(`no RL policy loaded for the ${this._envOf(this.mode)} task`);
    if (c === 'steer' && this.mode === 'crowd') throw new Error('the crowd walks by itself: steering drives one character (plane or obstacles)');
    this.controller = c;
    if (this.crowd) this._crowdPolicy();
  }

  setSearch(on) { this.search.on = !!on; }
  searching() { return this.search.on && this.mode === 'obstacles' && !!this.policy(); }
  setFootLock(on) {
    this.footLock = !!on;
    for (const a of this.agents) a.ch.setFootLock(this.footLock);
    this.crowd?.setFootLock(this.footLock);
  }
  setAvoidance(on) { this.avoidance = !!on; this.crowd?.setAvoidance(this.avoidance); this.crowd?.clearStats(); }
  // The person's stick: desired world velocity (m/s) and facing; facing (0, 0) keeps the facing.
  setSteer(vx, vz, fx = vx, fz = vz) { Object.assign(this.steer, { vx, vz, fx, fz }); }

  // A new level starts a new episode (the env applies a level from its next episode) when the step
  // playing ends, so what the panel says is what is on screen within 0.2 s.
  setLevel(level) {
    if (this.mode === 'obstacles') this.agents[0].ch.setLevel(level);  // throws outside 0..10: level kept
    this.level = level;
    if (this.mode === 'obstacles') this._restart(this.agents[0], null);
  }
  // A new episode now if no step plays, else when it ends (an episode starts between steps).
  _restart(a, target) {
    a.restart = { target: target ?? a.restart?.target ?? null };
    if (!a.ch.stepping()) this._newEpisode(a);
  }
  // The next episode continues from where the character stands: the env keeps its pose and root and
  // lays the discs out around it (towards the clicked target, if there is one). The old episode's
  // overlays go: its trajectory, the declined proposal, the sensor planes (the Character forgets its
  // step observation), the marker moves to the new goal.
  _newEpisode(a) {
    this.episode++;
    const seed = this.seed + 1000 + this.episode, t = a.restart?.target;
    a.restart = null;
    if (t) a.ch.continueEpisodeTo(seed, t[0], t[1]); else a.ch.continueEpisode(seed);
    a.traj = null; a.proposal = null; a.policyInput = null;
    this._readGoal(a);
  }
  // The obstacle env draws its own goal for every episode: the marker follows it.
  _readGoal(a) { const g = xyz(a.ch.goal()); a.target = [g[0], g[2]]; }

  setTarget(x, z) {
    if (!Number.isFinite(x) || !Number.isFinite(z)) throw new Error('target must be finite');
    if (this.mode === 'crowd') {
      // The whole crowd heads for the click (each member to its own spot around it), from the frame
      // after the ones already asked for: this.frameCount.
      this.crowd.setTarget(x, z);
      return;
    }
    const a = this.agents[0];
    a.target = [x, z];  // the policy sees it when the step playing ends (within 0.2 s)
    // Obstacle mode: a click is a new episode towards it, from where the character stands.
    if (this.mode === 'obstacles') this._restart(a, [x, z]); else a.ch.setGoal(x, z);
  }
  // A target to set when simulated frame `frame` starts (a shared link replays its clicks).
  schedule(frame, x, z) { this.scheduled.push([frame, x, z]); this.scheduled.sort((a, b) => a[0] - b[0]); }

  // Advances simulated time by `dt` seconds, one database frame at a time; characters whose step
  // is over act first (one batched policy call).
  async advance(dt) {
    this.clock += dt;
    if (this.crowd) {
      this.live = false;
      const crowd = this.crowd;
      while (crowd.pending) await crowd.pending;
      await this._crowdRun(this._owedFrames());
      while (crowd.pending) await crowd.pending;
      return;
    }
    while (this.clock >= this.frameSeconds - 1e-9) {
      await this.stepFrame();
      this.clock -= this.frameSeconds;
    }
  }

  // The frame loop's crowd: simulated time owed is asked of the worker whenever it is free (also as soon
  // as a frame comes back), and the loop draws what it has; the main thread never waits for the worker.
  advanceLive(dt) {
    this.live = true;
    // A worker slower than real time plays the crowd slower, with no backlog to catch up on.
    this.clock = Math.min(this.clock + dt, Math.max(dt, 0.25));
    this._pump();
  }
  _pump() {
    const crowd = this.crowd;
    if (!this.live || !crowd || crowd.pending || crowd.closed) return;
    const n = this._owedFrames();
    if (!n) return;
    this._crowdRun(n).then(() => { if (this.crowd === crowd) this._pump(); }, () => { /* crowd.host.failure: the loop reports it */ });
  }
  _owedFrames() {
    let n = 0;
    while (this.clock >= this.frameSeconds - 1e-9) { this.clock -= this.frameSeconds; n++; }
    return n;
  }
  // Asks the worker for n frames, with the targets scheduled for them set at their frames.
  _crowdRun(n) {
    const ops = [];
    for (let left = n; left > 0;) {
      while (this.scheduled.length && this.scheduled[0][0] <= this.frameCount) { const [, x, z] = this.scheduled.shift(); ops.push(['target', x, z]); }
      const k = Math.min(left, this.scheduled.length ? Math.max(1, this.scheduled[0][0] - this.frameCount) : left);
      ops.push(['frames', k]);
      left -= k; this.frameCount += k; this.simTime += k * this.frameSeconds;
    }
    return ops.length ? this.crowd.run(ops) : Promise.resolve();
  }

  // One database frame for everybody.
  async stepFrame() {
    if (this.crowd) {
      this.live = false;
      while (this.crowd.pending) await this.crowd.pending;
      return this._crowdRun(1);
    }
    while (this.scheduled.length && this.scheduled[0][0] <= this.frameCount) { const [, x, z] = this.scheduled.shift(); this.setTarget(x, z); }
    const a = this.agents[0];
    if (!a.ch.stepping()) await this._rlStep(a);
    if (a.ch.playFrame()) this._afterStep(a);
    this.frameCount++;
    this.simTime += this.frameSeconds;
    this.onFrame?.();
  }

  // Plays frames until the step playing now is over (the inspector's "one RL step").
  async stepRl() {
    if (this.crowd) return this.stepFrame();
    do await this.stepFrame(); while (this.agents[0].ch.stepping());
  }

  _action(a) {
    if (this.controller === 'steer') {
      const s = this.steer;
      return Float32Array.from(a.ch.steeringAction(s.vx, s.vz, s.fx, s.fz));
    }
    return Float32Array.from(a.ch.baselineAction());
  }

  async _rlStep(a) {
    const policy = this.policy();
    a.policyInput = null;
    a.ch.setPolicyController(!!policy);  // only a policy brakes early into its stop (plane_click_rule)
    if (this.mode === 'plane' && this.controller !== 'steer' && a.ch.stopping()) {
      // At the target, or braking before it (shared/env/click_target.h): the arrival query on either
      // controller, until the next click.
      a.action = Float32Array.from(a.ch.arrivalAction());
    } else if (policy) {
      const obs = Float32Array.from(a.ch.observe().subarray(0, policy.obsSize));
      a.policyInput = obs;  // what the policy was fed (the sensor overlay's test compares with it)
      a.action = Float32Array.from(await policy.run(obs, 1));
      this.policyMs = policy.avgMs; this.policyRuns = policy.runs;
    } else {
      a.action = this._action(a);
    }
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
    a.traj = Float32Array.from(a.ch.trajectoryWorld(a.action));
    // Timers are coarse in browsers (often 0.1 ms): show a running average.
    this.searchMicros += (a.ch.lastSearchMicros() - this.searchMicros) * (this.searchMicros ? 0.1 : 1);
  }

  // A step is over: the env says how (Character.lastStep). The next episode starts now if this one
  // ended or one was asked for (a click, a level) while the step played.
  _afterStep(a) {
    if (this.mode !== 'obstacles') return;
    const s = a.ch.lastStep();
    if (s.done) {
      const ev = s.collision ? 'collision' : s.success ? 'success' : 'timeout';
      this.events.push(ev); this.counts[ev]++;
      this.lastEpisodeEnd = { kind: ev, root: xyz(a.ch.rootPosition()), frame: this.frameCount };
    }
    if (s.done || a.restart) this._newEpisode(a);
  }

  count() { return this.crowd ? this.crowd.size() : 1; }
  rootPosition(i = 0) {
    if (this.crowd) { const r = this.crowd.roots(); return [r[4 * i], 0, r[4 * i + 1]]; }
    return xyz(this.agents[i].ch.rootPosition());
  }
  // Ground box of what the camera should frame: the character and its target, or the crowd.
  bounds() {
    if (this.crowd) {
      const r = this.crowd.roots(), n = this.crowd.size();
      let x0 = Infinity, z0 = Infinity, x1 = -Infinity, z1 = -Infinity;
      for (let i = 0; i < n; i++) { x0 = Math.min(x0, r[4 * i]); x1 = Math.max(x1, r[4 * i]); z0 = Math.min(z0, r[4 * i + 1]); z1 = Math.max(z1, r[4 * i + 1]); }
      return [x0, z0, x1, z1];
    }
    const p = this.rootPosition(0), t = this.agents[0].target;
    // The target counts while it is within a walk of a few seconds; a far click only pulls the view.
    const dx = t[0] - p[0], dz = t[1] - p[2], d = Math.hypot(dx, dz), k = d > 8 ? 8 / d : 1;
    const tx = p[0] + dx * k, tz = p[2] + dz * k;
    return [Math.min(p[0], tx), Math.min(p[2], tz), Math.max(p[0], tx), Math.max(p[2], tz)];
  }
  skin() { return this.crowd ? this.crowd.skin() : this.agents[0].ch.skin(); }
  obstacles() { return this.mode === 'obstacles' ? Float32Array.from(this.agents[0].ch.obstacles()) : new Float32Array(0); }
  // Obstacle mode: what the policy senses this step (Character.stepSensor), null before the episode's first step.
  sensor() { return this.mode === 'obstacles' ? this.agents[0].ch.stepSensor() : null; }

  _free() {
    for (const a of this.agents) a.ch.delete();
    this.agents = [];
    this.crowd?.delete();
    this.crowd = null;
  }
  dispose() { this._free(); }
}
