// Shared set-up for the browser tests: Debian's chromium driven by playwright-core (never a
// downloaded browser), dist/ served by scripts/serve.mjs on a free port.
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { startServer } from '../../scripts/serve.mjs';

export const repo = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
export const dist = path.join(repo, 'dist');
export const screenshots = path.join(repo, 'artifacts', 'screenshots');

export const CHROMIUM_ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking',
  '--disable-component-update', '--disable-sync', '--no-first-run', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

export function requireDist() {
  if (!fs.existsSync(path.join(dist, 'index.html'))) throw new Error('dist/ is not built: run `npm run build:web` first');
}

// One browser + server per test file. routes: extra files served by the test (e.g. a broken policy).
export async function launch({ routes = {} } = {}) {
  requireDist();
  const server = await startServer({ root: dist, port: 0, routes });
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: CHROMIUM_ARGS });
  return {
    server, browser,
    async close() { await browser.close(); await server.close(); },
  };
}

// A page with every console error and uncaught exception recorded, and every request made.
export async function openPage(env, query = '', { width = 1100, height = 700 } = {}) {
  const page = await env.browser.newPage({ viewport: { width, height } });
  const problems = [], requests = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('request', (r) => requests.push(r.url()));
  // MMRL_TEST_QUERY (e.g. "mock=1") is for developing the tests against the JS stand-in only.
  const q = [query, process.env.MMRL_TEST_QUERY].filter(Boolean).join('&');
  await page.goto(env.server.url + (q ? `?${q}` : ''));
  return { page, problems, requests };
}

// Waits for window.__mmrl.ready, or for the error panel (then throws with its text).
export async function waitReady(page, timeout = 30000) {
  await page.waitForFunction(() => window.__mmrl && (window.__mmrl.ready || window.__mmrl.errors.length), null, { timeout });
  const errors = await page.evaluate(() => window.__mmrl.errors);
  const ready = await page.evaluate(() => window.__mmrl.ready);
  if (!ready) throw new Error(`page did not start: ${errors.join('; ')}`);
}

export async function screenshot(page, name) {
  fs.mkdirSync(screenshots, { recursive: true });
  const file = path.join(screenshots, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

// Pixel variance of the canvas (a blank canvas has ~0). Read in the page from the WebGL canvas.
export async function canvasVariance(page) {
  return page.evaluate(() => {
    const src = document.querySelector('#app canvas');
    const c = document.createElement('canvas');
    c.width = 200; c.height = 120;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, c.width, c.height);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0, n = 0;
    for (let i = 0; i < d.length; i += 4) { const l = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2]; sum += l; sum2 += l * l; n++; }
    const mean = sum / n;
    return sum2 / n - mean * mean;
  });
}

// A click as a person makes one: press and release 80 ms apart by their event times. page.mouse.click
// waits for the page to take the press before releasing, and a page busy drawing with software GL then
// turns it into a long press (which the page does not take for a click).
export async function quickClick(page, x, y) {
  const cdp = await page.context().newCDPSession(page);
  const t = Date.now() / 1000;
  const send = (type, dt) => cdp.send('Input.dispatchMouseEvent', { type, x, y, button: 'left', clickCount: 1, timestamp: t + dt });
  await Promise.all([send('mousePressed', 0), send('mouseReleased', 0.08)]);
  await cdp.detach();
}
