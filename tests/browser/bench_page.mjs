// Benchmark (prints figures, asserts nothing): start-up time, download size, fps and per-frame costs
// of the built page in headless chromium (SwiftShader: software GL, so fps is a lower bound).
// `npm run build:web && node tests/browser/bench_page.mjs`
import { launch, openPage, waitReady } from './helpers.mjs';

const env = await launch();
const report = {};
for (const mode of ['plane', 'crowd', 'obstacles']) {
  const page = await env.browser.newPage({ viewport: { width: 1280, height: 720 } });
  let bytes = 0;
  page.on('response', async (r) => { try { bytes += (await r.body()).length; } catch { /* none */ } });
  const t0 = Date.now();
  await page.goto(env.server.url + (process.env.MMRL_TEST_QUERY ? `?${process.env.MMRL_TEST_QUERY}` : ''));
  await waitReady(page, 60000);
  const wallReady = Date.now() - t0;
  if (mode === 'obstacles' && !(await page.evaluate(() => window.__mmrl.obstaclesAvailable()))) { report.obstacles = 'not in this wasm build'; await page.close(); continue; }
  if (mode !== 'plane') await page.evaluate((m) => window.__mmrl.setMode(m), mode);
  // Per-frame costs sampled in the page over 5 s of real time.
  const r = await page.evaluate(() => new Promise((resolve) => {
    const s = { frames: 0, sim: 0, draw: 0, search: 0, policy: 0 };
    const start = performance.now();
    function sample() {
      const st = window.__mmrl.stats();
      s.frames++; s.sim += st.simMs || 0; s.draw += st.drawMs || 0; s.search += st.searchMicros; s.policy += st.policyMs;
      if (performance.now() - start < 5000) requestAnimationFrame(sample);
      else resolve({ fps: s.frames / ((performance.now() - start) / 1000), simMsPerFrame: s.sim / s.frames, drawMsPerFrame: s.draw / s.frames,
        usPerSearch: s.search / s.frames, msPerPolicyRun: s.policy / s.frames, timings: st });
    }
    requestAnimationFrame(sample);
  }));
  report[mode] = { wallReadyMs: wallReady, downloadMB: +(bytes / 1e6).toFixed(2), fps: +r.fps.toFixed(1),
    simMsPerFrame: +r.simMsPerFrame.toFixed(2), drawMsPerFrame: +r.drawMsPerFrame.toFixed(2),
    usPerSearch: +r.usPerSearch.toFixed(1), msPerPolicyRun: +r.msPerPolicyRun.toFixed(3),
    pageInteractiveMs: Math.round(r.timings.interactiveMs), databaseMs: Math.round(r.timings.databaseMs), agents: r.timings.agents };
  await page.close();
}
console.log(JSON.stringify(report, null, 2));
await env.close();
