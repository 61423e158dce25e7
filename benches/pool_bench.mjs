// The page's tuning pool in headless Chromium: evaluations per second of the Tune panel's
// built-in Example 1 spec (108 runs of 2 s) on 1, 2 and all the browser's reported cores,
// interleaved over rounds, with the medians and the scaling against one worker (the issue's
// target: at least 0.9 x linear). `npm run bench` runs it after the wasm benchmark.
import { start } from '../tests/node/browser.mjs';

const ROUNDS = 3;
const run = await start();
const page = await run.browser.newPage({ viewport: { width: 1400, height: 1000 } });
await page.goto(`${run.url}?lab=tracking&preset=example1`);
await page.waitForSelector('.lab[data-run="done"]', { timeout: 60000 });
await page.click('#tune > summary');
const cores = await page.evaluate(() => navigator.hardwareConcurrency);
const sizes = [...new Set([1, 2, cores])].filter((n) => n <= Math.max(cores, 1));

async function rate(workers) {
  await page.fill('#tune-workers', String(workers));
  await page.click('#tune-start');
  await page.waitForSelector('#tune[data-state="done"]', { timeout: 300000 });
  const r = Number(await page.getAttribute('#tune', 'data-rate'));
  await page.evaluate(() => { document.querySelector('#tune').dataset.state = 'idle'; });
  return r;
}

const rates = sizes.map(() => []);
for (let round = 0; round < ROUNDS; round++) {
  for (const [i, n] of sizes.entries()) rates[i].push(await rate(n));
}
const median = (v) => [...v].sort((a, b) => a - b)[v.length >> 1];
const one = median(rates[0]);
for (const [i, n] of sizes.entries()) {
  const m = median(rates[i]);
  console.log(`tune-example1-gains in the page, ${n} worker${n > 1 ? 's' : ''}: median ${m.toFixed(1)} evaluations/s over ${ROUNDS} rounds; ${(m / one / n).toFixed(2)} x linear`);
}
console.log(`(the browser reports ${cores} cores)`);
await run.close();
