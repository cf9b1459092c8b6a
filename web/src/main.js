// Page start-up and the frame loop. Query parameters: policy, obstaclesPolicy, db, wasm (URLs),
// speed, seed, mode, controller, crowd (size).
import * as THREE from 'three';
import GUI from 'lil-gui';
import { createScene } from './scene.js';
import { CharacterView } from './character_view.js';
import { createTargetMarker, createTrajectoryOverlay, createObstacleView, createCrowdTargets } from './overlays.js';
import { loadPolicy } from './policy.js';
import { World } from './world.js';
import { createUi } from './ui.js';
import { loadCore, loadDatabase } from './boot.js';

const params = new URLSearchParams(location.search);
const base = document.baseURI;
const ui = createUi();
const view = createScene(document.getElementById('app'));
const marker = createTargetMarker(view.scene);
const trajectory = createTrajectoryOverlay(view.scene);
// The policy's own trajectory, shown when the run-time search played one of its samples instead.
const declined = createTrajectoryOverlay(view.scene, { colors: [0xd04a4a, 0xd04a4a, 0xd04a4a], line: 0xa03030 });
const obstacleView = createObstacleView(view.scene);
let world = null, characters = null, crowdTargets = null, gui = null, contextLost = false;
// The world owns mode, controller, level and search; the panel (lil-gui) and the test hook reach
// them through these accessors, so there is one copy of each. The rest is the page's own.
const settings = {
  get mode() { return world.mode; }, set mode(m) { applyMode(m); },
  get controller() { return world.controller; }, set controller(c) { setController(c); },
  get level() { return world.level; }, set level(l) { world.setLevel(l); },
  get search() { return world.search.on; }, set search(on) { world.setSearch(on); },
  speed: Number(params.get('speed') || 1), overlays: true, paused: false,
};
const hook = { ready: false, errors: ui.errors, timings: {} };
Object.defineProperty(hook, 'mode', { get: () => world?.mode });
Object.defineProperty(hook, 'controller', { get: () => world?.controller });
window.__mmrl = hook;

let baseNotice = '';
let simQueue = Promise.resolve();
const simulate = (dt) => (simQueue = simQueue.then(() => world.advance(dt)));

function renderOnce() { if (!contextLost) view.renderer.render(view.scene, view.camera); }
renderOnce();  // the ground and sky show while the core loads, and behind any error panel

async function start() {
  const t0 = performance.now();
  ui.loading('Loading the motion-matching core…');
  let manifest = { policies: {}, database: null };
  try {
    const res = await fetch(new URL('manifest.json', base));
    if (res.ok) manifest = await res.json();
  } catch { /* served without a manifest (dev server): defaults below */ }

  const M = await loadCore(params, base);
  hook.timings.coreMs = performance.now() - t0;
  ui.loading('Building the motion database…');
  await new Promise((r) => setTimeout(r, 0));  // let the message paint
  const t1 = performance.now();
  const { db, source } = await loadDatabase(M, params.get('db') || manifest.database, base);
  const index = new M.SearchIndex(db);
  hook.timings.databaseMs = performance.now() - t1;
  hook.database = { source, frames: db.frames(), joints: db.joints() };

  ui.loading('Loading the RL policy…');
  const policies = { plane: null, obstacles: null };
  const notices = [];
  for (const [task, param] of [['plane', 'policy'], ['obstacles', 'obstaclesPolicy']]) {
    const url = params.get(param) || (manifest.policies || {})[task];
    if (!url) { if (task === 'plane') notices.push('No trained RL policy in this build (policies/plane.onnx) — using the baseline controller.'); continue; }
    const ch = new M.Character(db, index, task, 1), obsSize = ch.observationSize();
    ch.delete();
    try { policies[task] = await loadPolicy(url, obsSize, base, { task, databaseId: db.id() }); } catch (e) { ui.error(`RL policy (${task})`, e); }
  }
  hook.policies = { plane: !!policies.plane, obstacles: !!policies.obstacles };

  world = new World(M, db, index, policies, { seed: Number(params.get('seed') || 1), crowdSize: Number(params.get('crowd') || 50) });
  world.setSearch(params.get('search') !== '0');
  const ch0 = world.agents[0].ch;
  characters = new CharacterView(view.scene, db.jointNames(), db.jointParents(), Float32Array.from(ch0.positions()), world.crowdSize);
  crowdTargets = createCrowdTargets(view.scene, world.crowdSize);
  const colors = Array.from({ length: world.crowdSize }, (_, i) => new THREE.Color().setHSL((i * 0.618) % 1, 0.55, 0.55));
  characters.crowdColors = colors;
  applyMode(params.get('mode') || 'plane', true, params.get('controller') || 'rl');
  baseNotice = notices.join(' ');
  ui.notice(baseNotice);
  buildGui();
  installInput();
  hook.timings.interactiveMs = performance.now() - t0;
  ui.loading('');
  hook.ready = true;
  requestAnimationFrame(tick);
}

// The panel shows settings changed from code (test hooks, fallbacks) too.
// The obstacle task's settings are shown only in its mode.
const obstacleControls = [];
function refreshPanel() {
  gui?.controllersRecursive().forEach((c) => c.updateDisplay());
  obstacleControls.forEach((c) => c.show(world?.mode === 'obstacles'));
}

// `controller`: the one to keep (the one in use by default) when this task has a policy for it;
// otherwise the baseline takes over.
function applyMode(mode, initial = false, controller = world.controller) {
  const before = world.mode;
  try { world.setMode(mode); } catch (e) { if (!initial) ui.error('mode', e); world.setMode('plane'); }
  characters.setCount(world.agents.length);
  characters.setColors(world.mode === 'crowd' ? characters.crowdColors : [new THREE.Color(0x4f7cc4)]);
  crowdTargets.setCount(world.mode === 'crowd' ? world.agents.length : 0);
  marker.group.visible = world.mode !== 'crowd';
  obstacleView.clear();
  // Only entering or leaving the obstacle mode moves the camera; the user's orbit is kept otherwise.
  if (world.mode === 'obstacles') view.frame(9, 0.85); else if (before === 'obstacles') view.frame(5.9, 0.3);
  try { world.setController(controller); } catch { world.setController('baseline'); }
  refreshPanel();
}

function setController(c) {
  try { world.setController(c); } catch (e) { ui.notice(e.message); }
  refreshPanel();
}

function buildGui() {
  gui = new GUI({ title: 'mmrl' });
  const modes = { 'plane (one target)': 'plane', 'crowd': 'crowd', 'moving obstacles': 'obstacles' };
  gui.add(settings, 'mode', modes).name('mode');
  gui.add(settings, 'controller', { 'RL policy': 'rl', 'baseline (spring)': 'baseline' }).name('controller');
  gui.add(settings, 'speed', 0, 8, 0.05).name('playback speed');
  gui.add(settings, 'overlays').name('trajectory + frame');
  gui.add(settings, 'paused');
  obstacleControls.push(
    gui.add(settings, 'level', 0, 10, 1).name('obstacle level'),
    gui.add(settings, 'search').name('look-ahead search'));
  refreshPanel();
}

function installInput() {
  const el = view.renderer.domElement;
  let down = null;
  el.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY, t: performance.now() }; });
  el.addEventListener('pointerup', (e) => {
    // A click, not an orbit drag: little movement, short press.
    if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > 6 || performance.now() - down.t > 600) return;
    down = null;
    const p = view.pickGround(e.clientX, e.clientY);
    if (!p) { ui.hint('Click on the ground to set a target', e.clientX, e.clientY); return; }
    setTarget(p.x, p.z);
  });
  window.addEventListener('resize', () => { view.resize(); renderOnce(); });
  document.addEventListener('visibilitychange', () => { last = performance.now(); });
  el.addEventListener('webglcontextlost', (e) => { e.preventDefault(); contextLost = true; ui.notice('The graphics context was lost — restoring…'); });
  el.addEventListener('webglcontextrestored', () => { contextLost = false; ui.notice(baseNotice); hook.contextRestored = (hook.contextRestored || 0) + 1; });
}

function setTarget(x, z) {
  if (world.mode === 'crowd') {
    // The whole crowd heads for the click, each to its own spot around it.
    world.agents.forEach((a, i) => { const ang = i * 2.4, r = 0.8 * Math.sqrt(i); a.target = [x + Math.cos(ang) * r, z + Math.sin(ang) * r]; a.ch.setGoal(...a.target); });
  } else {
    world.setTarget(x, z);
  }
  marker.set(x, z);
}

let last = performance.now(), fps = 0, flashUntil = 0, fpsFrames = 0, fpsStart = performance.now();
async function tick(now) {
  const dt = Math.min((now - last) / 1000, 0.1);  // a long gap (tab switch, debugger) is not simulated
  last = now;
  // Frames counted over 1 s windows (an average of 1/dt would overstate a jerky frame rate).
  fpsFrames++;
  if (now - fpsStart >= 1000) { fps = (fpsFrames * 1000) / (now - fpsStart); fpsFrames = 0; fpsStart = now; }
  try {
    if (!document.hidden && !settings.paused) {
      const t0 = performance.now();
      await simulate(dt * settings.speed);
      hook.timings.simMs = performance.now() - t0;
      const t1 = performance.now();
      draw(dt);
      hook.timings.drawMs = performance.now() - t1;
    }
  } catch (e) {
    ui.error('simulation stopped', e);
    return;  // no further frames: the error panel stays over the last picture
  }
  requestAnimationFrame(tick);
}

function draw(dt) {
  const a0 = world.agents[0];
  world.agents.forEach((a, i) => {
    const pos = Float32Array.from(a.ch.positions());
    const rot = a.ch.rotations();
    characters.update(i, pos, [rot[0], rot[1], rot[2], rot[3]]);
    if (world.mode === 'crowd') crowdTargets.set(i, a.target[0], a.target[1], characters.crowdColors[i]);
  });
  const root = world.rootPosition(0);
  if (world.mode === 'crowd') view.follow(0, 0, dt); else view.follow(root[0], root[2], dt);
  if (world.mode !== 'crowd') { marker.group.position.set(a0.target[0], 0, a0.target[1]); marker.tick(dt); }
  trajectory.group.visible = settings.overlays && world.mode !== 'crowd';
  if (trajectory.group.visible) trajectory.set(a0.traj, root);
  declined.group.visible = trajectory.group.visible && !!a0.proposal;
  if (declined.group.visible) declined.set(a0.proposal, root);
  if (world.mode === 'obstacles') obstacleView.set(world.obstacles());
  for (const ev of world.events.splice(0)) {
    if (ev === 'collision') { flashUntil = world.simTime + 0.4; document.body.classList.add('flash'); }
  }
  if (flashUntil && world.simTime > flashUntil) { flashUntil = 0; document.body.classList.remove('flash'); }
  obstacleView.flash(flashUntil > 0);
  ui.frame(`matched frame ${a0.frame}${a0.rejected ? ' (kept)' : ''} / ${world.db.frames()}`, settings.overlays);
  ui.hud([
    ['fps', fps.toFixed(0)],
    ['search', `${world.searchMicros.toFixed(0)} µs`],
    ['policy', world.policy() ? `${world.policyMs.toFixed(2)} ms` : 'baseline'],
    ...(world.searching() ? [['look-ahead', `${world.searchStats.ms.toFixed(1)} ms, sample ${(100 * world.searchStats.sampled / Math.max(1, world.searchStats.steps)).toFixed(0)}%`]] : []),
    ['speed', `${a0.ch.speed().toFixed(2)} m/s`],
    ['to target', `${a0.ch.goalDistance().toFixed(2)} m`],
    ['sim time', `${world.simTime.toFixed(1)} s`],
  ]);
  renderOnce();
}

// Test hook (tests/browser): everything a test reads or drives, in world metres and simulated seconds.
Object.assign(hook, {
  setTarget: (x, z) => setTarget(x, z),
  rootPosition: () => world.rootPosition(0),
  simTime: () => world.simTime,
  joints: () => Array.from(world.agents[0].ch.positions()),
  allJoints: () => world.agents.flatMap((a) => Array.from(a.ch.positions())),
  goalDistance: () => world.agents[0].ch.goalDistance(),
  goal: () => Array.from(world.agents[0].ch.goal()),
  markerPosition: () => [marker.group.position.x, marker.group.position.z],
  setController: (c) => { world.setController(c); refreshPanel(); },
  setMode: (m) => applyMode(m),
  setSpeed: (s) => { settings.speed = s; refreshPanel(); },
  setPaused: (p) => { settings.paused = p; refreshPanel(); },
  setLevel: (l) => { world.setLevel(l); refreshPanel(); },
  simulate: async (seconds, chunk = 1 / 30) => { for (let t = 0; t < seconds - 1e-9; t += chunk) await simulate(Math.min(chunk, seconds - t)); },
  groundToScreen: (x, z) => view.toScreen(x, 0, z),
  lastStep: () => world.agents[0].ch.lastStep(),
  observationSize: () => world.agents[0].ch.observationSize(),
  stats: () => ({ fps, searchMicros: world.searchMicros, policyMs: world.policyMs, policyRuns: world.policyRuns, ...hook.timings, agents: world.agents.length }),
  counts: () => ({ ...world.counts }),
  setSearch: (on) => { world.setSearch(on); refreshPanel(); },
  searchStats: () => ({ on: world.searching(), ...world.searchStats, declined: !!world.agents[0].proposal }),
  loseContext: () => { const ext = view.renderer.getContext().getExtension('WEBGL_lose_context'); ext.loseContext(); return ext; },
});

start().catch((e) => { ui.loading(''); ui.error('The demo could not start', e); renderOnce(); });
