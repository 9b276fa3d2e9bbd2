import { describe, expect, it } from 'vitest';
import { breakAtRelations, breakLines } from '../../src/ui/panel-model';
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

describe('breaking an aligned formula further', () => {
  const thm = String.raw`\begin{aligned} \mathbf{r} &= 0.866 + 0.5\mathbf{i}, \quad \theta = 0.524, \quad \mathbf{u} = \mathbf{i} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= 1 + 2\mathbf{j} \end{aligned}`;

  it('leaves an aligned block alone at level 1', () => {
    expect(breakLines(thm, 1)).toBe(thm);
  });

  it('gives each \\quad statement inside it a line of its own at level 2', () => {
    const out = breakLines(thm, 2);
    expect(out).toBe(
      String.raw`\begin{aligned} \mathbf{r} &= 0.866 + 0.5\mathbf{i} \\ \theta &= 0.524 \\ \mathbf{u} &= \mathbf{i} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= 1 + 2\mathbf{j} \end{aligned}`,
    );
    expect(() => assertTex(out)).not.toThrow();
  });

  it('cuts each line at the + or − nearest its middle at level 3, never a leading sign', () => {
    const out = breakLines('q = -1.00 + 2.00i - 3.00j + 4.00k', 3);
    expect(out).toBe(
      String.raw`\begin{aligned} q &= -1.00 + 2.00i \\ &\quad - 3.00j + 4.00k \end{aligned}`,
    );
    expect(() => assertTex(out)).not.toThrow();
  });

  it('breaks a table and the product beside it onto two lines, leaving the table whole', () => {
    const tex = String.raw`\begin{array}{c|c} 1 & i \\ i & -1 \end{array} \qquad \mathbf{k}\mathbf{i} = \mathbf{j}`;
    const out = breakLines(tex, 1);
    expect(out).toContain(
      String.raw`\begin{array}{c|c} 1 & i \\ i & -1 \end{array} \\ \mathbf{k}\mathbf{i} &= \mathbf{j}`,
    );
    expect(() => assertTex(out)).not.toThrow();
  });
});

describe('breaking a chain inside an aligned line', () => {
  it('puts each further relation of an aligned line on a line of its own at level 2', () => {
    const tex = String.raw`\begin{aligned} u &= 0.188i \\ c\,u - s\,u^3 &= 0.750u + 0.250u = 0.188i + 0.282j \end{aligned}`;
    expect(breakLines(tex, 2)).toBe(
      String.raw`\begin{aligned} u &= 0.188i \\ c\,u - s\,u^3 &= 0.750u + 0.250u \\ &= 0.188i + 0.282j \end{aligned}`,
    );
  });

  it('halves only the longest lines at level 3', () => {
    const out = breakLines('a = 1 + 2 = 10.000 + 20.000 + 30.000 + 40.000', 3);
    expect(out).toBe(
      String.raw`\begin{aligned} a &= 1 + 2 \\ &= 10.000 + 20.000 \\ &\quad + 30.000 + 40.000 \end{aligned}`,
    );
  });
});
