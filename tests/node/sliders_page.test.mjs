// Browser tests of issue 28, items 1 and 2: every live field has a range control beside its
// box (the schema's span, a log scale where it says so, the value shown, arrow keys step
// it); dragging re-runs the whole run when stopped and changes the playing run from its
// current state; a lab opens on its key knobs with the rest folded under "More", and on one
// sentence and one button that starts its first lesson.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, waitDone, summary } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const slider = (path) => `.slider[data-path="${path}"] input[type="range"]`;
const box = (path) => `.field[data-path="${path}"] input`;
const config = (page, path) => page.evaluate((path) => path.split('.').reduce((o, k) => o?.[k], window.smclab.controller.state.config), path);

/** Drags the slider of `path` from its knob by `dx` pixels in `moves` mouse moves. */
async function drag(page, path, dx, moves = 12) {
  const b = await page.locator(slider(path)).boundingBox();
  const x0 = b.x + b.width * Number(await page.inputValue(slider(path))) / 200;
  const y = b.y + b.height / 2;
  await page.mouse.move(x0, y);
  await page.mouse.down();
  for (let i = 1; i <= moves; i++) await page.mouse.move(x0 + (dx * i) / moves, y);
  await page.mouse.up();
}

test('every live field of every lab has a slider on the schema\'s span, labelled and showing its value', async () => {
  for (const lab of ['tracking', 'vss', 'abs']) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}`);
    const report = await page.evaluate((lab) => {
      const fields = window.smclab.controller.fields;
      return fields.filter((f) => f.group && ['number', 'integer', 'optional'].includes(f.kind) && (f.live || f.slider)).map((f) => {
        const r = document.querySelector(`.slider[data-path="${f.path}"] input[type="range"]`);
        return { path: f.path, live: !!f.live, has: !!r, label: r?.getAttribute('aria-label') ?? '', text: r?.getAttribute('aria-valuetext') ?? '', log: !!f.slider?.log };
      });
    }, lab);
    assert.ok(report.length >= 7, `${lab}: ${report.length} sliders`);
    for (const r of report) {
      assert.ok(r.has, `${lab}: ${r.path} has a slider`);
      assert.match(r.label, /slider/, `${lab}: ${r.path} is labelled`);
      if (r.log) assert.match(r.label, /logarithmic/);
    }
    assert.deepEqual(errors, []);
    await page.close();
  }
  // The value beside its knob: mu = 250 on the log span 1 to 1000 sits at log(250)/log(1000).
  const { page } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  assert.equal(Number(await page.inputValue(slider('controller.mu'))), Math.round(200 * Math.log(250) / Math.log(1000)));
  assert.equal(await page.getAttribute(slider('controller.mu'), 'aria-valuetext'), '250 1/s');
  // u_max is none in Example 1: the slider says so, at its end.
  assert.equal(await page.getAttribute(slider('controller.u_max'), 'aria-valuetext'), 'none');
  await page.close();
});

test('arrow keys step a slider and the stopped run re-runs to its end with the new value', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const before = (await summary(page)).max_abs_e;
  await page.focus(slider('controller.mu'));
  await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => window.smclab.controller.state.config.controller.mu !== 250);
  await waitDone(page);
  const mu = await config(page, 'controller.mu');
  // One position left of 250's (160 of 200 on the log span 1 to 1000), to three digits.
  assert.equal(mu, Number((1000 ** (159 / 200)).toPrecision(3)));
  assert.equal(await page.inputValue(box('controller.mu')), String(mu));
  assert.equal(new URL(page.url()).searchParams.get('controller.mu'), String(mu));
  assert.notEqual((await summary(page)).max_abs_e, before, 'the run was made again');
  assert.equal(await page.evaluate(() => window.smclab.controller.state.runs[0].finished), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a drag while stopped re-runs with the value where it ends, one history entry a drag', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao`);
  const entries = await page.evaluate(() => window.history.length);
  await drag(page, 'controller.q', -60);
  await page.waitForFunction(() => !window.smclab.controller.busy());
  await waitDone(page);
  const q = await config(page, 'controller.q');
  assert.ok(q < 5, `q went down: ${q}`);
  // The box, the slider and the run agree on the last value.
  assert.equal(Number(await page.inputValue(box('controller.q'))), q);
  const pos = Number(await page.inputValue(slider('controller.q')));
  assert.equal(Number(Math.round(200 * Math.log(q / 0.1) / Math.log(1000))), pos);
  assert.equal(await page.evaluate(() => window.history.length), entries + 1, 'one entry for the whole drag');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a drag while playing changes a live field from the current state, without a restart', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2&speed=0.5`);
  await page.click('#play');
  await page.waitForFunction(() => {
    const s = window.smclab.controller.state;
    return s.playing && s.play && !s.pending.length && s.runs[0] && s.runs[0].time > 0.3;
  });
  const t = await page.evaluate(() => window.smclab.controller.state.runs[0].time);
  await drag(page, 'controller.gamma_f', -40, 6);
  await page.waitForFunction(() => /changed at t = /.test(document.querySelector('#config-error').textContent));
  await page.waitForFunction(() => !window.smclab.controller.busy());
  const s = await page.evaluate(() => ({ playing: window.smclab.controller.state.playing, time: window.smclab.controller.state.runs[0].time }));
  assert.equal(s.playing, true);
  assert.ok(s.time >= t, 'the run went on');
  assert.ok(await config(page, 'controller.gamma_f') < 5000);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a slider of a lab with no live field re-runs the stop (ABS: the initial speed)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc`);
  const stops = () => page.evaluate(() => JSON.stringify(window.smclab.controller.state.runs.map((r) => r.summary)));
  const before = await stops();
  await page.focus(slider('v0_kmh'));
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowLeft');
  await page.waitForFunction(() => !window.smclab.controller.busy() && window.smclab.controller.state.config.v0_kmh < 100);
  await waitDone(page);
  assert.ok(await config(page, 'v0_kmh') < 100);
  assert.notEqual(await stops(), before, 'the stops were made again');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a lab opens on its key knobs, the rest folded under More, and on its first step', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`, undefined, { more: false });
  const keys = await page.evaluate(() => [...document.querySelectorAll('.key-knobs .field')].map((r) => r.dataset.path));
  assert.ok(keys.length >= 3 && keys.length <= 6, keys.join());
  assert.ok(keys.includes('controller.mu'));
  assert.equal(await page.isVisible(box('controller.mu')), true);
  // A field that is not key is folded, and More opens it (and rides in the link).
  assert.equal(await page.isVisible(box('controller.s.0')), false);
  await page.click('details.more > summary');
  assert.equal(await page.isVisible(box('controller.s.0')), true);
  await page.waitForFunction(() => new URL(location.href).searchParams.get('more') === '1');
  // The first step: one sentence and one button that opens the lab's first lesson.
  assert.match(await page.textContent('#first-step .first-step-intro'), /^[A-Z][^.]+\.$/);
  await page.click('#first-step-start');
  await page.waitForFunction(() => window.smclab.controller.state.lesson?.id === 'tracking-adaptation');
  await page.waitForSelector('#lesson-panel:not([hidden])');
  assert.equal(await page.isVisible('#first-step'), false, 'the first step gives way to the lesson');
  assert.equal(await page.inputValue('#lesson'), 'tracking-adaptation');
  assert.deepEqual(errors, []);
  await page.close();
  // A link with more=1 opens the fold.
  const again = await open(run.browser, `${run.url}?lab=vss&more=1`, undefined, { more: false });
  assert.equal(await again.page.evaluate(() => document.querySelector('details.more').open), true);
  await again.page.close();
});
