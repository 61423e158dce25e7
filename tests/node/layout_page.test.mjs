// Browser tests of the layouts (issue 13, part 4): on a phone (390 x 844) no lab overflows
// sideways and its charts come before the panel; in an 800 x 700 iframe (embed), on a
// 1280 x 720 projector and a 1440 x 900 laptop the first chart starts on the first screen;
// the panel folds away.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const measure = (page) => page.evaluate(() => {
  const chart = document.querySelector('.results .chart, .results canvas').getBoundingClientRect();
  const panel = document.querySelector('#params').getBoundingClientRect();
  return { overflow: document.documentElement.scrollWidth - window.innerWidth, chartTop: chart.top, panelTop: panel.top };
});

for (const [width, height, extra, name] of [[390, 844, '', 'a phone'], [800, 700, '&embed=1', 'an 800 x 700 iframe'], [1280, 720, '', 'a 1280 x 720 projector'], [1440, 900, '', 'a 1440 x 900 laptop']]) {
  test(`on ${name} every lab fits its width and shows a chart on the first screen`, async () => {
    for (const lab of ['tracking', 'abs', 'vss']) {
      const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}${extra}`, { width, height });
      const m = await measure(page);
      assert.equal(m.overflow, 0, `${lab}: ${m.overflow} px too wide`);
      assert.ok(m.chartTop < height, `${lab}: the first chart starts at ${m.chartTop} px`);
      if (width <= 800) assert.ok(m.chartTop < m.panelTop, `${lab}: the charts come before the panel`);
      assert.deepEqual(errors, []);
      await page.close();
    }
  });
}

test('the parameter panel folds away and back', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=tracking&embed=1`, { width: 800, height: 700 });
  const field = '.field[data-path="controller.mu"] input';
  assert.equal(await page.isVisible(field), true);
  await page.click('#panel-details > summary');
  assert.equal(await page.isVisible(field), false);
  await page.click('#panel-details > summary');
  assert.equal(await page.isVisible(field), true);
  await page.close();
});

test('the presets are listed under their groups by human names, the machine name in the URL', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=abs&preset=abs-snow-id`);
  const snow = await page.evaluate(() => {
    const g = [...document.querySelectorAll('#preset optgroup')].find((o) => o.label === 'Snow');
    return g ? [...g.querySelectorAll('option')].map((o) => [o.value, o.textContent]) : null;
  });
  assert.ok(snow, 'a Snow group');
  assert.ok(snow.every(([v]) => v.startsWith('abs-snow-')), JSON.stringify(snow));
  const [, text] = snow.find(([v]) => v === 'abs-snow-id');
  assert.match(text, /^Quarter car from 100 km\/h on snow, surface identification/);
  const groups = await page.evaluate(() => [...document.querySelectorAll('#preset optgroup')].map((o) => o.label));
  assert.ok(groups.includes('Delay compensation, T_d = 50 ms') && groups.includes('MathWorks sldemo_absbrake'), groups.join(' | '));
  await page.selectOption('#preset', 'abs-ice-smc');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('preset') === 'abs-ice-smc');
  await page.close();
});

test("presentation mode: larger type, the panel folded, the lab's first view whole on a 1280 x 720 screen, kept in the link", async () => {
  for (const lab of ['tracking', 'abs', 'vss']) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&present=1`, { width: 1280, height: 720 });
    const m = await page.evaluate(() => {
      // The lab's first view: the first chart, the road (ABS) or the phase plane (VSS).
      const chart = document.querySelector('.results canvas').closest('figure, section').getBoundingClientRect();
      return {
        present: document.body.classList.contains('present'),
        font: parseFloat(getComputedStyle(document.body).fontSize),
        chartTop: chart.top,
        chartBottom: chart.bottom,
        overflow: document.documentElement.scrollWidth - window.innerWidth,
      };
    });
    assert.equal(m.present, true, lab);
    assert.ok(m.font >= 19, `${lab}: ${m.font} px type`);
    assert.ok(m.chartTop >= 0 && m.chartBottom <= 720, `${lab}: a chart from ${m.chartTop} to ${m.chartBottom} px`);
    assert.equal(m.overflow, 0, lab);
    assert.equal(await page.isVisible('#params'), false, `${lab}: the panel is folded`);
    await page.click('#present');
    await page.waitForFunction(() => !new URL(location.href).searchParams.has('present'));
    assert.equal(await page.evaluate(() => document.body.classList.contains('present')), false);
    assert.deepEqual(errors, []);
    await page.close();
  }
});

test('the open panels ride in the link', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&panel=0&tune=1`);
  assert.equal(await page.isVisible('#params'), false, 'the parameter panel is folded');
  assert.equal(await page.evaluate(() => document.querySelector('#tune').open), true, 'the Tune panel is open');
  await page.click('#panel-details > summary');
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('panel'));
  await page.click('#tune > summary');
  await page.waitForFunction(() => !new URL(location.href).searchParams.has('tune'));
  assert.deepEqual(errors, []);
  await page.close();
});
