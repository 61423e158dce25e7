// Browser test of the integrators on the page (issues 14 and 27): the integrator is a field
// of the tracking form, described by the schema; ROS34PW2, the default, and Dormand-Prince run
// in a small fraction of RK4's steps, the summary shows the steps, rejections and smallest
// step, the tolerances appear only for the error-controlled methods, and the link keeps the
// choice.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, summary, waitDone } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const field = (path) => `.field[data-path="${path}"]`;

test('the tracking lab runs ROS34PW2 by default; RK4 and Dormand-Prince are one choice away and the link keeps them', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?preset=example2`);
  await waitDone(page);
  const ros = await summary(page);
  assert.equal(ros.integrator, 'rosenbrock');
  const rosSteps = Number(ros.steps.replace(/[^0-9]/g, ''));
  assert.ok(rosSteps > 1000 && rosSteps < 100000, ros.steps);
  assert.equal(await page.isVisible(`${field('integrator.rtol')} input`), true);
  assert.doesNotMatch(page.url(), /integrator\.method=/);
  await page.selectOption(`${field('integrator.method')} select`, 'rk4');
  await page.waitForFunction(() => document.querySelector('#summary tr[data-key="steps"] td.value').textContent === '500000');
  await waitDone(page);
  const fixed = await summary(page);
  assert.equal(fixed.integrator, 'rk4');
  assert.equal(fixed.rejected_steps, '0');
  assert.equal(await page.isVisible(`${field('integrator.rtol')} input`), false);
  assert.match(page.url(), /integrator\.method=rk4/);
  await page.selectOption(`${field('integrator.method')} select`, 'dormand_prince');
  await page.waitForFunction(() => document.querySelector('#summary tr[data-key="steps"] td.value').textContent !== '500000');
  await waitDone(page);
  const adaptive = await summary(page);
  const steps = Number(adaptive.steps.replace(/[^0-9]/g, ''));
  assert.ok(steps > 1000 && steps < 100000, adaptive.steps);
  assert.ok(Number(adaptive.rejected_steps.replace(/[^0-9]/g, '')) > 0, adaptive.rejected_steps);
  // Its smallest step is shown (at the lab's tolerance it can be dt itself, the first step
  // tried, so it is not compared with RK4's).
  assert.match(adaptive.smallest_step_s, /\d/);
  assert.equal(await page.isVisible(`${field('integrator.rtol')} input`), true);
  assert.match(page.url(), /integrator\.method=dormand_prince/);
  // A bad tolerance is named beside its field and the last good run stays.
  await page.fill(`${field('integrator.rtol')} input`, '0');
  await page.press(`${field('integrator.rtol')} input`, 'Enter');
  await page.waitForFunction(() => document.querySelector('.field[data-path="integrator.rtol"] .error').textContent.length > 0);
  assert.match(await page.textContent(`${field('integrator.rtol')} .error`), /integrator\.rtol must be in/);
  assert.deepEqual(await summary(page), adaptive);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the ABS lanes run under Dormand-Prince too, with a steps column, in a tenth of the steps', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc&integrator.method=dormand_prince`);
  await waitDone(page);
  const cells = await page.$$eval('#summary td.steps', (tds) => tds.map((t) => t.textContent));
  assert.ok(cells.length >= 1, 'a steps column');
  for (const c of cells) {
    const steps = Number(c.split(' ')[0].replace(/[^0-9]/g, ''));
    assert.ok(steps > 500 && steps < 8000, c);
  }
  const distance = await page.textContent('#summary tr[data-key="sliding_mode"] td.distance');
  assert.match(distance, /^34\.5\d* m$/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a Dormand-Prince run plays at the speed asked, not at its steps\' pace', async () => {
  // The worker owes a played run simulated time; were it owed steps of dt, a run whose steps
  // are ten times longer would play ten times too fast (measured: x60 asked x10).
  const { page, errors } = await open(run.browser, `${run.url}?lab=abs&preset=abs-snow-smc&speed=2&integrator.method=dormand_prince`);
  await waitDone(page);
  await page.click('#play');
  await page.waitForFunction(() => {
    const s = window.smclab.controller.state;
    return s.playing && s.play && !s.pending.length && s.runs[0] && !s.runs[0].finished && s.runs[0].time > 0.2;
  });
  const t0 = await page.evaluate(() => [performance.now(), window.smclab.controller.state.runs[0].time]);
  await page.waitForTimeout(1500);
  const t1 = await page.evaluate(() => [performance.now(), window.smclab.controller.state.runs[0].time]);
  const rate = (t1[1] - t0[1]) / ((t1[0] - t0[0]) / 1000);
  // Owed steps, the run would play at x12 here. The test asks only that it plays and is not
  // ahead of x2: below x2 it may fall behind on a loaded machine (the page then says so), and
  // the speed reached is measured by `npm run bench`, not here.
  assert.ok(rate > 0.2 && rate < 2.6, `played at x${rate.toFixed(2)}`);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a step past RK4\'s stability limit stops the run and says so by name, with the step it needs', async () => {
  const eps = 'controller.eps1=12.5&controller.eps2=25&controller.eps3=12.5&controller.eps4=12.5';
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2&t_end=4&integrator.method=rk4&${eps}`);
  await page.waitForFunction(() => /stability limit/.test(document.querySelector('#status')?.textContent ?? ''), null, { timeout: 60000 });
  const status = await page.textContent('#status');
  assert.match(status, /stopped at t = 3\.\d+ s: the step is past RK4's stability limit on the σ mode \(\|λ\| dt = 2\.78\d+ > 2\.7853, which needs dt ≤ 2\.0+e-5 s\)/);
  assert.ok(await page.$eval('#summary', (t) => t.classList.contains('diverged')));
  // The table shows four figures: the limit itself, 2.785, or more.
  const lambda = Number(await page.textContent('#summary tr[data-key="max_lambda_dt"] td.value'));
  assert.ok(lambda >= 2.785, String(lambda));
  assert.deepEqual(errors, []);
  await page.close();
});
