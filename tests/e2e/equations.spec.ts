/**
 * Equation panels in the browser: they follow the controls, "show as printed" shows the paper's
 * misprint failing (E6, Eq 3), deep links open the state they promise, the errata page lists every
 * entry with working links, and KaTeX stays off the home page.
 */
import { ERRATA, deepLink } from '../../src/equations/errata';
import type { Page } from '@playwright/test';
import { expect, openLesson, settledHash, test } from './fixtures';

const VERMILLION = 'rgb(213, 94, 0)';

/** The cross-product lesson's Eq 3 math area, in the reading column. */
const eq3Math = (p: Page) => p.locator('.lesson-text .eqp[data-eq="eq3"] .eqp-math').first();

/** A screenshot of Eq 3 as drawn, once the fonts are in. */
async function eq3Shot(p: Page): Promise<Buffer> {
  await p.evaluate(() => document.fonts.ready);
  return eq3Math(p).locator('.katex-display').screenshot({ animations: 'disabled' });
}

test.describe('equation panels', () => {
  test('the Eq 3 panel re-renders with the new numbers when a vector control changes', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,2,3&r=-2,1,0.5' });
    const panel = page.locator('.lesson-text .eqp[data-eq="eq3"]').first();
    const math = panel.locator('.eqp-math .katex-html');
    // k component: x1 y2 − x2 y1 = 1·1 − (−2)·2 = 5.
    await expect(math).toContainText('5.00k');
    await expect(panel.locator('.eqp-check')).toHaveText(/^✓ holds \(\|lhs − rhs\| = /);

    await page.locator('input[name="q-x"]').fill('2');
    // Now 2·1 − (−2)·2 = 6, and the i and j brackets use the new x1 as well.
    await expect(math).toContainText('6.00k');
    await expect(math).not.toContainText('5.00k');
    await expect(panel.locator('.eqp-check')).toHaveText(/^✓ holds/);
    // The screen-reader MathML follows too (it is written once the controls rest).
    await expect(panel.locator('.katex-mathml').first()).toContainText('6.00');
  });

  test('a panel updated in place through sign changes looks exactly like the same state rendered afresh', async ({
    page,
    browser,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,2,3&r=-2,1,0.5' });
    await expect(eq3Math(page)).toContainText('5.00k');
    const renders = await eq3Math(page).getAttribute('data-renders');
    // x1 = −5: x1 turns into the factor (−5.00), and the k term x1 y2 − x2 y1 = −5 + 4 = −1 turns
    // its sign, so its "+" becomes "−".
    await page.locator('input[name="q-x"]').fill('-5');
    await expect(eq3Math(page).locator('.katex-html')).toContainText('(−5.00)');
    await expect(eq3Math(page).locator('.katex-html')).toContainText('−3.50j−1.00k');
    expect(await eq3Math(page).getAttribute('data-renders')).toBe(renders);

    const fresh = await browser.newPage({ viewport: page.viewportSize()! });
    await fresh.goto(`./${await settledHash(page)}`);
    await expect(fresh.locator('article[data-lesson="cross-product"]')).toHaveAttribute(
      'data-ready',
      'true',
    );
    await expect(eq3Math(fresh).locator('.katex-html')).toContainText('−3.50j−1.00k');
    // Numbers that got narrower keep their room until the controls rest.
    await expect(eq3Math(page)).not.toHaveAttribute('data-settling');
    expect((await eq3Shot(page)).equals(await eq3Shot(fresh))).toBe(true);
    // The screen-reader MathML is rebuilt once the controls rest, to the same tree.
    const mathml = (p: typeof page) =>
      eq3Math(p)
        .locator('.katex-mathml')
        .evaluate((e) => e.innerHTML);
    await expect.poll(() => mathml(page)).toBe(await mathml(fresh));
    await fresh.close();
  });

  for (const { from, drag, shown } of [
    { from: '20', drag: ['99', '100', '150', '-150', '-99', '-179'], shown: '(−179∘,30.0∘,40.0∘)' },
    // From a negative angle: KaTeX draws the minus of a superscript's base as a binary atom.
    { from: '-150', drag: ['-179', '-99', '5', '120'], shown: '(120∘,30.0∘,40.0∘)' },
  ])
    test(`an angle dragged from ${from}° through ±100°, where it loses its decimal point, is updated in place and looks exactly like the same state rendered afresh`, async ({
      page,
      browser,
    }) => {
      await openLesson(page, 'gimbal', { query: `alpha=${from}&beta=30&gamma=40` });
      const math = (p: Page) => p.locator('.lesson-text .eqp[data-eq="s41-r"] .eqp-math').first();
      await math(page).scrollIntoViewIfNeeded();
      await expect(math(page).locator('.katex-html')).toContainText(
        `(${from.replace('-', '−')}${from.length < 3 ? '.0' : ''}∘,30.0∘,40.0∘)`,
      );
      const renders = await math(page).getAttribute('data-renders');
      await page
        .locator('.lesson-controls input[type="range"]')
        .first()
        .evaluate(async (slider: HTMLInputElement, values: string[]) => {
          for (const value of values) {
            slider.value = value;
            slider.dispatchEvent(new Event('input', { bubbles: true }));
            await new Promise((done) => setTimeout(done, 120));
          }
        }, drag);
      await expect(math(page).locator('.katex-html')).toContainText(shown);
      expect(await math(page).getAttribute('data-renders')).toBe(renders);

      await expect(math(page)).not.toHaveAttribute('data-settling');
      const fresh = await browser.newPage({ viewport: page.viewportSize()! });
      await fresh.goto(`./${await settledHash(page)}`);
      await expect(math(fresh).locator('.katex-html')).toContainText(shown);
      await math(fresh).scrollIntoViewIfNeeded();
      const shot = async (p: Page) => {
        await p.evaluate(() => document.fonts.ready);
        return math(p).locator('.katex-display').screenshot({ animations: 'disabled' });
      };
      expect((await shot(page)).equals(await shot(fresh))).toBe(true);
      const mathml = (p: Page) =>
        math(p)
          .locator('.katex-mathml')
          .evaluate((e) => e.innerHTML);
      await expect.poll(() => mathml(page)).toBe(await mathml(fresh));
      await fresh.close();
    });

  test('a wide equation far down the page, not yet laid out, is reachable with the keyboard and says it scrolls once it is', async ({
    page,
  }) => {
    // Every panel now fits a phone, so make case 3 too wide as a reader's large minimum font size
    // would: its maths may not be drawn smaller than twice the size.
    await page.setViewportSize({ width: 390, height: 600 });
    await openLesson(page, 'rotation-proof');
    await page.addStyleTag({
      content:
        '.eqp[data-eq="case3"] .eqp-math .katex-display > .katex { font-size: 2.4em !important; }',
    });
    const area = page.locator('.lesson-text .eqp[data-eq="case3"] .eqp-math');
    await expect(area).toBeAttached();
    // Far below the view, its block is skipped (content-visibility), and it stays focusable.
    expect(await area.evaluate((e) => e.checkVisibility({ contentVisibilityAuto: true }))).toBe(
      false,
    );
    await expect(area).toHaveAttribute('tabindex', '0');
    await area.scrollIntoViewIfNeeded();
    await expect(area).toHaveAttribute('role', 'region');
    await expect(area).toHaveAttribute('aria-label', /scrolls sideways$/);
    expect(await area.evaluate((e) => e.scrollWidth > e.clientWidth + 1)).toBe(true);
  });

  test('a number that gets narrower closes up at once after one change, but keeps its room during a drag until the controls rest', async ({
    page,
    browser,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=0.5,2,3&r=-2,1,0.5' });
    await expect(eq3Math(page).locator('.katex-html')).toContainText('0.500');
    // On screen: a panel out of view catches up only when the controls rest.
    await eq3Math(page).scrollIntoViewIfNeeded();
    // Record, as it happens, each atom drawn narrower than its room (the gap, while settling).
    await eq3Math(page).evaluate((area) => {
      const w = window as unknown as { gaps: string[][] };
      w.gaps = [];
      new MutationObserver(() => {
        if (!area.hasAttribute('data-settling')) return;
        w.gaps.push(
          Array.from(area.querySelectorAll<HTMLElement>('[data-ghost]'))
            .filter((a) => a.dataset.ghost!.length > a.textContent!.length)
            .map((a) => `${a.textContent}<${a.dataset.ghost}`),
        );
      }).observe(area, { attributes: true, attributeFilter: ['data-settling'] });
    });
    const gaps = () => page.evaluate(() => (window as unknown as { gaps: string[][] }).gaps.flat());
    const renders = await eq3Math(page).getAttribute('data-renders');

    // One change, x1 from 0.500 to 1.00: drawn at its own width at once, with no KaTeX render.
    await page.locator('input[name="q-x"]').fill('1');
    await expect(eq3Math(page).locator('.katex-html')).toContainText('1.00⋅1.00');
    await page.waitForTimeout(600);
    expect(await gaps()).toEqual([]);

    // A drag: 0.700, then 1.00 120 ms later. 1.00 is drawn in the room 0.700 had until it rests.
    await page.locator('input[name="q-x"]').evaluate(async (field: HTMLInputElement) => {
      for (const value of ['0.7', '1']) {
        field.value = value;
        field.dispatchEvent(new Event('input', { bubbles: true }));
        await new Promise((done) => setTimeout(done, 120));
      }
    });
    await expect.poll(gaps).toContain('1.00<0.700');
    expect(await eq3Math(page).getAttribute('data-renders')).toBe(renders);
    // At rest every number has the width of its digits again, and the panel looks exactly like
    // the same state rendered afresh.
    await expect(eq3Math(page)).not.toHaveAttribute('data-settling');
    const fresh = await browser.newPage({ viewport: page.viewportSize()! });
    await fresh.goto(`./${await settledHash(page)}`);
    await expect(eq3Math(fresh).locator('.katex-html')).toContainText('1.00⋅1.00');
    expect((await eq3Shot(page)).equals(await eq3Shot(fresh))).toBe(true);
    await fresh.close();
  });

  for (const [id, eq] of [
    ['cross-product', 'eq3'],
    ['euler-matrices', 's31-rz'],
    ['slerp', 'eq6'],
  ] as const)
    test(`${id}: live numbers drawn out of flow sit exactly where KaTeX draws them in flow`, async ({
      page,
    }) => {
      await openLesson(page, id);
      const math = page.locator(`.lesson-text .eqp[data-eq="${eq}"] .eqp-math`).first();
      await math.scrollIntoViewIfNeeded();
      await expect(math.locator('.eqp-live').first()).toBeAttached();
      await page.evaluate(() => document.fonts.ready);
      const drawn = await math.screenshot({ animations: 'disabled' });
      // KaTeX's own layout: each text back in flow, with no room around it.
      await page.addStyleTag({
        content:
          '.eqp-live { position: static !important } [data-ghost] { display: inline !important } [data-ghost]::after { content: none !important }',
      });
      expect(drawn.equals(await math.screenshot({ animations: 'disabled' }))).toBe(true);
    });

  test('copying from an equation gives its TeX, not the drawn text broken into lines', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,2,3&r=-2,1,0.5' });
    const panel = page.locator('.lesson-text .eqp[data-eq="eq3"]').first();
    await expect(panel.locator('.eqp-math .katex-html')).toContainText('5.00k');
    const copied = await panel.locator('.eqp-math .katex-html').evaluate((html) => {
      const event = new ClipboardEvent('copy', {
        clipboardData: new DataTransfer(),
        bubbles: true,
        cancelable: true,
      });
      html.dispatchEvent(event);
      return event.clipboardData!.getData('text/plain');
    });
    expect(copied).toContain('\\mathbf{k}');
    expect(copied).toContain('5.00');
    expect(copied).not.toContain('\n');
  });

  test('"Show as printed" renders the paper’s Eq 3 with the same numbers and a failing residual (E6)', async ({
    page,
  }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,0,0&r=0,1,0' });
    const panel = page.locator('.lesson-text .eqp[data-eq="eq3"]').first();
    const check = panel.locator('.eqp-check');
    await expect(check).toHaveText('✓ holds (|lhs − rhs| = 0)');
    await expect(panel.locator('.eqp-erratum')).toContainText('The paper prints');
    await expect(panel.locator('.eqp-erratum')).toContainText('E6');

    const toggle = panel.getByRole('button', { name: 'Show as printed' });
    await expect(toggle).toHaveAttribute('aria-pressed', 'false');
    await toggle.click();
    await expect(panel.locator('.eqp-printed-toggle')).toHaveAttribute('aria-pressed', 'true');
    // V(ij) = k, but the printed formula gives −k: it misses by |k − (−k)| = 2.
    await expect(check).toHaveText('✗ fails by 2.0');
    await expect(check).toHaveCSS('color', VERMILLION);
    await expect(panel.locator('.eqp-math .katex-html')).toContainText('−1.00k');

    await panel.locator('.eqp-printed-toggle').click();
    await expect(check).toHaveText(/^✓ holds/);
  });

  test('switches between the symbolic form and the numbers, and copies the TeX on screen', async ({
    page,
    context,
  }) => {
    await context.grantPermissions(['clipboard-read', 'clipboard-write']);
    await openLesson(page, 'cross-product', { query: 'q=1,2,3&r=-2,1,0.5' });
    const panel = page.locator('.lesson-text .eqp[data-eq="eq3"]').first();
    await panel.getByRole('button', { name: 'Symbolic' }).click();
    await expect(panel.getByRole('button', { name: 'Symbolic' })).toHaveAttribute(
      'aria-pressed',
      'true',
    );
    await expect(panel.locator('.eqp-math .katex-html')).toContainText('(y1z2−y2z1)');
    await panel.getByRole('button', { name: 'Copy TeX of Eq 3' }).click();
    await expect(panel.locator('.eqp-copy')).toHaveText(/^Copied ✓/);
    const copied = await page.evaluate(() => navigator.clipboard.readText());
    expect(copied).toContain('V(\\mathbf{q}\\mathbf{r}) = (y_1 z_2 - y_2 z_1)\\mathbf{i}');
    expect(copied).not.toContain('htmlData');
  });

  test('a deep link with eq=eq3&printed=1 opens Eq 3 as printed, failing', async ({ page }) => {
    await openLesson(page, 'cross-product', { query: 'q=1,0,0&r=0,1,0&eq=eq3&printed=1' });
    const panel = page.locator('.lesson-text .eqp[data-eq="eq3"]').first();
    await expect(panel).toHaveClass(/is-printed/);
    await expect(panel.locator('.eqp-check')).toHaveText('✗ fails by 2.0');
    // Focus is on the linked panel, so the next Tab goes on from there.
    await expect(panel).toBeFocused();
  });
});

test.describe('errata page', () => {
  test('lists every ERRATA.md entry in the paper’s order, each with both forms in KaTeX and a why', async ({
    page,
  }) => {
    await page.goto('./#/errata');
    const cards = page.locator('.erratum');
    await expect(cards).toHaveCount(ERRATA.length);
    await expect(page.locator('h1')).toHaveText('Errata: what the paper gets wrong');
    const ids = await cards.evaluateAll((els) => els.map((e) => e.id.replace('erratum-', '')));
    expect(ids).toEqual(ERRATA.map((e) => e.id));
    for (const card of await cards.all()) {
      // Mathematics is typeset by KaTeX; an entry that is prose only (a typo in a sentence) is text.
      await expect(card.locator('.erratum-printed .errata-math')).not.toBeEmpty();
      await expect(card.locator('.erratum-correct .errata-math')).not.toBeEmpty();
      await expect(card.locator('.erratum-why')).not.toBeEmpty();
    }
    // The misprinted equations themselves are rendered by KaTeX.
    await expect(page.locator('#erratum-E6 .erratum-printed .katex')).toHaveCount(1);
    await expect(page.locator('#erratum-E7 .erratum-correct .katex')).toHaveCount(1);
    await expect(page.locator('.katex-error')).toHaveCount(0);
  });

  test('every deep link opens its lesson on valid state, on the linked panel, failing when "as printed"', async ({
    page,
  }) => {
    test.setTimeout(240_000);
    await page.goto('./#/errata');
    // The errata page is lazy-loaded: wait for its links before reading them all at once.
    await expect(page.locator('.erratum-link a')).toHaveCount(ERRATA.length);
    const hrefs = await page
      .locator('.erratum-link a')
      .evaluateAll((as) => as.map((a) => a.getAttribute('href')));
    expect(hrefs).toEqual(ERRATA.map((e) => deepLink(e.link)));
    for (const entry of ERRATA) {
      const href = deepLink(entry.link);
      await page.goto(`./${href}`);
      await expect(
        page.locator(`article[data-lesson="${entry.link.lesson}"]`),
        href,
      ).toHaveAttribute('data-ready', 'true');
      // No param of the link was rejected or unknown.
      await expect(page.locator('.notices'), href).toBeEmpty();
      if (entry.link.equation) {
        const panel = page.locator(`.eqp[data-eq="${entry.link.equation}"]`).first();
        await expect(panel, href).toBeVisible();
        if (entry.link.printed) {
          await expect(panel, href).toHaveClass(/is-printed/);
          await expect(panel.locator('.eqp-check'), href).toHaveText(/^✗ fails by /);
        }
      }
    }
  });

  test('an erratum link from a panel scrolls to that entry', async ({ page }) => {
    await page.goto('./#/errata?entry=E6');
    await expect(page.locator('#erratum-E6')).toHaveClass(/is-target/);
    await expect(page.locator('#erratum-E6')).toBeInViewport();
  });
});

test('the home page downloads no KaTeX', async ({ page }) => {
  const urls: string[] = [];
  page.on('request', (r) => urls.push(r.url()));
  await page.goto('./');
  await expect(page.locator('h1')).toBeVisible();
  await page.waitForLoadState('networkidle');
  expect(urls.filter((u) => /katex/i.test(u))).toEqual([]);
  expect(await page.locator('.katex').count()).toBe(0);
});
