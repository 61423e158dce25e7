// Browser tests of export, import and the page-level keys (issue 13, parts 2 and 4): the
// downloaded CSV parses to the CLI's trace, the JSON is the configuration on screen and loads
// back, a bad file is refused by name with the settings kept, a chart downloads as PNG, and
// Space, R and I drive the run.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { start, open, waitDone, summary } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

const CLI = 'target/release/smclab';
const parse = (text) => {
  const [head, ...rows] = text.trim().split('\n');
  return { names: head.split(','), rows: rows.map((r) => r.split(',').map(Number)) };
};

async function downloaded(page, click) {
  const [d] = await Promise.all([page.waitForEvent('download'), page.click(click)]);
  return { name: d.suggestedFilename(), text: readFileSync(await d.path(), 'utf8'), path: await d.path() };
}

test('the CSV of the charted run parses to the CLI trace of the same configuration', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1&t_end=0.5`);
  const csv = await downloaded(page, '#export-csv');
  assert.equal(csv.name, 'smclab-example1.csv');
  const json = await downloaded(page, '#export-json');
  assert.equal(json.name, 'smclab-example1.json');
  const config = JSON.parse(json.text);
  assert.equal(config.t_end, 0.5);
  if (!existsSync(CLI)) throw new Error(`${CLI} is missing: cargo build --release first`);
  const dir = mkdtempSync(join(tmpdir(), 'smclab-'));
  writeFileSync(join(dir, 'c.json'), json.text);
  execFileSync(CLI, ['run', join(dir, 'c.json'), '--csv', join(dir, 't.csv')], { stdio: 'ignore' });
  const page_ = parse(csv.text);
  const cli = parse(readFileSync(join(dir, 't.csv'), 'utf8'));
  assert.deepEqual(page_.names, cli.names);
  assert.equal(page_.rows.length, cli.rows.length);
  for (let i = 0; i < cli.rows.length; i++) {
    for (let j = 0; j < cli.names.length; j++) {
      const [a, b] = [page_.rows[i][j], cli.rows[i][j]];
      // The wasm build agrees with the native one to 1e-9 (tests/wasm_api.rs).
      assert.ok(a === b || Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b)), `row ${i} ${cli.names[j]}: ${a} against ${b}`);
    }
  }
  assert.deepEqual(errors, []);
  await page.close();
});

test('a configuration file loads, and a bad one is refused by name with the settings kept', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  const json = await downloaded(page, '#export-json');
  const config = JSON.parse(json.text);
  const dir = mkdtempSync(join(tmpdir(), 'smclab-'));
  config.controller.mu = 123;
  writeFileSync(join(dir, 'good.json'), JSON.stringify(config));
  await page.setInputFiles('#import-file', join(dir, 'good.json'));
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.mu') === '123');
  await waitDone(page);
  assert.equal(await page.inputValue('.field[data-path="controller.mu"] input'), '123');
  assert.match(await page.textContent('#config-error'), /Loaded good\.json\./);
  // A bad value: the named error, and the settings on screen stay.
  config.controller.mu = -5;
  writeFileSync(join(dir, 'bad.json'), JSON.stringify(config));
  await page.setInputFiles('#import-file', join(dir, 'bad.json'));
  await page.waitForFunction(() => /bad\.json was not loaded/.test(document.querySelector('#config-error').textContent));
  assert.match(await page.textContent('#config-error'), /controller\.mu must be > 0, got -5/);
  assert.equal(await page.inputValue('.field[data-path="controller.mu"] input'), '123');
  // Not JSON, and another lab's file.
  writeFileSync(join(dir, 'junk.json'), '{oops');
  await page.setInputFiles('#import-file', join(dir, 'junk.json'));
  await page.waitForFunction(() => /junk\.json is not valid JSON/.test(document.querySelector('#config-error').textContent));
  writeFileSync(join(dir, 'vss.json'), JSON.stringify({ lab: 'vss' }));
  await page.setInputFiles('#import-file', join(dir, 'vss.json'));
  await page.waitForFunction(() => /vss\.json holds a vss configuration, not one of the tracking lab/.test(document.querySelector('#config-error').textContent));
  writeFileSync(join(dir, 'abs.json'), JSON.stringify({ lab: 'abs' }));
  await page.setInputFiles('#import-file', join(dir, 'abs.json'));
  await page.waitForFunction(() => /abs\.json holds an abs configuration, not one of the tracking lab/.test(document.querySelector('#config-error').textContent));
  assert.equal(new URL(page.url()).searchParams.get('controller.mu'), '123');
  // Issue 25, item 4: a file nested 100,000 deep is refused by name on the main thread,
  // before anything is posted (the structured clone of postMessage recursed and stopped the
  // page); the settings stay and the page runs on.
  const deep = `{"lab":"tracking","controller":{"mu":${'['.repeat(100000)}1${']'.repeat(100000)}}}`;
  writeFileSync(join(dir, 'deep.json'), deep);
  await page.setInputFiles('#import-file', join(dir, 'deep.json'));
  await page.waitForFunction(() => /deep\.json is nested (deeper than 64 levels|too deeply)/.test(document.querySelector('#config-error').textContent));
  assert.equal(await page.inputValue('.field[data-path="controller.mu"] input'), '123');
  await page.fill('.field[data-path="controller.mu"] input', '124');
  await page.press('.field[data-path="controller.mu"] input', 'Enter');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('controller.mu') === '124');
  await page.click('#instant');
  await waitDone(page);
  assert.doesNotMatch(await page.textContent('body'), /The page stopped/);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a chart downloads as PNG', async () => {
  const { page } = await open(run.browser, `${run.url}?lab=abs&preset=abs-dry-smc`);
  const png = await downloaded(page, '.chart .chart-png');
  assert.match(png.name, /^smclab-.+\.png$/);
  const bytes = readFileSync(png.path);
  assert.deepEqual([...bytes.subarray(0, 4)], [0x89, 0x50, 0x4e, 0x47]);
  assert.ok(bytes.length > 2000, `${bytes.length} bytes`);
  await page.close();
});

test('Space plays and pauses, R resets, I runs to the end, and a focused field keeps its keys', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example1`);
  await page.locator('body').click({ position: { x: 5, y: 5 } });
  await page.keyboard.press('r');
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run === 'ready');
  await page.keyboard.press(' ');
  await page.waitForFunction(() => document.querySelector('.lab').dataset.run === 'playing');
  await page.keyboard.press(' ');
  await page.waitForFunction(() => document.querySelector('#play').textContent.includes('Play'));
  await page.keyboard.press('i');
  await waitDone(page);
  // Up on a focused number steps it by a tenth of its order of magnitude, and runs it.
  const field = '.field[data-path="controller.mu"] input';
  const v = Number(await page.inputValue(field));
  await page.focus(field);
  await page.keyboard.press('ArrowUp');
  const want = Number((v + 10 ** (Math.floor(Math.log10(v)) - 1)).toPrecision(12));
  assert.equal(Number(await page.inputValue(field)), want);
  await page.waitForFunction((w) => Number(new URL(location.href).searchParams.get('controller.mu')) === w, want);
  await waitDone(page);
  // Each chart has a label and a text alternative of what it shows.
  const alt = await page.evaluate(() => {
    const c = document.querySelector('#charts .chart');
    return { label: c.getAttribute('aria-label'), text: c.querySelector('.sr-only').textContent };
  });
  assert.ok(alt.label.length > 3, alt.label);
  assert.match(alt.text, /: t \[s\] from 0\.00 to .+; .+ from .+ to .+\./);
  const before2 = await summary(page);
  // In a field, the keys type.
  await page.click('.field[data-path="controller.mu"] input');
  await page.keyboard.press('i');
  assert.match(await page.inputValue('.field[data-path="controller.mu"] input'), /i/);
  assert.deepEqual(await summary(page), before2);
  assert.deepEqual(errors, []);
  await page.close();
});
