// Writes docs/screenshot.png of the built page (dist/), for the README.
import { start, open } from '../tests/node/browser.mjs';

const run = await start();
try {
  const { page } = await open(run.browser, `${run.url}?lab=tracking&preset=${process.argv[2] ?? 'example2'}`, { width: 1400, height: 1150 });
  await page.waitForTimeout(500);
  await page.screenshot({ path: 'docs/screenshot.png' });
  console.log('wrote docs/screenshot.png');
} finally {
  await run.close();
}
