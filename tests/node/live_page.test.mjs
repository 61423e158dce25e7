// Browser tests of the live knobs (issue 13, part 3): while a run plays, a change of a gain,
// the disturbance or the reference takes effect from the current state without a restart; a
// field whose change needs a restart says so beside it while playing, and restarts the run;
// an invalid value is shown beside its field and the run plays on.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { start, open } from './browser.mjs';

let run;
before(async () => { run = await start(); });
after(async () => { await run?.close(); });

// Playing (the played job on screen, not the finished run it replaces) past `t` seconds.
const playingPast = (page, t) => page.waitForFunction((t) => {
  const s = window.smclab.controller.state;
  return s.playing && s.play && !s.pending.length && s.runs[0] && !s.runs[0].finished && s.runs[0].time > t;
}, t);
const time = (page) => page.evaluate(() => window.smclab.controller.state.runs[0]?.time ?? 0);
const playing = (page) => page.evaluate(() => window.smclab.controller.state.playing);
const setField = async (page, path, value) => {
  await page.fill(`.field[data-path="${path}"] input, .field[data-path="${path}"] select`, value);
  await page.press(`.field[data-path="${path}"] input`, 'Enter');
};

test('a live change while playing goes on from the current state; a restart field restarts', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2&speed=0.5`);
  await page.click('#play');
  await playingPast(page, 0.4);
  // The fields that restart say so while the run plays; the live ones do not.
  assert.equal(await page.isVisible('.field[data-path="plant.j"] .restart-note'), true);
  assert.equal(await page.isVisible('.field[data-path="controller.gamma_f"] .restart-note'), false);
  const before = await time(page);
  await setField(page, 'controller.gamma_f', '100');
  await page.waitForFunction(() => /changed at t = /.test(document.querySelector('#config-error').textContent));
  assert.match(await page.textContent('#config-error'), /^γf changed at t = \d+\.\d{3} s, from the current state\.$/);
  assert.ok(await time(page) >= before, 'no restart');
  assert.equal(await playing(page), true);
  assert.equal(new URL(page.url()).searchParams.get('controller.gamma_f'), '100');
  assert.equal(await page.evaluate(() => window.smclab.controller.state.config.controller.gamma_f), 100);
  // The disturbance, a select, changes live too.
  const t1 = await time(page);
  await page.selectOption('.field[data-path="disturbance.kind"] select', 'none');
  await page.waitForFunction(() => window.smclab.controller.state.config.disturbance.kind === 'none');
  assert.ok(await time(page) >= t1, 'no restart');
  // An invalid live value: named beside the field, the run plays on as it was.
  await setField(page, 'controller.mu', '-1');
  await page.waitForFunction(() => document.querySelector('.field[data-path="controller.mu"] .error').textContent.length > 0);
  assert.match(await page.textContent('.field[data-path="controller.mu"] .error'), /controller\.mu must be > 0/);
  const t2 = await time(page);
  await page.waitForFunction((t) => window.smclab.controller.state.runs[0].time > t, t2);
  assert.equal(await page.evaluate(() => window.smclab.controller.state.config.controller.mu), 250);
  // A field that shapes the state restarts the run, which plays on from t = 0.
  await page.waitForFunction(() => window.smclab.controller.state.runs[0].time > 1.2);
  await setField(page, 'plant.j', '0.6');
  await page.waitForFunction(() => window.smclab.controller.state.config.plant.j === 0.6);
  assert.ok(await time(page) < 1.0, `restarted: t = ${await time(page)}`);
  assert.equal(await playing(page), true);
  assert.deepEqual(errors, []);
  await page.close();
});

test('the VSS law\'s gain changes live; when paused, a change re-runs as before', async () => {
  const { page, errors } = await open(run.browser, `${run.url}?lab=vss&preset=vss-double-integrator-gao&speed=0.25&lanes=gao`);
  await page.click('#play');
  await playingPast(page, 0.5);
  await setField(page, 'controller.eps', '0.05');
  await page.waitForFunction(() => /changed at t = /.test(document.querySelector('#config-error').textContent));
  assert.ok(await time(page) > 0.5, `no restart: t = ${await time(page)}, ${await page.textContent('#config-error')}`);
  await page.click('#play'); // pause
  await page.waitForFunction(() => !window.smclab.controller.state.playing);
  await setField(page, 'controller.eps', '0.1');
  // Paused: the edit re-runs the whole run (to its end, as every edit did before).
  await page.waitForFunction(() => window.smclab.controller.state.runs[0]?.finished && window.smclab.controller.state.config.controller.eps === 0.1);
  assert.deepEqual(errors, []);
  await page.close();
});

test('a run that cannot keep up with the speed asked says so plainly, and one that can does not', async () => {
  // The 12-unit RBF network on fixed-step RK4 at x100 needs 5 M steps a second, above what
  // wasm reaches here (about 1 M, docs/speed.md); at x1 it needs 50,000. RK4 by name: the
  // default error-controlled method takes a few hundred times fewer steps and keeps up.
  const { page, errors } = await open(run.browser, `${run.url}?lab=tracking&preset=example2-rbf&integrator.method=rk4&t_end=400&speed=100`);
  await page.click('#play');
  await page.waitForSelector('.lab[data-behind="1"]', { timeout: 20000 });
  assert.match(await page.textContent('#status'), /running at ×\d+(\.\d+)? \(falls behind ×100: the simulation cannot go faster on this machine\)$/);
  await page.selectOption('#speed', '1');
  await page.waitForFunction(() => window.smclab.controller.state.effective > 0.8 && window.smclab.controller.state.effective < 1.2, null, { timeout: 20000 });
  await page.waitForSelector('.lab[data-behind="0"]');
  assert.doesNotMatch(await page.textContent('#status'), /falls behind/);
  assert.deepEqual(errors, []);
  await page.close();
});
