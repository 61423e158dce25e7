// Browser tests of issue 28, item 3: predict, commit, run. A lesson step with a question does
// not run until the student commits a prediction; the prediction is shown beside the result;
// the lesson's record (predictions, results, goals) is saved as JSON and printed; a goal line
// says how a run that left its model ended; a link to a lesson loaded from a file says that
// it cannot carry it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { start, open } from './browser.mjs';
import { endedEarly } from '../../www/lessons/panel.js';
import { fmt } from '../../www/format.js';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const goal = (page, want) => page.waitForFunction((w) => document.querySelector('#lesson-panel')?.dataset.goal === w, want, { timeout: 30000 });
const param = (page, key) => new URL(page.url()).searchParams.get(key);

test('a run that left its model is named with its time', () => {
  assert.equal(endedEarly({ status: 'completed' }), null);
  assert.equal(endedEarly({ status: 'diverged', at_s: 0.016, variable: 'x' }), `the run diverged at t = ${fmt(0.016)} s: x left its range`);
  assert.equal(endedEarly({ status: 'step_past_stability_limit', at_s: 3.02, method: 'rk4', lambda_dt: 3.1, limit: 2.785, dt_max: 1e-4 }),
    `the run stopped at t = ${fmt(3.02)} s: the step left rk4's stability limit (|λ| dt = ${fmt(3.1)} against ${fmt(2.785)})`);
  assert.equal(endedEarly({ status: 'stopped_at_limit', at_s: 20, limit: 't_max' }), `the run stopped at t = ${fmt(20)} s, at its t_max`);
});

test('the first step opens a lesson whose question waits for a committed prediction, shown beside the result', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`, undefined, { more: false });
  const runsBefore = await page.evaluate(() => window.smclab.controller.state.runs[0]);
  await page.click('#first-step-start');
  await page.waitForSelector('#lesson-guess');
  // Nothing runs yet: the step's setting (gamma_f = 10) is not applied, the commit waits.
  assert.equal(await page.isDisabled('#lesson-commit'), true);
  assert.equal(await page.evaluate(() => window.smclab.controller.state.config.controller.gamma_f), 5000);
  assert.equal(param(page, 'controller.gamma_f'), null);
  assert.equal(await page.evaluate((r) => window.smclab.controller.state.runs[0] === r || window.smclab.controller.state.runs[0]?.summary?.steps === r?.summary?.steps, runsBefore), true);
  assert.equal(await page.isVisible('#lesson-run'), false);
  assert.equal(await page.getAttribute('#lesson-panel', 'data-goal'), 'pending');
  // What to look for would give the answer away: it waits for the run too.
  await page.waitForTimeout(300);
  assert.equal(await page.isVisible('#lesson-look'), false);
  await page.fill('#lesson-guess', 'x still follows x_d, a little worse.');
  assert.equal(await page.isDisabled('#lesson-commit'), false);
  await page.click('#lesson-commit');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.gamma_f') === '10');
  await goal(page, 'unmet');
  // The prediction beside the result, and the question answered stays answered.
  assert.equal(await page.isVisible('#lesson-yours'), true);
  assert.match(await page.textContent('#lesson-yours'), /You predicted\. x still follows x_d, a little worse\./);
  assert.equal(await page.isVisible('#lesson-guess'), false);
  assert.equal(await page.isVisible('#lesson-run'), true);
  // The record: saved as JSON with the prediction, the result and the goal.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#lesson-save-record')]);
  assert.equal(download.suggestedFilename(), 'lesson-record-tracking-adaptation.json');
  const record = JSON.parse(readFileSync(await download.path(), 'utf8'));
  assert.equal(record.lesson, 'tracking-adaptation');
  assert.equal(record.source, 'built-in');
  const s1 = record.steps.find((s) => s.step === 1);
  assert.equal(s1.prediction, 'x still follows x_d, a little worse.');
  assert.match(s1.question, /gamma_f = 10/);
  assert.equal(s1.result.outcome.status, 'completed');
  assert.deepEqual(s1.result.changed, { 'controller.gamma_f': 10 });
  assert.equal(s1.goal.met, false);
  assert.match(s1.goal.report, /^Not yet: rms e is/);
  // Printed: a page of its own with the prediction, the rest of the page hidden.
  const printed = await page.evaluate(() => new Promise((ok) => {
    window.print = () => {
      const sheet = document.querySelector('#lesson-record');
      const shown = [...document.body.children].filter((c) => getComputedStyle(c).display !== 'none').map((c) => c.id);
      ok({ text: sheet?.textContent ?? '', cls: document.body.className, shown });
      window.dispatchEvent(new Event('afterprint'));
    };
    document.querySelector('#lesson-print-record').click();
  }));
  assert.match(printed.text, /Lesson record: Adaptation/);
  assert.match(printed.text, /Prediction: x still follows x_d, a little worse\./);
  assert.match(printed.text, /Goal: .*Not met\./);
  assert.match(printed.cls, /print-record/);
  assert.equal(await page.evaluate(() => document.querySelector('#lesson-record')), null, 'gone after printing');
  assert.deepEqual(errors, []);
  await page.close();
});

test('a goal line names how the run ended when it stopped short (RK4 past its stability limit)', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2&lesson=tracking-step-size&step=1`);
  await page.fill('#lesson-guess', 'It will still track.');
  await page.click('#lesson-commit');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('dt') === '0.00015');
  await goal(page, 'unmet');
  assert.match(await page.textContent('#goal-status'), /^The run stopped at t = 3\.\d+ s: the step left rk4's stability limit .* Not yet: /);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a link to a lesson loaded from a file says it cannot carry it, and the file opens it at its step', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'smclab-lesson-'));
  const mine = JSON.parse(readFileSync('lessons/vss-gao-band.json', 'utf8'));
  mine.id = 'my-band';
  mine.title = 'My own band lesson';
  writeFileSync(join(dir, 'mine.json'), JSON.stringify(mine));
  const context = await run.browser.newContext();
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(run.url).origin });
  const page = await context.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(`${run.url}?lab=vss`);
  await page.waitForSelector('.lab[data-run="done"]');
  await page.setInputFiles('#import-file', join(dir, 'mine.json'));
  await page.waitForFunction(() => document.querySelector('#lesson-panel h2')?.textContent === 'Lesson: My own band lesson');
  await page.click('#lesson-next');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '2');
  assert.equal(param(page, 'lessonfile'), '1');
  // Copy link says what the link leaves behind.
  await page.click('#copy-link');
  await page.waitForFunction(() => /which a link cannot carry: send the lesson's file with it/.test(document.querySelector('#config-error').textContent));
  const link = page.url();
  await context.close();
  // The link opened elsewhere: it says so, keeps the page, and the file opens the step.
  const again = await open(run.browser, link);
  await again.page.waitForFunction(() => /names the lesson my-band, step 2, which was loaded from a file: a link cannot carry a lesson from a file/.test(document.querySelector('#config-error').textContent));
  assert.equal(await again.page.isVisible('#lesson-panel'), false);
  await again.page.setInputFiles('#import-file', join(dir, 'mine.json'));
  await again.page.waitForFunction(() => /^Step 2 of 2: /.test(document.querySelector('#lesson-panel h3')?.textContent ?? ''));
  assert.deepEqual(errors, []);
  assert.deepEqual(again.errors, []);
  await again.page.close();
});
