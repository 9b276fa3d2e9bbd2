/**
 * Every live check holds on random valid input and fails where it must: on the paper's misprinted
 * form, or on input that breaks the equation's precondition. Expected residuals of the misprints
 * are derived here by hand from the printed formulas, not taken from the code under test.
 */
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  STANDARD_UNITS,
  axisAngleQuat,
  axisMatrix,
  def201,
  eq1,
  eq2,
  eq3,
  eq4,
  eq5,
  eq6,
  lockedR,
  properEulerR,
  table1,
  taitBryanR,
  thm211,
  thm221,
  thm222,
  type EquationView,
} from '../../src/equations';
import { PRINTED_TABLE_1, multiplyByTable } from '../../src/equations/forms';
import { quat, toPolar, vec3 } from '../../src/math';
import { angle, nonZeroQuat, quatArb, RUNS, unitQuatArb, unitVec, vec } from './arb';

const printedCheck = (v: EquationView) => {
  if (!v.erratum) throw new Error(`${v.label} has no erratum`);
  return v.erratum.printed.check;
};

function expectHolds(v: EquationView): void {
  expect(v.check.status, `${v.label}: ${v.check.residual}`).toBe('holds');
  expect(v.check.residual).toBeLessThan(1e-9);
}

describe('Def 2.0.1', () => {
  it('holds for every quaternion', () => {
    fc.assert(
      fc.property(quatArb(), (q) => expectHolds(def201(q))),
      RUNS,
    );
  });

  it('fails as printed (a + bi + cj + ck) by |d − c| whenever d ≠ c', () => {
    fc.assert(
      fc.property(quatArb(), (q) => {
        fc.pre(Math.abs(q.z - q.y) > 1e-6);
        const c = printedCheck(def201(q));
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(Math.abs(q.z - q.y), 12);
      }),
      RUNS,
    );
  });
});

describe('Eq 1', () => {
  it('holds for Hamilton’s units', () => {
    expectHolds(eq1());
  });

  it('fails for a left-handed set of units (i, k, j), where ijk = +1', () => {
    const { i, j, k } = STANDARD_UNITS;
    const c = eq1({ i, j: k, k: j }).check;
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(2, 12);
  });
});

describe('Table 1', () => {
  it('holds as corrected, for every highlighted cell', () => {
    for (const row of ['i', 'j', 'k'] as const)
      for (const col of ['i', 'j', 'k'] as const) expectHolds(table1({ row, col }));
  });

  it('fails as printed by 2, the distance from j to −j', () => {
    const c = printedCheck(table1());
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(2, 12);
  });
});

describe('Thm 2.1.1', () => {
  it('holds for random non-zero q and any r, s', () => {
    fc.assert(
      fc.property(nonZeroQuat(), quatArb(), quatArb(), (q, r, s) => expectHolds(thm211(q, r, s))),
      RUNS,
    );
  });

  it('still holds at q = 0, where parts 3 and 4 do not apply', () => {
    const v = thm211(quat(0, 0, 0, 0), quat(1, 2, 0, 0), quat(0, 0, 3, 1));
    expect(v.check.status).toBe('holds');
    expect(v.notes?.join(' ')).toMatch(/q ≠ 0/);
  });

  it('fails as printed (cancellation without q ≠ 0) at q = 0 by |r − s|', () => {
    const r = quat(1, 2, 0, 0);
    const s = quat(0, 0, 3, 1);
    const c = printedCheck(thm211(quat(0, 0, 0, 0), r, s));
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(Math.hypot(1, 2, 3, 1), 12);
  });

  it('fails for the product the printed Table 1 defines, which is not associative', () => {
    const k = quat(0, 0, 0, 1);
    const i = quat(0, 1, 0, 0);
    const c = thm211(k, i, i, multiplyByTable(PRINTED_TABLE_1)).check;
    // (k i) i = (−j) i = k but k (i i) = −k: they differ by 2.
    expect(c.status).toBe('fails');
    expect(c.residual).toBeGreaterThanOrEqual(2 - 1e-12);
  });
});

describe('Eq 2', () => {
  it('holds for random pure quaternions', () => {
    fc.assert(
      fc.property(vec(), vec(), (q, r) => expectHolds(eq2(q, r))),
      RUNS,
    );
  });

  it('fails with scalar parts, by |a1 a2| (−S(qr) = v1·v2 − a1 a2)', () => {
    const scalar = fc.double({ min: 0.1, max: 5, noNaN: true });
    fc.assert(
      fc.property(vec(), vec(), scalar, scalar, fc.boolean(), (v1, v2, a1, a2, flip) => {
        const q = quat(flip ? -a1 : a1, v1.x, v1.y, v1.z);
        const r = quat(a2, v2.x, v2.y, v2.z);
        const c = eq2(q, r).check;
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(a1 * a2, 9);
      }),
      RUNS,
    );
  });
});

describe('Eq 3', () => {
  it('holds as corrected for random pure quaternions', () => {
    fc.assert(
      fc.property(vec(), vec(), (q, r) => expectHolds(eq3(q, r))),
      RUNS,
    );
  });

  it('fails as printed (− on k) by 2|x1 y2 − x2 y1|', () => {
    fc.assert(
      fc.property(vec(), vec(), (q, r) => {
        const k = q.x * r.y - r.x * q.y;
        fc.pre(Math.abs(k) > 1e-6);
        const c = printedCheck(eq3(q, r));
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(2 * Math.abs(k), 9);
      }),
      RUNS,
    );
  });

  it('fails as printed for q = i, r = j, the errata page’s example (V(ij) = k, printed −k)', () => {
    const c = printedCheck(eq3(vec3(1, 0, 0), vec3(0, 1, 0)));
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(2, 12);
  });
});

describe('Eq 4', () => {
  it('holds for random pure quaternions', () => {
    fc.assert(
      fc.property(vec(), vec(), (q, r) => expectHolds(eq4(q, r))),
      RUNS,
    );
  });

  it('fails when q has a scalar part', () => {
    const c = eq4(quat(1, 1, 2, 3), vec3(-2, 1, 0.5)).check;
    expect(c.status).toBe('fails');
    // The dropped terms: a1 r = 1 · (−2, 1, 0.5), so the residual is |(−2, 1, 0.5)|.
    expect(c.residual).toBeCloseTo(Math.hypot(2, 1, 0.5), 12);
  });
});

describe('Thm 2.2.1', () => {
  it('holds for every quaternion with the polar form from the math module', () => {
    fc.assert(
      fc.property(quatArb(), (q) => expectHolds(thm221(q))),
      RUNS,
    );
  });

  it('fails for a polar form with the wrong angle', () => {
    const q = quat(1, 2, 3, 4);
    const p = toPolar(q);
    expect(thm221(q, { ...p, angle: p.angle + 0.5 }).check.status).toBe('fails');
  });
});

describe('Thm 2.2.2', () => {
  it('holds for random unit r and pure q', () => {
    fc.assert(
      fc.property(unitQuatArb(), vec(), (r, q) => expectHolds(thm222(r, q))),
      RUNS,
    );
  });

  it('fails when r is not a unit quaternion (r q r* also scales by |r|²)', () => {
    const q = vec3(1, 2, 2);
    const c = thm222(quat(2, 0, 0, 0), q).check;
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(3 * 3, 12); // (|r|² − 1)|q| = 3 · 3
  });
});

describe('§3.1 R_x, R_y, R_z', () => {
  it('hold for random angles', () => {
    fc.assert(
      fc.property(angle(), (t) => {
        expectHolds(axisMatrix('x', t));
        expectHolds(axisMatrix('y', t));
        expectHolds(axisMatrix('z', t));
      }),
      RUNS,
    );
  });

  it('R_z fails as printed (passive) by 2√2|sin θ|', () => {
    fc.assert(
      fc.property(angle(), (t) => {
        fc.pre(Math.abs(Math.sin(t)) > 1e-6);
        const c = printedCheck(axisMatrix('z', t));
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(2 * Math.SQRT2 * Math.abs(Math.sin(t)), 12);
      }),
      RUNS,
    );
  });

  it('R_z as printed cannot be caught by the paper’s 180° example', () => {
    expect(printedCheck(axisMatrix('z', Math.PI)).status).toBe('holds');
  });
});

describe('§3.1 axis–angle quaternion', () => {
  it('holds for a unit axis and any angle', () => {
    fc.assert(
      fc.property(unitVec(), angle(), (b, a) => expectHolds(axisAngleQuat(b, a))),
      RUNS,
    );
  });

  it('fails as printed (β_x on k) by |sin(α/2)||β_z − β_x|', () => {
    fc.assert(
      fc.property(unitVec(), angle(), (b, a) => {
        const expected = Math.abs(Math.sin(a / 2)) * Math.abs(b.z - b.x);
        fc.pre(expected > 1e-6);
        const c = printedCheck(axisAngleQuat(b, a));
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(expected, 12);
      }),
      RUNS,
    );
  });

  it('fails for an axis that is not a unit vector', () => {
    expect(axisAngleQuat(vec3(0, 0, 2), Math.PI / 2).check.status).toBe('fails');
  });
});

describe('§3.2 R (proper Euler, ZXZ)', () => {
  it('holds for random angles', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), (f, t, p) => expectHolds(properEulerR(f, t, p))),
      RUNS,
    );
  });

  it('fails as printed for generic angles', () => {
    const c = printedCheck(properEulerR(0.5, 0.9, 1.2));
    expect(c.status).toBe('fails');
    // R12 differs by cos ψ (sin θ − sin φ), R22 by cos θ cos φ (sin ψ − cos ψ), R32 by sin θ (cos θ − cos φ).
    const [f, t, p] = [0.5, 0.9, 1.2];
    const d12 = Math.cos(p) * (Math.sin(t) - Math.sin(f));
    const d22 = Math.cos(t) * Math.cos(f) * (Math.sin(p) - Math.cos(p));
    const d32 = Math.sin(t) * (Math.cos(t) - Math.cos(f));
    expect(c.residual).toBeCloseTo(Math.hypot(d12, d22, d32), 12);
  });
});

describe('§4.1 R (Tait–Bryan, XYZ)', () => {
  it('holds for random angles', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), (a, b, g) => expectHolds(taitBryanR(a, b, g))),
      RUNS,
    );
  });

  it('fails as printed (cos α in R21) by |sin β cos γ (cos α − sin α)|', () => {
    fc.assert(
      fc.property(angle(), angle(), angle(), (a, b, g) => {
        const expected = Math.abs(Math.sin(b) * Math.cos(g) * (Math.cos(a) - Math.sin(a)));
        fc.pre(expected > 1e-6);
        const c = printedCheck(taitBryanR(a, b, g));
        expect(c.status).toBe('fails');
        expect(c.residual).toBeCloseTo(expected, 12);
      }),
      RUNS,
    );
  });
});

describe('§4.1 R at β = π/2', () => {
  it('holds, and equals the simplified matrix in α + γ', () => {
    fc.assert(
      fc.property(angle(), angle(), (a, g) => expectHolds(lockedR(a, g))),
      RUNS,
    );
  });

  it('fails as printed (R21 = cos α cos γ + cos α sin γ) by |cos γ (cos α − sin α)|', () => {
    const [a, g] = [0.3, 0.5];
    const c = printedCheck(lockedR(a, g));
    expect(c.status).toBe('fails');
    expect(c.residual).toBeCloseTo(Math.abs(Math.cos(g) * (Math.cos(a) - Math.sin(a))), 12);
  });
});

describe('Eq 5 and Eq 6', () => {
  const t = fc.double({ min: 0, max: 1, noNaN: true });
  const pair = fc.tuple(unitQuatArb(), unitQuatArb()).filter(([a, b]) => {
    const d = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
    return Math.abs(d) < 0.999;
  });

  it('agree for random unit quaternions, short arc and long arc', () => {
    fc.assert(
      fc.property(pair, t, ([a, b], s) => {
        expectHolds(eq5(a, b, s));
        expectHolds(eq6(a, b, s));
      }),
      RUNS,
    );
  });

  it('disagree when q1 is not a unit quaternion', () => {
    const q0 = quat(1, 0, 0, 0);
    const q1 = quat(0, 0, 2, 0);
    expect(eq5(q0, q1, 0.5).check.status).toBe('fails');
    expect(eq6(q0, q1, 0.5).check.status).toBe('fails');
  });

  it('say so when they take the long arc (q0 · q1 < 0)', () => {
    const v = eq5(quat(1, 0, 0, 0), quat(-0.5, 0, Math.sqrt(3) / 2, 0), 0.5);
    expect(v.notes?.join(' ')).toMatch(/long arc/);
  });

  it('do not apply where sin Ω = 0 (Eq 5) or q1 = −q0 (Eq 6)', () => {
    const q0 = quat(1, 0, 0, 0);
    expect(eq5(q0, q0, 0.3).check.status).toBe('undefined');
    expect(eq6(q0, quat(-1, 0, 0, 0), 0.3).check.status).toBe('undefined');
    expect(eq5(q0, quat(-1, 0, 0, 0), 0.3).check.reason).toMatch(/sin Ω = 0/);
  });
});
