// What the page asks of the browser's WebAssembly (www/wasm_features.js): SIMD, which the
// module is built with. A browser without it gets the page's own message, not a compile error.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import { hasSimd, missingFeature } from '../../www/wasm_features.js';
import { start } from './browser.mjs';

test('node and the browsers the page runs in have WebAssembly SIMD', () => {
  assert.equal(hasSimd(), true);
  assert.equal(missingFeature(), null);
});

test('every module is built with SIMD (its target_features section says so)', () => {
  const pkg = new URL('../../www/pkg/', import.meta.url);
  const files = ['smclab_bg.wasm', ...readdirSync(new URL('labs/', pkg)).filter((f) => f.endsWith('.wasm')).map((f) => `labs/${f}`)];
  assert.ok(files.length >= 5, files.join(' '));
  for (const file of files) {
    const module = new WebAssembly.Module(readFileSync(new URL(file, pkg)));
    const sections = WebAssembly.Module.customSections(module, 'target_features');
    assert.equal(sections.length, 1, file);
    assert.ok(targetFeatures(new Uint8Array(sections[0])).includes('+simd128'), file);
  }
});

/** The entries of a `target_features` section: a count, then each a prefix (`+` used, `-`
 * not allowed) and a name of a byte's length, e.g. `+simd128` (fewer than 128 of each). */
function targetFeatures(bytes) {
  const out = [];
  let at = 1;
  for (let i = 0; i < bytes[0]; i++) {
    const prefix = String.fromCharCode(bytes[at]);
    const len = bytes[at + 1];
    out.push(prefix + new TextDecoder().decode(bytes.subarray(at + 2, at + 2 + len)));
    at += 2 + len;
  }
  return out;
}

test('without SIMD, or without WebAssembly, the page says what is missing', () => {
  assert.match(missingFeature({ validate: () => false }), /no WebAssembly SIMD.*Safari 16\.4/);
  assert.match(missingFeature({ validate: () => { throw new Error('no'); } }), /no WebAssembly SIMD/);
  assert.match(missingFeature(null), /no WebAssembly,/);
});

test('a browser without SIMD sees the message in the page, and no lab', async () => {
  const run = await start();
  try {
    const page = await run.browser.newPage();
    await page.addInitScript(() => { WebAssembly.validate = () => false; });
    await page.goto(`${run.url}?lab=tracking&preset=example1`);
    await page.waitForSelector('#fatal:not([hidden])');
    assert.match(await page.textContent('#fatal'), /could not start: This browser has no WebAssembly SIMD/);
    assert.equal(await page.$('.lab'), null);
  } finally {
    await run.close();
  }
});
