/**
 * The rotation-proof lesson's panels (§2.2): Thm 2.2.1 on r, Thm 2.2.2 on the figure's vector, and
 * one panel per case of the proof. Each case panel computes r q r* with the math module and
 * compares it with the proof's own closed form; the typos of cases 2 and 3 (ERRATA.md "Typos") are
 * shown corrected, with the printed wording one switch away. One more panel scales r by λ (erratum
 * P7): with r⁻¹ the rotation forgives any λ ≠ 0, with r* it is stretched by λ².
 */
import {
  checkResidual,
  formatPlain,
  num,
  pureTex,
  quatDistance,
  quatTex,
  thm221,
  vecDistance,
  type EquationView,
} from '../../equations';
import {
  add3,
  applyMatrix,
  conjugate,
  cross,
  dot3,
  inverse,
  length,
  multiply,
  normSquared,
  pure,
  rotateVector,
  scale,
  scale3,
  toMatrix,
  vectorPart,
} from '../../math';
import type { Quat, Vec3 } from '../../math';
import { applyR, caseVector, decompose, rad, rodrigues, rotor, type ProofState } from './state';

const T = String.raw;

function vecScale(...vs: readonly Vec3[]): number {
  return Math.max(0, ...vs.flatMap((v) => [Math.abs(v.x), Math.abs(v.y), Math.abs(v.z)]));
}

/** Thm 2.2.1 on the figure's r: its polar form, recovered by the math module's `toPolar`. */
export function polarView(s: ProofState): EquationView {
  const r = rotor(s);
  const view = thm221(r);
  const asR = (tex: string): string => tex.replaceAll(T`\mathbf{q}`, T`\mathbf{r}`);
  const notes = ['u is a pure unit quaternion and θ ∈ [0, π]; the figure’s r has |r| = 1.'];
  if (s.neg) {
    notes.push(
      `−r = cos(180° − θ) + (−u) sin(180° − θ): its polar form has θ′ = ${formatPlain(180 - s.theta)}° about −u, a turn of ${formatPlain(360 - 2 * s.theta)}° about −u, which is the same rotation as ${formatPlain(2 * s.theta)}° about u (erratum E12: the paper calls −q the opposite rotation).`,
    );
  }
  if (s.nonPure) {
    notes.push(
      `u is not pure here (scalar part s = ${formatPlain(s.s)}), so r = (cos θ + s sin θ) + … and |r|² = 1 + s sin 2θ = ${formatPlain(rNorm2(s), 4)}: the polar form reads a different θ and a unit u of its own.`,
    );
  }
  return {
    ...view,
    title: 'Polar form of the figure’s r',
    symbolic: asR(view.symbolic),
    substituted: asR(view.substituted),
    notes,
  };
}

/** Thm 2.2.1 on any typed quaternion p (never zero: the field refuses it). */
export function polarAnyView(s: ProofState): EquationView {
  const view = thm221(s.p);
  const asP = (tex: string): string => tex.replaceAll(T`\mathbf{q}`, T`\mathbf{p}`);
  return {
    ...view,
    id: 'polar-any',
    title: 'Polar form of any quaternion p',
    symbolic: asP(view.symbolic),
    substituted: asP(view.substituted),
    notes: [
      'Any non-zero p has a polar form: |p| is its length, and p/|p| is a unit quaternion cos θ + u sin θ. For a real p, u can be any unit vector; the module picks i.',
    ],
  };
}

/** |r|² = 1 + s sin 2θ: 1 for a pure u. */
export function rNorm2(s: ProofState): number {
  const r = rotor(s);
  return r.w * r.w + r.x * r.x + r.y * r.y + r.z * r.z;
}

/**
 * Thm 2.2.2 on the vector the figure shows (the selected case's q): r q r* against the app's two
 * other ways to rotate (`rotateVector`, and r's matrix times q) and against the rotation by 2θ
 * about u written out (Rodrigues), which knows nothing of quaternions.
 */
export function theoremView(s: ProofState): EquationView {
  const r = rotor(s);
  const v = caseVector(s).vector;
  const rqr = applyR(r, v);
  const byRotate = rotateVector(r, v);
  const byMatrix = applyMatrix(toMatrix(r), v);
  const byRodrigues = rodrigues(s.u, v, 2 * rad(s.theta));
  const residual = Math.max(
    vecDistance(rqr, byRotate),
    vecDistance(rqr, byMatrix),
    vecDistance(rqr, byRodrigues),
  );
  const notes = [
    'u must be a pure unit quaternion (u² = −1); the lesson normalises the axis you set.',
    'The rotation angle is 2θ, twice the θ in r = cos θ + u sin θ.',
  ];
  if (s.neg)
    notes.push(
      'With −r the two minus signs cancel: (−r) q (−r)* = r q r*, the same image. Every rotation has two quaternions, r and −r.',
    );
  if (s.nonPure)
    notes.push(
      `u is not pure, so r is not a unit quaternion (|r|² = ${formatPlain(rNorm2(s), 4)}): r q r* is stretched by |r|² and turned by another angle than 2θ, so it no longer matches the rotation.`,
    );
  return {
    id: 'thm222',
    label: 'Thm 2.2.2',
    title: 'Rotation by conjugation',
    symbolic: T`R\mathbf{q} = \mathbf{r}\mathbf{q}\mathbf{r}^* = M(\mathbf{r})\,\mathbf{q} = \cos(2\theta)\,\mathbf{q} + \sin(2\theta)\,(\mathbf{u}\times\mathbf{q}) + \bigl(1 - \cos(2\theta)\bigr)(\mathbf{u}\cdot\mathbf{q})\,\mathbf{u}`,
    substituted: T`\begin{aligned} \mathbf{r} &= ${quatTex(r)}, \quad \theta = ${num(s.theta)}^\circ \\ \mathbf{q} &= ${pureTex(v)} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= ${pureTex(rqr)} \\ \texttt{rotateVector}(\mathbf{r}, \mathbf{q}) &= ${pureTex(byRotate)} \\ M(\mathbf{r})\,\mathbf{q} &= ${pureTex(byMatrix)} \\ \text{turned by } 2\theta \text{ about } \mathbf{u} &= ${pureTex(byRodrigues)} \end{aligned}`,
    check: checkResidual(residual, Math.max(1, vecScale(v, rqr))),
    notes,
  };
}

/** With the non-pure switch: |Rq| − |q| (0 for a rotation), as text for the reading column. */
export function lengthResidual(s: ProofState): number {
  const v = caseVector(s).vector;
  return length(applyR(rotor(s), v)) - length(v);
}

/** With the non-pure switch: the turn measured from the vectors minus 2θ, in degrees. */
export function angleResidual(s: ProofState): number | null {
  const turn = measuredTurn(s);
  if (turn === null) return null;
  let d = (turn * 180) / Math.PI - 2 * s.theta;
  d = ((((d + 180) % 360) + 360) % 360) - 180;
  return d;
}

/** Case 1: q = u, and R u = cos²θ u − sin²θ u³ = u. */
export function case1View(s: ProofState): EquationView {
  const r = rotor(s);
  const t = rad(s.theta);
  const u = s.u;
  const ru = applyR(r, u);
  const u3 = vectorPart(multiply(multiply(pure(u), pure(u)), pure(u)));
  const expanded = add3(scale3(u, Math.cos(t) ** 2), scale3(u3, -(Math.sin(t) ** 2)));
  const residual = Math.max(vecDistance(ru, u), vecDistance(expanded, u));
  return {
    id: 'case1',
    label: 'Case 1',
    title: 'q = u: the axis stays put',
    symbolic: T`\begin{aligned} R\mathbf{u} &= \mathbf{r}\mathbf{u}\mathbf{r}^* = (\cos\theta + \mathbf{u}\sin\theta)\,\mathbf{u}\,(\cos\theta - \mathbf{u}\sin\theta) \\ &= \cos^2\theta\,\mathbf{u} - \sin^2\theta\,\mathbf{u}^3 = \cos^2\theta\,\mathbf{u} - \sin^2\theta\,(-\mathbf{u}) = \mathbf{u} \end{aligned}`,
    substituted: T`\begin{aligned} \mathbf{u} &= ${pureTex(u)}, \quad \mathbf{u}^3 = ${pureTex(u3)} \\ \mathbf{r}\mathbf{u}\mathbf{r}^* &= ${pureTex(ru)} \\ \cos^2\theta\,\mathbf{u} - \sin^2\theta\,\mathbf{u}^3 &= ${num(Math.cos(t) ** 2)}\,\mathbf{u} + ${num(Math.sin(t) ** 2)}\,\mathbf{u} = ${pureTex(expanded)} \end{aligned}`,
    check: checkResidual(residual, 1),
    notes: ['u³ = −u because u² = −1 for a pure unit quaternion (Eq 4 with q = r = u).'],
  };
}

/** Case 2: q ⟂ u. The products uq, qu, uqu and the closed form cos 2θ q + sin 2θ (u × q). */
export function case2View(s: ProofState): EquationView {
  const r = rotor(s);
  const t = rad(s.theta);
  const u = s.u;
  const { vector: q } = caseVector({ ...s, case: '2' });
  const rq = applyR(r, q);
  const uq = multiply(pure(u), pure(q));
  const qu = multiply(pure(q), pure(u));
  const uqu = multiply(uq, pure(u));
  const uxq = cross(u, q);
  const closed = add3(scale3(q, Math.cos(2 * t)), scale3(uxq, Math.sin(2 * t)));
  const scale = Math.max(1, vecScale(q, rq, closed));
  // The proof's steps, each checked: uq = u × q, qu = −u × q (no scalar parts), uqu = q, and Rq = closed form.
  const residual = Math.max(
    Math.abs(uq.w),
    vecDistance(vectorPart(uq), uxq),
    Math.abs(qu.w),
    vecDistance(vectorPart(qu), scale3(uxq, -1)),
    Math.abs(uqu.w),
    vecDistance(vectorPart(uqu), q),
    vecDistance(rq, closed),
  );
  const symbolic = (lhs: string) =>
    T`\begin{aligned} ${lhs} &= \mathbf{r}\mathbf{q}\mathbf{r}^* = \cos^2\theta\,\mathbf{q} + \mathbf{u}\mathbf{q}\cos\theta\sin\theta - \mathbf{q}\mathbf{u}\cos\theta\sin\theta - \mathbf{u}\mathbf{q}\mathbf{u}\sin^2\theta \\ \mathbf{u}\mathbf{q} &= -(\mathbf{u}\cdot\mathbf{q}) + (\mathbf{u}\times\mathbf{q}) = \mathbf{u}\times\mathbf{q}, \quad \mathbf{q}\mathbf{u} = -(\mathbf{u}\times\mathbf{q}), \quad \mathbf{u}\mathbf{q}\mathbf{u} = \mathbf{q} \\ R\mathbf{q} &= \cos^2\theta\,\mathbf{q} + 2\cos\theta\sin\theta\,(\mathbf{u}\times\mathbf{q}) - \sin^2\theta\,\mathbf{q} = \cos(2\theta)\,\mathbf{q} + \sin(2\theta)\,(\mathbf{u}\times\mathbf{q}) \end{aligned}`;
  const substituted = (lhs: string, value: Vec3) =>
    T`\begin{aligned} \mathbf{q} &= ${pureTex(q)}, \quad \mathbf{u}\cdot\mathbf{q} = ${num(dot3(u, q))} \\ \mathbf{u}\mathbf{q} &= ${quatTex(uq)}, \quad \mathbf{q}\mathbf{u} = ${quatTex(qu)} \\ \mathbf{u}\mathbf{q}\mathbf{u} &= ${quatTex(uqu)} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= ${pureTex(rq)} \\ ${lhs} &= ${pureTex(value)} \end{aligned}`;
  const closedLine = T`\cos(2\theta)\,\mathbf{q} + \sin(2\theta)\,(\mathbf{u}\times\mathbf{q})`;
  return {
    id: 'case2',
    label: 'Case 2',
    title: 'q ⟂ u: q turns by 2θ',
    symbolic: symbolic(T`R\mathbf{q}`),
    substituted: substituted(closedLine, closed),
    check: checkResidual(residual, scale),
    notes: [
      'The paper writes “R u = r q r*” at the start of case 2; it means R q.',
      'Rq = cos(2θ) q + sin(2θ) (u × q) is q turned by 2θ about u: q and u × q span the plane across u, like i and j span the plane across k.',
    ],
    erratum: {
      id: 'T3',
      printedNote: T`R\mathbf{u} = \mathbf{r}\mathbf{q}\mathbf{r}^*`,
      printed: {
        symbolic: symbolic(T`R\mathbf{u}`),
        substituted: substituted(T`R\mathbf{u} = \mathbf{r}\mathbf{u}\mathbf{r}^*`, applyR(r, u)),
        check: checkResidual(vecDistance(applyR(r, u), rq), scale),
      },
    },
  };
}

/** Case 3: any q = q∥ + q⊥; by linearity Rq = q∥ + cos 2θ q⊥ + sin 2θ (u × q⊥). */
export function case3View(s: ProofState): EquationView {
  const r = rotor(s);
  const t = rad(s.theta);
  const u = s.u;
  const q = s.q;
  const { parallel, perpendicular } = decompose(q, u);
  const rq = applyR(r, q);
  const rPar = applyR(r, parallel);
  const rPerp = applyR(r, perpendicular);
  const closed = add3(
    parallel,
    add3(scale3(perpendicular, Math.cos(2 * t)), scale3(cross(u, perpendicular), Math.sin(2 * t))),
  );
  const scale = Math.max(1, vecScale(q, rq, closed));
  const residual = Math.max(vecDistance(rq, closed), vecDistance(rq, add3(rPar, rPerp)));
  return {
    id: 'case3',
    label: 'Case 3',
    title: 'Any q: the sum of cases 1 and 2',
    symbolic: T`\begin{aligned} \mathbf{q} &= \mathbf{q}_\parallel + \mathbf{q}_\perp, \quad \mathbf{q}_\parallel = (\mathbf{q}\cdot\mathbf{u})\,\mathbf{u} \\ R\mathbf{q} &= R\mathbf{q}_\parallel + R\mathbf{q}_\perp = \mathbf{q}_\parallel + \cos(2\theta)\,\mathbf{q}_\perp + \sin(2\theta)\,(\mathbf{u}\times\mathbf{q}_\perp) \end{aligned}`,
    // One relation a row, the closed form's symbols on a row of their own: a phone fits it.
    substituted: T`\begin{aligned} \mathbf{q}_\parallel &= ${pureTex(parallel)} \\ \mathbf{q}_\perp &= ${pureTex(perpendicular)} \\ R\mathbf{q}_\parallel + R\mathbf{q}_\perp &= ${pureTex(add3(rPar, rPerp))} \\ \mathbf{q}_\parallel + \cos(2\theta)\,\mathbf{q}_\perp &+ \sin(2\theta)\,(\mathbf{u}\times\mathbf{q}_\perp) \\ &= ${pureTex(closed)} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= ${pureTex(rq)} \end{aligned}`,
    check: checkResidual(residual, scale),
    notes: [
      'R is linear, so it is enough to know what it does to u and to two vectors perpendicular to u: a basis of 3D space.',
      'The paper’s “when u = q and u is perpendicular to u” means the two cases already proved, q = u and q ⟂ u.',
    ],
    erratum: {
      id: 'T4',
      printedNote: T`\text{“when } \mathbf{u} = \mathbf{q} \text{ and } \mathbf{u} \text{ is perpendicular to } \mathbf{u}\text{”}`,
      printed: {
        symbolic: T`\text{the two cases: } \mathbf{u} = \mathbf{q} \ \text{ and } \ \mathbf{u} \perp \mathbf{u}`,
        substituted: T`\mathbf{u}\cdot\mathbf{u} = ${num(dot3(u, u))} \neq 0: \ \text{no vector is perpendicular to itself}`,
        check: checkResidual(Math.abs(dot3(u, u)), 1),
      },
    },
  };
}

/** The angle R turned q⊥ by, measured from the vectors (not from θ), in radians in [0, 2π). */
export function measuredTurn(s: ProofState): number | null {
  const { perpendicular } = decompose(caseVector(s).vector, s.u);
  if (length(perpendicular) <= 1e-9) return null;
  const turned = decompose(applyR(rotor(s), perpendicular), s.u).perpendicular;
  const angle = Math.atan2(dot3(cross(perpendicular, turned), s.u), dot3(perpendicular, turned));
  return angle < 0 ? angle + 2 * Math.PI : angle;
}

/** The products of the P7 panel, each by the math module's own products. */
export interface ScaledSandwiches {
  /** λr, and its inverse (λr)⁻¹ = (λr)* / |λr|². */
  readonly lr: Quat;
  readonly lrInverse: Quat;
  /** (λr) q (λr)⁻¹: the same for every λ ≠ 0. */
  readonly byInverse: Quat;
  /** (λr) q (λr)*: λ² times r q r*. */
  readonly byConjugate: Quat;
  /** r q r⁻¹ and r q r*, for the unscaled r (equal when |r| = 1). */
  readonly rqrInverse: Quat;
  readonly rqrConjugate: Quat;
}

/** The two sandwiches of the pure quaternion v by λr, with r⁻¹ and with r*. */
export function scaledSandwiches(r: Quat, v: Vec3, lambda: number): ScaledSandwiches {
  const q = pure(v);
  const lr = scale(r, lambda);
  const lrInverse = inverse(lr);
  return {
    lr,
    lrInverse,
    byInverse: multiply(multiply(lr, q), lrInverse),
    byConjugate: multiply(multiply(lr, q), conjugate(lr)),
    rqrInverse: multiply(multiply(r, q), inverse(r)),
    rqrConjugate: multiply(multiply(r, q), conjugate(r)),
  };
}

const quatScale = (...qs: readonly Quat[]): number =>
  Math.max(0, ...qs.flatMap((q) => [Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z)]));

const sameQuat = (a: Quat, b: Quat): boolean =>
  a.w === b.w && a.x === b.x && a.y === b.y && a.z === b.z;
const sameVec = (a: Vec3, b: Vec3): boolean => a.x === b.x && a.y === b.y && a.z === b.z;

let lastScaled: { r: Quat; v: Vec3; lambda: number; neg: boolean; view: EquationView } | null =
  null;

/**
 * Erratum P7 on the figure's r and q: λr with r⁻¹ gives r q r* for every λ ≠ 0, while with r* it
 * gives λ² r q r*, stretched by |λr|², which is a rotation only when |λr| = 1. The check is the
 * r⁻¹ identity (with the r* line's λ² alongside, both true). Rebuilt only when r, q or λ change
 * (the same view is returned until then): a step of another slider, or the proof's walk, costs
 * nothing here.
 */
export function scaledView(s: ProofState): EquationView {
  const r = rotor(s);
  const v = caseVector(s).vector;
  const c = lastScaled;
  if (c && c.lambda === s.lambda && c.neg === s.neg && sameQuat(c.r, r) && sameVec(c.v, v))
    return c.view;
  const view = buildScaledView(r, v, s.lambda, s.neg);
  lastScaled = { r, v, lambda: s.lambda, neg: s.neg, view };
  return view;
}

function buildScaledView(r: Quat, v: Vec3, lambda: number, neg: boolean): EquationView {
  const p = scaledSandwiches(r, v, lambda);
  const r2 = normSquared(r);
  const lr2 = normSquared(p.lr);
  // |r| = 1 up to rounding (always, unless u has a scalar part): then r⁻¹ = r*.
  const unit = Math.abs(r2 - 1) < 1e-12;
  const qLength = length(v);
  const conjLength = length(vectorPart(p.byConjugate));
  const l2 = lambda * lambda;
  const size = Math.max(1, quatScale(p.byConjugate, p.byInverse, p.rqrConjugate), lr2 * qLength);
  const residual = Math.max(
    quatDistance(p.byInverse, p.rqrInverse),
    quatDistance(p.byConjugate, scale(p.rqrConjugate, l2)),
    unit ? quatDistance(p.byInverse, p.rqrConjugate) : 0,
    Math.abs(conjLength - lr2 * qLength),
  );
  const sandwich = (tail: string): string =>
    T`(\lambda\mathbf{r})\,\mathbf{q}\,(\lambda\mathbf{r})^{${tail}}`;
  const byInv = sandwich('-1');
  const byConj = sandwich('*');
  const rqrInv = T`\mathbf{r}\mathbf{q}\mathbf{r}^{-1}`;
  const rqr = T`\mathbf{r}\mathbf{q}\mathbf{r}^*`;
  const symbolic = T`\begin{aligned} (\lambda\mathbf{r})^{-1} &= \lambda^{-1}\mathbf{r}^{-1}, \quad (\lambda\mathbf{r})^* = \lambda\,\mathbf{r}^* \\ ${byInv} &= \lambda\lambda^{-1}\,${rqrInv} = ${unit ? rqr : rqrInv} \\ ${byConj} &= \lambda^2\,${rqr} \\ |${byConj}| &= |\lambda\mathbf{r}|^2\,|\mathbf{q}| \end{aligned}`;
  // One relation a row, so that a phone fits it; with |r| ≠ 1, r q r⁻¹ and r q r* differ.
  const rows = [
    T`\lambda &= ${num(lambda)}, \quad |\lambda\mathbf{r}| = ${num(Math.sqrt(lr2))}, \quad |\mathbf{q}| = ${num(qLength)}`,
    T`\lambda\mathbf{r} &= ${quatTex(p.lr)}`,
    T`(\lambda\mathbf{r})^{-1} &= ${quatTex(p.lrInverse)}`,
    T`\mathbf{q} &= ${pureTex(v)}`,
    T`${byInv} &= ${pureTex(vectorPart(p.byInverse))}`,
    ...(unit
      ? [T`${rqr} &= ${pureTex(vectorPart(p.rqrConjugate))}`]
      : [
          T`${rqrInv} &= ${pureTex(vectorPart(p.rqrInverse))}`,
          T`${rqr} &= ${pureTex(vectorPart(p.rqrConjugate))}`,
        ]),
    T`${byConj} &= ${pureTex(vectorPart(p.byConjugate))}`,
    T`\lambda^2\,${rqr} &= ${pureTex(scale3(vectorPart(p.rqrConjugate), l2))}`,
    T`|${byConj}| &= |\lambda\mathbf{r}|^2\,|\mathbf{q}| = ${num(conjLength)}`,
  ];
  const notes = [
    neg
      ? 'λ scales the figure’s −r (Use −r is on), in this panel only: λ = −1 gives back r. The figure and the other panels keep the unit −r.'
      : 'λ scales the figure’s r in this panel only: the figure and the other panels keep the unit r.',
    Math.abs(Math.sqrt(lr2) - 1) < 1e-12
      ? `|λr| = 1: r⁻¹ = r*, so both sandwiches are the rotation. These λ = ±1 give the paper’s two quaternions, r and −r.`
      : `|λr| = ${formatPlain(Math.sqrt(lr2))}: with r⁻¹ the λ and 1/λ cancel and q turns as r q r* turns it; with r* the λ stays twice, and q is stretched from length ${formatPlain(qLength)} to ${formatPlain(conjLength)} (|λr|² = ${formatPlain(lr2)} times), so it is no rotation.`,
    'Erratum P7: “only q and −q represent a rotation” is true of unit quaternions, with q v q*; with q v q⁻¹ any λq, λ ≠ 0, gives the same rotation.',
  ];
  if (!unit)
    notes.push(
      `u is not pure, so |r|² = ${formatPlain(r2, 4)} ≠ 1 and r⁻¹ ≠ r*: the r⁻¹ sandwich still forgives any λ, but r q r* is stretched by |r|² too.`,
    );
  return {
    id: 'p7-scale',
    label: '§3.3.4 λq',
    title: 'λr with r⁻¹, and with r*',
    symbolic,
    substituted: T`\begin{aligned} ${rows.join(T` \\ `)} \end{aligned}`,
    check: checkResidual(residual, size),
    notes,
  };
}

/** Every panel, in the paper's order. */
export const panels = (s: ProofState): EquationView[] => [
  polarView(s),
  polarAnyView(s),
  theoremView(s),
  case1View(s),
  case2View(s),
  case3View(s),
  scaledView(s),
];
