// Benchmark (prints figures, asserts nothing): start-up time, download size, fps and per-frame costs
// of the built page in headless chromium (SwiftShader: software GL, so fps is a lower bound).
// `npm run build:web && node tests/browser/bench_page.mjs`
import { launch, waitReady } from './helpers.mjs';
import { linearPolicyOnnx } from './onnx_writer.mjs';

// The RL cases use a small linear ONNX policy (a stand-in for the trained MLP when none ships).
const routes = {};
const env = await launch({ routes });
const report = {};
// obstacles: the shipped obstacle policy with the run-time search (on by default); obstacles-nosearch: without it.
for (const run of ['plane', 'crowd', 'plane+rl', 'crowd+rl', 'obstacles', 'obstacles-nosearch']) {
  const [mode, rl] = run.replace('-nosearch', '').split('+');
  const query = [process.env.MMRL_TEST_QUERY, rl ? 'policy=bench/linear.onnx' : '', run.endsWith('-nosearch') ? 'search=0' : '']
    .filter(Boolean).join('&');
  const page = await env.browser.newPage({ viewport: { width: 1280, height: 720 } });
  let bytes = 0;
  page.on('response', async (r) => { try { bytes += (await r.body()).length; } catch { /* none */ } });
  const t0 = Date.now();
  await page.goto(env.server.url + (query ? `?${query}` : ''));
  await waitReady(page, 60000);
  if (!routes['/bench/linear.onnx']) {
    const n = await page.evaluate(() => window.__mmrl.observationSize());
    routes['/bench/linear.onnx'] = linearPolicyOnnx(n, new Float32Array(n * 12).fill(0.01), Float32Array.from([0, 0.3, 0, 0.6, 0, 0.9, 0, 1, 0, 1, 0, 1]));
  }
  const wallReady = Date.now() - t0;
  if (mode !== 'plane') await page.evaluate((m) => window.__mmrl.setMode(m), mode);
  if (mode === 'obstacles') await page.evaluate(() => window.__mmrl.setLevel(10));  // moving discs: the search has work
  // Per-frame costs sampled in the page over 5 s of real time.
  const r = await page.evaluate(() => new Promise((resolve) => {
    const s = { frames: 0, sim: 0, simMax: 0, draw: 0, search: 0, policy: 0 };
    const start = performance.now();
    function sample() {
      const st = window.__mmrl.stats();
      s.frames++; s.sim += st.simMs || 0; s.simMax = Math.max(s.simMax, st.simMs || 0); s.draw += st.drawMs || 0; s.search += st.searchMicros; s.policy += st.policyMs;
      if (performance.now() - start < 5000) requestAnimationFrame(sample);
      else resolve({ fps: s.frames / ((performance.now() - start) / 1000), simMsPerFrame: s.sim / s.frames, simMsWorstFrame: s.simMax, drawMsPerFrame: s.draw / s.frames,
        usPerSearch: s.search / s.frames, msPerPolicyRun: s.policy / s.frames, timings: st });
    }
    requestAnimationFrame(sample);
  }));
  report[run] = { wallReadyMs: wallReady, downloadMB: +(bytes / 1e6).toFixed(2), fps: +r.fps.toFixed(1),
    simMsPerFrame: +r.simMsPerFrame.toFixed(2), simMsWorstFrame: +r.simMsWorstFrame.toFixed(2), drawMsPerFrame: +r.drawMsPerFrame.toFixed(2),
    usPerSearch: +r.usPerSearch.toFixed(1), msPerPolicyRun: +r.msPerPolicyRun.toFixed(3),
    pageInteractiveMs: Math.round(r.timings.interactiveMs), ...(mode === 'obstacles' ? { search: await page.evaluate(() => window.__mmrl.searchStats()) } : {}), databaseMs: Math.round(r.timings.databaseMs), agents: r.timings.agents };
  await page.close();
}
console.log(JSON.stringify(report, null, 2));
await env.close();
