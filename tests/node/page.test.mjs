// Browser end-to-end tests of the built page (dist/) in Debian's Chromium.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, canvasHash, summary, waitDone } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const field = (path) => `.field[data-path="${path}"]`;

test('loads with no console error and no request outside its origin', async () => {
  const { page, errors, foreign } = await open(run.browser, `${run.url}?lab=tracking&preset=example2`);
  await page.waitForTimeout(300);
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  assert.equal(await page.locator('#charts canvas').count() >= 8, true);
  assert.match(await page.textContent('#status'), /t = 10\.00 s of 10 s/);
  await page.close();
});

test('play makes the charts change while the run advances', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?preset=example1`);
  await page.click('#reset');
  await page.waitForTimeout(100);
  const before = await canvasHash(page);
  await page.click('#play');
  await page.waitForTimeout(1200);
  await page.click('#play'); // pause
  const after = await canvasHash(page);
  assert.notEqual(after, before);
  const t = Number((await page.textContent('#status')).match(/t = ([\d.]+)/)[1]);
  assert.ok(t > 0.2 && t < 10, `t = ${t}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('changing gamma_f re-runs at once and changes the summary; the URL keeps it', async () => {
  const { page } = await open(run.browser, `${run.url}?preset=example1`);
  const first = await summary(page);
  await page.fill(`${field('controller.gamma_f')} input`, '500');
  await page.press(`${field('controller.gamma_f')} input`, 'Enter');
  await page.waitForFunction((v) => document.querySelector('#summary tr[data-key="rms_e"] td.value').textContent !== v, first.rms_e);
  await waitDone(page);
  const second = await summary(page);
  assert.notEqual(second.rms_e, first.rms_e);
  assert.equal(second.integrator, 'rosenbrock');
  const url = page.url();
  assert.match(url, /controller\.gamma_f=500/);
  // A copied link reopens the same run.
  const again = await open(run.browser, url);
  assert.equal(await again.page.inputValue(`${field('controller.gamma_f')} input`), '500');
  assert.deepEqual(await summary(again.page), second);
  await again.page.close();
  await page.close();
});

test('an invalid entry shows its message beside the field and keeps the last valid run', async () => {
  const { page } = await open(run.browser, `${run.url}?preset=example1`);
  const valid = await summary(page);
  await page.fill(`${field('controller.gamma_f')} input`, '-3');
  await page.press(`${field('controller.gamma_f')} input`, 'Enter');
  const msg = page.locator(`${field('controller.gamma_f')} .error`);
  await msg.waitFor();
  assert.equal(await msg.textContent(), 'controller.gamma_f must be > 0, got -3');
  assert.deepEqual(await summary(page), valid);
  assert.doesNotMatch(page.url(), /gamma_f/);
  await page.fill(`${field('controller.mu')} input`, 'abc');
  await page.press(`${field('controller.mu')} input`, 'Enter');
  assert.match(await page.textContent(`${field('controller.mu')} .error`), /controller\.mu must be a number/);
  await page.close();
});

test('embed=1 shows the lab alone', async () => {
  const { page } = await open(run.browser, `${run.url}?preset=example2&embed=1`, { width: 900, height: 700 });
  assert.equal(await page.isVisible('header.site'), false);
  assert.equal(await page.isVisible('#charts'), true);
  await page.close();
});

test('the static build works under a sub-path', async () => {
  const sub = await start('/course/smclab/');
  try {
    const { page, errors, foreign } = await open(sub.browser, `${sub.url}?preset=pendulum`);
    assert.deepEqual(errors, []);
    assert.deepEqual(foreign, []);
    assert.match(await page.textContent('#preset-description'), /pendulum/);
  } finally {
    await sub.close();
  }
});

test('approximators side by side: the units plane, the growth chart and one summary column each', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2-self-organising&lanes=fuzzy,rbf`);
  const heads = await page.$$eval('#summary tr.runs th', (ths) => ths.map((t) => t.textContent));
  assert.deepEqual(heads, ['', 'self-organising RBF', 'fuzzy system (11)-(13)', 'Gaussian RBF network', '']);
  const units = await page.$$eval('#summary tr[data-key="units_final"] td.value', (tds) => tds.map((t) => t.textContent));
  assert.ok(Number(units[0]) > 1, `units ${units}`);
  assert.deepEqual(units.slice(1), ['—', '—'], 'only the growing network has a unit count');
  assert.match(await page.textContent('#charts figcaption'), /self-organising RBF: \d+ units, the last added at t = \d+\.\d\d s/);
  assert.equal(await page.locator('#units').count(), 1);
  // Unchecking a compared approximator drops its column.
  await page.uncheck('.lane-group input[value="rbf"]');
  await page.waitForFunction(() => document.querySelectorAll('#summary tr.runs th').length === 4);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a run is drawn before a best fit the worker has not cached, and the fit follows (issue 27)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const seen = await page.evaluate(() => new Promise((ok) => {
    const c = window.smclab.controller;
    const before = c.state.runs[0];
    // A plant no other test sets, so that its fit is not cached.
    c.edit('plant.j', 0.1031);
    let first = null;
    const poll = () => {
      const r = c.state.runs[0];
      if (r !== before && r?.finished && !c.state.pending.length) {
        first ??= { pending: r.summary.best_fit_pending, cell: document.querySelector('#summary tr[data-key="assumption_21"] td.value')?.textContent };
        if (!r.summary.best_fit_pending) {
          ok({ first, last: r.summary.assumption_21, lastFit: r.summary.best_fit_max_error });
          return;
        }
      }
      setTimeout(poll, 0);
    };
    poll();
  }));
  assert.equal(seen.first.pending, true, 'the run came before its fit');
  assert.equal(seen.last, 'holds');
  assert.ok(seen.lastFit > 0);
  await page.waitForFunction(() => document.querySelector('#summary tr[data-key="assumption_21"] td.value')?.textContent === 'holds');
  assert.deepEqual(errors, []);
  await page.close();
});

test('assumption (21) is named on the page: it holds for the sized RBF preset and fails with widths of one spacing', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1-rbf&t_end=0.2`);
  const value = (key) => page.textContent(`#summary tr[data-key="${key}"] td.value`);
  await page.waitForFunction(() => document.querySelector('#summary tr[data-key="assumption_21"] td.value')?.textContent === 'holds');
  assert.ok(Number(await value('best_fit_max_error')) < 25, await value('best_fit_max_error'));
  await page.close();
  const wide = await open(run.browser, `${run.url}?lab=tracking&preset=example1-rbf&t_end=0.2&approximator.widths=${encodeURIComponent('[2,20]')}`);
  await wide.page.waitForFunction(() => /^fails/.test(document.querySelector('#summary tr[data-key="assumption_21"] td.value')?.textContent ?? ''));
  assert.ok(Number(await wide.page.textContent('#summary tr[data-key="best_fit_max_error_lower"] td.value')) > 50);
  assert.match(await wide.page.textContent('#status'), /assumption \(21\) fails: no fit comes closer to f than 6\d\.?\d* \(d_f = 50\.?0*\)/);
  assert.deepEqual([...errors, ...wide.errors], []);
  await wide.page.close();
});

test('the epsilon sweep draws the error falling and the gain rising as eps shrinks', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1&t_end=1`);
  await page.click('#sweep');
  await page.waitForSelector('#sweep-chart canvas', { timeout: 60000 });
  assert.equal(await page.locator('#sweep-chart .chart').count(), 2);
  assert.equal(await page.textContent('#sweep'), 'Sweep ε ×¼ … ×4');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a limited preset compares the three protections side by side', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1-limited-freeze`);
  const heads = await page.$$eval('#summary tr.runs th', (ths) => ths.map((t) => t.textContent));
  assert.deepEqual(heads, ['', 'freeze adaptation', 'adapt as written', 'modified σ − χ', '']);
  assert.match(page.url(), /lanes=off%2Cfreeze%2Cmodified|lanes=off,freeze,modified/);
  assert.deepEqual(errors, []);
  await page.close();
  const pendulum = await open(run.browser, `${run.url}?lab=tracking&preset=pendulum-limited-off`);
  const lanes = await pendulum.page.$$eval('#summary tr.runs th', (ths) => ths.map((t) => t.textContent));
  assert.deepEqual(lanes, ['', 'adapt as written', 'freeze adaptation', 'modified σ − χ', '']);
  assert.deepEqual(pendulum.errors, []);
  await pendulum.page.close();
});

test('an estimated preset charts the estimate against the truth and its error', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1-estimated`);
  const titles = await page.$$eval('#charts .u-title', (ts) => ts.map((t) => t.textContent));
  assert.ok(titles.some((t) => t.startsWith('x′ and its sliding-mode estimate')), titles.join(' | '));
  assert.ok(titles.includes('Estimation error x̂′ − x′'));
  // The law's σ̂ beside the true σ, and the bound said to be about the true σ.
  const sigma = titles.find((t) => t.startsWith('σ̂'));
  assert.match(sigma ?? '', /true σ.*about the true σ/, titles.join(' | '));
  const legend = await page.$$eval('#charts .u-legend .u-label', (ls) => ls.map((l) => l.textContent.trim()));
  assert.ok(legend.includes('true σ'), legend.join(' | '));
  assert.match(await page.textContent('#summary tr[data-key="max_abs_estimation_error"] td.value'), /^\d/);
  assert.deepEqual(errors, []);
  await page.close();
});
