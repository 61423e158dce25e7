// The single-file offline build opened straight from disk (file://): no server, no request
// but the page itself and inlined data.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { CHROMIUM, FLAGS, waitDone } from './browser.mjs';

const FILE = 'dist-offline/index.html';

test('the offline HTML file runs every lab from disk', { skip: !existsSync(FILE) && 'run npm run build:offline first' }, async () => {
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
  try {
    const base = pathToFileURL(FILE).href;
    for (const [query, check] of [
      // With the theory panel open: KaTeX and its fonts come from the file too.
      ['?lab=tracking&preset=example1&theory=1', /t = 10\.00 s of 10 s/],
      ['?lab=abs&preset=abs-wet-smc', /ideal 49\.1 m/],
      ['?lab=vss&preset=vss-dc-motor-gao', /k = 400 of 400/],
    ]) {
      const page = await browser.newPage();
      const errors = [];
      const outside = [];
      page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
      page.on('pageerror', (e) => errors.push(String(e)));
      page.on('request', (r) => { if (!r.url().startsWith(base.split('?')[0]) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) outside.push(r.url()); });
      await page.addInitScript(() => {
        window.__csp = [];
        document.addEventListener('securitypolicyviolation', (e) => window.__csp.push(e.violatedDirective));
      });
      await page.goto(base + query);
      await page.waitForSelector('#summary td.value');
      await waitDone(page);
      // The file's policy allows its one script by hash, and nothing is refused.
      const policy = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
      assert.match(policy, /script-src 'sha256-[^']+' 'wasm-unsafe-eval'/);
      assert.doesNotMatch(policy, /'unsafe-eval'/);
      assert.doesNotMatch(policy.match(/script-src[^;]*/)[0], /'unsafe-inline'/);
      if (query.includes('theory=1')) {
        await page.waitForSelector('#theory[data-ready="1"] .katex');
        await page.evaluate(() => document.fonts.ready);
        assert.ok(await page.evaluate(() => [...document.fonts].some((f) => f.family.includes('KaTeX') && f.status === 'loaded')), 'a KaTeX font loaded');
      }
      assert.deepEqual(await page.evaluate(() => window.__csp), []);
      assert.match(await page.textContent('#status'), check);
      assert.deepEqual(errors, []);
      assert.deepEqual(outside, []);
      await page.close();
    }
  } finally {
    await browser.close();
  }
});
