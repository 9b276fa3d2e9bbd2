import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import {
  dot3,
  fromAxisAngle,
  length,
  multiply,
  normalize,
  quat,
  conjugate,
  toAxisAngle,
  vec3,
} from '../../../src/math';
import type { Quat } from '../../../src/math';
import {
  BODY_VECTOR,
  MARKER_COUNT,
  TRAIL_SAMPLES,
  buildChart,
  buildPath,
  effectiveKeys,
  literalForms,
  omega,
} from '../../../src/lessons/slerp/paths';
import { DEFAULT_Q0, DEFAULT_Q1, METHODS, PRESETS } from '../../../src/lessons/slerp/state';

const DEG = Math.PI / 180;
const tip = (xyz: Float64Array, i: number) => vec3(xyz[3 * i]!, xyz[3 * i + 1]!, xyz[3 * i + 2]!);
const dist = (a: { x: number; y: number; z: number }, b: { x: number; y: number; z: number }) =>
  Math.hypot(a.x - b.x, a.y - b.y, a.z - b.z);

/** Independent rotation of v by a unit quaternion through its matrix (not q v q*). */
function rotateByMatrix(q: Quat, v: { x: number; y: number; z: number }) {
  const { w, x, y, z } = q;
  return vec3(
    (1 - 2 * (y * y + z * z)) * v.x + 2 * (x * y - w * z) * v.y + 2 * (x * z + w * y) * v.z,
    2 * (x * y + w * z) * v.x + (1 - 2 * (x * x + z * z)) * v.y + 2 * (y * z - w * x) * v.z,
    2 * (x * z - w * y) * v.x + 2 * (y * z + w * x) * v.y + (1 - 2 * (x * x + y * y)) * v.z,
  );
}

const unitQuat = fc
  .tuple(
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
    fc.double({ min: -1, max: 1, noNaN: true }),
  )
  .filter(([w, x, y, z]) => Math.hypot(w, x, y, z) > 0.1)
  .map(([w, x, y, z]) => normalize(quat(w, x, y, z)));

describe('slerp trail', () => {
  const path = buildPath('slerp', DEFAULT_Q0, DEFAULT_Q1, true);

  it('starts at q0 v q0* and ends at q1 v q1*', () => {
    expect(dist(tip(path.trail, 0), rotateByMatrix(DEFAULT_Q0, BODY_VECTOR))).toBeLessThan(1e-12);
    expect(
      dist(tip(path.trail, TRAIL_SAMPLES - 1), rotateByMatrix(DEFAULT_Q1, BODY_VECTOR)),
    ).toBeLessThan(1e-12);
  });

  it('keeps the tip on a circle about the axis of q1 q0*, turning by equal angles per step', () => {
    const rel = toAxisAngle(multiply(DEFAULT_Q1, conjugate(DEFAULT_Q0)));
    const u = rel.axis;
    const h0 = dot3(tip(path.trail, 0), u);
    for (let i = 0; i < TRAIL_SAMPLES; i++) {
      const p = tip(path.trail, i);
      expect(Math.abs(dot3(p, u) - h0)).toBeLessThan(1e-12);
      expect(Math.abs(length(p) - length(BODY_VECTOR))).toBeLessThan(1e-12);
      // The tip is the start tip turned by t·angle about u (independent matrix rotation).
      const expected = rotateByMatrix(
        fromAxisAngle(u, (i / (TRAIL_SAMPLES - 1)) * rel.angle),
        tip(path.trail, 0),
      );
      expect(dist(p, expected)).toBeLessThan(1e-12);
    }
  });

  it('draws its markers at equal distances along the trail', () => {
    const gaps = Array.from({ length: MARKER_COUNT - 1 }, (_, k) =>
      dist(tip(path.markers, k), tip(path.markers, k + 1)),
    );
    for (const g of gaps) expect(g).toBeCloseTo(gaps[0]!, 12);
  });
});

describe('nlerp and raw lerp trails', () => {
  const nlerp = buildPath('nlerp', DEFAULT_Q0, DEFAULT_Q1, true);
  const lerp = buildPath('lerp', DEFAULT_Q0, DEFAULT_Q1, true);
  const slerp = buildPath('slerp', DEFAULT_Q0, DEFAULT_Q1, true);

  it('nlerp follows the same circle as slerp but its markers crowd at the ends and spread in the middle', () => {
    const rel = toAxisAngle(multiply(DEFAULT_Q1, conjugate(DEFAULT_Q0)));
    const h0 = dot3(tip(nlerp.trail, 0), rel.axis);
    for (let i = 0; i < TRAIL_SAMPLES; i++)
      expect(Math.abs(dot3(tip(nlerp.trail, i), rel.axis) - h0)).toBeLessThan(1e-12);
    const first = dist(tip(nlerp.markers, 0), tip(nlerp.markers, 1));
    const middle = dist(tip(nlerp.markers, 5), tip(nlerp.markers, 4));
    expect(middle).toBeGreaterThan(first * 1.1);
    expect(nlerp.maxSpeed / nlerp.minSpeed).toBeGreaterThan(1.2);
    expect(slerp.maxSpeed / slerp.minSpeed).toBeLessThan(1 + 1e-9);
  });

  it('raw lerp dips in norm to |q0 + q1|/2 at t = 1/2 and shrinks the tip by |q|²', () => {
    const q0 = DEFAULT_Q0;
    const q1 = DEFAULT_Q1;
    const mid = Math.hypot(q0.w + q1.w, q0.x + q1.x, q0.y + q1.y, q0.z + q1.z) / 2;
    expect(lerp.minNorm).toBeCloseTo(mid, 12);
    expect(lerp.minNormT).toBe(0.5);
    expect(mid).toBeLessThan(0.9);
    const i = (TRAIL_SAMPLES - 1) / 2;
    expect(length(tip(lerp.trail, i))).toBeCloseTo(mid * mid * length(BODY_VECTOR), 12);
    // Same orientations as nlerp: the chart lines coincide.
    for (let k = 0; k < TRAIL_SAMPLES; k++)
      expect(lerp.angleDeg[k]).toBeCloseTo(nlerp.angleDeg[k]!, 9);
  });
});

describe('Euler-angle trail', () => {
  it('joins the same key orientations but leaves the great circle and turns further', () => {
    const euler = buildPath('euler', DEFAULT_Q0, DEFAULT_Q1, true);
    const slerp = buildPath('slerp', DEFAULT_Q0, DEFAULT_Q1, true);
    expect(dist(tip(euler.trail, 0), tip(slerp.trail, 0))).toBeLessThan(1e-12);
    expect(
      dist(tip(euler.trail, TRAIL_SAMPLES - 1), tip(slerp.trail, TRAIL_SAMPLES - 1)),
    ).toBeLessThan(1e-12);
    const rel = toAxisAngle(multiply(DEFAULT_Q1, conjugate(DEFAULT_Q0)));
    const h0 = dot3(tip(slerp.trail, 0), rel.axis);
    let off = 0;
    for (let i = 0; i < TRAIL_SAMPLES; i++)
      off = Math.max(off, Math.abs(dot3(tip(euler.trail, i), rel.axis) - h0));
    expect(off).toBeGreaterThan(0.2);
    expect(euler.sweptDeg).toBeGreaterThan(slerp.sweptDeg + 30);
  });

  it('is the same circle as slerp for a single turn about y (the paper’s keys)', () => {
    const q1 = fromAxisAngle(vec3(0, 1, 0), 90 * DEG);
    const euler = buildPath('euler', quat(1, 0, 0, 0), q1, true);
    expect(euler.sweptDeg).toBeCloseTo(90, 6);
  });
});

describe('angle-from-q0 chart', () => {
  it('is a straight line for slerp, from 0 to the angle between the keys', () => {
    const p = buildPath('slerp', DEFAULT_Q0, DEFAULT_Q1, true);
    const total = toAxisAngle(multiply(DEFAULT_Q1, conjugate(DEFAULT_Q0))).angle / DEG;
    for (let i = 0; i < TRAIL_SAMPLES; i++)
      expect(p.angleDeg[i]).toBeCloseTo((i / (TRAIL_SAMPLES - 1)) * total, 9);
  });

  it('puts the y axis top at the first grid step above every line (45° steps up to 180°, then 90°)', () => {
    const paths = METHODS.map((m) => buildPath(m, DEFAULT_Q0, DEFAULT_Q1, true));
    const chart = buildChart(paths);
    const max = Math.max(...paths.flatMap((p) => [...p.angleDeg]));
    expect(max).toBeGreaterThan(180);
    expect(chart.stepDeg).toBe(90);
    expect(chart.yMaxDeg % chart.stepDeg).toBe(0);
    expect(chart.yMaxDeg).toBeGreaterThanOrEqual(max);
    expect(chart.yMaxDeg - max).toBeLessThan(chart.stepDeg);
    const paper = buildChart(
      METHODS.map((m) =>
        buildPath(m, quat(1, 0, 0, 0), fromAxisAngle(vec3(0, 1, 0), 90 * DEG), true),
      ),
    );
    expect(paper.stepDeg).toBe(45);
    expect(paper.yMaxDeg).toBe(90);
    expect(chart.series.map((s) => s.method)).toEqual(METHODS);
    expect(chart.series[0]!.points).toHaveLength(TRAIL_SAMPLES);
  });
});

describe('the long arc', () => {
  const q0 = quat(1, 0, 0, 0);
  const q1 = fromAxisAngle(vec3(0, 1, 0), 250 * DEG); // w = cos 125° < 0

  it('the literal form sweeps 2Ω = 250° in a straight chart line; the shortest path turns 110° the other way', () => {
    const literal = buildPath('slerp', q0, q1, false);
    const shortest = buildPath('slerp', q0, q1, true);
    expect(literal.sweptDeg).toBeCloseTo(250, 9);
    expect(shortest.sweptDeg).toBeCloseTo(110, 9);
    for (let i = 0; i < TRAIL_SAMPLES; i++)
      expect(literal.angleDeg[i]).toBeCloseTo((i / (TRAIL_SAMPLES - 1)) * 250, 9);
    // Both end at the same orientation: the double cover.
    expect(
      dist(tip(literal.trail, TRAIL_SAMPLES - 1), tip(shortest.trail, TRAIL_SAMPLES - 1)),
    ).toBeLessThan(1e-12);
    // At t = 1/2 they point in different directions (opposite sides of the circle about y).
    const mid = (TRAIL_SAMPLES - 1) / 2;
    expect(dist(tip(literal.trail, mid), tip(shortest.trail, mid))).toBeGreaterThan(1);
  });

  it('the fix flips q1 to −q1 exactly when q0·q1 < 0', () => {
    const k = effectiveKeys(q0, q1, true);
    expect(k.dot).toBeLessThan(0);
    expect(k.flipped).toBe(true);
    expect(k.q1).toEqual(quat(-q1.w, -q1.x, -q1.y, -q1.z));
    expect(effectiveKeys(q0, q1, false).flipped).toBe(false);
    expect(effectiveKeys(DEFAULT_Q0, DEFAULT_Q1, true).flipped).toBe(false);
  });

  it('reports the literal turn 2Ω and the other way round 360° − 2Ω', () => {
    const f = literalForms(q0, q1, 0.5);
    expect(f.omega).toBeCloseTo(125 * DEG, 12);
    expect(f.literalTurnDeg).toBeCloseTo(250, 9);
    expect(f.otherTurnDeg).toBeCloseTo(110, 9);
  });
});

describe('Eq 5 and Eq 6', () => {
  it('agree to 1e-12 for random unit keys (either sign) and t in [0, 1] wherever sin Ω ≠ 0', () => {
    fc.assert(
      fc.property(unitQuat, unitQuat, fc.double({ min: 0, max: 1, noNaN: true }), (a, b, t) => {
        // Eq 5 divides by sin Ω, so in floating point it carries an error of about ε/sin Ω; the
        // last milliradian before q1 = −q0 is covered by the conditioning test below.
        fc.pre(Math.PI - omega(a, b) > 1e-3);
        expect(literalForms(a, b, t).residual).toBeLessThan(1e-12);
      }),
      { numRuns: 3000 },
    );
  });

  it('agree within the conditioning of Eq 5, a few ε/sin Ω, as q1 approaches −q0', () => {
    const near = fc
      .tuple(
        unitQuat,
        fc.double({ min: -13, max: -3, noNaN: true }),
        fc.double({ min: 0, max: 1, noNaN: true }),
      )
      .map(([a, e, t]) => {
        const d = 10 ** e;
        return [a, normalize(quat(-a.w + d, -a.x - d, -a.y + 0.5 * d, -a.z)), t] as const;
      });
    fc.assert(
      fc.property(near, ([a, b, t]) => {
        const f = literalForms(a, b, t);
        expect(f.residual * Math.sin(f.omega)).toBeLessThan(4e-15);
      }),
      { numRuns: 2000 },
    );
  });

  it('agree to 1e-12 on the long arc (q0·q1 < 0) and at the paper’s keys', () => {
    const q0 = quat(1, 0, 0, 0);
    for (const deg of [181, 200, 250, 300, 359]) {
      const q1 = fromAxisAngle(vec3(0.2, 1, -0.3), deg * DEG);
      for (const t of [0, 0.1, 0.5, 0.9, 1])
        expect(literalForms(q0, q1, t).residual).toBeLessThan(1e-12);
    }
    const paper = normalize(quat(1, 0, 1, 0));
    for (const t of [0, 0.01, 0.5, 1])
      expect(literalForms(q0, paper, t).residual).toBeLessThan(1e-12);
  });

  it('has Eq 5 weights that match an independent evaluation with acos', () => {
    const f = literalForms(DEFAULT_Q0, DEFAULT_Q1, 0.3);
    const d =
      DEFAULT_Q0.w * DEFAULT_Q1.w +
      DEFAULT_Q0.x * DEFAULT_Q1.x +
      DEFAULT_Q0.y * DEFAULT_Q1.y +
      DEFAULT_Q0.z * DEFAULT_Q1.z;
    const om = Math.acos(d);
    expect(f.omega).toBeCloseTo(om, 12);
    expect(f.weights![0]).toBeCloseTo(Math.sin(0.7 * om) / Math.sin(om), 12);
    expect(f.weights![1]).toBeCloseTo(Math.sin(0.3 * om) / Math.sin(om), 12);
    expect(omega(DEFAULT_Q0, DEFAULT_Q1)).toBe(f.omega);
  });
});

describe('degenerate keys', () => {
  it.each(PRESETS.map((p) => [p.id, p] as const))(
    'the %s preset gives finite trails, charts and panels both with and without the shortest path',
    (_id, preset) => {
      for (const shortest of [true, false]) {
        for (const m of METHODS) {
          const p = buildPath(m, preset.q0, preset.q1, shortest);
          const all = [
            ...p.trail,
            ...p.markers,
            ...p.angleDeg,
            ...p.norms,
            p.sweptDeg,
            p.maxSpeed,
            p.minSpeed,
            p.minNorm,
          ];
          expect(all.every(Number.isFinite)).toBe(true);
        }
        for (const t of [0, 0.25, 0.5, 0.75, 1]) {
          const f = literalForms(preset.q0, preset.q1, t);
          expect(
            [
              f.eq5.w,
              f.eq5.x,
              f.eq5.y,
              f.eq5.z,
              f.eq6.w,
              f.eq6.x,
              f.eq6.y,
              f.eq6.z,
              f.residual,
              f.omega,
            ].every(Number.isFinite),
          ).toBe(true);
        }
      }
    },
  );

  it('near-equal keys: Ω is tiny but accurate and Eq 5’s weights tend to 1 − t and t', () => {
    const near = PRESETS.find((p) => p.id === 'near-equal')!;
    const f = literalForms(near.q0, near.q1, 0.25);
    expect(f.regime).toBe('near-equal');
    expect(f.omega).toBeCloseTo((1e-4 * DEG) / 2, 15);
    expect(f.weights![0]).toBeCloseTo(0.75, 9);
    expect(f.weights![1]).toBeCloseTo(0.25, 9);
  });

  it('opposite keys (q1 = −q0): the shortest path does not move; the literal form makes a full turn back to the start', () => {
    const opp = PRESETS.find((p) => p.id === 'opposite')!;
    const f = literalForms(opp.q0, opp.q1, 0.5);
    expect(f.regime).toBe('opposite');
    expect(f.weights).toBeNull();
    expect(buildPath('slerp', opp.q0, opp.q1, true).sweptDeg).toBeLessThan(1e-9);
    expect(buildPath('slerp', opp.q0, opp.q1, false).sweptDeg).toBeCloseTo(360, 9);
    // Raw lerp passes through the zero quaternion at t = 1/2: the vector shrinks to nothing.
    expect(buildPath('lerp', opp.q0, opp.q1, false).minNorm).toBeLessThan(1e-12);
  });
});
