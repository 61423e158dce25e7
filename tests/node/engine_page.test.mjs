// The page engine in the browser: the worst link of the audit (a car that never stops, for
// 5,000 s, in five lanes) runs in the worker while the page keeps drawing frames, shows its
// progress, and is cancelled by the next edit or by the Cancel button. The page's policy has
// no 'unsafe-eval' and nothing leaves its origin.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open, waitDone, cspViolations } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const WORST = 'lab=abs&preset=abs-dry-smc&driver.pressure=0&t_max=5000';

/** The animation frames drawn over `ms`, and the longest gap between two, measured in the
 * page. A main thread busy with the run would draw none: the count is the claim, the gap is
 * only reported (frame times are for `npm run bench`, not for a test on a shared machine). */
function framesOver(page, ms) {
  return page.evaluate((span) => new Promise((done) => {
    let last = performance.now();
    let worst = 0;
    let frames = 0;
    const end = last + span;
    const step = (now) => {
      frames += 1;
      worst = Math.max(worst, now - last);
      last = now;
      if (now < end) requestAnimationFrame(step);
      else done({ frames, worst });
    };
    requestAnimationFrame(step);
  }), ms);
}

test('the worst link runs in the worker: frames keep coming, progress shows, the next edit cancels it', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?${WORST}`, undefined, { until: 'summary' });
  await page.waitForSelector('.lab[data-run="running"]');
  const { frames, worst } = await framesOver(page, 2000);
  // 120 at 60 fps; a run on the main thread would allow one at most, at its end.
  assert.ok(frames >= 10, `${frames} frames in 2 s (longest gap ${worst.toFixed(0)} ms)`);
  assert.equal(await page.getAttribute('.lab', 'data-run'), 'running', 'the run is still in flight');
  // Past half a second: the progress bar and its Cancel button are on screen.
  await page.waitForSelector('#progress', { state: 'visible' });
  assert.ok(await page.isVisible('#cancel'));
  const busy = await page.textContent('#summary');
  assert.match(busy, /…/, 'the lanes are still braking');
  // The page answers input at once: the next edit replaces the run in flight.
  await page.fill('.field[data-path="driver.pressure"] input', '150');
  await page.press('.field[data-path="driver.pressure"] input', 'Enter');
  await waitDone(page, 30000);
  // The edited run's rows, once drawn (the frame that marks the runs done may come before the
  // one that draws the last lane's row: CI once read its '…').
  await page.waitForFunction(() => /^3\d\.\d+ m$/.test(document.querySelector('#summary tr[data-key="sliding_mode"] td.distance')?.textContent ?? ''), null, { timeout: 30000 });
  assert.equal(await page.isVisible('#progress'), false);
  assert.match(page.url(), /driver\.pressure=150/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('Cancel stops a long run and says where', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?${WORST}`, undefined, { until: 'summary' });
  await page.waitForSelector('#cancel', { state: 'visible' });
  await page.click('#cancel');
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run !== 'running');
  assert.match(await page.textContent('#config-error'), /Cancelled at t = \d+\.\d{3} s/);
  assert.equal(await page.isVisible('#progress'), false);
  // The worker is free again: a preset runs to its end.
  await page.selectOption('#preset', 'abs-wet-smc');
  await waitDone(page, 30000);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the served page has a Content-Security-Policy without unsafe-eval, and no request leaves its origin', async () => {
  for (const q of ['lab=tracking&preset=example2', 'lab=abs&preset=dry-to-ice', 'lab=vss&preset=vss-unstable3-sat']) {
    const { page, errors, foreign } = await open(run.browser, `${run.url}?${q}`);
    const policy = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', 'content');
    assert.match(policy, /script-src 'self' 'wasm-unsafe-eval'/);
    assert.doesNotMatch(policy, /'unsafe-eval'/);
    assert.deepEqual(await cspViolations(page), []);
    assert.deepEqual(foreign, []);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('a crafted link cannot pollute Object.prototype and unknown settings are named', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1&__proto__.polluted=1&constructor.prototype.polluted=1&controller.nope=2`);
  assert.equal(await page.evaluate(() => ({}).polluted), undefined);
  assert.match(await page.textContent('#config-error'), /Ignored link settings the tracking lab does not have: __proto__\.polluted, constructor\.prototype\.polluted, controller\.nope/);
  assert.deepEqual(errors, []);
  await page.close();
});
