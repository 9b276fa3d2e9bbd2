import { describe, expect, it } from 'vitest';
import { embedSnippet, fullLessonHref, isEmbed, resolveRoute } from '../../src/app/router';
import { lessons } from '../../src/lessons/registry';

describe('the lesson registry', () => {
  it('lists the six lessons in the paper’s order with fixed ids', () => {
    expect(lessons.map((l) => l.id)).toEqual([
      'algebra',
      'cross-product',
      'rotation-proof',
      'euler-matrices',
      'gimbal',
      'slerp',
    ]);
    expect(lessons.map((l) => l.section)).toEqual(['§2.1', '§2.2', '§2.2', '§3', '§4.1', '§4.2.1']);
  });

  it('gives every lesson a title, a one-sentence summary and an inline SVG preview', () => {
    for (const lesson of lessons) {
      expect(lesson.title.length).toBeGreaterThan(3);
      expect(lesson.summary).toMatch(/^[A-Z].*\.$/);
      expect(lesson.summary.split(/\.\s/).length).toBe(1);
      expect(lesson.preview).toMatch(/^<svg[^>]*aria-hidden="true"/);
      expect(lesson.preview).not.toMatch(/NaN|undefined/);
    }
  });
});

describe('routes', () => {
  it('resolves home, errata, each lesson, and anything else as not found', () => {
    expect(resolveRoute('').kind).toBe('home');
    expect(resolveRoute('#/').kind).toBe('home');
    expect(resolveRoute('#/errata').kind).toBe('errata');
    for (const lesson of lessons) {
      const route = resolveRoute(`#/${lesson.id}?t=0.3`);
      expect(route.kind === 'lesson' && route.lesson.id).toBe(lesson.id);
    }
    expect(resolveRoute('#/nope')).toEqual({ kind: 'not-found', path: 'nope' });
    expect(resolveRoute('#/SLERP').kind).toBe('not-found');
  });

  it('reads embed mode from the query string before the hash', () => {
    expect(isEmbed('?embed=1')).toBe(true);
    expect(isEmbed('?x=2&embed=1')).toBe(true);
    expect(isEmbed('')).toBe(false);
    expect(isEmbed('?embed=0')).toBe(false);
  });

  it('links an embedded view to the full lesson with the same state', () => {
    expect(fullLessonHref('https://host.example/course/q/?embed=1#/slerp?t=0.35')).toBe(
      'https://host.example/course/q/#/slerp?t=0.35',
    );
  });

  it('makes an iframe snippet that embeds the current view, with the title escaped', () => {
    const snippet = embedSnippet(
      'https://host.example/course/q/#/slerp?t=0.35&axis=0,0,1',
      'Slerp "vs" lerp',
    );
    expect(snippet).toBe(
      '<iframe src="https://host.example/course/q/?embed=1#/slerp?t=0.35&amp;axis=0,0,1" title="Slerp &quot;vs&quot; lerp" width="100%" height="640" style="border:0;max-width:100%" loading="lazy"></iframe>',
    );
  });
});
