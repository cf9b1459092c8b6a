// Page start-up and the frame loop. Query parameters (also the page's shareable state, kept in the URL):
// policy, obstaclesPolicy, db, wasm (URLs), dataset (default|cmu), speed, seed, mode, controller, crowd
// (size), footLock (0|1), clicks (targets set, frame:x:z,...), search (0|1), sensor (0|1: the obstacle
// policy's sensor overlay, off by default).
import * as THREE from 'three';
import GUI from 'lil-gui';
import { createScene } from './scene.js';
import { MannequinCrowd, buildMannequinGeometry, restPositions } from './mannequin.js';
import { createTargetMarker, createTrajectoryOverlay, createObstacleView, createCrowdTargets, createSelectionMarker } from './overlays.js';
import { createSensorOverlay } from './sensor_overlay.js';
import { loadPolicy, configure as prepareRuntime, runtimeSettings } from './policy.js';
import { CrowdWorker } from './crowd_client.js';
import { World } from './world.js';
import { createUi } from './ui.js';
import { loadCore, loadDatabase, downloadDatabase, synthesizeDefault } from './boot.js';
import { createSteeringInput } from './steering_input.js';
import { createInspector } from './inspector.js';
import { Timeline } from './timeline.js';

performance.mark('mmrl:script');
const params = new URLSearchParams(location.search);
const base = document.baseURI;
const ui = createUi();
const view = createScene(document.getElementById('app'));
const marker = createTargetMarker(view.scene);
const trajectory = createTrajectoryOverlay(view.scene);
// The policy's own trajectory, shown when the run-time search played one of its samples instead.
const declined = createTrajectoryOverlay(view.scene, { colors: [0xd04a4a, 0xd04a4a, 0xd04a4a], line: 0xa03030 });
const obstacleView = createObstacleView(view.scene);
const sensorView = createSensorOverlay(view.scene);  // what the obstacle policy senses (panel, sensor=1)
const selection = createSelectionMarker(view.scene);  // the crowd member inspected
const small = () => Math.min(window.innerWidth, window.innerHeight) < 560;
let M = null, manifest = null, world = null, gui = null, contextLost = false;
let crowdColors = [];
let person = null, crowdView = null, ghosts = null, crowdTargets = null, geometry = null;
let crowdHost = null;  // the data set's crowd worker, started when the crowd is first entered
const crowdHostFor = () => (crowdHost ??= new CrowdWorker({ mjsUrl: M.mjsUrl, wasmModule: M.wasmModule }, data.db, runtimeSettings()));
const data = { name: 'default', db: null, index: null, source: '' };
const clicks = [];  // [frame, x, z]: the targets set in this episode (the URL replays them)
const timeline = new Timeline(30);
// The world owns mode, controller, level and search; the panel (lil-gui) and the test hook reach
// them through these accessors, so there is one copy of each. The rest is the page's own.
const settings = {
  get mode() { return world.mode; }, set mode(m) { applyMode(m); },
  get controller() { return world.controller; }, set controller(c) { setController(c); },
  get level() { return world.level; }, set level(l) { world.setLevel(l); },
  get search() { return world.search.on; }, set search(on) { world.setSearch(on); },
  get footLock() { return world.footLock; }, set footLock(on) { world.setFootLock(on); saveUrl(); },
  get avoidance() { return world.avoidance; }, set avoidance(on) { world.setAvoidance(on); },
  get dataset() { return data.name; }, set dataset(d) { switchDataset(d); },
  speed: Number(params.get('speed') || 1), overlays: true, paused: false, inspector: false, scrub: 0,
  sensor: params.get('sensor') === '1',
  member: 0,  // the crowd member the inspector shows (a click on one picks it)
  stepFrame: () => stepOnce('frame'), stepRl: () => stepOnce('rl'),
};
const hook = { ready: false, errors: ui.errors, timings: {} };
Object.defineProperty(hook, 'mode', { get: () => world?.mode });
Object.defineProperty(hook, 'controller', { get: () => world?.controller });
Object.defineProperty(hook, 'policies', { get: () => ({ plane: !!world?.policies.plane, obstacles: !!world?.policies.obstacles }) });
Object.defineProperty(hook, 'crowdStats', { get: () => (world?.crowd && !world.crowd.closed ? world.crowd.stats() : undefined) });
Object.defineProperty(hook, 'database', { get: () => data.db && ({ name: data.name, source: data.source, frames: data.db.frames(), joints: data.db.joints(), id: data.db.id() }) });
window.__mmrl = hook;

// Simulation and everything that replaces the world or its characters (mode, data set) run one at a time:
// an advance awaiting the policy never resumes on characters a mode switch has freed.
let simQueue = Promise.resolve(), queued = 0;
function exclusive(fn) {
  queued++;
  const p = simQueue.catch(() => {}).then(fn).finally(() => { queued--; });
  simQueue = p.catch(() => {});
  return p;
}
const simulate = (dt) => exclusive(() => world.advance(dt));

// Nothing is drawn before the world is ready: under software GL the first frame (its shader programs, and
// the compositor reading it back) holds the main thread for seconds, which start-up needs; the page's sky
// colour shows meanwhile (the canvas is hidden until its first frame).
view.canvas.style.visibility = 'hidden';
function renderOnce() {
  if (contextLost || !view.renderer) return;
  view.renderer.render(view.scene, view.camera);
  view.canvas.style.visibility = '';
}
performance.mark('mmrl:scene');

// A policy for `task` on the data set loaded: a URL parameter, else policies/<task>-<db id>.onnx, else (the
// default set) policies/<task>.onnx. Failures are error cards; the baseline takes over (a notice says so).
// id null: the URL as far as it is known before the database is (start-up's early load).
function policyUrl(task, name, id) {
  const files = manifest.policyFiles || {};
  const generic = name === 'default' && !params.get('db');
  return (name === 'default' && params.get(task === 'plane' ? 'policy' : 'obstaclesPolicy'))
    || (id === null ? null : files[`${task}-${id}`]) || (generic ? (manifest.policies || {})[task] : null);
}
// Start-up loads the policies it needs while the core and the database load (the download, and the
// session, whose creation compiles onnxruntime's wasm): a policy whose file does not depend on the
// database id. Its checks against the database (id, observation size) wait for it (`settle`);
// policyFor takes it if it picks the same file, else it is released.
const early = new Map();  // task -> { url, policy: Promise<Policy>, settle({ id, obsSize }) }
function startPolicy(task, name) {
  const url = policyUrl(task, name, null);
  if (!url) return;
  let settle;
  const checks = new Promise((resolve) => { settle = resolve; });
  const policy = loadPolicy(url, checks.then((c) => c.obsSize), base, { task, databaseId: checks.then((c) => c.id) }, manifest.compressed?.ort);
  policy.catch(() => { /* reported by policyFor, if it is the one it picks */ });
  early.set(task, { url, policy, settle });
}
const policyCache = new Map();
async function policyFor(task) {
  const key = `${task}@${data.db.id()}`;
  if (policyCache.has(key)) return policyCache.get(key);
  const url = policyUrl(task, data.name, data.db.id());
  const started = early.get(task);
  early.delete(task);
  let policy = null, obsSize = 0;
  if (url || started) {
    const ch = new M.Character(data.db, data.index, task, 1);
    obsSize = ch.observationSize();
    ch.delete();
  }
  started?.settle({ id: data.db.id(), obsSize });
  if (started && started.url !== url) started.policy.then((p) => p.release(), () => {}).catch(() => {});
  if (url) {
    try {
      policy = await (started?.url === url ? started.policy : loadPolicy(url, obsSize, base, { task, databaseId: data.db.id() }, manifest.compressed?.ort));
    } catch (e) { ui.error(`RL policy (${task})`, e); }
  }
  if (!policy) ui.notice(`policy-${task}`, `No RL policy for the ${task} task on this data set${url ? ' (it failed to load)' : ''} — the baseline controller drives ${task === 'plane' ? 'the character' : 'the obstacle and crowd modes'}.`, 'Baseline controller');
  policyCache.set(key, policy);
  return policy;
}

const datasetUrl = (name) => (name === 'default' ? params.get('db') || manifest.database : manifest.datasets?.[name]?.database);
// download: the database's bytes when start-up began downloading them before the core was there.
async function loadDataset(name, download = null) {
  const url = datasetUrl(name);
  if (name !== 'default' && !url) throw new Error(`no ${name} data set in this build`);
  let loaded;
  try {
    loaded = await loadDatabase(M, url, base, download);
  } catch (e) {
    if (name !== 'default') throw e;
    // The default set can always be made in the page: a walking character instead of an empty scene.
    ui.error('motion database', e);
    loaded = synthesizeDefault(M);
    ui.notice('database', `The motion database could not be loaded; the page synthesized its default set (${loaded.source}).`, 'Synthesized database');
  }
  const index = new M.SearchIndex(loaded.db);
  return { name, db: loaded.db, index, source: loaded.source };
}

// Start-up: after the manifest, everything that needs no other part starts at once - onnxruntime's wasm
// download, the policies (download, session: onnxruntime compiles its wasm), the core (its script and
// wasm, compiled as they arrive), the database's download and gunzip; then what needs the core: the
// database (Database.fromBytes, the search index), the policies' checks against it, the views.
// hook.timings: ms since the page's script started (scriptStartMs after navigation; interactiveAtMs is
// the interactive time after navigation), and each phase's own ms.
async function start() {
  const t0 = performance.now(), since = () => performance.now() - t0;
  hook.timings.scriptStartMs = t0;
  ui.loading('Loading the motion-matching core…');
  manifest = { policies: {}, policyFiles: {}, database: null, datasets: {}, compressed: {} };
  try {
    const res = await fetch(new URL('manifest.json', base));
    if (res.ok) manifest = { ...manifest, ...(await res.json()) };
  } catch { /* served without a manifest (dev server): defaults below */ }
  hook.timings.manifestMs = since();
  performance.mark('mmrl:manifest');

  let wanted = params.get('dataset') || 'default';
  if (wanted !== 'default' && !(manifest.datasets || {})[wanted]) { ui.notice('dataset', `No '${wanted}' data set in this build: the default set is shown.`); wanted = 'default'; }
  const mode = params.get('mode') || 'plane';
  prepareRuntime(base, manifest.compressed?.ort).then(() => { hook.timings.ortDownloadMs = since(); }, () => { /* reported by the policy load */ });
  startPolicy('plane', wanted);
  if (mode !== 'plane') startPolicy('obstacles', wanted);  // per-mode assets: fetched when needed
  early.get('plane')?.policy.then(() => { hook.timings.policyReadyMs = since(); }, () => {});
  const dbUrl = datasetUrl(wanted);
  const download = dbUrl ? downloadDatabase(dbUrl, base) : null;
  download?.then(() => { hook.timings.databaseDownloadMs = since(); }, () => { /* reported by loadDataset */ });
  view.attach();  // the WebGL context, while all that downloads (scene.js)
  hook.timings.rendererMs = since();

  M = await loadCore(params, base, manifest.compressed?.core);
  hook.timings.coreMs = since();
  // The soak test watches it grow: the page's core and the crowd worker's.
  hook.wasmMemoryBytes = () => (M.HEAPU8?.buffer.byteLength ?? 0) + (crowdHost?.memoryBytes ?? 0);
  ui.loading('Building the motion database…');
  const t1 = performance.now();
  Object.assign(data, await loadDataset(wanted, download));
  hook.timings.databaseMs = performance.now() - t1;  // after the core: the wait for its bytes, fromBytes, the index

  ui.loading('Loading the RL policy…');
  const t2 = performance.now();
  const policies = { plane: await policyFor('plane'), obstacles: null };
  if (mode !== 'plane') policies.obstacles = await policyFor('obstacles');
  hook.timings.policyMs = performance.now() - t2;  // the wait for the policies after the database
  const t3 = performance.now();
  world = new World(M, data.db, data.index, policies, { seed: Number(params.get('seed') || 1), crowdSize: Number(params.get('crowd') || 50), crowdHost: crowdHostFor });
  world.setSearch(params.get('search') !== '0');
  world.onFrame = recordFrame;
  if (params.get('footLock') === '0') world.setFootLock(false);
  buildViews();
  await applyModeNow(mode, true, params.get('controller') || 'rl');
  for (const c of (params.get('clicks') || '').split(',').filter(Boolean)) {
    const [f, x, z] = c.split(':').map(Number);
    if ([f, x, z].every(Number.isFinite)) { world.schedule(f, x, z); clicks.push([f, x, z]); }
  }
  saveUrl();  // the link keeps its clicks (entering the mode above cleared the episode's)
  buildGui();
  installInput();
  hook.timings.viewsMs = performance.now() - t3;
  hook.timings.interactiveMs = since();
  hook.timings.interactiveAtMs = performance.now();
  ui.loading('');
  hook.ready = true;
  requestAnimationFrame(tick);
}

// The mannequins of the data set loaded: one person, the crowd, the inspector's ghosts.
function buildViews() {
  for (const v of [person, crowdView, ghosts]) if (v) view.scene.remove(v.mesh);
  geometry?.dispose();
  const db = data.db, J = db.joints();
  geometry = buildMannequinGeometry(db.jointNames(), db.jointParents(), restPositions(db.jointParents(), db.jointOffsets()));
  person = new MannequinCrowd(view.scene, geometry, J, 1);
  person.setColors([new THREE.Color(0x4f7cc4)]);
  person.setCount(1);
  crowdView = new MannequinCrowd(view.scene, geometry, J, world.crowdSize);
  crowdColors = Array.from({ length: world.crowdSize }, (_, i) => new THREE.Color().setHSL((i * 0.618) % 1, 0.5, 0.55));
  crowdView.setColors(crowdColors);
  ghosts = new MannequinCrowd(view.scene, geometry, J, 4, { opacity: 0.28, shadows: false });
  ghosts.setColors([new THREE.Color(0x8fd0ff), new THREE.Color(0xb0e0a0), new THREE.Color(0xffd08f), new THREE.Color(0xe0a0e0)]);
  if (!crowdTargets || crowdTargets.mesh.instanceMatrix.count < world.crowdSize) {
    if (crowdTargets) view.scene.remove(crowdTargets.mesh);
    crowdTargets = createCrowdTargets(view.scene, world.crowdSize);
  }
  crowdTargets.setColors(crowdColors);
}

// The panel shows settings changed from code (test hooks, fallbacks) too.
// Settings that apply to one mode are shown only in it.
const modeControls = { obstacles: [], crowd: [], single: [] };
function refreshPanel() {
  gui?.controllersRecursive().forEach((c) => c.updateDisplay());
  modeControls.obstacles.forEach((c) => c.show(world?.mode === 'obstacles'));
  modeControls.crowd.forEach((c) => c.show(world?.mode === 'crowd'));
  modeControls.single.forEach((c) => c.show(world?.mode !== 'crowd'));
  steering.show(world?.controller === 'steer');
  memberControl?.max(Math.max(0, (world?.count() ?? 1) - 1)).show(world?.mode === 'crowd' && settings.inspector);
  inspector.show(settings.inspector);
  if (world?.crowd) world.crowd.inspect(settings.inspector ? Math.min(settings.member, world.count() - 1) : -1).catch(() => { /* crowd.host.failure: the loop reports it */ });
}
let memberControl = null;

// `controller`: the one to keep (the one in use by default) when this mode has a policy for it;
// otherwise the baseline takes over.
function applyMode(mode, initial = false, controller = world.controller) {
  return exclusive(() => applyModeNow(mode, initial, controller));
}
async function applyModeNow(mode, initial = false, controller = world.controller) {
  const before = world.mode;
  if (mode !== 'plane' && !world.policies.obstacles) world.setPolicy('obstacles', await policyFor('obstacles'));
  try { await world.setMode(mode); } catch (e) { if (!initial) ui.error('mode', e); world.setMode('plane'); }
  if (crowdView.capacity < world.crowdSize) buildViews();  // a bigger crowd (the benchmark)
  const crowd = world.mode === 'crowd';
  person.visible = !crowd; crowdView.visible = crowd; ghosts.setCount(0);
  crowdView.setCount(crowd ? world.count() : 0);
  crowdTargets.setCount(crowd ? world.count() : 0);
  drawn.crowd = null;
  marker.group.visible = !crowd;
  obstacleView.clear();
  sensorView.hide();
  timeline.clear();
  clicks.length = 0;
  // The obstacle and crowd modes look from higher up, so the discs and people do not hide each other.
  if (world.mode !== 'plane') view.frame(crowd ? 16 : 9, crowd ? 1.0 : 0.85); else if (before !== 'plane') view.frame(5.9, 0.3);
  try { world.setController(controller); } catch (e) { if (!initial && controller !== world.controller) ui.notice('controller', e.message); if (!world.policy() && world.controller === 'rl') world.setController('baseline'); }
  if (world.controller === 'rl' && !world.policy()) world.setController('baseline');
  refreshPanel();
  saveUrl();
}

function setController(c) {
  try { world.setController(c); ui.notice('controller', ''); } catch (e) { ui.notice('controller', e.message); }
  refreshPanel();
  saveUrl();
}

// The other data set: its database (downloaded now, gunzipped), its index, its policies, its mannequin.
function switchDataset(name) {
  return exclusive(() => switchDatasetNow(name));
}
let switching = false;  // the world is being replaced: frames are not drawn
async function switchDatasetNow(name) {
  if (name === data.name) return;
  const t0 = performance.now();
  switching = true;
  ui.loading(`Loading the ${manifest.datasets?.[name]?.label || name} data set…`);
  try {
    const next = await loadDataset(name);
    const mode = world.mode, controller = world.controller, footLock = world.footLock;
    world.dispose();
    crowdHost?.terminate();
    crowdHost = null;
    Object.assign(data, next);
    const policies = { plane: await policyFor('plane'), obstacles: mode === 'plane' ? null : await policyFor('obstacles') };
    world = new World(M, data.db, data.index, policies, { seed: world.seed, crowdSize: world.crowdSize, crowdHost: crowdHostFor });
    world.setFootLock(footLock);
    world.onFrame = recordFrame;
    buildViews();
    await applyModeNow(mode, true, controller);
    hook.timings.datasetSwitchMs = performance.now() - t0;
  } catch (e) {
    ui.error(`data set ${name}`, e);
  }
  switching = false;
  ui.loading('');
  refreshPanel();
  saveUrl();
}

function buildGui() {
  gui = new GUI({ title: 'mmrl' });
  const modes = { 'plane (one target)': 'plane', 'crowd': 'crowd', 'moving obstacles': 'obstacles' };
  gui.add(settings, 'mode', modes).name('mode');
  gui.add(settings, 'controller', { 'RL policy': 'rl', 'baseline (spring)': 'baseline', 'you (keys / pad / touch)': 'steer' }).name('controller');
  const sets = Object.fromEntries(Object.entries(manifest.datasets || {}).map(([k, v]) => [v.label || k, k]));
  if (Object.keys(sets).length > 1) gui.add(settings, 'dataset', sets).name('data set');
  gui.add(settings, 'footLock').name('foot lock');
  gui.add(settings, 'speed', 0, 8, 0.05).name('playback speed');
  gui.add(settings, 'overlays').name('trajectory + frame');
  gui.add(settings, 'paused').onChange(() => { timeline.live(); settings.scrub = 0; refreshPanel(); });
  modeControls.single.push(
    gui.add(settings, 'stepFrame').name('step one frame'),
    gui.add(settings, 'stepRl').name('step one RL step'),
    gui.add(settings, 'scrub', -30, 0, 1 / 60).name('timeline (s, paused)').onChange((s) => scrub(s)));
  gui.add(settings, 'inspector').name('inspector + ghosts').onChange(() => refreshPanel());
  memberControl = gui.add(settings, 'member', 0, Math.max(0, world.count() - 1), 1).name('crowd member').onChange(() => refreshPanel());
  modeControls.crowd.push(gui.add(settings, 'avoidance').name('avoid each other'));
  modeControls.obstacles.push(
    gui.add(settings, 'level', 0, 10, 1).name('obstacle level'),
    gui.add(settings, 'search').name('look-ahead search'),
    gui.add(settings, 'sensor').name('policy sensor').onChange(() => { saveUrl(); draw(0); }));
  if (small()) gui.close();  // a phone: the panel is a title bar until tapped
  refreshPanel();
}

const steering = createSteeringInput(document.body, {
  camera: view.camera,
  // The first key or stick push takes the character over (the RL policy or baseline hands over).
  onTakeOver: () => { if (world.mode !== 'crowd' && world.controller !== 'steer') setController('steer'); },
});
const inspector = createInspector(document.getElementById('inspector'));

function installInput() {
  const el = view.canvas;
  let down = null;
  // Event time stamps, not handling time: a slow frame between press and release is not a long press.
  el.addEventListener('pointerdown', (e) => { down = { x: e.clientX, y: e.clientY, t: e.timeStamp }; });
  el.addEventListener('pointerup', (e) => {
    // A click or a tap, not an orbit drag: little movement, short press.
    if (!down || Math.hypot(e.clientX - down.x, e.clientY - down.y) > (e.pointerType === 'touch' ? 12 : 6) || e.timeStamp - down.t > 600) return;
    down = null;
    // The crowd's inspector on: a click on a member inspects it (elsewhere, it sets the target).
    const member = world.crowd && settings.inspector ? memberAt(e.clientX, e.clientY) : -1;
    if (member >= 0) { selectMember(member); return; }
    const p = view.pickGround(e.clientX, e.clientY);
    if (!p) { ui.hint('Tap or click the ground to set a target', e.clientX, e.clientY); return; }
    setTarget(p.x, p.z);
  });
  window.addEventListener('resize', () => { view.resize(); renderOnce(); });
  document.addEventListener('visibilitychange', () => { last = performance.now(); });
  el.addEventListener('webglcontextlost', (e) => { e.preventDefault(); contextLost = true; ui.notice('context', 'The graphics context was lost — restoring…', 'Graphics'); });
  el.addEventListener('webglcontextrestored', () => { contextLost = false; ui.notice('context', ''); hook.contextRestored = (hook.contextRestored || 0) + 1; });
}

// The crowd member drawn under a screen point: the nearest whose feet-to-head segment on screen passes
// within a quarter of its screen height (at least 8 px) of it; -1 if none.
function memberAt(x, y) {
  const r = world.crowd.roots(), n = world.count();
  let best = -1, bestD = Infinity;
  for (let i = 0; i < n; i++) {
    const a = view.toScreen(r[4 * i], 0, r[4 * i + 1]), b = view.toScreen(r[4 * i], 1.7, r[4 * i + 1]);
    if (!a.visible || !b.visible) continue;
    const dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy || 1;
    const t = Math.max(0, Math.min(1, ((x - a.x) * dx + (y - a.y) * dy) / len2));
    const d = Math.hypot(x - a.x - t * dx, y - a.y - t * dy);
    if (d < Math.max(8, 0.25 * Math.sqrt(len2)) && d < bestD) { best = i; bestD = d; }
  }
  return best;
}
function selectMember(i) {
  settings.member = i;
  settings.inspector = true;
  refreshPanel();
}

function setTarget(x, z) {
  world.setTarget(x, z);
  marker.set(x, z);
  if (world.mode !== 'obstacles') { clicks.push([world.frameCount, +x.toFixed(3), +z.toFixed(3)]); saveUrl(); }
}

// The page's state in its URL: a shared link replays the same episode (seed, mode, controller, data
// set, foot lock, and each target with the simulated frame it was set on).
function saveUrl() {
  if (!world) return;
  const q = new URLSearchParams(location.search);
  const set = (k, v, dflt) => (v === dflt || v === undefined ? q.delete(k) : q.set(k, String(v)));
  set('seed', world.seed, 1); set('mode', world.mode, 'plane'); set('controller', world.controller, 'rl');
  set('dataset', data.name, 'default'); set('footLock', world.footLock ? 1 : 0, 1);
  set('clicks', clicks.map((c) => c.join(':')).join(','), '');
  set('sensor', settings.sensor ? 1 : 0, 0);
  history.replaceState(null, '', `${location.pathname}?${q.toString()}`.replace(/\?$/, ''));
}

async function stepOnce(kind) {
  settings.paused = true;
  timeline.live(); settings.scrub = 0;
  await exclusive(() => (kind === 'rl' ? world.stepRl() : world.stepFrame()));
  draw(0);
  refreshPanel();
}

// Every simulated frame of one character goes into the timeline (what scrubbing shows).
function recordFrame() {
  if (world.crowd) return;
  const a0 = world.agents[0];
  timeline.record(world.frameCount, a0.ch.skin(), a0.ch.rootPosition());
}

// Paused: show the pose recorded `seconds` ago (<= 0), the simulation stays where it is.
function scrub(seconds) {
  if (!settings.paused) { settings.paused = true; refreshPanel(); }
  timeline.seek(seconds);
  draw(0);
}

let redraw = false, lastDrawn = 0;
view.controls.addEventListener('change', () => { redraw = true; });
let last = performance.now(), fps = 0, flashUntil = 0, fpsFrames = 0, fpsStart = performance.now();
async function tick(now) {
  const dt = Math.min((now - last) / 1000, 0.1);  // a long gap (tab switch, debugger) is not simulated
  last = now;
  // The frame after the first drawn one starts once that one is on screen (start-up's last figure).
  if (lastDrawn && !hook.timings.firstFrameAtMs) hook.timings.firstFrameAtMs = performance.now();
  // Frames counted over 1 s windows (an average of 1/dt would overstate a jerky frame rate).
  fpsFrames++;
  if (now - fpsStart >= 1000) { fps = (fpsFrames * 1000) / (now - fpsStart); fpsFrames = 0; fpsStart = now; }
  try {
    // A crowd whose worker has not sent its first frame yet has nothing to draw.
    if (!document.hidden && !switching && world.crowd?.latest !== null) {
      const drive = steering.poll();  // keys, gamepad stick, touch stick: desired velocity and facing
      if (world.controller === 'steer') world.setSteer(drive.vx, drive.vz, drive.fx, drive.fz);
      if (!settings.paused) {
        const t0 = performance.now();
        if (world.crowd) {
          // The crowd plays in its worker: ask for the time owed, draw the latest frame that came back.
          if (world.crowd.host.failure) throw world.crowd.host.failure;
          if (!queued) world.advanceLive(dt * settings.speed);
        } else {
          await simulate(dt * settings.speed);
        }
        hook.timings.simMs = performance.now() - t0;
      }
      // Paused, nothing changes but the camera: draw a few times a second, or when the user moves it
      // (software GL spends seconds on a big crowd's frame; the CPU is better left to the rest).
      if (!settings.paused || redraw || now - lastDrawn > 250) {
        redraw = false; lastDrawn = now;
        const t1 = performance.now();
        draw(dt);
        hook.timings.drawMs = performance.now() - t1;
      }
    }
  } catch (e) {
    ui.error('simulation stopped', e);
    return;  // no further frames: the error panel stays over the last picture
  }
  requestAnimationFrame(tick);
}

const crowdRows = () => {
  const s = world.crowd.stats();
  return [
    ['members', String(world.count())],
    ['collisions', `${s.collisionsPerMinute.toFixed(1)} /min`],
    ['to target', s.arrivals ? `${s.timeToTarget.toFixed(1)} s mean` : '—'],
    ['arrivals', String(s.arrivals)],
    ['sim / member', `${(1000 * world.crowd.stepMs() / world.count()).toFixed(1)} µs (worker)`],
    ['avoidance', world.avoidance && world.policy() ? 'obstacle policy' : world.policy() ? 'off' : 'baseline (none)'],
  ];
};

// The HUD's lines on the member inspected: where it is now (the latest frame), what its last search chose.
const memberRows = (info) => {
  const i = info.member, r = world.crowd.roots(), g = world.crowd.goals();
  return [
    ['member', `${i} of ${world.count()}`],
    ['its speed', `${r[4 * i + 3].toFixed(2)} m/s`],
    ['its target', `${Math.hypot(g[2 * i] - r[4 * i], g[2 * i + 1] - r[4 * i + 1]).toFixed(2)} m`],
    ['its steps', String(info.steps)],
    ['its match', `frame ${info.frame}, cost ${info.blocks.reduce((a, b) => a + b, 0).toFixed(3)}`],
  ];
};

const drawn = { crowd: null, version: -1, goals: -1 };  // the crowd frame and goals on the GPU
let hudAt = 0;
function draw(dt) {
  const crowd = world.mode === 'crowd';
  const [x0, z0, x1, z1] = world.bounds();
  view.track(x0, z0, x1, z1, dt, crowd ? { minDistance: 8 } : {});
  if (crowd) {
    // Only what changed since the last draw goes to the GPU: a new frame's matrices, new goals.
    const c = world.crowd;
    if (drawn.crowd !== c || drawn.version !== c.version) {
      const skin = world.skin();
      c.holding(crowdView.useSkins(skin) ? skin : null);  // the texture keeps it: not given back yet
    }
    if (drawn.crowd !== c || drawn.goals !== c.goalsVersion) crowdTargets.setPositions(c.goals(), Math.min(world.count(), crowdView.capacity));
    Object.assign(drawn, { crowd: c, version: c.version, goals: c.goalsVersion });
    trajectory.group.visible = declined.group.visible = false;
    sensorView.hide();
    drawMemberInspector(c);
  } else {
    selection.hide();
    const a0 = world.agents[0];
    person.setSkins(timeline.isLive() ? a0.ch.skin() : timeline.skin());
    const root = world.rootPosition(0);
    marker.group.position.set(a0.target[0], 0, a0.target[1]); marker.tick(dt);
    trajectory.group.visible = settings.overlays && timeline.isLive() && !!a0.traj;  // none yet this episode
    if (trajectory.group.visible) trajectory.set(a0.traj, root);
    declined.group.visible = trajectory.group.visible && !!a0.proposal;
    if (declined.group.visible) declined.set(a0.proposal, root);
    if (world.mode === 'obstacles') obstacleView.set(world.obstacles());
    // The sensor of the step playing; none at an episode's start until its first step.
    const sensed = settings.sensor && timeline.isLive() ? world.sensor() : null;
    if (sensed) sensorView.set(sensed); else sensorView.hide();
    drawInspector(a0);
  }
  for (const ev of world.events.splice(0)) {
    if (ev === 'collision') { flashUntil = world.simTime + 0.4; document.body.classList.add('flash'); }
  }
  if (flashUntil && world.simTime > flashUntil) { flashUntil = 0; document.body.classList.remove('flash'); }
  obstacleView.flash(flashUntil > 0);
  // The crowd's HUD is figures for a person: a few times a second is enough (rewriting it costs the
  // main thread a crowd frame's budget).
  const hudDue = !crowd || performance.now() - hudAt > 150;
  if (hudDue) hudAt = performance.now();
  if (!hudDue) { /* the HUD keeps its last figures */ } else if (crowd) {
    const info = inspectedMember();
    ui.frame(info ? `member ${info.member}: matched frame ${info.frame}${info.rejected ? ' (kept)' : ''} / ${world.db.frames()}` : '', !!info && settings.overlays);
    ui.hud([['fps', fps.toFixed(0)], ...crowdRows(), ['sim time', `${world.simTime.toFixed(1)} s`], ...(info ? memberRows(info) : [])]);
  } else {
    const a0 = world.agents[0], skate = a0.ch.footSkate();
    ui.frame(timeline.isLive() ? `matched frame ${a0.frame}${a0.rejected ? ' (kept)' : ''} / ${world.db.frames()}` : `replay ${timeline.offsetSeconds().toFixed(2)} s`, settings.overlays);
    ui.hud([
      ['fps', fps.toFixed(0)],
      ['search', `${world.searchMicros.toFixed(0)} µs`],
      ['policy', world.controller === 'steer' ? 'you steer' : world.policy() ? `${world.policyMs.toFixed(2)} ms` : 'baseline'],
      ...(world.searching() ? [['look-ahead', `${world.searchStats.ms.toFixed(1)} ms, sample ${(100 * world.searchStats.sampled / Math.max(1, world.searchStats.steps)).toFixed(0)}%`]] : []),
      ['speed', `${a0.ch.speed().toFixed(2)} m/s`],
      ['to target', `${a0.ch.goalDistance().toFixed(2)} m${world.mode === 'plane' && a0.ch.arrived() ? ', arrived' : ''}`],
      ['foot skate', `${skate.played.toFixed(2)} → ${skate.shown.toFixed(2)} cm/f`],
      ['sim time', `${world.simTime.toFixed(1)} s`],
    ]);
  }
  const r0 = performance.now();
  renderOnce();
  hook.timings.renderMs = performance.now() - r0;
}

// The inspector: the last search's query against the matched frame, cost per block, and the next best
// candidates as ghost poses where the character stands.
// An inspection's candidates as plain numbers (the test hook's copy of what the inspector shows).
const candidateList = (info) => info.candidates.map((c) => ({ frame: c.frame, cost: c.cost, blocks: Array.from(c.blocks) }));
let inspected = -1;
function drawInspector(a0) {
  const on = settings.inspector && world.mode !== 'crowd';
  if (!on) { ghosts.setCount(0); return; }
  ghosts.mesh.position.set(0, 0, 0); ghosts.mesh.rotation.y = 0;  // posed on the character's root itself
  let info = null;
  try { info = a0.ch.inspect(4, 20); } catch { ghosts.setCount(0); return; }  // nothing searched yet
  const stamp = a0.ch.lastStep().steps * 1e6 + a0.frame;
  ghosts.setCount(info.candidates.length - 1);
  // Candidates 2..k as ghosts (the first is what plays).
  ghosts.setSkins(info.ghosts.subarray(world.db.joints() * 12));
  if (stamp !== inspected) {
    inspected = stamp;
    inspector.set(info, Array.from(world.db.feature(a0.frame)), a0.frame, Array.from(a0.ch.frameBlocks(a0.frame)));
  }
  hook.inspection = { frame: a0.frame, candidates: candidateList(info) };
}

// The crowd member inspected, with its last search as the worker sent it (null: none, or not yet).
function inspectedMember() {
  const c = world.crowd, info = c?.inspection;
  return settings.inspector && info && info.member === c.inspecting ? info : null;
}
// The crowd's inspector: the member's last search (sent by the worker when it searched), its ghosts posed
// where it stood then and moved with it since (its root now against its root then), a ring at its feet.
const memberShown = { crowd: null, version: -1 };
function drawMemberInspector(c) {
  const info = inspectedMember();
  if (!info) { ghosts.setCount(0); selection.hide(); return; }
  const i = info.member, r = c.roots(), g = c.goals();
  if (memberShown.crowd !== c || memberShown.version !== c.inspectionVersion) {
    Object.assign(memberShown, { crowd: c, version: c.inspectionVersion });
    ghosts.setSkins(info.ghosts.subarray(world.db.joints() * 12));  // candidates 2..k (the first is what plays)
    ghosts.setCount(info.candidates.length - 1);
    inspector.set(info, Array.from(info.feature), info.frame, Array.from(info.blocks), `member ${i}, `);
    hook.inspection = { member: i, frame: info.frame, steps: info.steps, query: Array.from(info.query), candidates: candidateList(info) };
  }
  const yaw = r[4 * i + 2] - info.root[2], cos = Math.cos(yaw), sin = Math.sin(yaw);
  ghosts.mesh.rotation.y = yaw;
  // p_now - R(yaw) p_then: a point where the member stood goes where it stands.
  ghosts.mesh.position.set(r[4 * i] - (cos * info.root[0] + sin * info.root[1]), 0, r[4 * i + 1] - (-sin * info.root[0] + cos * info.root[1]));
  selection.set(r[4 * i], r[4 * i + 1], g[2 * i], g[2 * i + 1]);
}

// Test hook (tests/browser): everything a test reads or drives, in world metres and simulated seconds.
Object.assign(hook, {
  setTarget: (x, z) => setTarget(x, z),
  rootPosition: () => world.rootPosition(0),
  simTime: () => world.simTime,
  frameCount: () => world.frameCount,
  joints: () => Array.from(world.agents[0].ch.positions()),
  shownJoints: () => Array.from(world.agents[0].ch.shownPositions()),  // the pose drawn (foot lock applied)
  jointParents: () => Array.from(world.db.jointParents()),
  jointNames: () => Array.from(world.db.jointNames()),
  // Every character's joints (single modes) or every member's skinning matrices (crowd): all finite.
  allJoints: () => (world.crowd ? Array.from(world.crowd.skin()) : Array.from(world.agents[0].ch.positions())),
  vertices: () => geometry.attributes.position.count,
  crowdRoots: () => Array.from(world.crowd.roots()),
  crowdGoals: () => Array.from(world.crowd.goals()),
  crowdWorker: () => ({ stepMs: world.crowd.stepMs(), policyMs: world.crowd.policyMs(), receiveMs: world.crowd.receiveMs }),
  goalDistance: () => world.agents[0].ch.goalDistance(),
  goal: () => Array.from(world.agents[0].ch.goal()),
  markerPosition: () => [marker.group.position.x, marker.group.position.z],
  setController: (c) => { world.setController(c); refreshPanel(); saveUrl(); },
  setMode: (m) => applyMode(m),
  setDataset: (d) => switchDataset(d),
  setSpeed: (s) => { settings.speed = s; refreshPanel(); },
  setPaused: (p) => { settings.paused = p; refreshPanel(); },
  setLevel: (l) => { world.setLevel(l); refreshPanel(); },
  setFootLock: (on) => { settings.footLock = on; refreshPanel(); },
  setAvoidance: (on) => { world.setAvoidance(on); refreshPanel(); },
  setInspector: (on) => { settings.inspector = on; refreshPanel(); },
  // The crowd's inspector: pick member i (as the panel's selector does), where it is drawn on screen (1 m
  // up), what the worker reports for the member inspected (asked now, not the copy the page shows), and
  // the ghosts' roots in the world as drawn.
  selectMember: (i) => selectMember(i),
  memberScreen: (i) => { const r = world.crowd.roots(); return view.toScreen(r[4 * i], 1.0, r[4 * i + 1]); },
  workerInspection: async () => {
    const m = await world.crowd.host.call({ type: 'inspect', member: world.crowd.inspecting });
    const info = m.inspection;
    return info && { member: info.member, frame: info.frame, playing: info.playing, steps: info.steps, query: Array.from(info.query), root: Array.from(info.root), candidates: info.candidates.map((k) => ({ frame: k.frame, cost: k.cost })) };
  },
  ghostRoots: () => {
    ghosts.mesh.updateMatrix();
    const per = world.db.joints() * 12, d = ghosts.data;
    return Array.from({ length: ghosts.mesh.count }, (_, k) => new THREE.Vector3(d[k * per + 3], d[k * per + 7], d[k * per + 11]).applyMatrix4(ghosts.mesh.matrix).toArray());
  },
  footSkate: () => world.agents[0].ch.footSkate(),
  // The motion quality and arrival of the run towards the target now (wasm Character.quality).
  quality: () => world.agents[0].ch.quality(),
  arrived: () => world.agents[0].ch.arrived(),
  stopping: () => world.agents[0].ch.stopping(),
  speed: () => world.agents[0].ch.speed(),
  rootYaw: () => world.agents[0].ch.rootYaw(),
  clearFootSkate: () => world.agents[0].ch.clearFootSkate(),
  stepFrame: () => stepOnce('frame'),
  stepRl: () => stepOnce('rl'),
  scrub: (s) => scrub(s),
  // The benchmark: n simulated frames, each drawn; mean ms of the simulation, the scene update (JS) and
  // the render call (three.js submitting to WebGL; SwiftShader's own work is on its threads).
  // The crowd: the worker plays frame k + 1 while the main thread draws frame k (as the frame loop
  // does); mainMs is what the main thread spends per frame (asking, taking the frame in, updating the
  // scene, the render call), workerMs the worker's simulation of one frame, wallMs the frame's wall time.
  benchFrames: async (n) => {
    settings.paused = true;
    if (world.crowd) {
      const c = world.crowd, s = { main: 0, ask: 0, take: 0, update: 0, render: 0, worker: 0, wall: 0 };
      await exclusive(() => world.stepFrame());
      for (let i = 0; i < n; i++) {
        const t0 = performance.now();
        const next = world.stepFrame();
        const t1 = performance.now();
        draw(1 / 60);
        const t2 = performance.now(), render = hook.timings.renderMs;  // the loop may draw while we wait
        await next;
        const t3 = performance.now();
        s.main += t1 - t0 + (t2 - t1) + c.receiveMs; s.ask += t1 - t0; s.take += c.receiveMs; s.render += render;
        s.update += t2 - t1 - render; s.worker += c.latest.simMs; s.wall += t3 - t0;
      }
      return { mainMs: s.main / n, askMs: s.ask / n, takeMs: s.take / n, updateMs: s.update / n, renderMs: s.render / n, workerMs: s.worker / n, wallMs: s.wall / n };
    }
    const s = { sim: 0, update: 0, render: 0 };
    for (let i = 0; i < n; i++) {
      const t0 = performance.now();
      await exclusive(() => world.stepFrame());
      const t1 = performance.now();
      draw(1 / 60);
      const t2 = performance.now();
      s.sim += t1 - t0; s.render += hook.timings.renderMs; s.update += t2 - t1 - hook.timings.renderMs;
    }
    return { simMs: s.sim / n, updateMs: s.update / n, renderMs: s.render / n };
  },
  // The crowd at another size (the benchmark): views grow to fit.
  setCrowdSize: async (n) => { world.crowdSize = n; await applyMode('crowd'); },
  simulateFrames: (n) => exclusive(async () => { for (let i = 0; i < n; i++) await world.stepFrame(); }),  // exactly n database frames
  // The crowd's worker plays it all in one request (a round trip per chunk would wait on the page's frames).
  simulate: async (seconds, chunk = 1 / 30) => {
    if (world.crowd) return simulate(seconds);
    for (let t = 0; t < seconds - 1e-9; t += chunk) await simulate(Math.min(chunk, seconds - t));
  },
  groundToScreen: (x, z) => view.toScreen(x, 0, z),
  camera: () => ({ azimuth: view.azimuth(), distance: view.distance(), target: view.controls.target.toArray(), position: view.camera.position.toArray() }),
  lastStep: () => world.agents[0].ch.lastStep(),
  observationSize: () => world.agents[0].ch.observationSize(),
  stats: () => ({ fps, searchMicros: world.searchMicros, policyMs: world.policyMs, policyRuns: world.policyRuns, ...hook.timings, agents: world.count() }),
  counts: () => ({ ...world.counts }),
  notices: () => ui.notices(),
  steer: (vx, vz) => steering.set(vx, vz),
  setSearch: (on) => { world.setSearch(on); refreshPanel(); },
  searchStats: () => ({ on: world.searching(), ...world.searchStats, declined: !!world.agents[0].proposal }),
  // The sensor overlay: switch, what the wasm reports for the step playing, what is drawn, what the policy got.
  setSensor: (on) => { settings.sensor = !!on; refreshPanel(); saveUrl(); draw(0); },
  sensorOn: () => settings.sensor,
  stepSensor: () => {
    const s = world.sensor();
    return s && { ...s, planes: Array.from(s.planes), lookahead: Array.from(s.lookahead), root: Array.from(s.root), forward: Array.from(s.forward), left: Array.from(s.left) };
  },
  stepObservation: () => Array.from(world.agents[0].ch.stepObservation()),
  sensorDrawn: () => { const d = sensorView.drawn(); return d && { planes: Array.from(d.planes), centres: Array.from(d.centres), count: d.count }; },
  policyInput: () => (world.agents[0].policyInput ? Array.from(world.agents[0].policyInput) : null),
  obstacles: () => Array.from(world.obstacles()),
  episode: () => world.episode,
  lastEpisodeEnd: () => world.lastEpisodeEnd,
  // Which overlays are drawn now (after the last draw): the trajectory, the declined proposal, the sensor, the marker.
  overlays: () => ({ trajectory: trajectory.group.visible, declined: declined.group.visible, sensor: sensorView.group.visible, marker: [marker.group.position.x, marker.group.position.z] }),
  drawNow: () => draw(0),
  loseContext: () => { const ext = view.renderer.getContext().getExtension('WEBGL_lose_context'); ext.loseContext(); return ext; },
});

start().catch((e) => {
  ui.loading(''); ui.error('The demo could not start', e);
  try { view.attach(); renderOnce(); } catch { /* no WebGL: the error card says why the page is empty */ }
});
