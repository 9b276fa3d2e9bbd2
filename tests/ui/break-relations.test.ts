import { describe, expect, it } from 'vitest';
import { breakAtRelations } from '../../src/ui/panel-model';
import { assertTex } from '../../src/ui/katex';

describe('breaking a long formula at its relations', () => {
  it('puts each relation of a chain on its own line, aligned on it', () => {
    expect(breakAtRelations('a = b + c = d')).toBe(
      '\\begin{aligned} a &= b + c \\\\ &= d \\end{aligned}',
    );
  });

  it('gives each statement that \\quad separates lines of its own', () => {
    expect(breakAtRelations('r = 1 + 2i, \\quad \\theta = 0.5')).toBe(
      '\\begin{aligned} r &= 1 + 2i \\\\ \\theta &= 0.5 \\end{aligned}',
    );
  });

  it('never breaks inside braces, \\left…\\right or a matrix', () => {
    const tex = '\\frac{a = b}{c} = \\left( x = y \\right) = \\begin{pmatrix} 1 & 2 \\end{pmatrix}';
    const out = breakAtRelations(tex);
    expect(out).toContain('\\frac{a = b}{c} &= \\left( x = y \\right)');
    expect(out).toContain('&= \\begin{pmatrix} 1 & 2 \\end{pmatrix}');
    expect(() => assertTex(out)).not.toThrow();
  });

  it('leaves a formula with one relation, or one already on lines, as it is', () => {
    expect(breakAtRelations('a = b')).toBe('a = b');
    const aligned = '\\begin{aligned} a &= b \\\\ &= c \\end{aligned}';
    expect(breakAtRelations(aligned)).toBe(aligned);
  });

  it('keeps the live-number tags, so in-place updates still find their slots', () => {
    const tex = 'x = \\htmlData{qn=0}{1.00} = \\htmlData{qn=1}{2.00}';
    const out = breakAtRelations(tex);
    expect(out).toContain('\\htmlData{qn=0}{1.00}');
    expect(out).toContain('\\htmlData{qn=1}{2.00}');
    expect(() => assertTex(out)).not.toThrow();
  });
});
