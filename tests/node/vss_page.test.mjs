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
  assert.match(await page.textContent('#summary tr[data-key="continuous"]'), /σ drift 0 /);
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
  await page.fill('#matrix-a', '[[0,1,0,0],[0,0,1,0],[0,0,0,1],[0,0,0,0]]');
  await page.fill('#matrix-b', '[0,0,0,1]');
  await page.press('#matrix-b', 'Enter');
  await page.dispatchEvent('#matrix-b', 'change');
  await page.waitForFunction(() => document.querySelectorAll('#pair option').length === 6);
  assert.equal(await page.inputValue('.field[data-path="surface.sliding_poles.2"] input'), '-2');
  assert.equal(await page.textContent('#matrices .error'), '');
  // As a discrete pair B = e4 and S = e1 give S B = 0 exactly.
  await page.check('#matrix-discrete');
  await page.fill('#matrix-s', '[1,0,0,0]');
  await page.dispatchEvent('#matrix-s', 'change');
  assert.match(await page.textContent('#matrices .error'), /surface\.s must make S B invertible/);
  // The sampled laws need (A_c, B_c): left out of the overlay with the reason.
  assert.match(await page.textContent('#config-error'), /is not overlaid: controller\.kind must be equivalent or gao/);
  assert.deepEqual(errors, []);
  await page.close();
});
