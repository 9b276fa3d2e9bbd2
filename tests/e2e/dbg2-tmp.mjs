import { chromium } from '@playwright/test';
import { startServer } from './server.mjs';
const [dist, lesson, w, h] = process.argv.slice(2);
const server = await startServer({ port: 0, dist });
const port = server.address().port;
const browser = await chromium.launch({
  executablePath: '/usr/bin/chromium',
  args: ['--no-sandbox', '--disable-gpu'],
});
const page = await browser.newPage({ viewport: { width: +w, height: +h } });
page.on('console', (m) => console.log('console', m.text()));
await page.goto(`http://127.0.0.1:${port}/course/quaternions/#/${lesson}`);
await page.locator('article[data-ready="true"]').waitFor();
const n = await page.locator('.eqp .eqp-math').count();
for (let i = 0; i < n; i++) {
  const m = page.locator('.eqp .eqp-math').nth(i);
  await m.scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  console.log(
    JSON.stringify(
      await m.evaluate((el) => {
        const r = document.createRange();
        const html = el.querySelector('.katex-html');
        r.selectNodeContents(html);
        return {
          id: el.closest('.eqp').dataset.eq,
          fit: el.style.getPropertyValue('--eqp-fit'),
          sw: el.scrollWidth,
          cw: el.clientWidth,
          natural: Math.round(r.getBoundingClientRect().width),
          aligned: !!el.querySelector('.katex-html .col-align-r, .katex-html .col-align-l'),
          vis: el.checkVisibility({ contentVisibilityAuto: true }),
        };
      }),
    ),
  );
}
await browser.close();
server.close();
