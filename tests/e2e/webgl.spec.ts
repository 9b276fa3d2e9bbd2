/** The stage: render on demand, context loss, the pixel-ratio cap and the no-WebGL fallback. */
import {
  distinctColours,
  expect,
  LESSONS,
  openLesson,
  pixelDifference,
  saturatedPixels,
  test,
} from './fixtures';

const frames = async (page: import('@playwright/test').Page): Promise<number> =>
  Number(await page.locator('.lesson-figure .stage').getAttribute('data-frames'));

for (const lesson of LESSONS) {
  test(`${lesson.id}: renders on demand only, and nothing autoplays under prefers-reduced-motion`, async ({
    page,
  }) => {
    await page.emulateMedia({ reducedMotion: 'reduce' });
    await openLesson(page, lesson.id);
    // The render worker starts with the lesson: its first frames (and its first shader compiles)
    // come once it has loaded. Settled = the same count twice, 1 s apart.
    let previous = -1;
    await expect
      .poll(
        async () => {
          const now = await frames(page);
          const same = now > 0 && now === previous;
          previous = now;
          return same;
        },
        { intervals: [1000], timeout: 15_000 },
      )
      .toBe(true);
    const settled = await frames(page);
    await page.waitForTimeout(1000);
    expect(await frames(page), 'no frames are drawn while nothing changes').toBe(settled);
    const slider = page.locator('.lesson-controls input[type="range"]').first();
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(() => frames(page)).toBeGreaterThan(settled);
  });

  test(`${lesson.id}: without WebGL says so in the figure, and its controls still work`, async ({
    page,
    problems,
  }) => {
    await page.addInitScript(() => {
      const original = HTMLCanvasElement.prototype.getContext;
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      (HTMLCanvasElement.prototype as any).getContext = function (
        this: HTMLCanvasElement,
        type: string,
        ...rest: unknown[]
      ) {
        if (/webgl/i.test(type)) return null;
        // eslint-disable-next-line @typescript-eslint/no-explicit-any
        return (original as any).call(this, type, ...rest);
      };
    });
    // And in the render worker, which asks for its own context: no WebGL anywhere.
    const noWebGL = `{ const original = OffscreenCanvas.prototype.getContext;
      OffscreenCanvas.prototype.getContext = function (type, ...rest) {
        return /webgl/i.test(type) ? null : original.call(this, type, ...rest);
      }; }\n`;
    let workerRouted = 0;
    await page.route(/render-worker-[^/]*\.js$/, async (route) => {
      const response = await route.fetch();
      workerRouted += 1;
      await route.fulfill({ response, body: noWebGL + (await response.text()) });
    });
    await openLesson(page, lesson.id);
    await expect(page.locator('.lesson-figure')).toContainText(
      'This 3D view needs WebGL. The equations and controls still work.',
    );
    await expect(page.locator('.lesson-figure canvas')).toHaveCount(0);
    expect(workerRouted, 'the render worker was asked too').toBe(1);
    const slider = page.locator('.lesson-controls input[type="range"]').first();
    const before = await slider.inputValue();
    await slider.focus();
    await page.keyboard.press('ArrowRight');
    await expect(slider).not.toHaveValue(before);
    await expect.poll(() => page.evaluate(() => location.hash)).toContain('?');
    expect(problems.errors).toEqual([]);
  });
}

/** Colours of the canvas alone: the CSS labels and the Reset button over it are hidden. */
async function canvasColours(page: import('@playwright/test').Page): Promise<number> {
  await page.addStyleTag({ content: '.stage-labels, .stage-reset { visibility: hidden; }' });
  return distinctColours(page, '.lesson-figure canvas');
}

test('each stage draws in its own render worker, and the figure shows the scene', async ({
  page,
}) => {
  await openLesson(page, LESSONS[0]!.id);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  expect(page.workers()).toHaveLength(1);
  expect(await canvasColours(page)).toBeGreaterThan(8);
  await page.evaluate((hash) => {
    location.hash = hash;
  }, `#/${LESSONS[1]!.id}`);
  await expect(page.locator(`article[data-lesson="${LESSONS[1]!.id}"]`)).toHaveAttribute(
    'data-ready',
    'true',
  );
  // The first lesson's worker has closed itself; the new lesson has one.
  await expect.poll(() => page.workers().length).toBe(1);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  expect(await canvasColours(page)).toBeGreaterThan(8);
});

test('when a stage says it drew, its canvas shows the scene, so labels never float over a blank figure', async ({
  page,
}) => {
  await page.setViewportSize({ width: 390, height: 844 });
  for (const lesson of LESSONS) {
    await openLesson(page, lesson.id);
    // The canvas alone: the labels are what waits for the stage's first frame.
    await page.addStyleTag({ content: '.stage-labels { visibility: hidden !important; }' });
    await page.locator('.lesson-figure .stage[data-drawn]').waitFor();
    const box = await page.locator('.lesson-figure canvas').boundingBox();
    if (!box) throw new Error(`${lesson.id}: the figure's canvas has no box`);
    // A page shot with a clip is taken at once; an element shot first waits for it to be stable.
    const png = await page.screenshot({ clip: box });
    expect(await saturatedPixels(page, png), lesson.id).toBeGreaterThan(1000);
  }
});

test('every shown label sits inside its figure, also the label of a vector that points past the view', async ({
  page,
}) => {
  const cases = [
    ...LESSONS.map((lesson) => ({ id: lesson.id, query: '' })),
    // q × r = 2i − j reaches past the figure's left edge in the default view.
    { id: 'cross-product', query: 'q=1,2,0&r=0,0,1' },
  ];
  for (const [width, height, { id, query }] of [
    ...cases.map((c) => [1280, 800, c] as const),
    ...cases.map((c) => [390, 844, c] as const),
  ]) {
    await page.setViewportSize({ width, height });
    await openLesson(page, id, { query });
    await page.locator('.lesson-figure .stage[data-drawn]').waitFor();
    const outside = () =>
      page.evaluate(() => {
        const figure = document.querySelector('.lesson-figure canvas')!.getBoundingClientRect();
        return [...document.querySelectorAll<HTMLElement>('.lesson-figure .scene-label')]
          .filter((label) => label.offsetParent !== null && label.textContent !== '')
          .filter((label) => {
            const box = label.getBoundingClientRect();
            return (
              box.left < figure.left - 0.5 ||
              box.right > figure.right + 0.5 ||
              box.top < figure.top - 0.5 ||
              box.bottom > figure.bottom + 0.5
            );
          })
          .map((label) => label.textContent);
      });
    await expect.poll(outside, { message: `${id}?${query} at ${width} px` }).toEqual([]);
  }
});

test('without OffscreenCanvas the stage draws on the page itself', async ({ page }) => {
  await page.addInitScript(() => {
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    delete (HTMLCanvasElement.prototype as any).transferControlToOffscreen;
  });
  await openLesson(page, LESSONS[0]!.id);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  expect(page.workers()).toHaveLength(0);
  expect(await canvasColours(page)).toBeGreaterThan(8);
});

test('if the render worker cannot start, the stage draws on the page instead', async ({ page }) => {
  await page.addInitScript(() => {
    // What a Content-Security-Policy without worker-src, or a failed worker script, amounts to.
    window.Worker = class {
      constructor() {
        throw new Error('workers are blocked here');
      }
    } as unknown as typeof Worker;
  });
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning') warnings.push(m.text());
  });
  await openLesson(page, LESSONS[0]!.id);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  expect(await canvasColours(page)).toBeGreaterThan(8);
  expect(warnings.join('\n')).toMatch(/draws on the page.*workers are blocked here/);
});

test('if the render worker script fails to load, the stage switches to drawing on the page', async ({
  page,
}) => {
  await page.route('**/render-worker-*.js', (route) =>
    route.fulfill({ status: 503, body: 'unavailable' }),
  );
  await openLesson(page, LESSONS[0]!.id);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  expect(await canvasColours(page)).toBeGreaterThan(8);
  await expect(page.locator('.lesson-figure .stage-loading')).toHaveCount(0);
  // The controls drive the new canvas: a key on the slider draws another frame.
  const drawn = await frames(page);
  await page.locator('.lesson-controls input[type="range"]').first().focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => frames(page)).toBeGreaterThan(drawn);
});

test('a lost WebGL context is handled and the scene is drawn again when it is restored', async ({
  page,
}) => {
  // The page's own context (the worker's is out of reach of a test): the path without OffscreenCanvas.
  await page.addInitScript(() => {
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    delete (HTMLCanvasElement.prototype as any).transferControlToOffscreen;
  });
  const lesson = LESSONS[0]!;
  await openLesson(page, lesson.id);
  await page.waitForTimeout(300);
  await page.evaluate(async () => {
    const canvas = document.querySelector<HTMLCanvasElement>('.lesson-figure canvas')!;
    const gl = canvas.getContext('webgl2')!;
    const ext = gl.getExtension('WEBGL_lose_context')!;
    const lost = new Promise((resolve) =>
      canvas.addEventListener('webglcontextlost', resolve, { once: true }),
    );
    ext.loseContext();
    await lost;
    const restored = new Promise((resolve) =>
      canvas.addEventListener('webglcontextrestored', resolve, { once: true }),
    );
    setTimeout(() => ext.restoreContext(), 50);
    await restored;
  });
  const afterRestore = await frames(page);
  await page.locator('.lesson-controls input[type="range"]').first().focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(() => frames(page)).toBeGreaterThan(afterRestore);
  expect(await distinctColours(page, '.lesson-figure canvas')).toBeGreaterThan(8);
});

test('caps the pixel ratio at 2 on a high-density screen', async ({ browser }) => {
  const context = await browser.newContext({
    viewport: { width: 1280, height: 800 },
    deviceScaleFactor: 3,
  });
  const page = await context.newPage();
  await openLesson(page, LESSONS[0]!.id);
  await expect(page.locator('.lesson-figure .stage')).toHaveAttribute('data-drawing-buffer', /x/);
  // The drawing buffer's size as the renderer (in its worker) reports it.
  const { width, cssWidth } = await page
    .locator('.lesson-figure .stage')
    .evaluate((stage: HTMLElement) => ({
      width: Number(stage.dataset.drawingBuffer!.split('x')[0]),
      cssWidth: stage.querySelector('canvas')!.clientWidth,
    }));
  expect(width).toBeLessThanOrEqual(cssWidth * 2 + 1);
  expect(width).toBeGreaterThanOrEqual(cssWidth * 2 - 2);
  await context.close();
});

test('the Reset view button brings the camera back after the view is turned', async ({
  page,
}, testInfo) => {
  await openLesson(page, LESSONS[0]!.id);
  const canvas = page.locator('.lesson-figure canvas');
  await page.mouse.move(0, 0);
  await expect.poll(() => frames(page)).toBeGreaterThan(0);
  const box = (await canvas.boundingBox())!;
  // The scene above the Reset button (whose own hover and focus styles are not the point here).
  const clip = { x: box.x, y: box.y, width: box.width, height: box.height - 70 };
  // The view to come back to is the settled one: on a loaded machine a frame asked for while the
  // worker loaded can land later than any fixed wait, so wait until two captures agree.
  let start = await page.screenshot({ clip });
  await expect
    .poll(
      async () => {
        await page.waitForTimeout(250);
        const next = await page.screenshot({ clip });
        const still = next.equals(start);
        start = next;
        return still;
      },
      { timeout: 15_000 },
    )
    .toBe(true);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 120, box.y + box.height / 2 + 40, { steps: 8 });
  await page.mouse.up();
  // Frames arrive from the render worker a little after the page's own: wait for them.
  await expect.poll(async () => (await page.screenshot({ clip })).equals(start)).toBe(false);
  const turned = await page.screenshot({ clip });
  // The turn moved the scene: a large part of the picture changed.
  const moved = await pixelDifference(page, start, turned);
  expect(moved.differing).toBeGreaterThan(moved.pixels * 0.01);
  await page.getByRole('button', { name: 'Reset view' }).click();
  await page.mouse.move(0, 0);
  // Back where it started. Not bit for bit: when this failed in CI (3 runs of 7), one pixel of
  // 177,660 came back one level off in two channels (248,250,251 for 249,250,252), a software
  // rasterizer's rounding that nothing on screen shows (why it varies is not known: Reset runs
  // the same arithmetic as the first view). What must hold is that nothing visibly differs: no
  // channel off by more than 2, on at most 0.1% of the pixels. A Reset that did nothing leaves
  // the turned view, which differs on more than 1%.
  let restored = turned;
  let left = moved;
  try {
    await expect
      .poll(
        async () => {
          restored = await page.screenshot({ clip });
          left = await pixelDifference(page, start, restored);
          return left.worst <= 2 && left.differing <= left.pixels * 0.001;
        },
        { timeout: 15_000 },
      )
      .toBe(true);
  } catch (error) {
    // Written to the results folder, which the list reporter (unlike an attachment) keeps.
    const { writeFileSync } = await import('node:fs');
    for (const [name, body] of Object.entries({ start, turned, restored }))
      writeFileSync(testInfo.outputPath(`${name}.png`), body);
    console.log(`Reset view: ${left.differing} pixels still differ, by up to ${left.worst}`);
    throw error;
  }
});
