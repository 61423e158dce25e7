// The page has no import that runs back up and no circle: every file of www/ imports only
// from its own layer or lower ones (a layer marked apart, such as the lab pages, not from
// another module of its own), and no file reaches itself through its imports. The layers are
// written down once, in tests/layers.json (the Rust ones beside them, checked by
// tests/layers.rs).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, dirname, relative, normalize } from 'node:path';

const WWW = 'www';
const { www: LAYERS } = JSON.parse(readFileSync('tests/layers.json', 'utf8'));

/** Every .js file under www/, as a path relative to it; the built module (pkg/) left out. */
function files(dir = WWW, out = []) {
  for (const name of readdirSync(dir)) {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) {
      if (relative(WWW, path) !== 'pkg') files(path, out);
    } else if (name.endsWith('.js')) out.push(relative(WWW, path));
  }
  return out.sort();
}

/** `{layer, apart, module}` of a file: the entry naming it, or the folder (`tracking/`) it is in. */
function placeOf(file) {
  for (const [layer, l] of LAYERS.entries()) {
    for (const m of l.modules) {
      if (m.endsWith('/') ? file.startsWith(m) : file === m) return { layer, apart: Boolean(l.apart), module: m };
    }
  }
  return null;
}

/** The relative imports of `text` (static, re-exports and dynamic), without their `?query`. */
export function importsOf(text) {
  const code = text.replace(/^\s*\/\/.*$/gm, '');
  const found = [...code.matchAll(/(?:^|\n)\s*(?:import|export)\b[^'"]*?from\s*'(\.[^']+)'|(?:^|\n)\s*import\s*'(\.[^']+)'|import\(\s*'(\.[^']+)'\s*\)/g)];
  return found.map((m) => (m[1] ?? m[2] ?? m[3]).split('?')[0]);
}

test('the reader finds static, re-exported and dynamic imports and skips comments', () => {
  const text = "import { a } from './a.js';\n// import { b } from './b.js';\nexport { c } from '../c.js';\nimport './style.css';\nconst d = await import('./d.js?x');\nimport { e } from 'uplot';";
  assert.deepEqual(importsOf(text), ['./a.js', '../c.js', './style.css', './d.js']);
});

test('no file of www/ imports from a higher layer, from another module of a layer kept apart, or round a circle', () => {
  const all = files();
  const wrong = [];
  const graph = new Map();
  for (const file of all) {
    const here = placeOf(file);
    if (!here) {
      wrong.push(`${file} is in no layer of tests/layers.json`);
      continue;
    }
    const deps = [];
    for (const spec of importsOf(readFileSync(join(WWW, file), 'utf8'))) {
      const target = normalize(join(dirname(file), spec));
      if (!target.endsWith('.js') && !target.startsWith('pkg/')) continue; // CSS, the wasm URL
      const there = placeOf(target);
      if (!there) {
        wrong.push(`${file} imports ${target}, in no layer`);
        continue;
      }
      if (there.layer > here.layer) wrong.push(`${file} imports ${target}, of a higher layer`);
      else if (there.layer === here.layer && there.apart && there.module !== here.module) wrong.push(`${file} imports ${target}, of another module of a layer kept apart`);
      if (all.includes(target)) deps.push(target);
    }
    graph.set(file, deps);
  }
  for (const start of graph.keys()) {
    const seen = new Set();
    const stack = [...graph.get(start)];
    while (stack.length) {
      const f = stack.pop();
      if (f === start) {
        wrong.push(`${start} reaches itself through its imports`);
        break;
      }
      if (!seen.has(f)) {
        seen.add(f);
        stack.push(...(graph.get(f) ?? []));
      }
    }
  }
  assert.deepEqual(wrong, []);
  // The check reads what it should: the lab pages import the parts, the entry the lab pages.
  assert.ok(graph.get('tracking/lab.js').includes('charts.js'));
  assert.ok(graph.get('labs.js').includes('abs/lab.js'));
});

test('a lab page is named only in its folder and its line of www/labs.js', () => {
  const lines = readFileSync(join(WWW, 'labs.js'), 'utf8').split('\n').filter((l) => l.startsWith('export '));
  const pages = lines.map((l) => l.match(/^export \{ (\w+) \} from '\.\/(\w+)\/lab\.js';$/)).filter(Boolean).map((m) => ({ name: m[1], folder: `${m[2]}/` }));
  assert.equal(pages.length, lines.length, 'each line of www/labs.js exports one page from its folder');
  assert.ok(pages.length >= 3);
  const wrong = [];
  for (const file of files()) {
    if (file === 'labs.js') continue;
    const text = readFileSync(join(WWW, file), 'utf8');
    for (const { name, folder } of pages) {
      if (!file.startsWith(folder) && new RegExp(`\\b${name}\\b`).test(text)) wrong.push(`${file} names ${name}`);
    }
  }
  assert.deepEqual(wrong, []);
});
