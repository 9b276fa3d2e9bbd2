import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { checkResidual, quatDistance } from '../../../src/equations';
import {
  dot3,
  fromAxisAngle,
  length,
  pure,
  rotateVector,
  scale,
  vec3,
  vectorPart,
} from '../../../src/math';
import { unitVec, vec } from '../../equations/arb';
import { readParams } from '../../../src/ui/url-state';
import {
  DEFAULT_STATE,
  applyR,
  axisAngles,
  axisFromAngles,
  caseNote,
  caseVector,
  decompose,
  lambdaProblem,
  measuredTurnDegrees,
  rotor,
  schema,
  turnOf,
  wrapDegrees,
  type ProofState,
} from '../../../src/lessons/rotation-proof/state';
import {
  case1View,
  case2View,
  case3View,
  measuredTurn,
  panels,
  polarView,
  scaledSandwiches,
  scaledView,
  theoremView,
} from '../../../src/lessons/rotation-proof/equations';

const state = (over: Partial<ProofState>): ProofState => ({ ...DEFAULT_STATE, ...over });

describe('rotation-proof state', () => {
  it('reads the errata page deep links (θ in degrees, u and q as x,y,z, the case)', () => {
    const { values, invalid } = readParams(
      schema,
      new URLSearchParams('theta=45&u=0,0,1&q=1,0,0&case=2'),
    );
    expect(invalid).toEqual([]);
    expect(values).toMatchObject({
      theta: 45,
      u: { x: 0, y: 0, z: 1 },
      q: { x: 1, y: 0, z: 0 },
      case: '2',
    });
  });

  it('normalises the axis from the URL and rejects the zero axis with a message', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('u=0,0,5'));
    expect(values.u).toEqual({ x: 0, y: 0, z: 1 });
    const zero = readParams(schema, new URLSearchParams('u=0,0,0'));
    expect(zero.values.u).toEqual(DEFAULT_STATE.u);
    expect(zero.invalid[0]?.expects).toMatch(/not all zero/);
    expect(invalid).toEqual([]);
  });

  it('keeps θ in [0°, 360°) without changing r (θ = −90° is θ = 270°)', () => {
    expect(readParams(schema, new URLSearchParams('theta=-90')).values.theta).toBe(270);
    expect(wrapDegrees(360)).toBe(0);
    const a = rotor(state({ theta: -90 }));
    const b = rotor(state({ theta: 270 }));
    expect(a).toBeQuat(b);
  });

  it('builds a unit r = cos θ + u sin θ whose conjugation turns by 2θ (checked against fromAxisAngle)', () => {
    for (const theta of [0, 15, 45, 90, 135, 200, 359]) {
      const s = state({ theta });
      const r = rotor(s);
      expect(r).toBeUnit();
      const expected = rotateVector(fromAxisAngle(s.u, (2 * theta * Math.PI) / 180), s.q);
      expect(applyR(r, s.q)).toBeVec3(expected);
    }
  });

  it('uses u for case 1, the perpendicular part of q for case 2, and q for case 3', () => {
    expect(caseVector(state({ case: '1' })).vector).toEqual(DEFAULT_STATE.u);
    const v2 = caseVector(state({ case: '2' })).vector;
    expect(Math.abs(dot3(v2, DEFAULT_STATE.u))).toBeLessThan(1e-12);
    expect(caseVector(state({ case: '3' })).vector).toEqual(DEFAULT_STATE.q);
  });

  it('gives case 2 a perpendicular vector of the same length when q lies along u, and says so', () => {
    const s = state({ case: '2', u: vec3(0, 0, 1), q: vec3(0, 0, 2) });
    const { vector, substituted } = caseVector(s);
    expect(substituted).toBe(true);
    expect(length(vector)).toBeCloseTo(2, 12);
    expect(vector.z).toBe(0);
    expect(caseNote(s)).toMatch(/lies along u/);
  });

  it('converts the axis to azimuth and elevation and back', () => {
    const u = DEFAULT_STATE.u;
    const { azimuth, elevation } = axisAngles(u);
    expect(axisFromAngles(azimuth, elevation)).toBeVec3(u);
    expect(axisAngles(vec3(0, 0, 1))).toEqual({ azimuth: 0, elevation: 90 });
  });

  it('splits q into a part along u and a part across it', () => {
    const { parallel, perpendicular } = decompose(DEFAULT_STATE.q, DEFAULT_STATE.u);
    expect(Math.abs(dot3(perpendicular, DEFAULT_STATE.u))).toBeLessThan(1e-12);
    expect({
      x: parallel.x + perpendicular.x,
      y: parallel.y + perpendicular.y,
      z: parallel.z + perpendicular.z,
    }).toBeVec3(DEFAULT_STATE.q);
  });
});

describe('rotation-proof panels', () => {
  it('prove every case for many angles, axes and vectors', () => {
    const axes = [
      vec3(1, 0, 0),
      vec3(0, 1, 0),
      vec3(0, 0, 1),
      DEFAULT_STATE.u,
      axisFromAngles(-130, -20),
    ];
    for (const u of axes) {
      for (const theta of [0, 10, 45, 90, 170, 180, 200, 300]) {
        for (const c of ['1', '2', '3'] as const) {
          const s = state({ u, theta, case: c, q: vec3(0.7, -1.3, 2) });
          for (const view of panels(s))
            expect(view.check.status, `${view.id} θ=${theta} case ${c}`).toBe('holds');
        }
      }
    }
  });

  it('measures the turn of q⊥ as exactly 2θ (modulo 360°)', () => {
    for (const theta of [10, 45, 100, 170, 250]) {
      const turn = measuredTurn(state({ theta }));
      expect(turn).not.toBeNull();
      expect((turn! * 180) / Math.PI).toBeCloseTo(wrapDegrees(2 * theta), 9);
    }
    expect(measuredTurn(state({ case: '1' }))).toBeNull();
  });

  it('calls the turn at θ = 180° a whole turn, 360°, measured or from θ', () => {
    expect(turnOf(180)).toBe(360);
    expect(turnOf(0)).toBe(0);
    expect(turnOf(100)).toBe(200);
    expect(turnOf(270)).toBe(180);
    // Measured from the vectors, a whole turn comes out a rounding error from 0 or from 2π.
    const turn = measuredTurn(state({ theta: 180 }));
    expect(turn).not.toBeNull();
    expect(measuredTurnDegrees(turn!, 180)).toBe(360);
    expect(measuredTurnDegrees(2 * Math.PI - 1e-12, 180)).toBe(360);
    expect(measuredTurnDegrees(1e-12, 180)).toBe(360);
    expect(measuredTurnDegrees(1e-12, 0)).toBe(0);
    expect(measuredTurnDegrees(1e-12, 179.99999999)).toBe(360);
    expect(measuredTurnDegrees(Math.PI / 2, 45)).toBeCloseTo(90, 12);
  });

  it('shows the case 2 typo “R u = r q r*” failing and the corrected R q holding', () => {
    const view = case2View(state({ case: '2', theta: 30, u: vec3(0, 0, 1), q: vec3(1, 0, 0) }));
    expect(view.check.status).toBe('holds');
    expect(view.erratum?.id).toBe('T3');
    expect(view.erratum!.printed.check.status).toBe('fails');
  });

  it('shows the case 3 wording “u ⟂ u” impossible and the corrected form holding', () => {
    const view = case3View(state({ theta: 30, u: vec3(0, 0, 1), q: vec3(1, 1, 1) }));
    expect(view.check.status).toBe('holds');
    expect(view.erratum!.printed.check.status).toBe('fails');
    expect(view.erratum!.printed.substituted).toContain('1.00 \\neq 0');
  });

  it('keeps u fixed in case 1 for every θ', () => {
    for (const theta of [0, 33, 90, 271])
      expect(case1View(state({ theta })).check.status).toBe('holds');
  });

  it('writes −r in polar form as 180° − θ about −u, the same rotation (E12)', () => {
    const notes = polarView(state({ theta: 20, neg: true })).notes?.join(' ') ?? '';
    expect(notes).toMatch(/θ′ = 160° about −u/);
    expect(notes).toMatch(/same rotation/);
    expect(polarView(state({ theta: 30 })).notes?.join(' ')).not.toMatch(/about −u/);
  });

  it('names the figure’s quaternion r in the polar-form panel, as the text does', () => {
    const view = polarView(DEFAULT_STATE);
    expect(view.symbolic).toContain('\\mathbf{r} = |\\mathbf{r}|');
    expect(view.symbolic).not.toContain('\\mathbf{q}');
  });

  it('checks r q r* against rotateVector, r’s matrix and the rotation by 2θ written out', () => {
    const view = theoremView(state({ case: '3', theta: 40 }));
    expect(view.substituted).toContain('rotateVector');
    expect(view.substituted).toContain('M(\\mathbf{r})');
    expect(view.check.status).toBe('holds');
    // r's matrix is always a rotation; with a non-pure u, r q r* stretches q and the check fails.
    expect(theoremView(state({ nonPure: true, s: 0.4, theta: 40 })).check.status).toBe('fails');
  });

  it('states that the rotation angle is 2θ and u must be a pure unit quaternion', () => {
    const notes = theoremView(DEFAULT_STATE).notes?.join(' ') ?? '';
    expect(notes).toMatch(/2θ/);
    expect(notes).toMatch(/pure unit quaternion/);
  });

  it('never shows NaN, even for q = 0', () => {
    const s = state({ q: vec3(0, 0, 0) });
    for (const c of ['1', '2', '3'] as const)
      for (const view of panels({ ...s, case: c }))
        expect(view.substituted).not.toMatch(/NaN|Infinity/);
  });
});

describe('λ, the scale of r (erratum P7)', () => {
  const read = (query: string) => readParams(schema, new URLSearchParams(query));

  it('reads λ from the link as the number it says, and writes it back as the same text', () => {
    for (const text of ['2', '-0.35', '0.01', '3', '-3', '1e-2', '0.1']) {
      const { values, invalid } = read(`lambda=${text}`);
      expect(invalid, text).toEqual([]);
      expect(values.lambda, text).toBe(Number(text));
      expect(schema.lambda.format(values.lambda), text).toBe(String(Number(text)));
    }
    expect(read('').values.lambda).toBe(1);
    expect(DEFAULT_STATE.lambda).toBe(1);
  });

  it('refuses λ = 0, a λ too close to 0, one beyond ±3 and text that is not a number, naming what it expects', () => {
    for (const text of [
      '0',
      '-0',
      '0.0',
      '0.001',
      '1e-9',
      '3.5',
      '-4',
      'abc',
      '',
      'NaN',
      'Infinity',
    ]) {
      const { values, invalid } = read(`lambda=${text}`);
      expect(values.lambda, text).toBe(1);
      expect(
        invalid.map((p) => p.key),
        text,
      ).toEqual(['lambda']);
      expect(invalid[0]!.expects).toMatch(/other than 0/);
    }
  });

  it('says at the field why λ = 0 cannot scale r, and takes every λ the link takes', () => {
    expect(lambdaProblem(0)).toMatch(/λ = 0 is not allowed: 0·r = 0 has no inverse/);
    expect(lambdaProblem(-0)).toMatch(/not allowed/);
    expect(lambdaProblem(0.004)).toMatch(/at least 0.01 away from 0/);
    expect(lambdaProblem(Number.NaN)).toMatch(/must be a number/);
    expect(lambdaProblem(7)).toMatch(/between −3 and 3/);
    for (const v of [2, -2, 0.05, -0.05, 1, -1, 3]) expect(lambdaProblem(v), String(v)).toBeNull();
  });

  it('leaves the figure’s r unit: only the λ panel scales it', () => {
    const s = state({ lambda: 2.5 });
    expect(rotor(s)).toBeQuat(rotor(DEFAULT_STATE));
    expect(scaledSandwiches(rotor(s), s.q, 2.5).lr).toBeQuat(scale(rotor(s), 2.5));
    // With −r, λ multiplies −r: λ = −1 gives back r.
    const negR = rotor(state({ neg: true }));
    expect(scaledSandwiches(negR, s.q, -1).lr).toBeQuat(rotor(DEFAULT_STATE));
    for (const view of panels(s).filter((v) => v.id !== 'p7-scale'))
      expect(view, view.id).toEqual(panels(DEFAULT_STATE).find((v) => v.id === view.id));
  });

  it('gives (λr) q (λr)⁻¹ = r q r* for any λ ≠ 0, θ, axis and q: the panel’s check holds', () => {
    fc.assert(
      fc.property(
        fc.double({ min: -3, max: 3, noNaN: true }).filter((v) => lambdaProblem(v) === null),
        fc.double({ min: 0, max: 180, noNaN: true }),
        unitVec(),
        vec(3),
        fc.boolean(),
        (lambda, theta, u, q, neg) => {
          const s = state({ lambda, theta, u, q, neg, case: '3' });
          const view = scaledView(s);
          expect(view.check.status).toBe('holds');
          const p = scaledSandwiches(rotor(s), q, lambda);
          expect(p.byInverse).toBeQuat(pure(applyR(rotor(s), q)), 1e-9);
          expect(view.substituted).not.toMatch(/NaN|Infinity/);
        },
      ),
      { numRuns: 200 },
    );
  });

  it('gives (λr) q (λr)* = λ² r q r*, so a panel checked with r* in place of r⁻¹ would fail at λ = 2', () => {
    const s = state({ theta: 45, u: vec3(0, 0, 1), q: vec3(1, 0, 0), lambda: 2 });
    const r = rotor(s);
    const p = scaledSandwiches(r, s.q, 2);
    const rqr = pure(applyR(r, s.q));
    // The r* sandwich: 4 times the rotated q, of length 4 and not 1, so it misses r q r* by 3.
    expect(p.byConjugate).toBeQuat(scale(rqr, 4), 1e-12);
    expect(length(vectorPart(p.byConjugate))).toBeCloseTo(4, 12);
    expect(checkResidual(quatDistance(p.byConjugate, rqr)).status).toBe('fails');
    expect(quatDistance(p.byConjugate, rqr)).toBeCloseTo(3, 12);
    // The r⁻¹ sandwich is r q r* itself.
    expect(checkResidual(quatDistance(p.byInverse, rqr)).status).toBe('holds');
    const view = scaledView(s);
    expect(view.check.status).toBe('holds');
    expect(view.substituted).toContain('|\\lambda\\mathbf{r}|^2\\,|\\mathbf{q}| = 4.00');
    expect(view.notes?.join(' ')).toMatch(/stretched from length 1\.00 to 4\.00 .* no rotation/);
  });

  it('says both sandwiches rotate when |λr| = 1, as λ = ±1 are the paper’s r and −r', () => {
    for (const lambda of [1, -1]) {
      const view = scaledView(state({ lambda }));
      expect(view.check.status).toBe('holds');
      expect(view.notes?.join(' '), String(lambda)).toMatch(/\|λr\| = 1: r⁻¹ = r\*/);
    }
  });

  it('keeps the r⁻¹ identity when u is not pure, and says that r⁻¹ ≠ r* there', () => {
    const view = scaledView(state({ nonPure: true, s: 0.4, theta: 40, lambda: 2 }));
    expect(view.check.status).toBe('holds');
    expect(view.substituted).toContain('\\mathbf{r}\\mathbf{q}\\mathbf{r}^{-1} &=');
    expect(view.notes?.join(' ')).toMatch(/r⁻¹ ≠ r\*/);
  });

  it('builds the λ panel again only when r, q or λ change', () => {
    const s = state({ lambda: 2 });
    const view = scaledView(s);
    expect(scaledView({ ...s, step: 2 })).toBe(view);
    expect(scaledView({ ...s, p: { w: 2, x: 0, y: 0, z: 0 } })).toBe(view);
    expect(scaledView({ ...s, lambda: 2.05 })).not.toBe(view);
    expect(scaledView({ ...s, theta: s.theta + 1 })).not.toBe(scaledView(s));
    const q = { x: s.q.x + 0.5, y: s.q.y, z: s.q.z };
    expect(scaledView({ ...s, q })).not.toBe(scaledView(s));
    expect(scaledView({ ...s, neg: !s.neg })).not.toBe(scaledView(s));
  });
});
