// One preset of every kind opens in the built page with no console error and runs to its end.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const CASES = [
  ['lab=tracking&preset=pendulum', /t = 10\.00 s of 10 s · done/],
  ['lab=abs&preset=abs-ice-fuzzy-2axle', /ideal 786\.5 m · done/],
  ['lab=abs&preset=mathworks-absbrake', /ideal 146\.7 m · done/],
  ['lab=abs&preset=dry-to-ice', /ideal 450\.5 m · done/],
  ['lab=abs&preset=abs-snow-rules&embed=1', /ideal 206\.9 m · done/],
  ['lab=vss&preset=vss-unstable3-sat', /k = 400 of 400 · done/],
  ['lab=vss&preset=vss-dc-motor-sign', /k = 400 of 400 · done/],
];

for (const [query, status] of CASES) {
  test(`?${query} runs to its end`, async () => {
    const { page, errors } = await open(run.browser, `${run.url}?${query}`);
    assert.match(await page.textContent('#status'), status);
    assert.equal(await page.textContent('#config-error'), '');
    assert.deepEqual(errors, []);
    await page.close();
  });
}
