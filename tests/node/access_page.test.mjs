// Browser tests of issue 28, item 4 (access for everyone): axe-core on every lab with the
// theory, lesson and tune panels open, light and dark, at 390 and 1280 px, finds no serious
// or critical violation; the charts' text alternatives are rewritten when a run ends; the
// theory's tied symbols are not hidden and show a focus ring; the status line is the page's
// one live region; a skip link leads to the charts; R, I and K work with a button focused;
// embed mode has a heading; the phase plane and the mu-slip figure describe their data.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { start, open, waitDone } from './browser.mjs';

const AXE = readFileSync(new URL('../../node_modules/axe-core/axe.min.js', import.meta.url), 'utf8');
const LESSON = { tracking: 'tracking-adaptation', abs: 'abs-why-abs', vss: 'vss-gao-band' };

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

test('axe finds no serious or critical violation in any lab, panel, theme or width', async () => {
  const counts = [];
  for (const lab of ['tracking', 'abs', 'vss']) {
    for (const scheme of ['light', 'dark']) {
      for (const width of [390, 1280]) {
        const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&theory=1&tune=1&lesson=${LESSON[lab]}`, { width, height: 900 });
        await page.emulateMedia({ colorScheme: scheme });
        await page.waitForSelector('#theory[data-ready="1"]', { state: 'attached' });
        await page.waitForSelector('#lesson-panel:not([hidden])');
        await page.waitForSelector('#tune-genes', { state: 'attached' });
        // CI once saw the page's context replaced under axe ("Execution context was destroyed"):
        // then the page is awaited again and axe run once more on the new context.
        const audit = async () => {
          await page.evaluate(AXE);
          return page.evaluate(async () => (await window.axe.run(document, { resultTypes: ['violations'] })).violations
            .map((v) => ({ id: v.id, impact: v.impact, nodes: v.nodes.length, where: v.nodes.slice(0, 2).map((n) => n.target.join(' ')) })));
        };
        const found = await audit().catch(async (e) => {
          if (!/Execution context was destroyed/.test(e.message)) throw e;
          await page.waitForLoadState('load');
          await page.waitForSelector('#theory[data-ready="1"]', { state: 'attached' });
          return audit();
        });
        const bad = found.filter((v) => v.impact === 'serious' || v.impact === 'critical');
        assert.deepEqual(bad, [], `${lab}, ${scheme}, ${width} px`);
        counts.push(`${lab}/${scheme}/${width}: ${found.map((v) => `${v.id} (${v.impact}) ${v.nodes}`).join(', ') || 'none'}`);
        assert.deepEqual(errors, []);
        await page.close();
      }
    }
  }
  // The figures docs/testing.md quotes.
  console.log(`axe violations of any impact:\n${counts.join('\n')}`);
});

test('a chart\'s text alternative describes the whole run once it has ended, with the key metric', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const alt = () => page.evaluate(() => [...document.querySelectorAll('#charts .chart-alt')].map((p) => p.textContent));
  // Every time chart spans the whole 10 s (the text was left at the first chunk before).
  const timed = (texts) => texts.filter((t) => t.includes('t [s] from'));
  await page.waitForFunction(() => [...document.querySelectorAll('#charts .chart-alt')].filter((p) => p.textContent.includes('t [s] from'))
    .every((p) => /t \[s\] from 0\.00 to 10\.0;/.test(p.textContent)), null, { timeout: 5000 });
  const texts = await alt();
  assert.ok(timed(texts).length >= 5, texts.join('\n'));
  for (const text of texts) {
    assert.match(text, /at the end -?\d/, text);
    assert.match(text, /Key metric: max \|e\| [\d.e-]+ rad, rms e [\d.e-]+ rad\./, text);
  }
  // A new run rewrites them.
  await page.evaluate(() => window.smclab.controller.edit('t_end', 5));
  await waitDone(page);
  await page.waitForFunction(() => [...document.querySelectorAll('#charts .chart-alt')].filter((p) => p.textContent.includes('t [s] from'))
    .every((p) => /t \[s\] from 0\.00 to 5\.00;/.test(p.textContent)), null, { timeout: 5000 });
  assert.deepEqual(errors, []);
  await page.close();
});

test('the theory\'s tied symbols are not hidden from a screen reader, and show a focus ring', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&theory=1`);
  await page.waitForSelector('#theory[data-ready="1"]');
  const r = await page.evaluate(() => {
    const symbols = [...document.querySelectorAll('#theory [data-field]')];
    return { n: symbols.length, hidden: symbols.filter((s) => s.closest('[aria-hidden="true"]')).length, links: symbols.filter((s) => s.getAttribute('role') === 'link' && s.tabIndex === 0).length };
  });
  assert.ok(r.n >= 10, `${r.n} symbols`);
  assert.equal(r.hidden, 0);
  assert.equal(r.links, r.n);
  await page.focus('#theory [data-field]');
  await page.keyboard.press('Shift+Tab');
  await page.keyboard.press('Tab');
  const ring = await page.evaluate(() => { const s = getComputedStyle(document.activeElement); return { field: document.activeElement.dataset.field, style: s.outlineStyle, width: s.outlineWidth }; });
  assert.ok(ring.field, 'a symbol has the focus');
  assert.notEqual(ring.style, 'none');
  assert.notEqual(ring.width, '0px');
  assert.deepEqual(errors, []);
  await page.close();
});

test('the status line is the one live region; a notice is a status, not an alert', async () => {
  for (const lab of ['tracking', 'abs', 'vss']) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&theory=1&tune=1&lesson=${LESSON[lab]}`);
    const live = await page.evaluate(() => [...document.querySelectorAll('[aria-live], [role="alert"], [role="status"], [role="log"], output')].map((e) => e.id || e.className));
    assert.deepEqual(live, ['config-error'], lab);
    assert.equal(await page.getAttribute('#config-error', 'role'), 'status');
    assert.equal(await page.evaluate(() => document.querySelector('main').hasAttribute('aria-live')), false);
    assert.deepEqual(errors, []);
    await page.close();
  }
  // An invalid entry: beside its field (tied to the input) and said in the status line.
  const { page } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  await page.fill('.field[data-path="controller.mu"] input', '-1');
  await page.press('.field[data-path="controller.mu"] input', 'Enter');
  await page.waitForFunction(() => document.querySelector('.field[data-path="controller.mu"] .error').textContent !== '');
  assert.equal(await page.getAttribute('.field[data-path="controller.mu"] input', 'aria-invalid'), 'true');
  const described = await page.evaluate(() => document.getElementById(document.querySelector('.field[data-path="controller.mu"] input').getAttribute('aria-describedby')).textContent);
  assert.match(described, /controller\.mu/);
  assert.match(await page.textContent('#config-error'), /^Not applied: .*controller\.mu/);
  await page.close();
});

test('a skip link leads to the charts; R, I and K work while a button has the focus', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss`);
  await page.keyboard.press('Tab');
  assert.equal(await page.evaluate(() => document.activeElement.className), 'skip-link');
  assert.equal(await page.isVisible('.skip-link'), true, 'shown when focused');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement.id), 'results');
  // K with the Play button focused keeps the run; I runs it at once; R resets it.
  await page.focus('#play');
  await page.keyboard.press('k');
  await page.waitForFunction(() => window.smclab.controller.state.pins.length === 1);
  await page.keyboard.press('i');
  await waitDone(page);
  await page.keyboard.press('r');
  await page.waitForFunction(() => window.smclab.controller.state.play === true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('embed mode has a heading; the phase plane and the mu-slip figure describe their data', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&embed=1`);
  assert.equal(await page.isVisible('h1.embed-title'), true);
  assert.equal(await page.textContent('h1.embed-title'), 'SMC Lab: Discrete VSS lab');
  assert.equal(await page.getAttribute('#phase-plane', 'role'), 'img');
  assert.match(await page.getAttribute('#phase-plane', 'aria-label'), /^Phase plane x1–x2 .*: \d+ points from \(1\.00, 0\.00\) to \(/);
  assert.match(await page.getAttribute('#phase-plane', 'aria-label'), /Switching line/);
  await page.close();
  const abs = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc`);
  assert.equal(await abs.page.getAttribute('#mu-slip', 'role'), 'img');
  assert.match(await abs.page.getAttribute('#mu-slip', 'aria-label'), /peak [\d.]+ at slip [\d.]+ .*operating point is at slip [\d.]+, μ [\d.]+/);
  assert.deepEqual(errors, []);
  assert.deepEqual(abs.errors, []);
  await abs.page.close();
});
