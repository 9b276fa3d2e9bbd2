/**
 * The derivations of §2.1 (ij = k, ji = −k) and of each Table 1 entry from Eq 1: every line is
 * multiplied out by the math module, and a line with a slip fails its check.
 */
import { describe, expect, it } from 'vitest';
import { additionView } from '../../../src/lessons/algebra/equations';
import {
  DERIVATION,
  STEP_TOTAL,
  cellDerivation,
  evaluateWord,
  lineCheck,
  stepPosition,
  whyTex,
  wordTex,
} from '../../../src/lessons/algebra/derive';
import { CELLS, DEFAULT_STATE, UNIT, cellParts, schema } from '../../../src/lessons/algebra/state';
import { powersOf, powersText } from '../../../src/lessons/algebra/table';
import { tableView } from '../../../src/lessons/algebra/equations';
import { def201, quatDistance, thm212 } from '../../../src/equations';
import { add, multiply, quat } from '../../../src/math';
import { assertTex } from '../../../src/ui/katex';
import { readParams } from '../../../src/ui/url-state';

const near = (a: ReturnType<typeof quat>, b: ReturnType<typeof quat>) =>
  expect(quatDistance(a, b)).toBeLessThan(1e-15);

describe('words in the units', () => {
  it('multiply out as the math module does, with −, ² and grouping', () => {
    near(evaluateWord('ij'), quat(0, 0, 0, 1));
    near(evaluateWord('−(−1)k'), quat(0, 0, 0, 1));
    near(evaluateWord('ijk²'), quat(0, 0, 0, -1));
    near(evaluateWord('ijk'), quat(-1, 0, 0, 0));
    near(evaluateWord('j²k'), quat(0, 0, 0, -1));
  });

  it('refuse what they cannot read, rather than read it as 1', () => {
    expect(() => evaluateWord('ix')).toThrow(/unexpected "x"/);
    expect(() => evaluateWord('²')).toThrow(/nothing to square/);
  });

  it('are written as valid TeX with bold units', () => {
    expect(wordTex('−ijk²')).toBe(String.raw`-\mathbf{i}\mathbf{j}\mathbf{k}^2`);
    for (const d of DERIVATION) for (const l of d.lines) assertTex(wordTex(l.rhs));
  });
});

describe('the walk through ij = k and ji = −k', () => {
  it('has every line equal to its left side, ending on the math module’s product', () => {
    for (const d of DERIVATION) {
      for (const line of d.lines) expect(lineCheck(d.lhs, line.rhs).status, line.rhs).toBe('holds');
      near(evaluateWord(d.lines.at(-1)!.rhs), evaluateWord(d.lhs));
    }
    expect(DERIVATION.map((d) => d.lines.at(-1)!.rhs)).toEqual(['k', '−k']);
  });

  it('fails a line with a slip: ji = k, or ij = −ijk', () => {
    expect(lineCheck('ji', 'k').status).toBe('fails');
    expect(lineCheck('ij', '−ijk').status).toBe('fails');
  });

  it('maps a step to its derivation and line, and clamps steps outside 1 … STEP_TOTAL', () => {
    const first = DERIVATION[0]!.lines.length;
    expect(stepPosition(1)).toEqual({ derivation: 0, shown: 1 });
    expect(stepPosition(first)).toEqual({ derivation: 0, shown: first });
    expect(stepPosition(first + 1)).toEqual({ derivation: 1, shown: 1 });
    expect(stepPosition(0)).toEqual({ derivation: 0, shown: 1 });
    expect(stepPosition(STEP_TOTAL + 5)).toEqual({
      derivation: DERIVATION.length - 1,
      shown: DERIVATION.at(-1)!.lines.length,
    });
  });

  it('keeps the step in the URL, and answers a step past the end with the default', () => {
    expect(readParams(schema, new URLSearchParams('step=7')).values.step).toBe(7);
    const past = readParams(schema, new URLSearchParams(`step=${STEP_TOTAL + 1}`));
    expect(past.values.step).toBe(1);
    expect(past.invalid.map((p) => p.key)).toEqual(['step']);
  });
});

describe('a Table 1 entry explains itself', () => {
  it('derives every entry from Eq 1, each relation checked, the last one the entry', () => {
    for (const cell of CELLS) {
      const relations = cellDerivation(cell);
      expect(relations.length).toBeGreaterThan(0);
      for (const r of relations) {
        expect(lineCheck(r.lhs, r.rhs).status, `${cell}: ${r.lhs} = ${r.rhs}`).toBe('holds');
        assertTex(whyTex(r));
      }
      const last = relations.at(-1)!;
      const { row, col } = cellParts(cell);
      near(evaluateWord(last.rhs), multiply(UNIT[row], UNIT[col]));
      if (row !== col) expect(last.lhs).toBe(cell);
    }
  });

  it('spells out the picked entry’s derivation in the panel, and its note follows the entry', () => {
    const ji = tableView({ ...DEFAULT_STATE, cell: 'ji' });
    expect(ji.substituted).toContain(String.raw`\mathbf{j}^2\mathbf{k} &= \mathbf{j}\mathbf{i}`);
    expect(ji.notes).toEqual(['Read a cell as (row)·(column): row j, column i is j·i = −k.']);
    expect(ji.check.status).toBe('holds');
    expect(tableView({ ...DEFAULT_STATE, cell: 'ki' }).notes?.[0]).toContain('k·i = j');
    assertTex(ji.substituted);
  });
});

describe('checks that compare two independent sides', () => {
  it('fail the addition panel for a sum that drops or doubles a coefficient', () => {
    expect(additionView(DEFAULT_STATE).check.status).toBe('holds');
    const dropsK = (q: ReturnType<typeof quat>, r: ReturnType<typeof quat>) => {
      const s = add(q, r);
      return quat(s.w, s.x, s.y, 0);
    };
    const doublesA = (q: ReturnType<typeof quat>, r: ReturnType<typeof quat>) => {
      const s = add(q, r);
      return quat(2 * s.w, s.x, s.y, s.z);
    };
    expect(additionView(DEFAULT_STATE, dropsK).check.status).toBe('fails');
    expect(additionView(DEFAULT_STATE, doublesA).check.status).toBe('fails');
  });

  it('read Def 2.0.1’s coefficients back from q with products, so the printed form still fails', () => {
    const view = def201(quat(1, 2, 3, 4));
    expect(view.check.status).toBe('holds');
    expect(view.erratum?.printed.check.status).toBe('fails');
    expect(view.erratum?.printed.check.residual).toBeCloseTo(1, 12);
  });
});

describe('Thm 2.1.2, corrected', () => {
  it('leaves ij − (a + bi + cj) of size 1 at the least-squares a, b, c, the k part', () => {
    const view = thm212();
    expect(view.check.status).toBe('holds');
    expect(view.substituted).toContain('(a, b, c) = (0, 0, 0)');
    expect(view.substituted).toContain('&= 1.00 =');
    assertTex(view.substituted);
  });

  it('fails as printed: with k in the basis nothing is left, so the quaternions are closed', () => {
    const printed = thm212().erratum!.printed;
    expect(printed.check.status).toBe('fails');
    expect(printed.check.residual).toBeCloseTo(1, 12);
  });
});

describe('Figure 1’s powers', () => {
  it('list each element’s powers up to 1, multiplied out by the math module', () => {
    expect(powersOf('i')).toEqual(['i', '−1', '−i', '1']);
    expect(powersOf('−k')).toEqual(['−k', '−1', 'k', '1']);
    expect(powersOf('−1')).toEqual(['−1', '1']);
    expect(powersOf('1')).toEqual(['1']);
    expect(powersText('j')).toBe(
      'Powers of j: j, j² = −1, j³ = −j, j⁴ = 1. j has order 4: it generates the cycle 1 → j → −1 → −j → 1.',
    );
    expect(powersText('−1')).toBe('Powers of −1: −1, (−1)² = 1. −1 has order 2.');
  });
});
