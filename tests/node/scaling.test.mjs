// Issue 25, item 9: the cluster recipes of docs/scaling.md run, not only read. The Slurm
// array script and the Dask code are taken from the doc itself; Slurm's tasks run in turn
// with SLURM_ARRAY_TASK_ID set, Dask on a local cluster of two workers (scripts/setup.sh
// installs dask into .venv-scaling). Both merged outputs equal one process's, line for line,
// and a task killed and rerun alone replaces its output exactly.
import { test, before } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, readdirSync, symlinkSync, writeFileSync, mkdirSync } from 'node:fs';
import { join, resolve } from 'node:path';
import { tmpdir } from 'node:os';

const ROOT = resolve(new URL('../..', import.meta.url).pathname);
const BIN = process.env.SMCLAB_BIN ?? join(ROOT, 'target/release/smclab');
const PYTHON = join(ROOT, '.venv-scaling/bin/python');
const DOC = readFileSync(join(ROOT, 'docs/scaling.md'), 'utf8');

/** The first fenced block of `lang` after the heading `heading` in docs/scaling.md. */
function block(heading, lang) {
  const from = DOC.indexOf(`### ${heading}`);
  assert.ok(from >= 0, heading);
  const m = DOC.slice(from).match(new RegExp('```' + lang + '\\n([\\s\\S]*?)```'));
  assert.ok(m, `${heading}: no ${lang} block`);
  return m[1];
}

let dir;
let env;
let whole;
const CHUNKS = 6;

before(() => {
  assert.ok(existsSync(BIN), `${BIN} is missing: cargo build --release first`);
  dir = mkdtempSync(join(tmpdir(), 'smclab-scaling-'));
  mkdirSync(join(dir, 'bin'));
  symlinkSync(BIN, join(dir, 'bin', 'smclab'));
  env = { ...process.env, PATH: `${join(dir, 'bin')}:${process.env.PATH}` };
  // A small sweep of the doc's kind over three labs, with a bad line among them.
  const lines = [];
  // The fixed step, so that a task takes long enough for the kill below to cut it.
  for (let i = 0; i < 40; i++) lines.push(JSON.stringify({ preset: 'example2', set: { t_end: 0.2, 'controller.gamma_f': 100 + 20 * i, seed: i, 'integrator.method': 'rk4' } }));
  for (let i = 0; i < 6; i++) lines.push(JSON.stringify({ preset: 'abs-dry-smc', set: { v0_kmh: 20 + 5 * i } }));
  lines.push(JSON.stringify({ preset: 'vss-dc-motor-gao' }));
  lines.push('{"preset": "example1", "set": {"dt": -1}}');
  writeFileSync(join(dir, 'sweep.jsonl'), `${lines.join('\n')}\n`);
  execFileSync('split', ['-d', '-a', '4', '-n', `l/${CHUNKS}`, 'sweep.jsonl', 'chunk.'], { cwd: dir });
  whole = execFileSync('smclab', ['batch', '--keep-going'], { cwd: dir, env, input: readFileSync(join(dir, 'sweep.jsonl')) }).toString();
  assert.equal(whole.split('\n').length - 1, lines.length);
});

test('the Slurm array script, each task in turn, merges to one process\'s output', () => {
  const script = block('Slurm job array', 'sh');
  assert.match(script, /SLURM_ARRAY_TASK_ID/);
  writeFileSync(join(dir, 'sweep.sbatch'), script);
  const task = (id, extra = {}) => spawnSync('bash', ['sweep.sbatch'], { cwd: dir, env: { ...env, SLURM_ARRAY_TASK_ID: String(id), SLURM_CPUS_PER_TASK: '2', ...extra } });
  for (let id = 0; id < CHUNKS; id++) assert.equal(task(id).status, 0, `task ${id}`);
  const merged = () => readdirSync(dir).filter((f) => /^out\.\d{4}$/.test(f)).sort().map((f) => readFileSync(join(dir, f), 'utf8')).join('');
  assert.equal(merged(), whole);
  // A task killed midway leaves a partial output; rerun alone, it replaces it exactly. The
  // kill is made certain, not timed: an `smclab` first on PATH passes on the real batch's
  // first two lines and then is killed, as Slurm kills a task out of time.
  const before = readFileSync(join(dir, 'out.0002'), 'utf8');
  assert.ok(before.split('\n').length > 3, 'chunk 2 has more than two lines');
  mkdirSync(join(dir, 'killbin'));
  writeFileSync(join(dir, 'killbin', 'smclab'), `#!/bin/bash\n"${BIN}" "$@" | head -n 2\nkill -KILL $$\n`, { mode: 0o755 });
  const killed = spawnSync('bash', ['sweep.sbatch'], { cwd: dir, env: { ...env, PATH: `${join(dir, 'killbin')}:${env.PATH}`, SLURM_ARRAY_TASK_ID: '2', SLURM_CPUS_PER_TASK: '1' } });
  assert.notEqual(killed.status, 0, 'the task was killed');
  assert.notEqual(readFileSync(join(dir, 'out.0002'), 'utf8'), before, 'the killed task left a partial output');
  assert.equal(task(2).status, 0);
  assert.equal(readFileSync(join(dir, 'out.0002'), 'utf8'), before);
  assert.equal(merged(), whole);
});

test('the Dask recipe on a local cluster of two workers merges to one process\'s output', { skip: !existsSync(PYTHON) && 'no .venv-scaling: run scripts/setup.sh' }, () => {
  let code = block('Dask', 'python');
  assert.match(code, /Client\("scheduler-address:8786"\)/);
  // The doc's code as it stands, with the scheduler's address replaced by a local cluster.
  code = code.replace('client = Client("scheduler-address:8786")', 'from dask.distributed import LocalCluster\nclient = Client(LocalCluster(n_workers=2, threads_per_worker=1, processes=False, dashboard_address=None))');
  writeFileSync(join(dir, 'recipe.py'), `${code}\nassert len(client.scheduler_info()["workers"]) == 2\nclient.close()\n`);
  const r = spawnSync(PYTHON, ['recipe.py'], { cwd: dir, env });
  assert.equal(r.status, 0, r.stderr.toString());
  // `cat out/*.jsonl`: the shell's order.
  const parts = readdirSync(join(dir, 'out')).filter((f) => f.endsWith('.jsonl')).sort();
  assert.equal(parts.length, CHUNKS);
  const merged = parts.map((f) => readFileSync(join(dir, 'out', f), 'utf8')).join('');
  assert.equal(merged, whole);
});
