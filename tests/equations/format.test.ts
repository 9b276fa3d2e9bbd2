import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { assertTex } from '../../src/ui/katex';
import {
  angleTex,
  factor,
  formatPlain,
  matTex,
  num,
  pureTex,
  quatPlain,
  quatTex,
  residualText,
  term,
  vecTex,
} from '../../src/equations';
import { parseQuaternion } from '../../src/math';
import { quatArb, RUNS } from './arb';

describe('num', () => {
  it('prints three significant digits by default', () => {
    expect(num(0.5)).toBe('0.500');
    expect(num(12.345)).toBe('12.3');
    expect(num(0.70710678)).toBe('0.707');
    expect(num(1)).toBe('1.00');
    expect(num(123.4)).toBe('123');
  });

  it('honours another digit count', () => {
    expect(num(Math.PI, 5)).toBe('3.1416');
    expect(num(Math.PI, 1)).toBe('3');
  });

  it('writes negative numbers with a TeX minus (typeset as −)', () => {
    expect(num(-0.25)).toBe('-0.250');
  });

  it('never shows -0, for negative zero or float noise', () => {
    expect(num(-0)).toBe('0');
    expect(num(0)).toBe('0');
    expect(num(Math.cos(Math.PI / 2))).toBe('0');
    expect(num(-1e-17)).toBe('0');
  });

  it('switches to scientific notation for very small and very large magnitudes', () => {
    expect(num(0.0000123)).toBe('1.23 \\times 10^{-5}');
    expect(num(-45678)).toBe('-4.57 \\times 10^{4}');
    expect(num(9999.7)).toBe('1.00 \\times 10^{4}');
  });

  it('keeps fixed point down to 1e-4, so an entry passing near zero stays in line', () => {
    expect(num(0.000123)).toBe('0.000123');
    expect(num(-0.000872)).toBe('-0.000872');
    expect(num(0.0001)).toBe('0.000100');
    expect(num(0.0000999)).toBe('9.99 \\times 10^{-5}');
    // Decided on the rounded value: this rounds to 1.00e-4, so it prints like 1e-4 does.
    expect(num(0.000099996)).toBe('0.000100');
  });

  it('never prints NaN or Infinity', () => {
    expect(num(Number.NaN)).not.toMatch(/NaN|Infinity/);
    expect(num(Infinity)).not.toMatch(/NaN|Infinity/);
  });
});

describe('angles', () => {
  it('print in degrees with the degree sign, and stay valid TeX in scientific notation', () => {
    expect(angleTex(Math.PI / 4)).toBe('45.0^\\circ');
    expect(angleTex(-Math.PI)).toBe('-180^\\circ');
    // 1e-4° is below fixed point's reach: a bare `… 10^{-4}^\circ` would be a double superscript.
    const tiny = angleTex((1e-5 * Math.PI) / 180);
    expect(tiny).toBe('(1.00 \\times 10^{-5})^\\circ');
    for (const tex of [tiny, angleTex(Math.PI / 4), angleTex(1e30)])
      expect(() => assertTex(tex)).not.toThrow();
  });
});

describe('signed terms', () => {
  it('write a negative later term as "- 0.500", never "+ -0.500"', () => {
    expect(term(-0.5, '\\mathbf{i}', false)).toBe(' - 0.500\\mathbf{i}');
    expect(term(0.5, '\\mathbf{i}', false)).toBe(' + 0.500\\mathbf{i}');
    expect(term(-0.5, '', true)).toBe('-0.500');
  });

  it('put negative factors of a product in parentheses', () => {
    expect(factor(-2)).toBe('(-2.00)');
    expect(factor(2)).toBe('2.00');
    expect(factor(-0)).toBe('0');
  });

  it('print a quaternion as a + bi + cj + dk with every unit present', () => {
    expect(quatTex({ w: 0.5, x: -0.5, y: 0, z: 1 })).toBe(
      '0.500 - 0.500\\mathbf{i} + 0\\mathbf{j} + 1.00\\mathbf{k}',
    );
    expect(pureTex({ x: -1, y: 2, z: -0 })).toBe(
      '-1.00\\mathbf{i} + 2.00\\mathbf{j} + 0\\mathbf{k}',
    );
  });

  it('show a tiny value in scientific form when told its size, and float noise as 0', () => {
    // q q* for q = 1e-7 (1 + i) is 2e-14 exactly: a value, not rounding noise, at that scale.
    expect(quatTex({ w: 2e-14, x: 0, y: 0, z: 0 }, 3, 2e-14)).toBe(
      '2.00 \\times 10^{-14} + 0\\mathbf{i} + 0\\mathbf{j} + 0\\mathbf{k}',
    );
    // Without a size, values are of order 1: a commutator that is 0 in real arithmetic prints 0.
    expect(quatTex({ w: 0, x: 2.78e-17, y: 0, z: -5.55e-17 })).toBe(
      '0 + 0\\mathbf{i} + 0\\mathbf{j} + 0\\mathbf{k}',
    );
    expect(pureTex({ x: 2.78e-17, y: 0, z: 0 })).toBe('0\\mathbf{i} + 0\\mathbf{j} + 0\\mathbf{k}');
    expect(matTex([1, 6e-17, 0, 0, 1, 0, 0, 0, 1])).not.toContain('10^');
  });

  it('never contain "+ -", a "-0" or a double sign, for any quaternion', () => {
    fc.assert(
      fc.property(quatArb(1e6), (q) => {
        const tex = quatTex(q);
        expect(tex).not.toMatch(/\+\s*-|-\s*-|\+\s*\+/);
        expect(tex).not.toMatch(/-0(?![.\d])/);
        expect(tex).not.toMatch(/-0\.0+(?![0-9]*[1-9])(?!\d)/);
        expect(tex).not.toMatch(/NaN|Infinity/);
      }),
      RUNS,
    );
  });
});

describe('vectors and matrices', () => {
  it('print a vector as a column bmatrix', () => {
    expect(vecTex({ x: 1, y: -2, z: 0.5 })).toBe(
      '\\begin{bmatrix} 1.00 \\\\ -2.00 \\\\ 0.500 \\end{bmatrix}',
    );
  });

  it('print a 3×3 row-major matrix as a bmatrix, row by row', () => {
    expect(matTex([1, 0, 0, 0, 0, -1, 0, 1, 0])).toBe(
      '\\begin{bmatrix} 1.00 & 0 & 0 \\\\ 0 & 0 & -1.00 \\\\ 0 & 1.00 & 0 \\end{bmatrix}',
    );
  });
});

describe('plain text', () => {
  it('uses the proper minus sign U+2212', () => {
    expect(formatPlain(-0.5)).toBe('\u22120.500');
    expect(formatPlain(-0)).toBe('0');
  });

  it('prints residuals with two significant digits and a proper minus in the exponent', () => {
    expect(residualText(2.220446049250313e-16)).toBe('2.2e\u221216');
    expect(residualText(0.7311)).toBe('0.73');
    expect(residualText(0)).toBe('0');
    expect(residualText(2)).toBe('2.0');
  });

  it('writes a quaternion for a text field that parseQuaternion reads back', () => {
    fc.assert(
      fc.property(quatArb(100), (q) => {
        const text = quatPlain(q);
        const parsed = parseQuaternion(text);
        expect(parsed.ok).toBe(true);
        if (parsed.ok) {
          for (const k of ['w', 'x', 'y', 'z'] as const)
            expect(Math.abs(parsed.value[k] - q[k])).toBeLessThanOrEqual(5e-5);
        }
      }),
      RUNS,
    );
    expect(quatPlain({ w: 1, x: -0.5, y: 0, z: 2 })).toBe('1 \u2212 0.5i + 0j + 2k');
  });
});
