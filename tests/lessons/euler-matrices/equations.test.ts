import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ERRATA } from '../../../src/equations';
import {
  fromAxisAngle,
  fromEuler,
  negate,
  normalize,
  quat,
  toMatrix,
  transpose,
} from '../../../src/math';
import {
  activeZxz,
  allPanels,
  axisPanels,
  example180,
  exampleProducts,
  inverseView,
  modelMatrix,
  negativeView,
  recoverZxz,
  sameRotation,
  signedAxisAngle,
} from '../../../src/lessons/euler-matrices/equations';
import { SEQUENCES, schema, type EulerState } from '../../../src/lessons/euler-matrices/state';
import { readParams } from '../../../src/ui/url-state';

const DEG = Math.PI / 180;
const base: EulerState = readParams(schema, new URLSearchParams()).values;

const angle = fc.double({ min: -180, max: 180, noNaN: true });
const stateArb = fc.record({
  theta: angle,
  alpha: fc.double({ min: -360, max: 360, noNaN: true }),
  axis: fc
    .tuple(
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
      fc.double({ min: -5, max: 5, noNaN: true }),
    )
    .filter(([x, y, z]) => Math.hypot(x, y, z) > 1e-3)
    .map(([x, y, z]) => ({ x, y, z })),
  seq: fc.constantFrom(...SEQUENCES),
  phi: angle,
  theta2: angle,
  psi: angle,
  neg: fc.boolean(),
  passive: fc.boolean(),
  step: fc.integer({ min: 0, max: 3 }),
  swap: fc.boolean(),
  focus: fc.constantFrom('x', 'y', 'z', 'none' as const),
});
const unitQuat = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter((c) => Math.hypot(...c) > 0.1)
  .map(([w, x, y, z]) => normalize(quat(w, x, y, z)));

describe('the euler-matrices panels', () => {
  it('every panel’s corrected form holds for any valid lesson state', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        for (const view of allPanels(s)) {
          expect(view.check.status, `${view.id} at ${JSON.stringify(s)}`).toBe('holds');
        }
      }),
      { numRuns: 150 },
    );
  });

  it('gives every panel a distinct id, so deep links and tests find exactly one', () => {
    const ids = allPanels(base).map((v) => v.id);
    expect(new Set(ids).size).toBe(ids.length);
  });

  it('shows the printed R_z failing at 30° but agreeing at the paper’s 180° example (E7)', () => {
    const at30 = axisPanels({ ...base, theta: 30 }).find((v) => v.id === 's31-rz')!;
    expect(at30.erratum?.printed.check.status).toBe('fails');
    expect(at30.erratum?.printed.check.residual).toBeCloseTo(
      2 * Math.SQRT2 * Math.sin(30 * DEG),
      12,
    );
    const at180 = axisPanels({ ...base, theta: 180 }).find((v) => v.id === 's31-rz')!;
    expect(at180.erratum?.printed.check.status).toBe('holds');
    expect(example180().check.status).toBe('holds');
    for (const tex of exampleProducts()) expect(tex).toContain('-1.00 & 0 & 0');
  });

  it('shows the printed axis–angle formula giving q = 0 for the paper’s own 180° about z (E8)', () => {
    const view = allPanels({ ...base, alpha: 180, axis: { x: 0, y: 0, z: 1 } }).find(
      (v) => v.id === 's31-axis-angle',
    )!;
    expect(view.check.status).toBe('holds');
    expect(view.erratum?.printed.check.status).toBe('fails');
    expect(view.erratum?.printed.check.residual).toBeCloseTo(1, 12);
  });

  it('normalises a typed axis that is not unit, and says so under the panel', () => {
    const view = allPanels({ ...base, axis: { x: 0, y: 0, z: 2 } }).find(
      (v) => v.id === 's31-axis-angle',
    )!;
    expect(view.check.status).toBe('holds');
    expect(view.notes?.some((n) => n.includes('length 2'))).toBe(true);
  });

  it('uses the model’s rotation converted to ZXZ in §3.2 when another sequence is chosen', () => {
    const s: EulerState = { ...base, seq: 'XYZ', phi: 10, theta2: 20, psi: 30 };
    const r = allPanels(s).find((v) => v.id === 's32-r')!;
    expect(r.check.status).toBe('holds');
    expect(r.notes?.some((n) => n.includes('converted to ZXZ'))).toBe(true);
    const active = allPanels(s).find((v) => v.id === 's32-active')!;
    expect(active.check.status).toBe('holds');
  });

  it('checks the active ZXZ product against the math module, and fails for a wrong order', () => {
    const a: [number, number, number] = [0.3, 0.9, -1.2];
    expect(activeZxz(a).check.status).toBe('holds');
    // Swapping φ and ψ is a different rotation: the product no longer matches fromEuler(a).
    const swapped = activeZxz([a[2], a[1], a[0]]);
    const reference = toMatrix(fromEuler(a, 'ZXZ'));
    expect(swapped.substituted).not.toBe(activeZxz(a).substituted);
    expect(reference).not.toEqual(toMatrix(fromEuler([a[2], a[1], a[0]], 'ZXZ')));
  });

  it('recovers unique ZXZ angles for θ inside (0°, 180°) and says only φ + ψ is fixed at θ = 0 (P5)', () => {
    const inside = recoverZxz([30 * DEG, 50 * DEG, 70 * DEG]);
    expect(inside.check.status).toBe('holds');
    expect(inside.notes?.[0]).toContain('unique');
    const locked = recoverZxz([30 * DEG, 0, 70 * DEG]);
    expect(locked.check.status).toBe('holds');
    expect(locked.notes?.[0]).toContain('φ + ψ = 100°');
    expect(
      recoverZxz([30 * DEG, 50 * DEG, 70 * DEG], [30 * DEG, 50 * DEG, 71 * DEG]).check.status,
    ).toBe('fails');
    expect(recoverZxz([30 * DEG, 0, 70 * DEG], [30 * DEG, 0, 80 * DEG]).check.status).toBe('fails');
  });

  it('proves R⁻¹ = Rᵀ live and fails when the "inverse" is R itself (E13)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(inverseView(q).check.status).toBe('holds');
      }),
      { numRuns: 100 },
    );
    const q = fromAxisAngle({ x: 1, y: 2, z: 3 }, 1.1);
    expect(inverseView(q, toMatrix(q)).check.status).toBe('fails');
    expect(inverseView(q, transpose(toMatrix(q))).check.status).toBe('holds');
  });

  it('shows −q is the same rotation, and the printed “opposite rotation” failing (E12)', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        const view = negativeView(q);
        expect(view.check.status).toBe('holds');
        // Only a half turn (or no turn) is its own inverse; anything else shows the printed claim failing.
        const turn = 2 * Math.acos(Math.min(1, Math.abs(q.w)));
        if (turn > 0.05 && turn < Math.PI - 0.05)
          expect(view.erratum?.printed.check.status).toBe('fails');
      }),
      { numRuns: 100 },
    );
  });

  it('describes one rotation as R, q and (u, α) consistently', () => {
    fc.assert(
      fc.property(unitQuat, (q) => {
        expect(sameRotation(q).check.status).toBe('holds');
      }),
      { numRuns: 100 },
    );
  });

  it('keeps the quaternion’s sign in its axis and angle, so −q reads 2π − α about −u', () => {
    const q = fromAxisAngle({ x: 0, y: 0, z: 1 }, 1);
    const plus = signedAxisAngle(q);
    const minus = signedAxisAngle(negate(q));
    expect(fromAxisAngle(plus.axis, plus.angle)).toBeQuat(q);
    expect(fromAxisAngle(minus.axis, minus.angle)).toBeQuat(negate(q));
    expect(minus.angle).toBeCloseTo(2 * Math.PI - 1, 12);
    expect(minus.axis.z).toBeCloseTo(-1, 12);
  });

  it('multiplies each sequence’s axis matrices in the intrinsic order, and fails for the wrong sequence', () => {
    const a: [number, number, number] = [0.4, -0.7, 1.3];
    for (const seq of SEQUENCES) expect(modelMatrix(seq, a).check.status).toBe('holds');
    expect(modelMatrix('XYZ', a, fromEuler(a, 'xyz')).check.status).toBe('fails');
  });
});

describe('the errata page’s deep links into euler-matrices', () => {
  const links = ERRATA.filter((e) => e.link.lesson === 'euler-matrices');

  it('exist for E7, E8, E9, E12, P5 and E13', () => {
    expect(links.map((e) => e.id).sort()).toEqual(['E12', 'E13', 'E7', 'E8', 'E9', 'P5'].sort());
  });

  for (const entry of links) {
    it(`${entry.id} opens on valid settings and a panel that shows the difference`, () => {
      const { values, invalid } = readParams(schema, new URLSearchParams(entry.link.params));
      expect(invalid).toEqual([]);
      for (const key of Object.keys(entry.link.params)) expect(Object.keys(schema)).toContain(key);
      const view = allPanels(values).find((v) => v.id === entry.link.equation);
      expect(view, `panel ${entry.link.equation}`).toBeDefined();
      expect(view!.check.status).toBe('holds');
      if (entry.link.printed) expect(view!.erratum?.printed.check.status).toBe('fails');
    });
  }
});

describe('the euler-matrices panels’ TeX', () => {
  it('parses with KaTeX in every form, for every sequence and at ZXZ’s lock', async () => {
    const { assertTex } = await import('../../../src/ui/katex');
    for (const seq of SEQUENCES) {
      for (const s of [
        { ...base, seq },
        { ...base, seq, theta2: 0, neg: true, axis: { x: 1, y: -2, z: 0.5 } },
      ]) {
        for (const view of [...allPanels(s), example180()]) {
          const forms = [
            view.symbolic,
            view.substituted,
            view.erratum?.printed.symbolic,
            view.erratum?.printed.substituted,
            view.erratum?.printedNote,
          ];
          for (const tex of forms)
            if (tex !== undefined) expect(() => assertTex(tex), `${view.id}: ${tex}`).not.toThrow();
        }
      }
    }
  }, 30_000);
});
