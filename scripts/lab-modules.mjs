// The page's module of each lab (scripts/build-wasm.sh): `names` prints the registry's labs,
// one a line, read from the module of every lab (www/pkg/smclab_bg.wasm); `index` writes
// www/pkg/labs/index.js, the URLs of the modules built, in the registry's order, for Vite.
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { initSync, labs } from '../www/pkg/smclab.js';

initSync({ module: readFileSync(new URL('../www/pkg/smclab_bg.wasm', import.meta.url)) });
const registered = labs().map((l) => l.lab);
const mode = process.argv[2];
if (mode === 'names') {
  console.log(registered.join('\n'));
} else if (mode === 'index') {
  const built = registered.filter((lab) => existsSync(new URL(`../www/pkg/labs/${lab}.wasm`, import.meta.url)));
  const ident = (lab) => `m_${lab}`;
  const text = [
    '// Written by scripts/build-wasm.sh: the served page\'s module of each lab, in the registry\'s',
    '// order, as [lab, URL]. The offline file replaces this list with an empty one.',
    ...built.map((lab) => `import ${ident(lab)} from './${lab}.wasm?url';`),
    `export default [${built.map((lab) => `['${lab}', ${ident(lab)}]`).join(', ')}];`,
    '',
  ].join('\n');
  writeFileSync(new URL('../www/pkg/labs/index.js', import.meta.url), text);
  console.log(`lab-modules: www/pkg/labs/index.js lists ${built.join(', ')}`);
} else {
  throw new Error('usage: node scripts/lab-modules.mjs names|index');
}
