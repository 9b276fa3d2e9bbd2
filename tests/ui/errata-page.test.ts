import { describe, expect, it } from 'vitest';
import { ERRATA } from '../../src/equations';
import { splitProse } from '../../src/app/errata-page';
import { assertTex } from '../../src/ui/katex';

describe('the errata page’s prose splitting', () => {
  it('turns top-level \\text{…} into prose and keeps the mathematics between', () => {
    expect(
      splitProse(String.raw`-\mathbf{q} \text{ is the same rotation: } 2\pi - \theta`),
    ).toEqual([
      { prose: false, text: String.raw`-\mathbf{q}` },
      { prose: true, text: ' is the same rotation: ' },
      { prose: false, text: String.raw`2\pi - \theta` },
    ]);
  });

  it('leaves \\text inside a group alone', () => {
    expect(splitProse(String.raw`x^{\text{a}} + 1`)).toEqual([
      { prose: false, text: String.raw`x^{\text{a}} + 1` },
    ]);
  });

  it('leaves every mathematics segment of every entry valid TeX', () => {
    for (const e of ERRATA) {
      for (const tex of [e.printed, e.correct]) {
        for (const part of splitProse(tex))
          if (!part.prose)
            expect(() => assertTex(part.text), `${e.id}: ${part.text}`).not.toThrow();
      }
    }
  });
});
