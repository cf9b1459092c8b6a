// A new user's click, in the page: after 2.5 s of walking, a target 6 m to the character's side
// (90 degrees to its left), on the shipped plane policy and on the baseline (`mmrl click` replays the
// same click natively). The character must end within 0.5 m of the target, standing still, within
// 6 s, and the page's own quality figures of the click (wasm Character.quality) must show no frozen
// glide, no held frame, no rewind. The poses are drawn every 0.1 s into a contact sheet per
// controller, docs/img/contact-<controller>.png.
import fs from 'node:fs';
import path from 'node:path';
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { launch, openPage, waitReady, repo } from './helpers.mjs';

let env;
before(async () => { env = await launch(); });
after(async () => { await env?.close(); });

const WALK = 2.5, DISTANCE = 6, ANGLE = 90, SECONDS = 6;

// Replays the click in a fresh plane episode (seed 1, as the page starts) and records a sample every
// 0.1 s: root, distance, shown joints.
async function click(page, controller) {
  return page.evaluate(async ({ controller, WALK, DISTANCE, ANGLE, SECONDS }) => {
    const h = window.__mmrl;
    h.setPaused(true);
    h.setController(controller);
    await h.setMode('plane');  // a new episode from the page's seed: simulated time 0
    await h.simulateFrames(WALK * 60);
    const walked = h.frameCount();
    const r = h.rootPosition(), yaw = h.rootYaw() + ANGLE * Math.PI / 180;
    const target = [r[0] + DISTANCE * Math.sin(yaw), r[2] + DISTANCE * Math.cos(yaw)];
    h.setTarget(target[0], target[1]);
    const samples = [];
    for (let i = 1; i <= SECONDS * 10; i++) {
      await h.simulateFrames(6);
      const p = h.rootPosition();
      samples.push({ t: i / 10, root: [p[0], p[2]], distance: h.goalDistance(), arrived: h.arrived(), joints: h.shownJoints() });
    }
    return { walked, frames: h.frameCount() - walked, target, samples, quality: h.quality(), parents: h.jointParents() };
  }, { controller, WALK, DISTANCE, ANGLE, SECONDS });
}

// Ground speed over the last 0.1 s (the root moved between the last two samples).
const lastSpeed = (s) => {
  const a = s[s.length - 2].root, b = s[s.length - 1].root;
  return Math.hypot(b[0] - a[0], b[1] - a[1]) / 0.1;
};

// The contact sheet: one tile per sample (10 a row: a row is a second), each the shown pose from a
// fixed oblique bearing, centred on its root; left side blue, right side orange; the ground line and
// an arrow towards the target; the time and the distance. Drawn in the page, returned as PNG bytes.
async function contactSheet(page, run, title) {
  const url = await page.evaluate(({ run, title }) => {
    const W = 80, H = 100, cols = 10, rows = Math.ceil(run.samples.length / cols), top = 22;
    const c = document.createElement('canvas');
    c.width = W * cols; c.height = top + H * rows;
    const g = c.getContext('2d');
    g.fillStyle = '#fff'; g.fillRect(0, 0, c.width, c.height);
    g.fillStyle = '#222'; g.font = '11px sans-serif'; g.fillText(title, 4, 14);
    // Orthographic view from azimuth 35 degrees, 15 degrees above the ground; 40 px per metre.
    const az = 35 * Math.PI / 180, el = 15 * Math.PI / 180, s = 40;
    const proj = (x, y, z, ox, oz, tx, ty) => {
      const dx = x - ox, dz = z - oz;
      const u = dx * Math.cos(az) - dz * Math.sin(az);
      const depth = dx * Math.sin(az) + dz * Math.cos(az);
      const v = y * Math.cos(el) - depth * Math.sin(el);
      return [tx + u * s, ty - v * s];
    };
    const J = run.parents.length;
    run.samples.forEach((smp, i) => {
      const tx = (i % cols) * W + W / 2, ty = top + Math.floor(i / cols) * H + H - 18;
      const [ox, oz] = smp.root;
      g.strokeStyle = '#ccc'; g.lineWidth = 1;
      const a = proj(-0.8, 0, 0, 0, 0, tx, ty), b = proj(0.8, 0, 0, 0, 0, tx, ty), c0 = proj(0, 0, -0.8, 0, 0, tx, ty), c1 = proj(0, 0, 0.8, 0, 0, tx, ty);
      g.beginPath(); g.moveTo(...a); g.lineTo(...b); g.moveTo(...c0); g.lineTo(...c1); g.stroke();
      // Arrow to the target on the ground (0.5 m long), green once arrived.
      const dx = run.target[0] - ox, dz = run.target[1] - oz, dl = Math.hypot(dx, dz) || 1;
      const e = proj(ox + 0.5 * dx / dl, 0, oz + 0.5 * dz / dl, ox, oz, tx, ty);
      g.strokeStyle = smp.arrived ? '#2a2' : '#999'; g.lineWidth = 2;
      g.beginPath(); g.moveTo(tx, ty); g.lineTo(...e); g.stroke();
      const P = (j) => proj(smp.joints[3 * j], smp.joints[3 * j + 1], smp.joints[3 * j + 2], ox, oz, tx, ty);
      g.lineWidth = 1.6;
      for (let j = 1; j < J; j++) {
        const p = run.parents[j];
        if (p <= 0) continue;  // the simulation root is not a bone
        g.strokeStyle = run.side[j] < 0 ? '#1f6fd1' : run.side[j] > 0 ? '#e07b00' : '#333';
        g.beginPath(); g.moveTo(...P(p)); g.lineTo(...P(j)); g.stroke();
      }
      g.fillStyle = '#444'; g.font = '9px sans-serif';
      g.fillText(`${smp.t.toFixed(1)} s ${smp.distance.toFixed(2)} m`, tx - W / 2 + 2, ty + 13);
    });
    return c.toDataURL('image/png');
  }, { run, title });
  return Buffer.from(url.split(',')[1], 'base64');
}

// Left (-1) / right (+1) / centre (0) per joint, from the db's names (the synthesized set and CMU
// both name sides with a leading "l"/"left" or "r"/"right").
async function sides(page) {
  return page.evaluate(() => {
    const names = window.__mmrl.jointNames();
    const side = names.map((n) => (/^(left|l[_A-Z]|L)/.test(n) ? -1 : /^(right|r[_A-Z]|R)/.test(n) ? 1 : 0));
    const parents = window.__mmrl.jointParents();
    // A child inherits its parent's side (toes, fingers).
    for (let j = 0; j < names.length; j++) if (!side[j] && parents[j] >= 0) side[j] = side[parents[j]];
    return side;
  });
}

const runs = {};
for (const controller of ['rl', 'baseline']) {
  test(`the 6 m / 90 degree click on the ${controller} controller: at rest within 0.5 m of the target within 6 s`, async (t) => {
    const { page, problems } = await openPage(env, `controller=${controller}`);
    await waitReady(page, 60000);
    if (controller === 'rl') assert.equal(await page.evaluate(() => window.__mmrl.policies.plane), true, 'the shipped plane policy is loaded');
    const run = await click(page, controller);
    run.side = await sides(page);
    runs[controller] = run;
    const { quality: q, arrival: a } = run.quality;
    const end = run.samples[run.samples.length - 1], speed = lastSpeed(run.samples);
    t.diagnostic(`${controller}: click after ${run.walked} frames; at 6 s ${end.distance.toFixed(2)} m from the target, ` +
      `${speed.toFixed(2)} m/s; success at ${a.time_to_target.toFixed(2)} s, settled ${a.settled} (${a.settle_seconds.toFixed(2)} s after), ` +
      `overshoot ${a.overshoot.toFixed(2)} m; foot skate mean ${q.foot_skate.mean.toFixed(3)} m/s (L ${q.foot_skate_left_mean.toFixed(3)}, ` +
      `R ${q.foot_skate_right_mean.toFixed(3)}), p95 ${q.foot_skate.p95.toFixed(3)}; frozen ${q.frozen_frames}, held ${q.held_frames}, ` +
      `rewinds ${q.rewinds}; ${q.transitions_per_second.toFixed(2)} transitions/s, pose jump p95 ${q.pose_jump.p95.toFixed(3)} m; ` +
      `root acceleration p99 ${q.root_acceleration.p99.toFixed(2)} m/s2, yaw rate p99 ${q.yaw_rate.p99.toFixed(2)} rad/s`);
    assert.equal(run.walked, WALK * 60, 'the click lands after 2.5 s of walking');
    assert.equal(run.frames, SECONDS * 60);
    assert.ok(end.distance < 0.5, `within 0.5 m of the target at 6 s (${end.distance.toFixed(2)} m)`);
    assert.ok(speed < 0.2, `standing still at 6 s (${speed.toFixed(2)} m/s)`);
    assert.ok(end.arrived, 'the page has it arrived');
    // The page's quality figures of the click.
    assert.equal(a.success, true);
    assert.ok(a.time_to_target < SECONDS, `reached in ${a.time_to_target} s`);
    assert.equal(a.settled, true, 'at rest within 2 s of reaching the target');
    assert.equal(q.frozen_frames, 0, 'no frozen glide');
    assert.equal(q.held_frames, 0, 'no held frame');
    assert.equal(q.rewinds, 0, 'no rewind');
    assert.ok(q.frames >= SECONDS * 60, `every frame measured (${q.frames})`);
    assert.ok(q.foot_skate.mean < 0.25, `foot skate mean ${q.foot_skate.mean.toFixed(3)} m/s`);
    assert.match(await page.textContent('#hud'), /to target\s*[\d.]+ m, arrived/);
    assert.deepEqual(problems, []);
    await page.close();
  });
}

test('contact sheets of the click, policy and baseline, a frame every 0.1 s (docs/img)', async (t) => {
  assert.ok(runs.rl && runs.baseline, 'both clicks ran');
  const { page } = await openPage(env);
  await waitReady(page, 60000);
  for (const [controller, name] of [['rl', 'policy'], ['baseline', 'baseline']]) {
    const png = await contactSheet(page, runs[controller], `${name}: 6 m / 90° click after 2.5 s of walking, every 0.1 s; left blue, right orange; arrow to the target (green: reached)`);
    const file = path.join(repo, 'docs', 'img', `contact-${name}.png`);
    fs.writeFileSync(file, png);
    t.diagnostic(`${file}: ${(png.length / 1024).toFixed(0)} KB`);
    assert.ok(png.length > 5000 && png.length < 400 * 1024, `${png.length} bytes`);
  }
  await page.close();
});
