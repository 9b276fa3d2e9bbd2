import { describe, expect, it } from 'vitest';
import { checkResidual, eq3, notApplicable, taitBryanR } from '../../src/equations';
import { vec3 } from '../../src/math';
import {
  changedSlots,
  checkLine,
  prepareTex,
  slotDigits,
  slotForm,
  slotText,
  slotTexts,
} from '../../src/ui/panel-model';

describe('the check line', () => {
  it('reads "✓ holds (|lhs − rhs| = 2.2e−16)" for a residual of one ulp', () => {
    expect(checkLine(checkResidual(2.220446049250313e-16)).text).toBe(
      '✓ holds (|lhs − rhs| = 2.2e\u221216)',
    );
  });

  it('reads "✗ fails by 0.73" for a failing residual', () => {
    const line = checkLine(checkResidual(0.7311));
    expect(line).toEqual({ status: 'fails', text: '✗ fails by 0.73' });
  });

  it('says why an equation does not apply', () => {
    expect(checkLine(notApplicable('sin Ω = 0')).text).toBe('– does not apply here: sin Ω = 0');
  });

  it('always starts with a symbol, so colour is never the only signal', () => {
    for (const c of [checkResidual(0), checkResidual(1), notApplicable('x')])
      expect(checkLine(c).text).toMatch(/^[✓✗–] /);
  });
});

describe('number slots', () => {
  it('mark the formatter’s numbers with their signs and parentheses, and nothing symbolic', () => {
    const p = prepareTex(
      'x_1 x_2 + 0.500 \\cdot (-12.3) = \\tfrac{1}{2}^{2} \\hspace{0.5em} 1.00\\mathbf{k} - 2.50\\mathbf{i} = -0.120 + \\arccos(-0.866)',
    );
    expect(p.values).toEqual(['+', '0.500', '(-12.3)', '1.00', '-', '2.50', '-0.120', '-0.866']);
    expect(p.kinds).toEqual([
      'sign',
      'number',
      'number',
      'number',
      'sign',
      'number',
      'number',
      'number',
    ]);
    expect(p.marked).toContain('\\htmlData{qn=1}{0.500}');
    expect(p.marked).toContain('\\htmlData{qn=2}{(-12.3)}');
    expect(p.marked).toContain('\\htmlData{qn=4}{-} \\htmlData{qn=5}{2.50}');
    // A function's own parentheses stay outside the slot.
    expect(p.marked).toContain('\\arccos(\\htmlData{qn=7}{-0.866})');
    expect(p.marked).toContain('\\hspace{0.5em}');
    expect(p.marked).toContain('\\tfrac{1}{2}^{2}');
  });

  it('give two views of an equation the same shape when only their numbers differ', () => {
    const a = prepareTex(eq3(vec3(1.1, 2.2, 3.3), vec3(0.4, 0.5, 0.6)).substituted);
    const b = prepareTex(eq3(vec3(1.2, 2.2, 3.3), vec3(0.4, 0.5, 0.6)).substituted);
    expect(b.shape).toBe(a.shape);
    expect(changedSlots(a, b).length).toBeGreaterThan(0);
    expect(changedSlots(a, a)).toEqual([]);
  });

  it('keep the shape when signs flip, so a slider dragged through zero updates in place', () => {
    const a = prepareTex(eq3(vec3(1, 2, 3), vec3(-2, 1, 0.5)).substituted);
    const b = prepareTex(eq3(vec3(-5, 2, 3), vec3(-2, 1, 0.5)).substituted);
    expect(b.shape).toBe(a.shape);
    const changed = changedSlots(a, b).map((i) => [a.values[i], b.values[i]]);
    expect(changed).toContainEqual(['1.00', '(-5.00)']);
    expect(changed).toContainEqual(['+', '-']);
  });

  it('mark a number written straight after a control word, as in \\cdot0.300, so a drag patches it', () => {
    const p = prepareTex('0.300\\cdot0.400\\,\\mathbf{i} + 0.300\\cdot(-0.400) + 2\\cdot0');
    expect(p.values).toEqual(['0.300', '0.400', '+', '0.300', '(-0.400)', '0']);
  });

  it('keep the shape when a number becomes the formatter’s exact 0', () => {
    const a = prepareTex(eq3(vec3(1, 2, 3), vec3(-2, 1, 0.5)).substituted);
    const b = prepareTex(eq3(vec3(0, 2, 3), vec3(-2, 1, 0.5)).substituted);
    expect(b.shape).toBe(a.shape);
    expect(prepareTex('p_0 + q_{0} + 10^{-4} = 0').values).toEqual(['0']);
  });

  it('keep the shape when an angle reaches 100°, where the formatter drops its decimal point', () => {
    const d = Math.PI / 180;
    const views = [-179, -172, -100, -99, 5, 99.4, 100, 180].map((alpha) =>
      prepareTex(taitBryanR(alpha * d, 20 * d, 30 * d).substituted),
    );
    for (const v of views) expect(v.shape).toBe(views[0]!.shape);
    expect(views[0]!.values.slice(0, 3)).toEqual(['-179', '20.0', '30.0']);
    expect(views[6]!.values[0]).toBe('100');
    // Symbolic integers stay symbolic, and a number before a unit is not a degree.
    expect(prepareTex('x_{100}^\\circ + 10^{-4} + \\hspace{100em}').values).toEqual([]);
  });

  it('change the shape when the structure changes (a number needs scientific notation)', () => {
    const a = prepareTex(eq3(vec3(1, 2, 3), vec3(-2, 1, 0.5)).substituted);
    const b = prepareTex(eq3(vec3(1e-5, 2, 3), vec3(-2, 1, 0.5)).substituted);
    expect(b.shape).not.toBe(a.shape);
  });

  it('draw TeX minus signs as U+2212, as KaTeX does', () => {
    expect(slotText('(-0.300)')).toBe('(\u22120.300)');
    expect(slotText('-')).toBe('\u2212');
  });

  it('give every number four atom texts, the absent parts empty, and a sign one', () => {
    expect(slotTexts('(-0.300)')).toEqual(['(', '\u2212', '0.300', ')']);
    expect(slotTexts('0.300')).toEqual(['', '', '0.300', '']);
    expect(slotTexts('-0.120')).toEqual(['', '\u2212', '0.120', '']);
    expect(slotTexts('(0)')).toEqual(['(', '', '0', ')']);
    expect(slotTexts('-')).toEqual(['\u2212']);
    expect(slotTexts('+')).toEqual(['+']);
  });

  it('split a slot into its form, which MathML spells out, and its digits, an <mn>', () => {
    expect(slotForm('(-0.300)')).toBe('(-)');
    expect(slotForm('0.300')).toBe('');
    expect(slotForm('+')).toBe('+');
    expect(slotDigits('(-0.300)')).toBe('0.300');
  });
});
