// Browser end-to-end tests of the discrete VSS tab of the built page (dist/).
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const cell = (page, law, col) => page.evaluate(([l, c]) => document.querySelector(`#summary tr[data-key="${l}"]`).children[c].textContent, [law, col]);

test('the VSS tab draws the phase plane and the laws reach as the report says', async () => {
  const { page, errors, foreign } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  // The phase plane has ink: more than a few distinct pixels.
  const inked = await page.evaluate(() => {
    const c = document.querySelector('#phase-plane');
    const d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 3; i < d.length; i += 4) if (d[i] > 0) n++;
    return n;
  });
  assert.ok(inked > 5000, `only ${inked} pixels drawn`);
  assert.equal(await cell(page, 'equivalent', 1), '1', 'u_eq reaches in one step');
  assert.match(await page.textContent('#summary tr[data-key="continuous"]'), /σ drift 0 from σ\(0\)/);
  await page.close();
});

test('the continuous row says why the companion is left out, and is gone when it is off (issue 24)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-eq&surface.s=${encodeURIComponent('[1,0]')}`);
  const row = page.locator('#summary tr[data-key="continuous"]');
  await row.waitFor();
  assert.match(await row.textContent(), /left out: S B_c = 0e0 is singular.*the discrete laws run/);
  assert.equal(await cell(page, 'equivalent', 1), '1', 'u_eq still reaches in one step');
  assert.doesNotMatch(await page.textContent('#charts'), /u_eq \(4\), u_eq \(4\)/);
  await page.goto(`${run.url}?lab=vss&preset=vss-double-integrator-eq&continuous.enabled=false`);
  await page.locator('#summary tr[data-key="equivalent"]').waitFor();
  await page.waitForFunction(() => document.querySelector('#status')?.textContent.includes('done'));
  assert.equal(await page.locator('#summary tr[data-key="continuous"]').count(), 0);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the compared laws run without the continuous companion, which the charted law alone draws (issue 27)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  const runs = await page.evaluate(() => window.smclab.controller.state.runs.map((r) => ({
    key: r.key, traces: r.buffers.length, continuous: r.summary.continuous_outcome ? r.summary.continuous_outcome.status : null,
  })));
  assert.equal(runs.length, 4);
  assert.deepEqual(runs[0], { key: 'gao', traces: 2, continuous: 'completed' });
  for (const r of runs.slice(1)) assert.deepEqual({ traces: r.traces, continuous: r.continuous }, { traces: 1, continuous: null }, r.key);
  // (tests/vss_presets.rs: a law's own figures do not depend on its companion.)
  assert.match(await page.textContent('#summary tr[data-key="continuous"]'), /σ drift/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('clicking in the phase plane sets the initial state and re-runs', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-eq`);
  const before = await cell(page, 'gao', 1);
  const box = await page.locator('#phase-plane').boundingBox();
  await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.3);
  await page.waitForFunction(() => new URL(location.href).searchParams.has('x0'));
  const x0 = JSON.parse(new URL(page.url()).searchParams.get('x0'));
  assert.equal(x0.length, 2);
  assert.equal(await page.inputValue('.field[data-path="x0.0"] input'), String(x0[0]));
  assert.notEqual(await cell(page, 'gao', 1), before, 'the Gao reaching step did not change');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a bad q shows the rule beside the field', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=vss&preset=vss-dc-motor-gao`);
  await page.fill('.field[data-path="controller.q"] input', '500');
  await page.press('.field[data-path="controller.q"] input', 'Enter');
  const msg = page.locator('.field[data-path="controller.q"] .error');
  await msg.waitFor();
  assert.match(await msg.textContent(), /controller\.q must satisfy 1 - q T > 0 \(q < 100\), got 500/);
  await page.close();
});

test('matrices typed in: a 4th-order plant runs, S with S B = 0 is refused with its message', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  const input = (path) => `.field[data-path="${path}"] input, .field[data-path="${path}"] select`;
  const enter = async (path, text) => {
    await page.fill(input(path), text);
    await page.dispatchEvent(input(path), 'change');
  };
  // A then B, one field at a time: the refused A (B has the old size) is kept as the draft.
  await enter('plant.a', '[[0,1,0,0],[0,0,1,0],[0,0,0,1],[0,0,0,0]]');
  await page.locator('.field[data-path="plant.b"] .error').waitFor();
  await enter('plant.b', '[0,0,0,1]');
  await page.waitForFunction(() => document.querySelectorAll('#pair option').length === 6);
  assert.equal(await page.inputValue('.field[data-path="surface.sliding_poles.2"] input'), '-2');
  assert.equal(await page.textContent('.field[data-path="plant.b"] .error'), '');
  // As a discrete pair B = e4 and S = e1 give S B = 0 exactly.
  await page.selectOption('.field[data-path="plant.discrete"] select', 'true');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('plant.discrete') === 'true');
  // The sampled laws need (A_c, B_c): left out of the overlay with the reason.
  await page.waitForFunction(() => /left out: controller\.kind must be equivalent or gao/.test(document.querySelector('#config-error').textContent));
  await enter('surface.s', '[1,0,0,0]');
  const msg = page.locator('.field[data-path="surface.s"] .error');
  await msg.waitFor();
  assert.match(await msg.textContent(), /surface\.s must make S B invertible/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the phase plane legend sits below the plot, off the trajectories', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  const m = await page.evaluate(() => {
    const c = document.querySelector('#phase-plane');
    return { plotBottom: Number(c.dataset.plotBottom), legendTop: Number(c.dataset.legendTop), height: c.getBoundingClientRect().height };
  });
  assert.ok(m.legendTop > m.plotBottom + 20, JSON.stringify(m));
  assert.ok(m.legendTop < m.height, JSON.stringify(m));
  await page.close();
});

test('two inputs: both σ components per law, u per input with Kotta\'s box, both switching lines (issue 24)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-two-input-eq`);
  await page.waitForFunction(() => document.querySelector('#status')?.textContent.includes('done'));
  assert.equal(await cell(page, 'equivalent', 1), '1', 'u_eq reaches both σ in one step');
  const titles = await page.$$eval('#charts .u-title', (ts) => ts.map((t) => t.textContent));
  assert.ok(titles.some((t) => /2 components, one per input/.test(t)), titles.join(' | '));
  assert.ok(titles.some((t) => /per input/.test(t) && t.startsWith('u_k')), titles.join(' | '));
  const legend = await page.$$eval('#charts .u-legend .u-label', (ls) => ls.map((l) => l.textContent.trim()));
  for (const l of ['u_eq (4) σ1', 'u_eq (4) σ2', 'u1_k', 'u2_k', 'Kotta low2']) assert.ok(legend.includes(l), `${l} in ${legend.join(' | ')}`);
  assert.match(await page.textContent('.plane-host'), /switching lines of the 2 rows of S/);
  // σ final is the vector of both components.
  assert.match(await cell(page, 'equivalent', 6), /^\[.*, .*\]$/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a re-run keeps the charts and redraws them; a change of their shape rebuilds them', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-dc-motor-gao`);
  // Mark the charts on screen, re-run with another seed, and see the marked ones redrawn.
  const marked = () => page.evaluate(() => [...document.querySelectorAll('#charts .chart')].map((c) => c.dataset.mark ?? null));
  await page.evaluate(() => document.querySelectorAll('#charts .chart').forEach((c, i) => { c.dataset.mark = String(i); }));
  const ink = () => page.evaluate(() => {
    const c = document.querySelector('#charts .chart canvas');
    return c.toDataURL();
  });
  const before = await ink();
  await page.evaluate(() => { const c = window.smclab.controller; c.edit('x0', c.state.config.x0.map((v) => v / 2)); });
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run === 'done' && new URL(location.href).searchParams.has('x0'));
  assert.deepEqual(await marked(), ['0', '1'], 'the same two charts');
  assert.notEqual(await ink(), before, 'drawn with the new run');
  // Another law charted: other series, so new charts.
  await page.selectOption('.field[data-path="controller.kind"] select', 'equivalent');
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run === 'done' && new URL(location.href).searchParams.get('controller.kind') === 'equivalent');
  assert.deepEqual(await marked(), [null, null], 'built afresh');
  assert.deepEqual(errors, []);
  await page.close();
});
