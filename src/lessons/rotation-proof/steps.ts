/**
 * The proof of Thm 2.2.2, line by line (§2.2, typos corrected in place). Each case is a list of
 * steps; each step is one line of the paper's proof, written `lhs = t₁ + t₂ + …`:
 * - `lhs` is what the line's left side says, computed with the math module's products;
 * - `terms` are its right side, each computed on its own (a cross product, a cosine times q), and
 *   drawn head to tail in the figure, so that the figure shows their sum;
 * - the line's check compares the two: |lhs − Σ terms|.
 * The proof's `r` is the paper's `cos θ + u sin θ` and its `r*` the paper's `cos θ − u sin θ`
 * (which needs u pure too); with the non-pure switch, u is `s + √(1 − s²) û`, and the lines that
 * use u² = −1 fail their checks.
 */
import {
  checkResidual,
  formatPlain,
  num,
  pureTex,
  quatPlain,
  quatTex,
  type Check,
  type EquationView,
} from '../../equations';
import {
  add,
  cross,
  dot3,
  multiply,
  pure,
  quat,
  scale,
  vectorPart,
  type Quat,
  type Vec3,
} from '../../math';
import {
  STEP_COUNTS,
  caseVector,
  decompose,
  rad,
  uQuat,
  type ProofCase,
  type ProofState,
} from './state';

const T = String.raw;

/** One term of a line's right side. */
export interface Term {
  /** TeX of the term: `\cos^2\theta\,\mathbf{q}`. */
  readonly tex: string;
  /** Its label in the figure, plain text: `cos²θ q`. */
  readonly label: string;
  readonly value: Quat;
}

export interface ProofStep {
  readonly case: ProofCase;
  /** From 1. */
  readonly index: number;
  /** A few words: `Expand the sandwich`. */
  readonly title: string;
  /** One sentence: what the line does, and why it holds. */
  readonly says: string;
  /** TeX of the left side: `R\mathbf{q}`. */
  readonly lhsTex: string;
  /** TeX between the left side and the terms, if any: `= (\cos\theta + …)\,\mathbf{q}\,(…)`. */
  readonly middleTex?: string;
  readonly lhs: Quat;
  readonly terms: readonly Term[];
  /**
   * What the line needs of a pure u (u² = −1, or Eq 4, which is for pure quaternions), if it
   * needs it: such a line breaks when u has a scalar part.
   */
  readonly needsPure?: string;
  /** Said instead when u is not pure and the line holds all the same. */
  readonly holdsAnyway?: string;
}

/** Σ terms. */
export function sumOf(terms: readonly { readonly value: Quat }[]): Quat {
  return terms.reduce((acc, t) => add(acc, t.value), quat(0, 0, 0, 0));
}

const dist4 = (a: Quat, b: Quat): number => Math.hypot(a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z);
const size4 = (q: Quat): number =>
  Math.max(Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z));

/** The line's check: its left side against the sum of its terms, whatever the terms are. */
export function checkStep(lhs: Quat, terms: readonly { readonly value: Quat }[]): Check {
  const sum = sumOf(terms);
  const scaleOf = Math.max(1, size4(lhs), ...terms.map((t) => size4(t.value)));
  return checkResidual(dist4(lhs, sum), scaleOf);
}

const mul3 = (a: Quat, b: Quat, c: Quat): Quat => multiply(multiply(a, b), c);

const B = {
  u: T`\mathbf{u}`,
  q: T`\mathbf{q}`,
  r: T`(\cos\theta + \mathbf{u}\sin\theta)`,
  rs: T`(\cos\theta - \mathbf{u}\sin\theta)`,
  uxq: T`(\mathbf{u}\times\mathbf{q})`,
};

/** The lines of `state.case`'s proof, for the state's θ, u and q. */
export function proofSteps(state: ProofState): ProofStep[] {
  const t = rad(state.theta);
  const c = Math.cos(t);
  const sn = Math.sin(t);
  const U = uQuat(state);
  const uVec = vectorPart(U);
  // The paper's r and r* (the switch −r changes neither r q r* nor these lines).
  const r = quat(c + U.w * sn, U.x * sn, U.y * sn, U.z * sn);
  const rStar = quat(c - U.w * sn, -U.x * sn, -U.y * sn, -U.z * sn);
  const sandwich = (q: Quat): Quat => mul3(r, q, rStar);
  const term = (tex: string, label: string, value: Quat): Term => ({ tex, label, value });
  const step = (index: number, fields: Omit<ProofStep, 'case' | 'index'>): ProofStep => ({
    case: state.case,
    index,
    ...fields,
  });

  if (state.case === '1') {
    const U3 = mul3(U, U, U);
    const rU = sandwich(U);
    return [
      step(1, {
        title: 'Expand the sandwich',
        says: 'Multiply out (cos θ + u sin θ) u (cos θ − u sin θ). The middle terms cos θ sin θ u² and −cos θ sin θ u² cancel, because u commutes with itself.',
        lhsTex: T`R\mathbf{u}`,
        middleTex: T`${B.r}\,\mathbf{u}\,${B.rs}`,
        lhs: rU,
        terms: [
          term(T`\cos^2\theta\,\mathbf{u}`, 'cos²θ u', scale(U, c * c)),
          term(T`-\sin^2\theta\,\mathbf{u}^3`, '−sin²θ u³', scale(U3, -sn * sn)),
        ],
      }),
      step(2, {
        title: 'u³ = −u',
        says: 'Eq 4 with q = r = u gives u² = −u·u + u × u = −1, since u is a pure unit quaternion; so u³ = u²u = −u.',
        lhsTex: T`\mathbf{u}^3`,
        lhs: U3,
        terms: [term(T`-\mathbf{u}`, '−u', scale(U, -1))],
        needsPure: 'This line uses u² = −1',
      }),
      step(3, {
        title: 'The axis stays put',
        says: 'Put −u for u³: the two terms are cos²θ u and sin²θ u, which add up to u because cos²θ + sin²θ = 1. Rotating u about itself leaves it where it is.',
        lhsTex: T`R\mathbf{u}`,
        lhs: rU,
        terms: [
          term(T`\cos^2\theta\,\mathbf{u}`, 'cos²θ u', scale(U, c * c)),
          term(T`\sin^2\theta\,\mathbf{u}`, 'sin²θ u', scale(U, sn * sn)),
        ],
      }),
    ];
  }

  if (state.case === '2') {
    const Q = pure(caseVector({ ...state, case: '2' }).vector);
    const uxq = pure(cross(uVec, vectorPart(Q)));
    const rQ = sandwich(Q);
    return [
      step(1, {
        title: 'Expand into four terms',
        says: 'Multiply out (cos θ + u sin θ) q (cos θ − u sin θ), keeping the order of each product: quaternions do not commute.',
        lhsTex: T`R\mathbf{q}`,
        middleTex: T`${B.r}\,\mathbf{q}\,${B.rs}`,
        lhs: rQ,
        terms: [
          term(T`\cos^2\theta\,\mathbf{q}`, 'cos²θ q', scale(Q, c * c)),
          term(
            T`\cos\theta\sin\theta\,\mathbf{u}\mathbf{q}`,
            'cos θ sin θ uq',
            scale(multiply(U, Q), c * sn),
          ),
          term(
            T`-\cos\theta\sin\theta\,\mathbf{q}\mathbf{u}`,
            '−cos θ sin θ qu',
            scale(multiply(Q, U), -c * sn),
          ),
          term(
            T`-\sin^2\theta\,\mathbf{u}\mathbf{q}\mathbf{u}`,
            '−sin²θ uqu',
            scale(mul3(U, Q, U), -sn * sn),
          ),
        ],
      }),
      step(2, {
        title: 'uq = u × q',
        says: 'Eq 4 for two pure quaternions: uq = −u·q + u × q, and u·q = 0 because q ⟂ u.',
        lhsTex: T`\mathbf{u}\mathbf{q}`,
        lhs: multiply(U, Q),
        terms: [term(T`\mathbf{u}\times\mathbf{q}`, 'u × q', uxq)],
        needsPure: 'Eq 4 is for two pure quaternions: a scalar part s of u adds s q',
      }),
      step(3, {
        title: 'qu = −u × q',
        says: 'The same with the factors swapped: qu = −q·u + q × u, and q × u = −(u × q).',
        lhsTex: T`\mathbf{q}\mathbf{u}`,
        lhs: multiply(Q, U),
        terms: [term(T`-(\mathbf{u}\times\mathbf{q})`, '−u × q', scale(uxq, -1))],
        needsPure: 'Eq 4 is for two pure quaternions: a scalar part s of u adds s q',
      }),
      step(4, {
        title: 'uqu = q',
        says: 'uqu = −quu = −q u² = q: the first step is line 3 (uq = −qu, as q ⟂ u), the last is u² = −1.',
        lhsTex: T`\mathbf{u}\mathbf{q}\mathbf{u}`,
        lhs: mul3(U, Q, U),
        terms: [term(T`\mathbf{q}`, 'q', Q)],
        holdsAnyway:
          'With a scalar part in u, uq = −qu and u² = −1 are both false, yet uqu = s²q + (1 − s²)q = q still holds: the two slips cancel. Lines 2 and 3 are where case 2 breaks.',
      }),
      step(5, {
        title: 'The middle terms add',
        says: 'Put lines 2–4 into line 1: cos θ sin θ (u × q) and −cos θ sin θ (−u × q) add up to 2 cos θ sin θ (u × q), instead of cancelling as in case 1.',
        lhsTex: T`R\mathbf{q}`,
        lhs: rQ,
        terms: [
          term(T`\cos^2\theta\,\mathbf{q}`, 'cos²θ q', scale(Q, c * c)),
          term(T`2\cos\theta\sin\theta\,${B.uxq}`, '2 cos θ sin θ (u × q)', scale(uxq, 2 * c * sn)),
          term(T`-\sin^2\theta\,\mathbf{q}`, '−sin²θ q', scale(Q, -sn * sn)),
        ],
      }),
      step(6, {
        title: 'The double angle: q turns by 2θ',
        says: 'cos²θ − sin²θ = cos 2θ and 2 cos θ sin θ = sin 2θ. q and u × q are perpendicular, of equal length, across u: this is q turned by 2θ on the circle across u.',
        lhsTex: T`R\mathbf{q}`,
        lhs: rQ,
        terms: [
          term(T`\cos(2\theta)\,\mathbf{q}`, 'cos 2θ q', scale(Q, Math.cos(2 * t))),
          term(T`\sin(2\theta)\,${B.uxq}`, 'sin 2θ (u × q)', scale(uxq, Math.sin(2 * t))),
        ],
      }),
    ];
  }

  const q = state.q;
  const { parallel, perpendicular } = decompose(q, state.u);
  const Q = pure(q);
  const Qpar = pure(parallel);
  const Qperp = pure(perpendicular);
  const uxqPerp = pure(cross(uVec, perpendicular));
  const turnedPerp = [
    term(T`\cos(2\theta)\,\mathbf{q}_\perp`, 'cos 2θ q⊥', scale(Qperp, Math.cos(2 * t))),
    term(
      T`\sin(2\theta)\,(\mathbf{u}\times\mathbf{q}_\perp)`,
      'sin 2θ (u × q⊥)',
      scale(uxqPerp, Math.sin(2 * t)),
    ),
  ];
  return [
    step(1, {
      title: 'Split q along and across u',
      says: `q∥ = (q·u) u is the part of q along u (here q·u = ${num(dot3(q, state.u))}), and q⊥ = q − q∥ is the part across it.`,
      lhsTex: T`\mathbf{q}`,
      lhs: Q,
      terms: [term(T`\mathbf{q}_\parallel`, 'q∥', Qpar), term(T`\mathbf{q}_\perp`, 'q⊥', Qperp)],
    }),
    step(2, {
      title: 'Case 1 for q∥',
      says: 'q∥ is a multiple of u, and R is linear, so case 1 gives R q∥ = (q·u) R u = q∥: the part along the axis stays.',
      lhsTex: T`R\mathbf{q}_\parallel`,
      lhs: sandwich(Qpar),
      terms: [term(T`\mathbf{q}_\parallel`, 'q∥', Qpar)],
    }),
    step(3, {
      title: 'Case 2 for q⊥',
      says: 'q⊥ is perpendicular to u, so case 2 turns it by 2θ in the plane across u.',
      lhsTex: T`R\mathbf{q}_\perp`,
      lhs: sandwich(Qperp),
      terms: turnedPerp,
    }),
    step(4, {
      title: 'Add them: R is linear',
      says: 'R(q∥ + q⊥) = R q∥ + R q⊥: the part along u stays, the part across u turns by 2θ, so R turns every q by 2θ about u.',
      lhsTex: T`R\mathbf{q}`,
      lhs: sandwich(Q),
      terms: [term(T`\mathbf{q}_\parallel`, 'q∥', Qpar), ...turnedPerp],
    }),
  ];
}

/** The step on show: the state's step, kept within its case. */
export function currentStep(state: ProofState): ProofStep {
  const steps = proofSteps(state);
  return steps[Math.min(steps.length, Math.max(1, state.step)) - 1]!;
}

const valueTex = (q: Quat): string =>
  Math.abs(q.w) > 1e-12 * Math.max(1, size4(q)) ? quatTex(q) : pureTex(vectorPart(q));

/** The step on show as a panel: the line with its terms, each term's value, and the check. */
export function stepView(state: ProofState): EquationView {
  const s = currentStep(state);
  const rhs = s.terms
    .map((t, i) => (i > 0 && !t.tex.startsWith('-') ? `+ ${t.tex}` : t.tex))
    .join(' ');
  const symbolic = s.middleTex
    ? T`\begin{aligned} ${s.lhsTex} &= ${s.middleTex} \\ &= ${rhs} \end{aligned}`
    : T`${s.lhsTex} = ${rhs}`;
  const sum = sumOf(s.terms);
  const lines = [
    T`${s.lhsTex} &= ${valueTex(s.lhs)}`,
    ...s.terms.map((t) => T`${t.tex} &= ${valueTex(t.value)}`),
    ...(s.terms.length > 1 ? [T`\text{sum of the terms} &= ${valueTex(sum)}`] : []),
  ];
  const notes = [s.says];
  if (state.nonPure && s.needsPure) {
    const U = uQuat(state);
    notes.push(
      `${s.needsPure}. With the scalar part s = ${formatPlain(state.s)}, u² = ${quatPlain(multiply(U, U), 3)}, not −1, and the line fails.`,
    );
  } else if (state.nonPure && s.holdsAnyway) notes.push(s.holdsAnyway);
  return {
    id: 'proof-step',
    label: `Case ${s.case}, line ${s.index} of ${STEP_COUNTS[s.case]}`,
    title: s.title,
    symbolic,
    substituted: T`\begin{aligned} ${lines.join(' \\\\ ')} \end{aligned}`,
    check: checkStep(s.lhs, s.terms),
    notes,
  };
}

/** The terms of a line, as vectors for the figure, head to tail. */
export function stepArrows(s: ProofStep): { label: string; from: Vec3; to: Vec3 }[] {
  let at: Vec3 = { x: 0, y: 0, z: 0 };
  return s.terms.map((t) => {
    const v = vectorPart(t.value);
    const to = { x: at.x + v.x, y: at.y + v.y, z: at.z + v.z };
    const arrow = { label: t.label, from: at, to };
    at = to;
    return arrow;
  });
}
