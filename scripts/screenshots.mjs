// Regenerates the page screenshots in docs/ (after `npm run build`: node scripts/screenshots.mjs).
import { start, open } from '../tests/node/browser.mjs';
const run = await start();
const shot = async (query, viewport, file, act) => {
  const { page } = await open(run.browser, `${run.url}${query}`, viewport);
  if (act) await act(page);
  await page.waitForTimeout(300);
  await page.screenshot({ path: `docs/${file}` });
  await page.close();
};
// Every lab at a phone's and a laptop's width (docs/screens/).
for (const [lab, preset] of [['tracking', 'example2'], ['abs', 'abs-dry-smc'], ['vss', 'vss-double-integrator-gao'], ['vehicle', 'vehicle-sine-with-dwell']]) {
  if (process.env.SMCLAB_SCREENS && !process.env.SMCLAB_SCREENS.split(',').includes(lab)) continue;
  for (const width of [390, 1280]) await shot(`?lab=${lab}&preset=${preset}`, { width, height: width === 390 ? 844 : 900 }, `screens/${lab}-${width}.png`);
}
if (process.env.SMCLAB_SCREENS) {
  await run.close();
  process.exit(0);
}
await shot('?lab=vss&preset=vss-double-integrator-gao', { width: 390, height: 844 }, 'layout-phone.png');
await shot('?lab=abs&preset=abs-dry-smc&embed=1', { width: 800, height: 700 }, 'layout-iframe.png');
await shot('?lab=tracking&preset=example2', { width: 1280, height: 720 }, 'layout-projector.png');
await shot('?lab=tracking&preset=example2&present=1', { width: 1280, height: 720 }, 'layout-present.png');
await shot('?lab=vss&lesson=vss-gao-band&step=1', { width: 1280, height: 900 }, 'lesson.png', (p) => p.waitForSelector('#lesson-panel[data-goal="unmet"]'));
await shot('?lab=tracking&preset=example2&theory=1', { width: 1280, height: 900 }, 'theory.png', async (p) => {
  await p.waitForSelector('#theory[data-ready="1"]');
  await p.evaluate(() => document.fonts.ready);
  await p.hover('#theory [data-field="controller.gamma_f"]');
});
await shot('?lab=tracking&preset=example1', { width: 1280, height: 900 }, 'pins.png', async (p) => {
  await p.click('#keep-run');
  await p.fill('.field[data-path="controller.eps1"] input', '5');
  await p.press('.field[data-path="controller.eps1"] input', 'Enter');
  await p.waitForFunction(() => { const s = window.smclab.controller.state; return s.config.controller.eps1 === 5 && !s.pending.length && s.runs[0]?.finished; });
  await p.click('#keep-run');
  await p.fill('.field[data-path="controller.eps1"] input', '0.8');
  await p.press('.field[data-path="controller.eps1"] input', 'Enter');
  await p.waitForFunction(() => { const s = window.smclab.controller.state; return s.config.controller.eps1 === 0.8 && !s.pending.length && s.runs[0]?.finished; });
});
await run.close();
