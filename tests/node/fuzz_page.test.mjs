// Issue 25, item 8: the page under a storm of edits, and a worker that dies midway. Counts in
// docs/testing.md.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, waitDone } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run.close(); });

test('100 edits within a second, some invalid, end in the last one run', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const values = await page.evaluate(async () => {
    const input = document.querySelector('.field[data-path="controller.gamma_f"] input');
    const typed = [];
    // A fixed pseudo-random sequence: valid gains, and now and then a refusal.
    let s = 12345;
    const next = () => { s = (s * 1103515245 + 12345) % 2147483648; return s / 2147483648; };
    for (let i = 0; i < 100; i++) {
      const r = next();
      const v = r < 0.1 ? '-5' : r < 0.15 ? 'abc' : r < 0.2 ? '' : String(Math.round(500 + 8000 * next()));
      input.value = i === 99 ? '4321' : v;
      typed.push(input.value);
      input.dispatchEvent(new Event('input', { bubbles: true }));
      input.dispatchEvent(new Event('change', { bubbles: true }));
      await new Promise((ok) => setTimeout(ok, 8));
    }
    return typed;
  });
  assert.equal(values.length, 100);
  assert.ok(values.filter((v) => v === '-5' || v === 'abc' || v === '').length > 5, 'some edits were refusals');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.gamma_f') === '4321', null, { timeout: 30000 });
  await page.click('#instant');
  await waitDone(page);
  assert.equal(await page.inputValue('.field[data-path="controller.gamma_f"] input'), '4321');
  assert.doesNotMatch(await page.textContent('#config-error'), /gamma_f/, 'the last edit is valid: no error left standing');
  assert.doesNotMatch(await page.textContent('body'), /The page stopped/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a worker that dies midway is named, restarted, and the next edit runs', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  await page.click('#play');
  const [worker] = page.workers();
  assert.ok(worker, 'the simulation worker');
  // An exception inside the worker, as a crash would raise.
  await worker.evaluate(() => { setTimeout(() => { throw new Error('killed by the test'); }, 0); });
  await page.waitForFunction(() => /simulation worker stopped|simulator restarted/.test(document.body.textContent), null, { timeout: 20000 });
  // The next edit runs on the fresh worker.
  await page.fill('.field[data-path="controller.gamma_f"] input', '3000');
  await page.press('.field[data-path="controller.gamma_f"] input', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.gamma_f') === '3000');
  await page.click('#instant');
  await waitDone(page);
  const value = await page.textContent('#summary td.value');
  assert.ok(value && value !== '—', value);
  // The console error of the dying worker is the test's own; nothing else.
  assert.deepEqual(errors.filter((e) => !/killed by the test/.test(e)), []);
  await page.close();
});
