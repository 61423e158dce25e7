// Browser tests of the custom element (issue 13, part 2): <smclab-lab> mounts a lab in any
// page, in embed mode, from its attributes, and follows a change of them.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

test('the example course page mounts two labs by their presets and settings', async () => {
  const page = await run.browser.newPage({ viewport: { width: 1100, height: 900 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  await page.goto(new URL('embed-example.html', run.url).href);
  const frameOf = async (id) => {
    const handle = await page.waitForSelector(`#${id} iframe`);
    const frame = await handle.contentFrame();
    await frame.waitForSelector('.lab[data-run="done"]', { timeout: 60000 });
    return frame;
  };
  const abs = await frameOf('abs');
  assert.equal(await abs.inputValue('#preset'), 'abs-snow-id');
  assert.equal(await abs.evaluate(() => document.body.classList.contains('embed')), true);
  const vss = await frameOf('vss');
  assert.equal(await vss.inputValue('#preset'), 'vss-dc-motor-gao');
  assert.equal(await vss.inputValue('.field[data-path="controller.q"] input'), '20');
  // A new preset attribute reloads the lab.
  await page.evaluate(() => document.querySelector('#vss').setAttribute('preset', 'vss-unstable3-eq'));
  await page.waitForFunction(() => document.querySelector('#vss iframe').src.includes('preset=vss-unstable3-eq'));
  const again = await frameOf('vss');
  await again.waitForFunction(() => document.querySelector('#preset').value === 'vss-unstable3-eq');
  assert.deepEqual(errors, []);
  await page.close();
});
