import { describe, expect, it } from 'vitest';
import { embedHref, fullLessonHref } from '../../src/app/router';
import { leaveOutRule, readShow } from '../../src/ui/embed-parts';

describe('show=, the parts an embed keeps', () => {
  it('is absent when the query has no show: every part shows', () => {
    expect(readShow('?embed=1')).toBeNull();
  });

  it('lists the ids given, in any case, and sets apart the ones that cannot be ids', () => {
    expect(readShow('?embed=1&show=eq5,T, eq6,<b>')).toEqual({
      ids: ['eq5', 't', 'eq6'],
      malformed: ['<b>'],
    });
  });

  it('reads none (or nothing) as no part at all', () => {
    expect(readShow('?show=none')).toEqual({ ids: [], malformed: [] });
    expect(readShow('?show=')).toEqual({ ids: [], malformed: [] });
  });

  it('goes into the embed link before the hash, none for an empty choice, and stays out of the full lesson', () => {
    const view = 'https://host.example/course/q/#/slerp?t=0.35';
    expect(embedHref(view, { show: ['eq5', 't'] })).toBe(
      'https://host.example/course/q/?embed=1&show=eq5,t#/slerp?t=0.35',
    );
    expect(embedHref(view, { show: [] })).toContain('?embed=1&show=none#');
    expect(embedHref(view, { show: null })).toBe(
      'https://host.example/course/q/?embed=1#/slerp?t=0.35',
    );
    expect(fullLessonHref(embedHref(view, { show: ['eq5'], figure: false }))).toBe(view);
  });

  it('hides the parts not listed, but not one that holds a listed part or sits inside one', () => {
    const rule = leaveOutRule(['steps', 'eq5']);
    const selector = rule.slice(0, rule.indexOf('{')).trim();
    expect(selector).toContain(
      ':not([data-part="steps"], [data-eq="steps"], [data-part="eq5"], [data-eq="eq5"])',
    );
    expect(selector).toContain(':not(:has([data-part="steps"]');
    expect(selector).toContain(':not(:is([data-part="steps"]');
    // With nothing listed, every part goes.
    expect(leaveOutRule([])).toMatch(
      /:is\(\[data-part\], \.eqp\[data-eq\]\) \{ display: none !important; \}$/,
    );
  });
});
