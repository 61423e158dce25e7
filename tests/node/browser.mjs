// Shared set-up for the browser tests: Debian's Chromium through playwright-core, and the
// built dist/ served from inside the test process.
import { chromium } from 'playwright-core';
import { existsSync } from 'node:fs';
import { serve } from '../../scripts/serve.mjs';

export const CHROMIUM = process.env.CHROMIUM_PATH ?? '/usr/bin/chromium';

export const FLAGS = [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-quic',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run',
];

/** Starts the server and the browser; returns `{browser, url, close}`. */
export async function start(prefix = '/') {
  if (!existsSync('dist/index.html')) throw new Error('dist/ is missing: run `npm run build` first');
  const { server, url } = await serve('dist', 0, prefix);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
  return {
    browser,
    url,
    async close() {
      await browser.close();
      await new Promise((ok) => server.close(ok));
    },
  };
}

/** Opens `url` in a new page, records console errors, Content-Security-Policy violations and
 * requests to other origins, and waits until the runs on screen are done (`until: 'done'`),
 * or only until the page shows a summary (`until: 'summary'`). With `more` (the default) the
 * panel's folded settings are opened, so that a test may reach any field. */
export async function open(browser, url, viewport = { width: 1400, height: 1000 }, { until = 'done', more = true } = {}) {
  const page = await browser.newPage({ viewport });
  await page.addInitScript(() => {
    window.__csp = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  const errors = [];
  const foreign = [];
  const origin = new URL(url).origin;
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => {
    const u = r.url();
    if (!u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:')) foreign.push(u);
  });
  await page.goto(url);
  await page.waitForSelector('#summary td.value');
  if (more) await page.evaluate(() => { for (const d of document.querySelectorAll('details.more')) d.open = true; });
  if (until === 'done') await waitDone(page);
  return { page, errors, foreign };
}

/** Waits until the runs on screen have all ended. */
export async function waitDone(page, timeout = 60000) {
  await page.waitForSelector('.lab[data-run="done"]', { timeout });
}

/** The Content-Security-Policy violations the page reported. */
export async function cspViolations(page) {
  return page.evaluate(() => window.__csp);
}

/** A hash of every chart canvas's pixels, to tell whether the charts changed. */
export async function canvasHash(page) {
  return page.evaluate(() => [...document.querySelectorAll('#charts canvas')].map((c) => c.toDataURL()).join('|'));
}

/** The summary table as {key: text}. */
export async function summary(page) {
  return page.evaluate(() => Object.fromEntries([...document.querySelectorAll('#summary tr')].map((r) => [r.dataset.key, r.querySelector('td.value').textContent])));
}
