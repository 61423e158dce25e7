// Browser tests of the theory panel (issue 13, part 1): each lab's equations typeset by the
// bundled KaTeX with the report's numbers, every symbol tied to a field of the lab's schema,
// a symbol lighting its field and back, a click going to the field, and the open panel in
// the link.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { start, open } from './browser.mjs';
import katex from 'katex';
import { fieldPaths, KATEX_OPTIONS } from '../../www/theory/panel.js';
import * as labPages from '../../www/labs.js';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

test('every lab of the module has a page with a theory whose every symbol names a field of that lab\'s schema', () => {
  const pages = Object.fromEntries(Object.values(labPages).map((p) => [p.name, p]));
  const labs = JSON.parse(execFileSync('target/release/smclab', ['schema'], { encoding: 'utf8' })).map((s) => s.lab);
  assert.deepEqual(Object.keys(pages).sort(), [...labs].sort(), 'www/labs.js lists a page for each lab of the module, and no other');
  for (const lab of labs) {
    const content = pages[lab].theory;
    const schema = JSON.parse(execFileSync('target/release/smclab', ['schema', lab], { encoding: 'utf8' }));
    const paths = new Set(schema.fields.map((f) => f.path));
    const used = fieldPaths(content);
    assert.ok(used.length >= 6, `${lab}: ${used.length} symbols tied to fields`);
    for (const p of used) assert.ok(paths.has(p), `${lab}: ${p} is not a field`);
  }
});

test('every equation of every lab typesets without a TeX error and holds no control character', () => {
  // A TeX string written through a language's escapes loses its \\frac, \\beta and \\right to
  // form feeds, backspaces and carriage returns; the page would show KaTeX's red error text.
  for (const p of Object.values(labPages)) {
    for (const e of p.theory.equations) {
      assert.doesNotMatch(e.tex, /[\u0000-\u001f]/, `${p.name}: ${e.title} holds a control character`);
      assert.doesNotThrow(() => katex.renderToString(e.tex, { ...KATEX_OPTIONS, throwOnError: true }), `${p.name}: ${e.title}`);
    }
  }
});

test('the equations are typeset with their numbers, and symbols and fields light each other', async () => {
  const { page, errors, foreign } = await open(run.browser, `${run.url}?lab=tracking&preset=example2`);
  assert.equal(await page.getAttribute('#theory', 'open'), null, 'closed by default');
  await page.click('#theory > summary');
  await page.waitForSelector('#theory[data-ready="1"]');
  await page.waitForFunction(() => new URL(location.href).searchParams.get('theory') === '1');
  const tags = await page.$$eval('#theory .katex-display .katex-tag', (t) => t.map((x) => x.textContent));
  for (const n of ['(27)', '(33)', '(44)', '(50)', '(51)', '(14)–(16)']) assert.ok(tags.some((t) => t.includes(n)), `${n} in ${tags.join(' ')}`);
  assert.equal(await page.$$eval('#theory .katex-error', (e) => e.length), 0, 'no TeX error');
  // A symbol lights its field, and the field its symbols.
  await page.hover('#theory [data-field="controller.gamma_g"]');
  assert.equal(await page.getAttribute('.field[data-path="controller.gamma_g"]', 'class'), 'field linked');
  await page.mouse.move(5, 5);
  assert.equal(await page.getAttribute('.field[data-path="controller.gamma_g"]', 'class'), 'field');
  await page.hover('.field[data-path="controller.eps1"]');
  const lit = await page.$$eval('#theory [data-field="controller.eps1"]', (s) => s.map((x) => x.classList.contains('linked')));
  assert.ok(lit.length >= 1 && lit.every(Boolean));
  // A click (or Enter) on a symbol goes to its field.
  await page.click('#theory [data-field="controller.mu"]');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.field')?.dataset.path), 'controller.mu');
  await page.focus('#theory [data-field="controller.d"]');
  await page.keyboard.press('Enter');
  assert.equal(await page.evaluate(() => document.activeElement.closest('.field')?.dataset.path), 'controller.d');
  assert.deepEqual(errors, []);
  assert.deepEqual(foreign, []);
  await page.close();
});

test('ABS and VSS theory open from the link', async () => {
  for (const [lab, n] of [['abs', '(8)'], ['vss', '(4)']]) {
    const { page, errors } = await open(run.browser, `${run.url}?lab=${lab}&theory=1`);
    await page.waitForSelector('#theory[data-ready="1"] .katex');
    const tags = await page.$$eval('#theory .katex-tag', (t) => t.map((x) => x.textContent).join(' '));
    assert.ok(tags.includes(n), `${lab}: ${tags}`);
    assert.deepEqual(errors, [], lab);
    await page.close();
  }
});
