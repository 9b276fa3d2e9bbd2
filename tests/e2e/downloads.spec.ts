/**
 * What a first visit downloads: three.js once, shared by the page and its render worker, which is
 * a chunk of the same build (build/vite-plugin-render-worker.ts), not a bundle with its own copy.
 */
import { expect, LESSONS, test } from './fixtures';

/** A string from three.js's core (its scene graph) and one from its WebGLRenderer. */
const CORE = "Object3D.add: object can't be added as a child of itself";
const RENDERER = 'WebGLRenderer: Context Lost.';

for (const lesson of LESSONS) {
  test(`${lesson.id}: a first visit downloads three.js once, for the page and its render worker`, async ({
    page,
  }) => {
    const fetched: { path: string; core: boolean; renderer: boolean }[] = [];
    // The context, not the page: it also sees the render worker's requests.
    await page.context().route(/\.js$/, async (route) => {
      const response = await route.fetch();
      const body = (await response.body()).toString();
      fetched.push({
        path: new URL(route.request().url()).pathname,
        core: body.includes(CORE),
        renderer: body.includes(RENDERER),
      });
      await route.fulfill({ response, body });
    });
    await page.goto(`./#/${lesson.id}`);
    await expect(page.locator(`article[data-lesson="${lesson.id}"]`)).toHaveAttribute(
      'data-ready',
      'true',
    );
    // The worker's first frame: by then it has loaded everything it imports.
    await expect(page.locator('.lesson-figure .stage')).toHaveAttribute('data-drawn', 'true');
    // Each part of three.js is in one file, whoever asks for it: the page and the worker ask for
    // the same URLs, which a static host's cache then serves once. (This test server says
    // no-store, so here they may be fetched twice; what must not happen is a second copy.)
    const files = (pick: (f: (typeof fetched)[number]) => boolean) => [
      ...new Set(fetched.filter(pick).map((f) => f.path)),
    ];
    expect(files((f) => f.core)).toHaveLength(1);
    expect(files((f) => f.renderer)).toHaveLength(1);
    // The page itself never loads the WebGLRenderer: only its render worker runs one, and the
    // page's fallback renderer (local-painter) is a dynamic import taken only when it must draw.
    // Followed from the page's entry: every static and dynamic import but that one (the worker's
    // script is a URL, not an import, so it is not followed either).
    const base = new URL('./assets/', page.url());
    const entry = await page.evaluate(
      () => document.querySelector<HTMLScriptElement>('script[type="module"][src]')!.src,
    );
    const seen = new Set<string>();
    const queue = [new URL(entry).pathname];
    while (queue.length > 0) {
      const path = queue.shift()!;
      if (seen.has(path)) continue;
      seen.add(path);
      const text = await (await page.request.get(path)).text();
      for (const [, target] of text.matchAll(
        /(?:from|import)\s*\(?\s*["'`]\.\/([\w.-]+\.js)["'`]/g,
      ))
        if (!target!.startsWith('local-painter')) queue.push(new URL(target!, base).pathname);
    }
    expect([...seen]).not.toContain(files((f) => f.renderer)[0]);
    expect([...seen]).toContain(files((f) => f.core)[0]);
    await page.context().unrouteAll({ behavior: 'ignoreErrors' });
  });
}
