/**
 * The algebra lesson's panels in the paper's order (§2 and §2.1): Def 2.0.1 (E1), addition, Eq 1,
 * Table 1 (E2), the product qr beside rq (non-commutative, E4), Thm 2.1.1 (E3), and the conjugate,
 * absolute value and inverse.
 */
import {
  checkResidual,
  def201,
  eq1,
  notApplicable,
  num,
  pureTex,
  quatDistance,
  quatParen,
  quatTex,
  table1,
  thm211,
  thm212,
  worst,
  type EquationView,
} from '../../equations';
import {
  add,
  conjugate,
  cross,
  identity,
  inverse,
  multiply,
  norm,
  quat,
  scale,
  vectorPart,
} from '../../math';
import type { Quat } from '../../math';
import { cellDerivation, lineCheck, whyTex, wordTex } from './derive';
import { cellParts, commutator, type AlgebraState } from './state';

const T = String.raw;

function quatScale(...qs: readonly Quat[]): number {
  return Math.max(
    0,
    ...qs.flatMap((q) => [Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z)]),
  );
}

/**
 * §2.1: adding quaternions adds the coefficients of 1, i, j and k separately. The check does not
 * add them again: it tests the sum against |q + r|² = |q|² + |r|² + 2 S(q r*), whose right side
 * comes from the absolute values and a product, so a wrong sum (one that dropped or doubled a
 * coefficient) fails. `plus` lets a test supply such a wrong sum.
 */
export function additionView(
  s: AlgebraState,
  plus: (q: Quat, r: Quat) => Quat = add,
): EquationView {
  const { q, r } = s;
  const sum = plus(q, r);
  // |q + r| rather than its square: a square reaches 100 and prints without its decimal point,
  // which would change the equation's shape (and render it afresh) on every step of a drag.
  const lhs = norm(sum);
  const rhs = Math.sqrt(Math.max(0, norm(q) ** 2 + norm(r) ** 2 + 2 * multiply(q, conjugate(r)).w));
  return {
    id: 'addition',
    label: '§2.1',
    title: 'Addition, coefficient by coefficient',
    symbolic: T`(a_1 + b_1\mathbf{i} + c_1\mathbf{j} + d_1\mathbf{k}) + (a_2 + b_2\mathbf{i} + c_2\mathbf{j} + d_2\mathbf{k}) = (a_1 + a_2) + (b_1 + b_2)\mathbf{i} + (c_1 + c_2)\mathbf{j} + (d_1 + d_2)\mathbf{k}`,
    substituted: T`\begin{aligned} \mathbf{q} + \mathbf{r} &= ${quatParen(q)} + ${quatParen(r)} \\ &= ${quatTex(sum)} \\ |\mathbf{q} + \mathbf{r}| &= ${num(lhs)} = \bigl(|\mathbf{q}|^2 + |\mathbf{r}|^2 + 2\,S(\mathbf{q}\mathbf{r}^*)\bigr)^{1/2} \end{aligned}`,
    check: checkResidual(Math.abs(lhs - rhs), Math.max(1, rhs, lhs)),
    notes: [
      'The check adds nothing twice: |q + r|² must equal |q|² + |r|² + 2 S(q r*), which uses the absolute values and a product instead.',
    ],
  };
}

/** qr beside rq: they differ by 2 (V q × V r), and agree exactly when the vector parts are parallel. */
export function commuteView(s: AlgebraState): EquationView {
  const { q, r } = s;
  const qr = multiply(q, r);
  const rq = multiply(r, q);
  const { difference, commute } = commutator(q, r);
  const c = cross(vectorPart(q), vectorPart(r));
  const twice = quat(0, 2 * c.x, 2 * c.y, 2 * c.z);
  return {
    id: 'commute',
    label: '§2.1',
    title: commute ? 'qr = rq: this pair commutes' : 'qr ≠ rq: this pair does not commute',
    symbolic: T`\mathbf{q}\mathbf{r} - \mathbf{r}\mathbf{q} = 2\,(V\mathbf{q} \times V\mathbf{r})`,
    substituted: T`\begin{aligned} \mathbf{q}\mathbf{r} &= ${quatTex(qr)} \\ \mathbf{r}\mathbf{q} &= ${quatTex(rq)} \\ \mathbf{q}\mathbf{r} - \mathbf{r}\mathbf{q} &= ${quatTex(difference)} \\ 2\,(V\mathbf{q} \times V\mathbf{r}) &= ${pureTex(twice)} \end{aligned}`,
    check: checkResidual(quatDistance(difference, twice), quatScale(qr, rq)),
    notes: [
      'Quaternion multiplication is not commutative: ij = k but ji = −k. That does not mean no pair commutes.',
      commute
        ? 'These two commute: their vector parts are parallel (or one is zero), so V q × V r = 0.'
        : 'These two do not commute: their vector parts are not parallel. Make them parallel (or set one to a real number) and qr = rq.',
    ],
  };
}

/** Table 1 for the picked entry, with how it follows from Eq 1, and E2 (row k) one switch away. */
export function tableView(s: AlgebraState): EquationView {
  const relations = cellDerivation(s.cell);
  const lines = relations.map((r) => T`${wordTex(r.lhs)} &= ${wordTex(r.rhs)} && ${whyTex(r)}`);
  return table1(cellParts(s.cell), {
    tex: T`\begin{aligned} ${lines.join(' \\\\ ')} \end{aligned}`,
    check: worst(...relations.map((r) => lineCheck(r.lhs, r.rhs))),
  });
}

/** The conjugate q* = Sq − Vq, |q|, |qr| = |q||r| and the inverse q* over |q|²; q = 0 has none. */
export function conjugateView(s: AlgebraState): EquationView {
  const { q, r } = s;
  const qc = conjugate(q);
  const nq = norm(q);
  const nr = norm(r);
  const nqr = norm(multiply(q, r));
  const byHand = quat(q.w, -q.x, -q.y, -q.z);
  const qqc = multiply(q, qc);
  const normCheck = checkResidual(Math.abs(nqr - nq * nr), Math.max(1, nq * nr));
  const conjCheck = checkResidual(quatDistance(qc, byHand), quatScale(q));
  const squared = checkResidual(
    Math.abs(qqc.w - nq * nq) + Math.hypot(qqc.x, qqc.y, qqc.z),
    Math.max(1, nq * nq),
  );
  const symbolic = T`\begin{aligned} \mathbf{q}^* &= S\mathbf{q} - V\mathbf{q} = a - b\mathbf{i} - c\mathbf{j} - d\mathbf{k}, \qquad |\mathbf{q}| = \sqrt{a^2 + b^2 + c^2 + d^2} \\ \mathbf{q}\mathbf{q}^* &= |\mathbf{q}|^2, \qquad |\mathbf{q}\mathbf{r}| = |\mathbf{q}||\mathbf{r}|, \qquad \mathbf{q}^{-1} = \mathbf{q}^* / |\mathbf{q}|^2 \ (\mathbf{q} \neq 0) \end{aligned}`;
  const common = T`\mathbf{q}^* &= ${quatTex(qc)} \\ |\mathbf{q}| &= ${num(nq)}, \quad \mathbf{q}\mathbf{q}^* = ${quatTex(qqc, undefined, nq * nq)} \\ |\mathbf{q}\mathbf{r}| &= ${num(nqr)}, \quad |\mathbf{q}||\mathbf{r}| = ${num(nq)} \cdot ${num(nr)} = ${num(nq * nr)}`;
  if (nq === 0) {
    return {
      id: 'conjugate',
      label: '§2.1',
      title: 'Conjugate, absolute value and inverse',
      symbolic,
      substituted: T`\begin{aligned} ${common} \\ \mathbf{q}^{-1} &: \text{none, because } \mathbf{q} = 0 \end{aligned}`,
      check: worst(conjCheck, normCheck, squared, notApplicable('q = 0 has no inverse')),
      notes: [
        'q = 0 has no inverse: q⁻¹ = q*/|q|² would divide by |q|² = 0. Give q any non-zero coefficient.',
      ],
    };
  }
  const qInv = inverse(q);
  const byFormula = scale(qc, 1 / (nq * nq));
  const one = multiply(q, qInv);
  const invCheck = checkResidual(
    Math.max(quatDistance(one, identity), quatDistance(qInv, byFormula) * nq),
    1,
  );
  return {
    id: 'conjugate',
    label: '§2.1',
    title: 'Conjugate, absolute value and inverse',
    symbolic,
    substituted: T`\begin{aligned} ${common} \\ \mathbf{q}^{-1} &= ${quatTex(qInv)}, \quad \mathbf{q}\,\mathbf{q}^{-1} = ${quatTex(one)} \end{aligned}`,
    check: worst(conjCheck, normCheck, squared, invCheck),
  };
}

/** Def 2.0.1 on q (E1 corrected). */
export const defView = (s: AlgebraState): EquationView => def201(s.q);
/** Eq 1, Hamilton's rule, from the math module's products of the units. */
export const eq1View = (): EquationView => eq1();
/** Thm 2.1.1 on q, r, s (E3: cancellation needs q ≠ 0). */
export const propertiesView = (s: AlgebraState): EquationView => thm211(s.q, s.r, s.s);

/** `ij` worked out from Eq 1 alone, as the paper does: ij = −ij(−1) = −ijk² = −(ijk)k = k. */
export function ijSteps(): { ij: Quat; ijk: Quat; kk: Quat } {
  const i = quat(0, 1, 0, 0);
  const j = quat(0, 0, 1, 0);
  const k = quat(0, 0, 0, 1);
  const ij = multiply(i, j);
  return { ij, ijk: multiply(ij, k), kk: multiply(k, k) };
}

/** Every panel, in the paper's order. */
export const panels = (s: AlgebraState): EquationView[] => [
  defView(s),
  additionView(s),
  eq1View(),
  tableView(s),
  commuteView(s),
  propertiesView(s),
  conjugateView(s),
  thm212(),
];
