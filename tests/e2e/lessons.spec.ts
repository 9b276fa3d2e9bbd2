/** Every registered lesson, driven from the registry: loads cleanly, draws, and is accessible. */
import {
  distinctColours,
  expect,
  horizontalOverflow,
  LESSONS,
  openLesson,
  seriousA11yViolations,
  test,
  tornPunctuation,
} from './fixtures';

for (const [index, lesson] of LESSONS.entries()) {
  test.describe(`lesson ${lesson.id}`, () => {
    test('loads with no console errors or failed requests and draws a scene that is not blank', async ({
      page,
      problems,
    }) => {
      await openLesson(page, lesson.id);
      const canvas = page.locator('.lesson-figure canvas');
      await expect(canvas).toHaveCount(1);
      await expect(page.locator('.lesson-figure .stage')).toHaveAttribute('data-frames', /[1-9]/);
      expect(await distinctColours(page, '.lesson-figure canvas')).toBeGreaterThan(8);
      expect(problems.errors).toEqual([]);
    });

    test('has its title as the only h1, a page title and a description', async ({ page }) => {
      await openLesson(page, lesson.id);
      await expect(page.locator('h1')).toHaveCount(1);
      await expect(page.locator('h1')).toContainText(lesson.title);
      await expect(page.locator('h1')).toContainText(lesson.section);
      await expect(page).toHaveTitle(`${lesson.title} (${lesson.section}) · Quaternion Lab`);
      await expect(page.locator('meta[name="description"]')).toHaveAttribute(
        'content',
        lesson.summary,
      );
    });

    test('links to the previous and next lessons in the paper’s order', async ({ page }) => {
      await openLesson(page, lesson.id);
      const prev = LESSONS[index - 1];
      const next = LESSONS[index + 1];
      const pager = page.getByRole('navigation', { name: 'Previous and next lesson' });
      await expect(pager.locator('.pager-prev')).toHaveAttribute(
        'href',
        prev ? `#/${prev.id}` : '#/',
      );
      await expect(pager.locator('.pager-next')).toHaveAttribute(
        'href',
        next ? `#/${next.id}` : '#/errata',
      );
      if (next) {
        await pager.locator('.pager-next').click();
        await expect(page.locator(`article[data-lesson="${next.id}"]`)).toHaveAttribute(
          'data-ready',
          'true',
        );
        await expect(page.locator('h1')).toBeFocused();
      }
    });

    test('has no serious or critical accessibility violations', async ({ page }) => {
      // axe over a page full of KaTeX takes a while on a loaded machine.
      test.setTimeout(180_000);
      await openLesson(page, lesson.id);
      expect(await seriousA11yViolations(page)).toEqual([]);
    });

    test('fits a 390 px phone with no horizontal scrolling and works by touch', async ({
      browser,
    }) => {
      const context = await browser.newContext({
        viewport: { width: 390, height: 844 },
        hasTouch: true,
        isMobile: true,
      });
      const page = await context.newPage();
      const errors: string[] = [];
      page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
      await openLesson(page, lesson.id);
      expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
      const figure = await page.locator('.lesson-figure').boundingBox();
      expect(figure, 'the scene is on screen').not.toBeNull();
      expect(figure!.y).toBeLessThan(844);
      await page.locator('.stage-reset').tap();
      // A control reached from further down the page scrolls into view below the sticky figure,
      // label and all, not under it.
      const control = page.locator('.lesson-controls .control:visible').last();
      await page.evaluate(() => window.scrollTo(0, document.body.scrollHeight));
      await control.locator('input, select').first().focus();
      await expect
        .poll(async () => {
          const label = await control.locator('.control-label').first().boundingBox();
          const scene = await page.locator('.lesson-figure').boundingBox();
          return label && scene ? Math.round(label.y - (scene.y + scene.height)) : -1;
        })
        .toBeGreaterThanOrEqual(0);
      expect(errors).toEqual([]);
      await context.close();
    });

    test('never tears punctuation from a formula at a line break, on a desktop or a phone', async ({
      page,
    }) => {
      for (const width of [1280, 390]) {
        await page.setViewportSize({ width, height: 844 });
        await openLesson(page, lesson.id);
        const { torn, formulas } = await tornPunctuation(page);
        expect(formulas, 'inline formulas in the prose').toBeGreaterThan(0);
        expect(torn, `at ${width} px`).toEqual([]);
      }
    });

    test('a “Skip to the controls” link near the top takes keyboard users to the first control', async ({
      page,
    }) => {
      await openLesson(page, lesson.id);
      await page.locator('body').focus();
      const skip = page.getByRole('link', { name: 'Skip to the controls' });
      let reached = false;
      for (let i = 0; i < 8 && !reached; i += 1) {
        await page.keyboard.press('Tab');
        reached = await skip.evaluate((el) => el === document.activeElement);
      }
      expect(reached, 'the skip link is among the first few Tab stops').toBe(true);
      await expect(skip).toBeInViewport();
      await page.keyboard.press('Enter');
      const focusedInControls = () =>
        page.evaluate(() => !!document.activeElement?.closest('.lesson-controls'));
      await expect.poll(focusedInControls).toBe(true);
    });

    test('Tab alone reaches every control of the lesson, in the text and beside the figure', async ({
      page,
    }) => {
      await openLesson(page, lesson.id);
      await page.locator('body').focus();
      // Mark each element as focus reaches it, until focus leaves the page's end (or 600 stops).
      for (let i = 0; i < 600; i += 1) {
        await page.keyboard.press('Tab');
        const done = await page.evaluate(() => {
          const el = document.activeElement as HTMLElement | null;
          if (!el || el === document.body) return true;
          if (el.dataset.tabbed) return el.closest('footer') !== null;
          el.dataset.tabbed = '1';
          return false;
        });
        if (done) break;
      }
      const missed = await page.evaluate(() =>
        [
          ...document.querySelectorAll<HTMLElement>(
            'article :is(button, input, select, textarea, summary, a[href], [tabindex="0"])',
          ),
        ]
          .filter(
            (el) =>
              el.tabIndex >= 0 &&
              !(el as HTMLButtonElement).disabled &&
              el.checkVisibility({ visibilityProperty: true }) &&
              !el.closest('[inert], [aria-hidden="true"]') &&
              !el.dataset.tabbed,
          )
          .map((el) => el.outerHTML.slice(0, 120)),
      );
      expect(missed, 'controls that Tab never reached').toEqual([]);
    });

    test('every control is reachable with the keyboard and a slider moves with the arrow keys', async ({
      page,
    }) => {
      await openLesson(page, lesson.id);
      const slider = page.locator('.lesson-controls input[type="range"]').first();
      await expect(slider).toHaveCount(1);
      // From the top of the page, a few Tabs reach "Skip to the controls", past the reading
      // column; from there a few more reach the slider: it is in the tab order, and near.
      await page.locator('body').focus();
      const skip = page.getByRole('link', { name: 'Skip to the controls' });
      let onSkip = false;
      for (let i = 0; i < 10 && !onSkip; i += 1) {
        await page.keyboard.press('Tab');
        onSkip = await skip.evaluate((el) => el === document.activeElement);
      }
      expect(onSkip, 'the skip link is among the first ten Tab stops').toBe(true);
      await page.keyboard.press('Enter');
      let reached = await slider.evaluate((el) => el === document.activeElement);
      for (let i = 0; i < 10 && !reached; i += 1) {
        await page.keyboard.press('Tab');
        reached = await slider.evaluate((el) => el === document.activeElement);
      }
      expect(reached, 'the first slider is a few Tabs past the skip link').toBe(true);
      const before = await slider.inputValue();
      await page.keyboard.press('ArrowRight');
      await page.keyboard.press('ArrowRight');
      await expect(slider).not.toHaveValue(before);
    });
  });
}
