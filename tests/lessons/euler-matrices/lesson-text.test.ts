import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { compileLessonMarkdown } from '../../../build/lesson-markdown';
import { deepLink, ERRATA } from '../../../src/equations';
import { parts } from '../../../src/lessons/euler-matrices/parts';

const file = 'src/lessons/euler-matrices/lesson.md';

describe('euler-matrices lesson text', () => {
  it('links “See E7 at θ = 30°” to the same view as the errata page’s E7 link', async () => {
    const { html } = await compileLessonMarkdown(
      readFileSync(join(__dirname, '../../..', file), 'utf8'),
      { file, parts },
    );
    const link = /<a class="inline-link" data-link="e7" href="([^"]*)">See E7 at θ = 30°<\/a>/.exec(
      html,
    );
    expect(link, 'lesson.md has the E7 link the code wires').not.toBeNull();
    const href = link![1]!.replace(/&amp;/g, '&');
    expect(href).toBe(
      deepLink({
        lesson: 'euler-matrices',
        params: { theta: '30' },
        equation: 's31-rz',
        printed: true,
      }),
    );
    expect(href).toBe(deepLink(ERRATA.find((e) => e.id === 'E7')!.link));
  });
});
