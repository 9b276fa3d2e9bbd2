import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { add, normalize3, scale, vec3, type Quat } from '../../../src/math';
import {
  DEFAULT_STATE,
  STEP_COUNTS,
  applyR,
  caseVector,
  fromLink,
  rotor,
  type ProofCase,
  type ProofState,
} from '../../../src/lessons/rotation-proof/state';
import {
  checkStep,
  currentStep,
  proofSteps,
  stepArrows,
  stepView,
  sumOf,
} from '../../../src/lessons/rotation-proof/steps';
import { coverAngle, coverValues } from '../../../src/lessons/rotation-proof/cover';
import {
  angleResidual,
  lengthResidual,
  panels,
} from '../../../src/lessons/rotation-proof/equations';
import { assertTex } from '../../../src/ui/katex';

const state = (over: Partial<ProofState>): ProofState => ({ ...DEFAULT_STATE, ...over });
const dist = (a: Quat, b: Quat): number => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);

const coordinate = fc.double({ min: -2, max: 2, noNaN: true });
const axis = fc
  .tuple(coordinate, coordinate, coordinate)
  .filter(([x, y, z]) => Math.hypot(x, y, z) > 0.1)
  .map(([x, y, z]) => normalize3(vec3(x, y, z)));
const vector = fc.tuple(coordinate, coordinate, coordinate).map(([x, y, z]) => vec3(x, y, z));
const theta = fc.double({ min: 0, max: 180, noNaN: true });
const proofCase = fc.constantFrom<ProofCase>('1', '2', '3');

/** The lines whose left side is R of the case's vector: the chain from the sandwich to the end. */
const chain = (steps: ReturnType<typeof proofSteps>) =>
  steps.filter((s) => s.lhsTex.startsWith('R\\mathbf') && !s.lhsTex.includes('_'));

describe('the proof of Thm 2.2.2, line by line', () => {
  it('has as many lines in each case as the step buttons count', () => {
    for (const c of ['1', '2', '3'] as const)
      expect(proofSteps(state({ case: c }))).toHaveLength(STEP_COUNTS[c]);
  });

  it('holds on every line, for any θ, unit u and q', () => {
    fc.assert(
      fc.property(theta, axis, vector, proofCase, (t, u, q, c) => {
        for (const step of proofSteps(state({ theta: t, u, q, case: c }))) {
          const check = checkStep(step.lhs, step.terms);
          expect(check.status, `case ${c} line ${step.index}`).toBe('holds');
          expect(check.residual).toBeLessThan(1e-12 * Math.max(1, Math.hypot(q.x, q.y, q.z)));
        }
      }),
    );
  });

  it('sums each line’s terms to the next line’s value, and the last to r q r*', () => {
    fc.assert(
      fc.property(theta, axis, vector, proofCase, (t, u, q, c) => {
        const s = state({ theta: t, u, q, case: c });
        const lines = chain(proofSteps(s));
        const image = applyR(rotor(s), c === '3' ? q : caseVector(s).vector);
        for (let i = 0; i + 1 < lines.length; i++)
          expect(dist(sumOf(lines[i]!.terms), sumOf(lines[i + 1]!.terms))).toBeLessThan(1e-12);
        const last = sumOf(lines.at(-1)!.terms);
        expect(Math.hypot(last.x - image.x, last.y - image.y, last.z - image.z)).toBeLessThan(
          1e-12 * Math.max(1, Math.hypot(q.x, q.y, q.z)),
        );
      }),
    );
  });

  it('fails a line’s check when one of its terms has its sign flipped', () => {
    fc.assert(
      fc.property(
        fc.double({ min: 5, max: 85, noNaN: true }),
        axis,
        vector.filter((v) => Math.hypot(v.x, v.y, v.z) > 0.3),
        proofCase,
        (t, u, q, c) => {
          for (const step of proofSteps(state({ theta: t, u, q, case: c }))) {
            step.terms.forEach((term, i) => {
              const size = Math.hypot(term.value.w, term.value.x, term.value.y, term.value.z);
              if (size < 1e-6) return; // −0 is 0: nothing to flip.
              const flipped = step.terms.map((x, j) =>
                j === i ? { ...x, value: scale(x.value, -1) } : x,
              );
              expect(checkStep(step.lhs, flipped).status, `case ${c} line ${step.index}`).toBe(
                'fails',
              );
            });
          }
        },
      ),
    );
  });

  it('writes every line, and every panel, in TeX that KaTeX renders, with no NaN', () => {
    for (const c of ['1', '2', '3'] as const)
      for (const extra of [{}, { nonPure: true }, { neg: true }, { q: vec3(0, 0, 0) }])
        for (let step = 1; step <= STEP_COUNTS[c]; step++) {
          const s = state({ case: c, step, ...extra });
          for (const view of [stepView(s), ...panels(s)]) {
            expect(() => assertTex(view.symbolic), `${view.id} ${c}.${step}`).not.toThrow();
            expect(() => assertTex(view.substituted), `${view.id} ${c}.${step}`).not.toThrow();
            expect(view.substituted + (view.notes ?? []).join(' ')).not.toMatch(/NaN|Infinity/);
          }
        }
  });

  it('draws a line’s terms head to tail, ending at their sum', () => {
    const s = state({ case: '2', step: 5, theta: 30 });
    const arrows = stepArrows(currentStep(s));
    expect(arrows).toHaveLength(3);
    expect(arrows[0]!.from).toEqual({ x: 0, y: 0, z: 0 });
    expect(arrows[1]!.from).toEqual(arrows[0]!.to);
    const sum = sumOf(proofSteps(s)[4]!.terms);
    expect(arrows[2]!.to).toBeVec3({ x: sum.x, y: sum.y, z: sum.z });
  });

  it('breaks at the lines that need a pure u when u has a scalar part, and says so', () => {
    const s = state({ nonPure: true, s: 0.4, theta: 35 });
    const failing = (c: ProofCase) =>
      proofSteps({ ...s, case: c })
        .filter((step) => checkStep(step.lhs, step.terms).status === 'fails')
        .map((step) => step.index);
    expect(failing('1')).toContain(2); // u³ = −u
    expect(failing('1')).not.toContain(1); // the expansion holds for any u
    expect(failing('2')).toEqual(expect.arrayContaining([2, 3])); // uq = u × q, qu = −u × q
    expect(failing('2')).not.toContain(1);
    // uqu = (s + v) q (s + v) = s²q + (1 − s²)q = q for q ⟂ v: the line holds, and says why.
    expect(failing('2')).not.toContain(4);
    for (const c of ['1', '2', '3'] as const)
      for (const step of proofSteps({ ...s, case: c }))
        if (step.needsPure) expect(checkStep(step.lhs, step.terms).status).toBe('fails');
    const view = stepView({ ...s, case: '1', step: 2 });
    expect(view.check.status).toBe('fails');
    expect(view.notes?.join(' ')).toMatch(/uses u² = −1.*not −1/);
    expect(stepView({ ...s, case: '2', step: 4 }).notes?.join(' ')).toMatch(/slips cancel/);
  });

  it('shows the length and angle residuals of a non-pure u, and none for a pure one', () => {
    const pure = state({ theta: 35 });
    expect(Math.abs(lengthResidual(pure))).toBeLessThan(1e-12);
    expect(Math.abs(angleResidual(pure)!)).toBeLessThan(1e-9);
    const bent = state({ theta: 35, nonPure: true, s: 0.4 });
    const r = rotor(bent);
    const n2 = r.w ** 2 + r.x ** 2 + r.y ** 2 + r.z ** 2;
    expect(n2).toBeCloseTo(1 + 0.4 * Math.sin((70 * Math.PI) / 180), 12);
    const q = Math.hypot(bent.q.x, bent.q.y, bent.q.z);
    expect(lengthResidual(bent)).toBeCloseTo(q * (n2 - 1), 12);
    expect(Math.abs(angleResidual(bent)!)).toBeGreaterThan(1);
  });

  it('leaves the image unchanged when r is replaced by −r', () => {
    fc.assert(
      fc.property(theta, axis, vector, (t, u, q) => {
        const a = applyR(rotor(state({ theta: t, u })), q);
        const b = applyR(rotor(state({ theta: t, u, neg: true })), q);
        expect(b).toBeVec3(a, 1e-12 * Math.max(1, Math.hypot(q.x, q.y, q.z)));
        expect(
          add(rotor(state({ theta: t, u })), rotor(state({ theta: t, u, neg: true }))),
        ).toBeQuat({ w: 0, x: 0, y: 0, z: 0 });
      }),
    );
  });
});

describe('reading a link', () => {
  it('reads θ above 180° as −r at θ − 180°, the same quaternion, and says so', () => {
    const linked = state({ theta: 210 });
    const { state: read, note } = fromLink(linked);
    expect(read.theta).toBe(30);
    expect(read.neg).toBe(true);
    expect(rotor(read)).toBeQuat(rotor(linked), 1e-15);
    expect(note).toMatch(/210° is above 180°.*−r with θ = 30°/);
    expect(fromLink(state({ theta: 120 })).note).toBeNull();
  });

  it('keeps a step from the link within its case, with a note', () => {
    const { state: read, note } = fromLink(state({ case: '1', step: 6 }));
    expect(read.step).toBe(3);
    expect(note).toMatch(/step=6.*line 3 of 3/);
  });
});

describe('the double-cover plot', () => {
  it('puts −r 360° further along, where the vector’s curve is the same and r’s is opposite', () => {
    const r = coverAngle(state({ theta: 50 }));
    const minus = coverAngle(state({ theta: 50, neg: true }));
    expect(minus - r).toBe(360);
    expect(coverValues(minus).vector).toBeCloseTo(coverValues(r).vector, 12);
    expect(coverValues(minus).r).toBeCloseTo(-coverValues(r).r, 12);
    expect(coverValues(minus).r).toBeCloseTo(rotor(state({ theta: 50, neg: true })).w, 12);
  });

  it('brings the vector back after 360° of rotation and r only after 720°', () => {
    expect(coverValues(360).vector).toBeCloseTo(1, 12);
    expect(coverValues(360).r).toBeCloseTo(-1, 12);
    expect(coverValues(720).r).toBeCloseTo(1, 12);
  });
});
