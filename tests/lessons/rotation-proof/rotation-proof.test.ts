import { describe, expect, it } from 'vitest';
import { dot3, fromAxisAngle, length, rotateVector, vec3 } from '../../../src/math';
import { readParams } from '../../../src/ui/url-state';
import {
  DEFAULT_STATE,
  applyR,
  axisAngles,
  axisFromAngles,
  caseNote,
  caseVector,
  decompose,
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
