import { describe, expect, it } from 'vitest';
import { checkResidual, eq3, notApplicable } from '../../src/equations';
import { vec3 } from '../../src/math';
import { changedSlots, checkLine, prepareTex } from '../../src/ui/panel-model';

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
  it('mark the formatter’s decimals and nothing symbolic', () => {
    const p = prepareTex(
      'x_1 x_2 + 0.500 \\cdot (-12.3) = \\tfrac{1}{2}^{2} \\hspace{0.5em} 1.00\\mathbf{k}',
    );
    expect(p.values).toEqual(['0.500', '12.3', '1.00']);
    expect(p.marked).toContain('\\htmlData{qn=0}{0.500}');
    expect(p.marked).toContain('\\htmlData{qn=1}{12.3}');
    expect(p.marked).toContain('\\hspace{0.5em}');
  });

  it('give two views of an equation the same shape when only their numbers differ', () => {
    const a = prepareTex(eq3(vec3(1.1, 2.2, 3.3), vec3(0.4, 0.5, 0.6)).substituted);
    const b = prepareTex(eq3(vec3(1.2, 2.2, 3.3), vec3(0.4, 0.5, 0.6)).substituted);
    expect(b.shape).toBe(a.shape);
    expect(changedSlots(a, b).length).toBeGreaterThan(0);
    expect(changedSlots(a, a)).toEqual([]);
  });

  it('give a different shape when a sign flips, so the panel renders afresh', () => {
    const a = prepareTex(eq3(vec3(1, 2, 3), vec3(0.4, 0.5, 0.6)).substituted);
    const b = prepareTex(eq3(vec3(-1, 2, 3), vec3(0.4, 0.5, 0.6)).substituted);
    expect(b.shape).not.toBe(a.shape);
  });
});
