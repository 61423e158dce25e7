// Browser tests of the lessons (issue 13, part 1): a lesson opens from its link, its step's
// goal is checked from the run's summary when the run ends (not met at the start, met after
// the student's change, refused for a change outside the allowed fields), the steps and the
// picker ride in the link and the history, another lab's lesson opens that lab, every lab has
// a lesson whose solution reaches its goal on the page, and a course author's file loads.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const goal = (page, want) => page.waitForFunction((w) => document.querySelector('#lesson-panel')?.dataset.goal === w, want, { timeout: 30000 });
const param = (page, key) => new URL(page.url()).searchParams.get(key);
/** Writes a prediction for the open step and commits it, which runs the step. */
const predict = async (page, text = 'It will settle.') => {
  await page.fill('#lesson-guess', text);
  await page.click('#lesson-commit');
};
const setField = async (page, path, value) => {
  await page.fill(`.field[data-path="${path}"] input`, value);
  await page.press(`.field[data-path="${path}"] input`, 'Enter');
};

test('a lesson step: its goal unmet at the start, met by the allowed change, refused outside it', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&lesson=vss-gao-band&step=1`);
  assert.equal(await page.isVisible('#lesson-panel'), true);
  assert.equal(await page.inputValue('#lesson'), 'vss-gao-band');
  // The question first: the goal waits for the prediction and the step's run.
  assert.equal(await page.getAttribute('#lesson-panel', 'data-goal'), 'pending');
  await predict(page);
  await goal(page, 'unmet');
  assert.match(await page.textContent('#goal-status'), /^Not yet: the measured band half-width is 0\.007567, it must be below 5\.000e-4\.$/);
  // What to look for shows once the step has run.
  assert.equal(await page.isVisible('#lesson-look'), true);
  await setField(page, 'controller.eps', '0.03');
  await goal(page, 'met');
  assert.equal(await page.textContent('#goal-status'), 'Goal reached.');
  await setField(page, 'period', '0.005');
  await goal(page, 'unmet');
  assert.match(await page.textContent('#goal-status'), /this goal allows no change of period/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('steps ride in the link and the history; the picker opens and closes lessons, and another lab\'s', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&lesson=vss-equivalent-control`);
  await predict(page);
  await goal(page, 'unmet');
  await page.click('#lesson-next');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '2');
  // Step 2 asks first: its settings wait for the prediction, then ride in the link.
  assert.equal(param(page, 'disturbance.kind'), null);
  await predict(page);
  await page.waitForFunction(() => new URL(location.href).searchParams.get('disturbance.kind') === 'constant');
  // Step 3, the last: S = [1, 0], whose continuous runs are left out with the reason.
  await page.click('#lesson-next');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '3');
  await predict(page);
  await page.waitForFunction(() => /left out: S B_c/.test(document.querySelector('#summary tr[data-key="continuous"]')?.textContent ?? ''));
  assert.equal(await page.isDisabled('#lesson-next'), true);
  // Back: step 3's question, step 2 as run, step 2's question, step 1.
  await page.goBack();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '3');
  await page.goBack();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '2' && new URL(location.href).searchParams.get('disturbance.kind') === 'constant');
  await page.goBack();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '2' && !new URL(location.href).searchParams.get('disturbance.kind'));
  await page.goBack();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('step') === '1');
  await page.waitForFunction(() => /Step 1 of 3/.test(document.querySelector('#lesson-panel h3').textContent));
  assert.equal(param(page, 'disturbance.kind'), null);
  await page.selectOption('#lesson', '');
  assert.equal(await page.isHidden('#lesson-panel'), true);
  assert.equal(param(page, 'lesson'), null);
  // Another lab's lesson: that lab's page opens on it.
  await page.selectOption('#lesson', 'abs-why-abs');
  await page.waitForURL(/lab=abs/);
  await page.waitForSelector('#lesson-panel:not([hidden])');
  assert.equal(param(page, 'lesson'), 'abs-why-abs');
  await predict(page);
  await goal(page, 'unmet');
  assert.deepEqual(errors, []);
  await page.close();
});

test('in every lab a lesson\'s solution reaches its goal on the page', async () => {
  for (const [lab, id, step] of [['tracking', 'tracking-limited', 1], ['abs', 'abs-target-slip', 1], ['vss', 'vss-sampled-sign', 1]]) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&lesson=${id}&step=${step}`);
    await predict(page);
    await goal(page, 'unmet');
    await page.click('.lesson-solution summary');
    await page.click('#lesson-solution');
    await goal(page, 'met');
    assert.deepEqual(errors, [], id);
    await page.close();
  }
});

test('a course author\'s lesson file loads, and a bad one is refused by name', async () => {
  const dir = mkdtempSync(join(tmpdir(), 'smclab-lesson-'));
  const mine = JSON.parse(readFileSync('lessons/vss-gao-band.json', 'utf8'));
  mine.id = 'my-band';
  mine.title = 'My own band lesson';
  writeFileSync(join(dir, 'mine.json'), JSON.stringify(mine));
  mine.steps[0].preset = 'example1';
  writeFileSync(join(dir, 'bad.json'), JSON.stringify(mine));
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss`);
  await page.setInputFiles('#import-file', join(dir, 'bad.json'));
  await page.waitForFunction(() => /bad\.json is not a valid lesson: steps\.0\.preset must name a preset of the vss lab/.test(document.querySelector('#config-error').textContent));
  await page.setInputFiles('#import-file', join(dir, 'mine.json'));
  await page.waitForFunction(() => document.querySelector('#lesson-panel h2')?.textContent === 'Lesson: My own band lesson');
  await predict(page);
  await goal(page, 'unmet');
  assert.equal(await page.inputValue('#lesson'), 'my-band');
  assert.deepEqual(errors, []);
  await page.close();
});
