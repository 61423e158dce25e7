// Browser tests of the link and the history (issue 13, part 2): a preset or parameter change
// adds a history entry so Back undoes it, the speed rides in the link, and Copy link copies
// the link to the run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, waitDone } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const mu = (page) => page.inputValue('.field[data-path="controller.mu"] input');

test('Back undoes a parameter change and a preset change, Forward redoes them', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const first = await mu(page);
  await page.fill('.field[data-path="controller.mu"] input', '77');
  await page.press('.field[data-path="controller.mu"] input', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.mu') === '77');
  await waitDone(page);
  await page.selectOption('#preset', 'example2');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('preset') === 'example2');
  await waitDone(page);
  await page.goBack();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('preset') === 'example1');
  await page.waitForFunction(() => document.querySelector('#preset').value === 'example1');
  await waitDone(page);
  assert.equal(await mu(page), '77');
  await page.goBack();
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('controller.mu'));
  await page.waitForFunction((v) => document.querySelector('.field[data-path="controller.mu"] input').value === v, first);
  await waitDone(page);
  await page.goForward();
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.mu') === '77');
  await page.waitForFunction(() => document.querySelector('.field[data-path="controller.mu"] input').value === '77');
  await waitDone(page);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the speed rides in the link, and Copy link copies it', async () => {
  const context = await run.browser.newContext();
  await context.grantPermissions(['clipboard-read', 'clipboard-write'], { origin: new URL(run.url).origin });
  const page = await context.newPage();
  await page.goto(`${run.url}?lab=abs&preset=abs-dry-smc&speed=0.1`);
  await page.waitForSelector('.lab[data-run="done"]');
  assert.equal(await page.inputValue('#speed'), '0.1');
  await page.selectOption('#speed', '1');
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('speed'));
  await page.click('#copy-link');
  await page.waitForFunction(() => /^Link copied: /.test(document.querySelector('#config-error').textContent));
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), page.url());
  await context.close();
});
