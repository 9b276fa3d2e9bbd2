/**
 * The errata page's "see it live" links, followed as a student follows them: from `#/errata`, a
 * click on each entry's link opens its lesson with every setting of the link read, on the panel
 * the link names (by the label that panel shows), scrolled to and focused. A link "as printed"
 * shows that entry's printed form failing, a precondition link that breaks the precondition shows
 * the panel's own check failing, and every other linked panel holds. A link to a part of a lesson
 * with no panel opens at the section it names, and the numbers an entry quotes are on screen.
 * One test per lesson, each walking through that lesson's entries.
 */
import type { Page } from '@playwright/test';
import { ERRATA, PANEL_LABELS, deepLink, type ErratumEntry } from '../../src/equations/errata';
import { LESSONS, expect, test } from './fixtures';

/**
 * Opens the errata page afresh, clicks the entry's link, and waits for the lesson it opens. Each
 * link starts from a new document, as a link opened from the errata page in a new tab or a first
 * visit does: the lesson mounts once, so the panel it lands on is this link's doing alone.
 */
async function follow(page: Page, entry: ErratumEntry): Promise<void> {
  const { link } = entry;
  await page.goto('about:blank');
  await page.goto('./#/errata');
  const anchor = page.locator(`#erratum-${entry.id} .erratum-link a`);
  await expect(anchor).toHaveAttribute('href', deepLink(link));
  // The text says where to look, and what the panel shows there.
  if (link.equation) await expect(anchor).toContainText(`, ${PANEL_LABELS[link.equation]}`);
  if (link.section) await expect(anchor).toContainText(`, section “${link.section.title}”`);
  if (link.printed) await expect(anchor).toContainText(', as printed →');
  else await expect(anchor).not.toContainText('as printed');
  if (link.fails) await expect(anchor).toContainText(', where it fails →');
  await anchor.click();
  await expect(page).toHaveURL(new RegExp(`#/${link.lesson}(\\?|$)`));
  await expect(page.locator(`article[data-lesson="${link.lesson}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  // Every setting of the link was read: no notice of ignored or unknown settings.
  await expect(page.locator('.notice-url')).toHaveCount(0);
}

/** The linked panel: there, labelled, scrolled to and focused, its check as the entry says. */
async function expectLinkedPanel(page: Page, entry: ErratumEntry): Promise<void> {
  const { link } = entry;
  if (!link.equation) return;
  const panel = page.locator(`.lesson-text .eqp[data-eq="${link.equation}"]`);
  await expect(panel).toHaveCount(1);
  await expect(panel).toBeVisible();
  await expect(panel).toHaveClass(/is-linked/);
  // Scrolled to: its head, which names it, is on screen, and the keyboard goes on from it. (Soft,
  // so that a link landing off its panel still fails the test but leaves the other links checked.)
  await expect(panel.locator('.eqp-label')).toHaveText(PANEL_LABELS[link.equation]);
  await expect.soft(panel.locator('.eqp-label'), `${entry.id} lands on its panel`).toBeInViewport();
  await expect(panel).toBeFocused();
  const check = panel.locator('.eqp-check');
  if (link.printed) {
    // The paper's form of this very entry, failing for these numbers.
    await expect(panel).toHaveClass(/is-printed/);
    await expect(panel.locator('.eqp-badge')).toBeVisible();
    await expect(panel.locator('.eqp-printed-toggle')).toHaveAttribute('aria-pressed', 'true');
    await expect(panel.locator('.eqp-erratum-link')).toHaveText(entry.id);
    await expect(check).toHaveAttribute('data-status', 'fails');
    await expect(check).toHaveText(/^✗ fails by /);
  } else {
    await expect(panel).not.toHaveClass(/is-printed/);
    await expect(check).toHaveAttribute('data-status', link.fails ? 'fails' : 'holds');
    await expect(check).toHaveText(link.fails ? /^✗ fails by / : /^✓ holds /);
  }
}

/** The section a link without a panel names, and the live numbers the entry quotes. */
async function expectSectionAndNumbers(page: Page, entry: ErratumEntry): Promise<void> {
  const { link } = entry;
  if (link.section) {
    // Opened there: the heading is on screen without a scroll of ours, and focused.
    const heading = page.locator(`.lesson-text #${link.section.id}`);
    await expect(heading).toHaveCount(1);
    await expect(heading).toHaveText(link.section.title);
    await expect.soft(heading, `${entry.id} lands on its section`).toBeInViewport();
    await expect(heading).toBeFocused();
  }
  for (const [id, text] of Object.entries(link.live ?? {})) {
    await expect(page.locator(`.lesson-text [data-live="${id}"]`)).toHaveText(text);
    expect(entry.why).toContain(text);
  }
}

for (const lesson of LESSONS) {
  const entries = ERRATA.filter((e) => e.link.lesson === lesson.id);
  test(`every errata link into ${lesson.id} (${entries.map((e) => e.id).join(', ')}) opens its case on the panel or section it names, failing where it says so`, async ({
    page,
  }) => {
    expect(entries.length).toBeGreaterThan(0);
    test.setTimeout(30_000 + 15_000 * entries.length);
    for (const entry of entries) {
      await test.step(`${entry.id}: ${deepLink(entry.link)}`, async () => {
        await follow(page, entry);
        await expectLinkedPanel(page, entry);
        await expectSectionAndNumbers(page, entry);
        if (entry.link.params.n !== undefined) {
          // The slerp lesson's MATLAB listing runs with the link's iterations (T5: 2 draw 3).
          const n = Number(entry.link.params.n);
          await expect(page.getByTestId('matlab-iterations')).toHaveValue(String(n));
          await expect(page.locator('.slerp-matlab-caption')).toContainText(
            `${n} iterations draw ${n + 1} vectors`,
          );
        }
      });
    }
  });
}
