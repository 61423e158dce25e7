// Browser tests of the charts' robustness (issue 13, part 5): near-constant, single-value and
// non-finite series of every magnitude draw without an exception or a hang, a chart that
// fails says so in its own box while the page goes on, and the page's frames survive it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, waitDone } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

test('near-constant, single-value and non-finite series draw in the charts of the page', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2`);
  const result = await page.evaluate(() => {
    const host = document.createElement('div');
    document.body.append(host);
    const chart = window.smclab.makeChart(host, { title: 'probe', yLabel: 'y', series: [{ label: 'a' }, { label: 'b' }] });
    const mags = [0, 5e-324, 1e-300, 1e-9, 0.33, 1, 60, 1e6, 1e15, 1e300, 1.7e308];
    const rels = [0, 1e-17, 1e-15, 1e-13, 1e-11, 1e-9, 1e-6];
    let n = 0;
    const failures = [];
    let seed = 7;
    const rnd = () => { seed = (seed * 1103515245 + 12345) % 2147483648; return seed / 2147483648; };
    for (const m of mags) for (const sign of [1, -1]) for (const r of rels) for (const len of [1, 2, 7]) {
      const mid = sign * m * (1 + rnd());
      const t = Float64Array.from({ length: len }, (_, i) => 0.33 + i * 1e-5);
      const a = Float64Array.from({ length: len }, (_, i) => mid + (i % 2 ? r : -r) * Math.abs(mid));
      const b = Float64Array.from({ length: len }, (_, i) => (i === 1 ? Infinity : i === 2 ? NaN : mid));
      chart.set([t, a, b], [t[0], t[len - 1]]);
      n += 1;
      const shown = host.querySelector('.view-error');
      if (!shown.hidden) failures.push({ mid, r, len, text: shown.textContent });
    }
    chart.destroy();
    host.remove();
    return { n, failures };
  });
  assert.equal(result.n, 462);
  assert.deepEqual(result.failures, []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('an axis of tiny relative width never stalls uPlot\'s ticks (the RangeError of the frozen run)', async () => {
  // theta_g resting on its bound of 150 with a 1e-8 wobble hung the page for seconds and threw
  // "RangeError: Invalid array length" from uPlot's tick loop; every offset and relative width
  // around uPlot's own flatness threshold (1e-10), on y and on a played x window.
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2`);
  const result = await page.evaluate(() => {
    const host = document.createElement('div');
    document.body.append(host);
    const chart = window.smclab.makeChart(host, { title: 'narrow', yLabel: 'y', series: [{ label: 'a' }] });
    const failures = [];
    let n = 0;
    for (const off of [1, -1, 0.33, 7, 150, -150, 1e4, 1e6, 1e9, 1e12]) {
      for (let k = -26; k <= -10; k++) {
        const rel = 10 ** (k / 2);
        for (const xw of [null, [0, 2], [off, off * (1 + rel)]]) {
          const t = Float64Array.from({ length: 6 }, (_, i) => (xw ? xw[0] + (i / 5) * (xw[1] - xw[0]) : i));
          const y = Float64Array.from({ length: 6 }, (_, i) => off * (1 + (i % 2 ? rel : -rel)));
          chart.set([t, y], xw && xw[1] > xw[0] ? xw : null);
          n += 1;
          const shown = host.querySelector('.view-error');
          if (!shown.hidden) failures.push({ off, rel, xw, text: shown.textContent.slice(0, 80) });
        }
      }
    }
    chart.destroy();
    host.remove();
    return { n, failures };
  });
  assert.equal(result.n, 10 * 17 * 3);
  assert.deepEqual(result.failures, []);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a chart whose drawing throws says so, and draws again with the next data (no frozen chart)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const result = await page.evaluate(async () => {
    const host = document.createElement('div');
    document.body.append(host);
    const chart = window.smclab.makeChart(host, { title: 'draw fails', yLabel: 'y', series: [{ label: 'a' }] });
    const t = Float64Array.from({ length: 50 }, (_, i) => i / 49);
    const pixels = () => host.querySelector('canvas').toDataURL();
    chart.set([t, t.map((v) => v * v)]);
    const first = pixels();
    // A kept run without columns: the scale's range and the draw hook throw inside uPlot's
    // commit, as any fault in drawing would.
    chart.set([t, t.map((v) => v)], null, [{ data: null, colour: '#000' }]);
    const shown = !host.querySelector('.view-error').hidden;
    // The next data draws: the chart is not stuck in its failed commit.
    chart.set([t, t.map((v) => 1 - v)]);
    await new Promise((ok) => requestAnimationFrame(() => requestAnimationFrame(ok)));
    const after = pixels();
    // A resize draws too (a stuck plot would ignore it).
    window.dispatchEvent(new Event('resize'));
    const hidden = host.querySelector('.view-error').hidden;
    chart.destroy();
    host.remove();
    return { shown, changed: after !== first, hidden };
  });
  assert.deepEqual(result, { shown: true, changed: true, hidden: true });
  // The failure reached the console, once, through the chart's own report.
  assert.equal(errors.length, 1);
  assert.match(errors[0], /chart draw fails/);
  await page.close();
});

test('a chart that fails says so in its box, and the page goes on', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const text = await page.evaluate(() => {
    const host = document.createElement('div');
    document.body.append(host);
    const chart = window.smclab.makeChart(host, { title: 'broken', yLabel: 'y', series: [{ label: 'a' }] });
    chart.set('not columns');
    return host.querySelector('.view-error').hidden ? '' : host.querySelector('.view-error').textContent;
  });
  assert.match(text, /^This chart could not be drawn: .+ The run goes on/);
  // The page's own views and controls still work: a run plays to its end.
  await page.click('#play');
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run === 'playing');
  await page.click('#instant');
  await waitDone(page);
  // The failure reached the console too (so that the other tests see any such bug).
  assert.equal(errors.length, 1);
  assert.match(errors[0], /chart broken/);
  await page.close();
});

test("a view that throws is reported above the views, and the page's frames go on", async () => {
  const { page } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  // Break the phase plane's canvas for one draw: its context throws.
  await page.evaluate(() => {
    const c = document.querySelector('#phase-plane');
    c.getContext = () => { throw new Error('no canvas today'); };
  });
  await page.click('#reset');
  await page.waitForSelector('#view-error:not([hidden])');
  assert.match(await page.textContent('#view-error'), /A view could not be drawn: no canvas today\. The simulation goes on/);
  // Frames go on: the status line still follows a run played to its end.
  await page.click('#instant');
  await waitDone(page);
  const frames = await page.evaluate(() => new Promise((ok) => { let n = 0; const f = () => (++n < 10 ? requestAnimationFrame(f) : ok(n)); requestAnimationFrame(f); }));
  assert.equal(frames, 10);
  await page.close();
});
