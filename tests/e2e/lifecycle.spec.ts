/**
 * Going through the lessons 50 times must not exhaust WebGL contexts or grow memory: each
 * navigation disposes the lesson and then its stage (renderer.dispose + forceContextLoss).
 */
import { expect, LESSONS, test } from './fixtures';

test('50 lesson switches leave one live WebGL context and a bounded JS heap', async ({ page }) => {
  test.setTimeout(180_000);
  await page.addInitScript(() => {
    const refs: WeakRef<WebGLRenderingContext | WebGL2RenderingContext>[] = [];
    const original = HTMLCanvasElement.prototype.getContext;
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    (HTMLCanvasElement.prototype as any).getContext = function (
      this: HTMLCanvasElement,
      type: string,
      ...rest: unknown[]
    ) {
      // eslint-disable-next-line @typescript-eslint/no-explicit-any
      const ctx = (original as any).call(this, type, ...rest);
      if (ctx && /webgl/i.test(type) && !refs.some((r) => r.deref() === ctx))
        refs.push(new WeakRef(ctx));
      return ctx;
    };
    // eslint-disable-next-line @typescript-eslint/no-explicit-any
    (window as any).__webgl = () => ({
      created: refs.length,
      live: refs.filter((r) => {
        const c = r.deref();
        return c !== undefined && !c.isContextLost();
      }).length,
    });
  });
  const cdp = await page.context().newCDPSession(page);
  const heap = async (): Promise<number> => {
    await cdp.send('HeapProfiler.collectGarbage');
    await cdp.send('HeapProfiler.collectGarbage');
    const { usedSize } = await cdp.send('Runtime.getHeapUsage');
    return usedSize;
  };
  await page.goto('./');
  const visit = async (i: number): Promise<void> => {
    const id = LESSONS[i % LESSONS.length]!.id;
    await page.evaluate((hash) => {
      location.hash = hash;
    }, `#/${id}`);
    await expect(page.locator(`article[data-lesson="${id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
    );
  };
  for (let i = 0; i < 10; i += 1) await visit(i);
  const warm = await heap();
  for (let i = 10; i < 50; i += 1) await visit(i);
  await page.waitForTimeout(200);
  const after = await heap();
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  const contexts = (await page.evaluate(() => (window as any).__webgl())) as {
    created: number;
    live: number;
  };
  const { JSHeapUsedSize } = Object.fromEntries(
    (await cdp.send('Performance.enable'), (await cdp.send('Performance.getMetrics')).metrics).map(
      (m) => [m.name, m.value],
    ),
  ) as Record<string, number>;
  const summary = `after 50 switches: ${contexts.live} live WebGL context(s) of ${contexts.created} created; JS heap ${(warm / 1e6).toFixed(2)} MB after 10 switches, ${(after / 1e6).toFixed(2)} MB after 50 (Performance.getMetrics JSHeapUsedSize ${((JSHeapUsedSize ?? 0) / 1e6).toFixed(2)} MB)`;
  console.log(summary);
  test.info().annotations.push({ type: 'lifecycle', description: summary });
  expect(contexts.created).toBeGreaterThanOrEqual(50);
  expect(contexts.live).toBe(1);
  await expect(page.locator('canvas')).toHaveCount(1);
  expect(after - warm, 'the heap does not grow with lesson switches').toBeLessThan(4 * 1024 * 1024);
});
