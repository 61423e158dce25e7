// The served page's module of each lab (issue 27, the size): www/pkg/labs/<lab>.wasm carries
// its lab alone, lists every lab for the tabs, and runs its presets to the same bits as the
// module of every lab; the page of a lab fetches its own module and no other.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import * as every from '../../www/pkg/smclab.js';
import { start, open } from './browser.mjs';

const pkg = (file) => new URL(`../../www/pkg/${file}`, import.meta.url);
every.initSync({ module: readFileSync(pkg('smclab_bg.wasm')) });
const registered = every.labs();

/** The glue as a module instance of its own (a query makes a new one), on lab `lab`'s module. */
async function moduleOf(lab) {
  const m = await import(`../../www/pkg/smclab.js?lab=${lab}`);
  m.initSync({ module: readFileSync(pkg(`labs/${lab}.wasm`)) });
  return m;
}

/** A short run of `config` to its end: the summary and the last row of every column. */
function run(m, config) {
  const sim = new m.Simulation(config);
  sim.run();
  const last = sim.columns().map((_, i) => { const c = sim.column(i, 0); return c[c.length - 1]; });
  const out = { summary: sim.summary(), outcome: sim.outcome(), last };
  sim.free();
  return out;
}

test('the module of every lab lists and carries the four labs, in the order of the tabs', () => {
  assert.deepEqual(registered.map((l) => l.lab), ['tracking', 'abs', 'vss', 'vehicle']);
  assert.ok(registered.every((l) => l.carried));
  assert.deepEqual(registered.map((l) => l.title), every.schema().map((s) => s.title));
});

for (const { lab } of registered) {
  test(`the ${lab} module carries its lab alone and runs it to the same bits`, async () => {
    const m = await moduleOf(lab);
    assert.deepEqual(m.labs(), registered.map((l) => ({ ...l, carried: l.lab === lab })));
    assert.deepEqual(m.schema().map((s) => s.lab), [lab]);
    assert.deepEqual(m.schema(lab), every.schema(lab));
    const mine = every.presets().filter((p) => p.config.lab === lab);
    assert.deepEqual(m.presets(), mine);
    assert.deepEqual(Object.keys(m.tuningSpecs()), Object.keys(every.tuningSpecs()));
    assert.deepEqual(m.lessons(), every.lessons(), 'every lab\'s lessons, for the picker');
    // The first preset (a tracking run shortened) to the bit.
    const config = structuredClone(mine[0].config);
    if (typeof config.t_end === 'number') config.t_end = Math.min(config.t_end, 0.5);
    assert.deepEqual(run(m, config), run(every, config));
    // Another lab's configuration is refused by name.
    const other = registered.find((l) => l.lab !== lab).lab;
    const foreign = every.presets().find((p) => p.config.lab === other).config;
    assert.throws(() => new m.Simulation(foreign), (e) => e.field === 'lab'
      && new RegExp(`names the ${other} lab, which this build leaves out \\(it carries "${lab}"\\)`).test(e.message));
    assert.throws(() => m.validate({ lab: 'nope' }), /lab.*must be one of "tracking", "abs", "vss", "vehicle", got "nope"/);
  });
}

test('each lab\'s module is smaller than the module of every lab', () => {
  const whole = readFileSync(pkg('smclab_bg.wasm')).length;
  for (const { lab } of registered) {
    const own = readFileSync(pkg(`labs/${lab}.wasm`)).length;
    assert.ok(own < 0.7 * whole, `${lab}: ${own} of ${whole} bytes`);
  }
});

test('the offline file carries the module of every lab once, and no one-lab module', () => {
  const html = readFileSync('dist-offline/index.html', 'utf8');
  const inlined = [...html.matchAll(/data:application\/wasm;base64,([A-Za-z0-9+/=]+)/g)];
  assert.equal(inlined.length, 1);
  assert.equal(Buffer.from(inlined[0][1], 'base64').length, readFileSync(pkg('smclab_bg.wasm')).length);
});

let browser;
before(async () => { browser = await start(); });
after(async () => { await browser?.close(); });

/** Records the .wasm files `page` fetches, by name without Vite's hash, into the list returned. */
function recordModules(page) {
  const fetched = [];
  page.on('request', (r) => { const m = /\/([a-z_]+)-[\w-]+\.wasm$/.exec(r.url()); if (m) fetched.push(m[1]); });
  return fetched;
}

/** The .wasm files `url` fetches, and its tabs. */
async function modulesFetched(url) {
  const page = await browser.browser.newPage();
  const fetched = recordModules(page);
  await page.goto(url);
  await page.waitForSelector('#summary td.value');
  const tabs = await page.evaluate(() => [...document.querySelectorAll('nav.tabs a')].map((a) => [a.dataset.lab, a.getAttribute('href'), a.textContent, a.getAttribute('aria-current')]));
  await page.close();
  return { fetched, tabs };
}

test('the page of each lab fetches that lab\'s module alone and still shows every tab', async () => {
  for (const { lab, title } of registered) {
    const { fetched, tabs } = await modulesFetched(`${browser.url}?lab=${lab}`);
    assert.deepEqual(fetched, [lab], lab);
    assert.deepEqual(tabs, registered.map((l) => [l.lab, `?lab=${l.lab}`, l.title, l.lab === lab ? 'page' : null]), `${lab} (${title})`);
  }
  // No lab, or no such lab: the first lab's page on the first lab's module.
  for (const q of ['', '?lab=nope']) {
    const { fetched, tabs } = await modulesFetched(`${browser.url}${q}`);
    assert.deepEqual(fetched, ['tracking'], q);
    assert.equal(tabs.find((t) => t[3] === 'page')[0], 'tracking', q);
  }
});

test('a link to another lab\'s lesson opens that lab\'s page on its module', async () => {
  const page = await browser.browser.newPage();
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  const fetched = recordModules(page);
  await page.goto(`${browser.url}?lab=vss&lesson=abs-why-abs`);
  await page.waitForURL(/lab=abs/);
  await page.waitForSelector('#summary td.value');
  assert.equal(await page.evaluate(() => document.querySelector('nav.tabs a.active').dataset.lab), 'abs');
  assert.equal(await page.evaluate(() => window.smclab.controller.state.lesson?.id ?? document.querySelector('#lesson').value), 'abs-why-abs');
  // The link's lab's module first (it learns there whose lesson it is), then the lesson's.
  assert.deepEqual(fetched, ['vss', 'abs']);
  assert.deepEqual(errors, []);
  await page.close();
});
