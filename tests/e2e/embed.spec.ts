/** Embed mode in a course page served from another sub-path of the same host. */
import { expect, LESSONS, seriousA11yViolations, settledHash, test } from './fixtures';

for (const lesson of LESSONS) {
  test(`embeds ${lesson.id} in a 320 px iframe: scene and controls, no site navigation, no horizontal scroll`, async ({
    page,
    problems,
  }) => {
    const src = `/course/quaternions/?embed=1#/${lesson.id}`;
    await page.goto(`/course/host.html?width=320&src=${encodeURIComponent(src)}`);
    const frame = page.frameLocator('#lesson');
    await expect(frame.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
    );
    await expect(frame.locator('.site-header')).toHaveCount(0);
    await expect(frame.locator('.site-footer')).toHaveCount(0);
    await expect(frame.locator('.lesson-text')).toHaveCount(0);
    await expect(frame.locator('.lesson-figure canvas')).toHaveCount(1);
    await expect(
      frame
        .locator('.lesson-controls input, .lesson-controls button, .lesson-controls select')
        .first(),
    ).toBeVisible();
    const open = frame.getByRole('link', { name: /open full lesson/i });
    await expect(open).toHaveAttribute('target', '_blank');
    const href = await open.getAttribute('href');
    expect(new URL(href!).pathname).toBe('/course/quaternions/');
    expect(new URL(href!).search).toBe('');
    expect(new URL(href!).hash).toBe(`#/${lesson.id}`);

    const inner = page.frames().find((f) => f.url().includes('embed=1'))!;
    const overflow = await inner.evaluate(
      () => document.documentElement.scrollWidth - document.documentElement.clientWidth,
    );
    expect(overflow).toBeLessThanOrEqual(0);
    const width = await inner.evaluate(() => document.documentElement.clientWidth);
    expect(width).toBe(320);
    expect(problems.errors).toEqual([]);
  });
}

test('an embedded view keeps its state, and the full-lesson link carries it', async ({ page }) => {
  const lesson = LESSONS[LESSONS.length - 1]!;
  // Find a valid state by moving the first slider on the full page.
  await page.goto(`./#/${lesson.id}`);
  await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  const slider = page.locator('.lesson-controls input[type="range"]').first();
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  const hash = await settledHash(page);
  const value = await slider.inputValue();

  const src = `/course/quaternions/?embed=1${hash}`;
  await page.goto(`/course/host.html?width=480&src=${encodeURIComponent(src)}`);
  const frame = page.frameLocator('#lesson');
  await expect(frame.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  await expect(frame.locator('.lesson-controls input[type="range"]').first()).toHaveValue(value);
  const href = await frame.getByRole('link', { name: /open full lesson/i }).getAttribute('href');
  expect(new URL(href!).hash).toBe(hash);
});

/**
 * What a course author's reader sees at `width`: every control and panel of the embedded view
 * inside the iframe (an equation wider than its panel scrolls inside the panel, which fits).
 */
async function cutOff(frame: import('@playwright/test').Frame, width: number): Promise<string[]> {
  return frame.evaluate((width) => {
    const scrolls = (e: Element): boolean => {
      const s = getComputedStyle(e);
      return ['auto', 'scroll', 'hidden', 'clip'].includes(s.overflowX);
    };
    const out: string[] = [];
    for (const e of document.querySelectorAll(
      '.lesson-controls *, .lesson-keypanels *, .embed-bar *, .lesson-figure',
    )) {
      const box = e.getBoundingClientRect();
      if (box.width === 0 || box.height === 0 || getComputedStyle(e).visibility === 'hidden')
        continue;
      let p = e.parentElement;
      let inside = false;
      while (p && p !== document.body) {
        if (scrolls(p) && p.getBoundingClientRect().right <= width + 0.5) inside = true;
        p = p.parentElement;
      }
      if (inside) continue;
      if (box.right > width + 0.5 || box.left < -0.5)
        out.push(
          `${e.tagName.toLowerCase()}.${String(e.className).split(' ')[0]} ends at ${Math.round(box.right)} px`,
        );
    }
    return out;
  }, width);
}

for (const lesson of LESSONS) {
  test(`${lesson.id} embedded at 320, 600 and 800 px: no control or panel is cut off`, async ({
    page,
  }) => {
    const src = `/course/quaternions/?embed=1#/${lesson.id}`;
    await page.setViewportSize({ width: 900, height: 800 });
    await page.goto(`/course/host.html?width=320&src=${encodeURIComponent(src)}`);
    await expect(
      page.frameLocator('#lesson').locator(`article[data-lesson="${lesson.id}"]`),
    ).toHaveAttribute('data-ready', 'true');
    const inner = page.frames().find((f) => f.url().includes('embed=1'))!;
    for (const width of [320, 600, 800]) {
      await page.locator('#lesson').evaluate((f, w) => f.setAttribute('width', String(w)), width);
      await expect
        .poll(() => inner.evaluate(() => document.documentElement.clientWidth))
        .toBe(width);
      // Two frames for the layout (and the panels' fit-to-width pass) after the resize.
      await inner.evaluate(
        () => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))),
      );
      expect(await cutOff(inner, width), `at ${width} px`).toEqual([]);
    }
  });
}

test('slerp embedded shows Eq 5 and Eq 6 beside its chart', async ({ page }) => {
  await page.goto(`./?embed=1#/slerp`);
  await expect(page.locator('article[data-lesson="slerp"]')).toHaveAttribute('data-ready', 'true');
  const panels = page.locator('.lesson-keypanels [data-eq]');
  await expect(panels.filter({ hasText: 'Eq 5' }).first()).toBeVisible();
  await expect(panels.filter({ hasText: 'Eq 6' }).first()).toBeVisible();
});

test('the resize script fits the iframe to the lesson, from another origin, and follows it', async ({
  page,
  baseURL,
}) => {
  // The host page is on 127.0.0.1; the lesson and the script on localhost: another origin.
  const app = new URL(baseURL!);
  const other = `${app.protocol}//localhost:${app.port}/course/quaternions/`;
  const src = `${other}?embed=1#/gimbal`;
  await page.goto(
    `/course/host.html?width=600&height=200&src=${encodeURIComponent(src)}&script=${encodeURIComponent(`${other}embed-v1.js`)}`,
  );
  const frame = page.frameLocator('#lesson');
  await expect(frame.locator('article[data-lesson="gimbal"]')).toHaveAttribute(
    'data-ready',
    'true',
  );
  const inner = page.frames().find((f) => f.url().includes('embed=1'))!;
  expect(new URL(inner.url()).origin).not.toBe(new URL(page.url()).origin);
  const content = () =>
    inner.evaluate(() =>
      Math.ceil(document.querySelector('article')!.getBoundingClientRect().bottom),
    );
  const iframeHeight = () =>
    page.locator('#lesson').evaluate((f) => f.getBoundingClientRect().height);
  // Grown from 200 px to the whole lesson: nothing of it is below the iframe's fold.
  await expect.poll(iframeHeight).toBeGreaterThan(600);
  expect(await iframeHeight()).toBeGreaterThanOrEqual(await content());
  await expect
    .poll(() => inner.evaluate(() => document.documentElement.scrollHeight - innerHeight))
    .toBeLessThanOrEqual(1);
  // A message from anywhere else is ignored.
  await page.evaluate(() =>
    window.postMessage({ type: 'quaternion-lab:height', version: 1, height: 90 }, '*'),
  );
  await page.waitForTimeout(200);
  expect(await iframeHeight()).toBeGreaterThan(600);
});

test('without the script, the snippet’s height is the embed’s own height at its width', async ({
  page,
}) => {
  await page.goto('./#/euler-matrices');
  await expect(page.locator('article[data-lesson="euler-matrices"]')).toHaveAttribute(
    'data-ready',
    'true',
  );
  await page.getByRole('button', { name: 'Embed' }).click();
  await page.getByLabel('Width').selectOption('600');
  await page.getByLabel(/Add the resize script/).uncheck();
  await expect(page.locator('.embed-height')).toContainText('Height');
  const snippet = await page.locator('.embed-code').inputValue();
  expect(snippet).not.toContain('<script');
  const height = Number(/height="(\d+)"/.exec(snippet)![1]);
  expect(snippet).toContain('width="600"');
  // The same embed in a course page at that width and height: all of it shows, with no scrolling.
  const src = /src="([^"]+)"/.exec(snippet)![1]!.replace(/&amp;/g, '&');
  await page.goto(`/course/host.html?width=600&height=${height}&src=${encodeURIComponent(src)}`);
  const frame = page.frameLocator('#lesson');
  await expect(frame.locator('article[data-lesson="euler-matrices"]')).toHaveAttribute(
    'data-ready',
    'true',
  );
  const inner = page.frames().find((f) => f.url().includes('embed=1'))!;
  await expect
    .poll(() => inner.evaluate(() => document.documentElement.scrollHeight - innerHeight))
    .toBeLessThanOrEqual(1);
  // …and not much taller than the lesson: no big empty band under it.
  const bottom = await inner.evaluate(() =>
    Math.ceil(document.querySelector('article')!.getBoundingClientRect().bottom),
  );
  expect(height - bottom).toBeLessThan(40);
});

test('an embed can leave the figure out, and its “Open full lesson” follows the student', async ({
  page,
}) => {
  await page.goto(`./?embed=1&figure=0#/gimbal?beta=80`);
  await expect(page.locator('article[data-lesson="gimbal"]')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('.lesson-figure')).toBeHidden();
  const gamma = page.getByRole('slider', { name: /γ: inner ring/ });
  await gamma.focus();
  await page.keyboard.press('ArrowLeft');
  const open = page.getByRole('link', { name: /open full lesson/i });
  await expect
    .poll(async () => new URL((await open.getAttribute('href'))!).hash)
    .toContain('gamma=39');
  const hash = new URL((await open.getAttribute('href'))!).hash;
  expect(hash).toContain('beta=80');
  expect(new URL((await open.getAttribute('href'))!).search).toBe('');
});

for (const lesson of LESSONS) {
  test(`${lesson.id}: the Embed panel offers each panel and control, and the embed keeps only those left checked`, async ({
    page,
  }) => {
    await page.goto(`./#/${lesson.id}`);
    await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
    );
    await page.getByRole('button', { name: 'Embed' }).click();
    const boxes = page.locator('.embed-parts input[type="checkbox"]');
    // Listed from the preview, which is the embed itself: its own key panels included.
    await expect.poll(() => boxes.count()).toBeGreaterThanOrEqual(2);
    const ids = await boxes.evaluateAll((inputs) =>
      inputs.map((i) => (i as HTMLInputElement).value),
    );
    for (const box of await boxes.all()) await expect(box).toBeChecked();
    // Every check box is named by its label, in a group named by its legend.
    expect(await seriousA11yViolations(page, '.embed-panel')).toEqual([]);
    await expect(page.getByRole('group', { name: 'Panels and controls to show' })).toBeVisible();
    // All checked: no show= at all.
    await expect(page.locator('.embed-code')).not.toHaveValue(/show=/);

    const [left, ...kept] = ids as [string, ...string[]];
    await boxes.first().uncheck();
    await expect(page.locator('.embed-code')).toHaveValue(
      new RegExp(`\\?embed=1&amp;show=${kept.join(',')}#/${lesson.id}`),
    );
    // The preview is that embed: the part left out is gone, the others are there.
    const preview = page.frameLocator('.embed-preview');
    const part = (id: string) => preview.locator(`[data-part="${id}"], .eqp[data-eq="${id}"]`);
    await expect(preview.locator('article')).toHaveAttribute('data-ready', 'true');
    for (const element of await part(left).all()) await expect(element).toBeHidden();
    await expect(part(kept[0]!).first()).toBeAttached();
    expect(
      await part(kept[0]!)
        .first()
        .evaluate((e) => getComputedStyle(e).display),
    ).not.toBe('none');
    // Nothing left checked: show=none, the figure alone.
    for (const box of await boxes.all()) await box.uncheck();
    await expect(page.locator('.embed-code')).toHaveValue(/show=none/);
  });
}

test('an embed with show= keeps the parts it lists, and names the parts it has for one it lacks', async ({
  page,
}) => {
  // An embed made from a link that opened a section (at=) ignores it quietly.
  await page.goto(`./?embed=1&show=eq5,t,nope#/slerp?at=slerp-matlab-title`);
  await expect(page.locator('article[data-lesson="slerp"]')).toHaveAttribute('data-ready', 'true');
  await expect(page.locator('.eqp[data-eq="eq5"]')).toBeVisible();
  await expect(page.getByRole('slider', { name: 't' })).toBeVisible();
  await expect(page.locator('.eqp[data-eq="eq6"]')).toBeHidden();
  await expect(page.locator('[data-part="chart"]')).toBeHidden();
  await expect(page.locator('[data-part="keys"]')).toBeHidden();
  await expect(page.locator('.notice-url')).toContainText(
    "Ignored show=nope: expected the ids of this embed's parts, or none: t, trails,",
  );
  await expect(page.locator('.notice-url')).not.toContainText('at=');
  // The full lesson shows everything again: show= belongs to the embed.
  const open = page.getByRole('link', { name: /open full lesson/i });
  expect(new URL((await open.getAttribute('href'))!).search).toBe('');
});

test('a part kept by show= keeps what is inside it, and the Embed panel does not offer that on its own', async ({
  page,
}) => {
  await page.goto(`./?embed=1&show=steps#/rotation-proof`);
  await expect(page.locator('article[data-lesson="rotation-proof"]')).toHaveAttribute(
    'data-ready',
    'true',
  );
  // The walk's steps, with the proof line in them; the cases and the sliders are left out.
  await expect(page.locator('[data-part="steps"] .eqp[data-eq]').first()).toBeVisible();
  await expect(page.locator('[data-part="cases"]')).toBeHidden();
  await expect(page.locator('[data-part="theta"]')).toBeHidden();
  await expect(page.locator('.notice-url')).toHaveCount(0);

  await page.goto(`./#/rotation-proof`);
  await page.getByRole('button', { name: 'Embed' }).click();
  const boxes = page.locator('.embed-parts input[type="checkbox"]');
  await expect.poll(() => boxes.count()).toBeGreaterThan(0);
  const ids = await boxes.evaluateAll((inputs) => inputs.map((i) => (i as HTMLInputElement).value));
  expect(ids).toContain('steps');
  expect(ids).not.toContain('proof-step');
});
