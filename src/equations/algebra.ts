/**
 * §2 and §2.1, algebra: Def 2.0.1, Eq 1, Table 1 and Thm 2.1.1.
 */
import { add, identity, inverse, multiply, norm, quat, scale, sub } from '../math';
import type { Quat } from '../math';
import { checkResidual, notApplicable, quatDistance, quatScale, worst } from './check';
import {
  CORRECT_TABLE_1,
  PRINTED_TABLE_1,
  printedDef201,
  unitQuat,
  type Imaginary,
  type Unit,
} from './forms';
import { num, quatParen, quatTex } from './format';
import type { Check, EquationForm, EquationView } from './types';

const I = quat(0, 1, 0, 0);
const J = quat(0, 0, 1, 0);
const K = quat(0, 0, 0, 1);

/** The Cartesian form rebuilt from four coefficients, with the math module's `add` and `scale`. */
function fromCoefficients(a: number, b: number, c: number, d: number): Quat {
  return add(add(add(scale(identity, a), scale(I, b)), scale(J, c)), scale(K, d));
}

/**
 * Def 2.0.1: `q = a + b i + c j + d k`. The check rebuilds q from its four coefficients with the
 * paper's form; the printed form (E1, `… + c k`) misses by |d − c|.
 */
export function def201(q: Quat): EquationView {
  const coeffs = `(a, b, c, d) = (${num(q.w)}, ${num(q.x)}, ${num(q.y)}, ${num(q.z)})`;
  const correct = fromCoefficients(q.w, q.x, q.y, q.z);
  const printed = printedDef201(q.w, q.x, q.y, q.z);
  const scaleQ = quatScale(q);
  return {
    id: 'def201',
    label: 'Def 2.0.1',
    title: 'Quaternion',
    symbolic: String.raw`\mathbf{q} = a + b\mathbf{i} + c\mathbf{j} + d\mathbf{k}, \qquad a, b, c, d \in \mathbb{R}`,
    substituted: String.raw`${coeffs}: \quad a + b\mathbf{i} + c\mathbf{j} + d\mathbf{k} = ${quatTex(correct)}`,
    check: checkResidual(quatDistance(correct, q), scaleQ),
    erratum: {
      id: 'E1',
      printedNote: String.raw`a + b\mathbf{i} + c\mathbf{j} + c\mathbf{k}`,
      printed: {
        symbolic: String.raw`\mathbf{q} = a + b\mathbf{i} + c\mathbf{j} + c\mathbf{k}`,
        substituted: String.raw`${coeffs}: \quad a + b\mathbf{i} + c\mathbf{j} + c\mathbf{k} = ${quatTex(printed)}`,
        check: checkResidual(quatDistance(printed, q), scaleQ),
      },
    },
  };
}

/** The imaginary units i, j, k as quaternions, for Eq 1 and Table 1. */
export interface Units {
  readonly i: Quat;
  readonly j: Quat;
  readonly k: Quat;
}

export const STANDARD_UNITS: Units = Object.freeze({ i: I, j: J, k: K });

/**
 * Eq 1: `i² = j² = k² = ijk = −1`. The substituted form multiplies the units with the math module;
 * the check is the largest distance from −1. Passing a left-handed set (i, k, j) makes it fail
 * (`ikj = +1`).
 */
export function eq1(units: Units = STANDARD_UNITS): EquationView {
  const minusOne = quat(-1, 0, 0, 0);
  const ii = multiply(units.i, units.i);
  const jj = multiply(units.j, units.j);
  const kk = multiply(units.k, units.k);
  const ijk = multiply(multiply(units.i, units.j), units.k);
  const residual = Math.max(...[ii, jj, kk, ijk].map((p) => quatDistance(p, minusOne)));
  return {
    id: 'eq1',
    label: 'Eq 1',
    title: "Hamilton's rule",
    symbolic: String.raw`\mathbf{i}^2 = \mathbf{j}^2 = \mathbf{k}^2 = \mathbf{i}\mathbf{j}\mathbf{k} = -1`,
    substituted: String.raw`\begin{aligned} \mathbf{i}^2 &= ${quatTex(ii)} \\ \mathbf{j}^2 &= ${quatTex(jj)} \\ \mathbf{k}^2 &= ${quatTex(kk)} \\ \mathbf{i}\mathbf{j}\mathbf{k} &= ${quatTex(ijk)} \end{aligned}`,
    check: checkResidual(residual),
  };
}

const IMAGINARY: readonly Imaginary[] = ['i', 'j', 'k'];

function unitTex(u: Unit): string {
  if (u === '1' || u === '-1') return u;
  return u.startsWith('-') ? String.raw`-\mathbf{${u.slice(1)}}` : String.raw`\mathbf{${u}}`;
}

function tableTex(
  table: Readonly<Record<Imaginary, Readonly<Record<Imaginary, Unit>>>>,
  cell?: { row: Imaginary; col: Imaginary },
): string {
  const head = String.raw`\times & \mathbf{i} & \mathbf{j} & \mathbf{k}`;
  const rows = IMAGINARY.map((r) => {
    const cells = IMAGINARY.map((c) => {
      const t = unitTex(table[r][c]);
      return cell && cell.row === r && cell.col === c ? String.raw`\boxed{${t}}` : t;
    });
    return [String.raw`\mathbf{${r}}`, ...cells].join(' & ');
  });
  return String.raw`\begin{array}{c|ccc} ${head} \\ \hline ${rows.join(' \\\\ ')} \end{array}`;
}

/** Largest distance between a table's entries and the math module's products. */
function tableResidual(
  table: Readonly<Record<Imaginary, Readonly<Record<Imaginary, Unit>>>>,
): number {
  let worstResidual = 0;
  for (const r of IMAGINARY) {
    for (const c of IMAGINARY) {
      const product = multiply(STANDARD_UNITS[r], STANDARD_UNITS[c]);
      worstResidual = Math.max(worstResidual, quatDistance(unitQuat(table[r][c]), product));
    }
  }
  return worstResidual;
}

/**
 * Table 1 (row × column). The check compares all nine entries with the math module's Hamilton
 * product; the printed table (E2, row k) fails by 2. `cell` picks the entry whose product the
 * substituted form spells out.
 */
export function table1(
  cell: { row: Imaginary; col: Imaginary } = { row: 'k', col: 'i' },
): EquationView {
  const a = STANDARD_UNITS[cell.row];
  const b = STANDARD_UNITS[cell.col];
  const product = multiply(a, b);
  const spelled = (table: typeof CORRECT_TABLE_1) =>
    String.raw`${tableTex(table, cell)} \qquad \mathbf{${cell.row}}\,\mathbf{${cell.col}} = ${quatParen(a)}${quatParen(b)} = ${quatTex(product)}, \ \text{table: } ${unitTex(table[cell.row][cell.col])}`;
  return {
    id: 'table1',
    label: 'Table 1',
    title: 'Quaternion characteristics (row × column)',
    symbolic: tableTex(CORRECT_TABLE_1),
    substituted: spelled(CORRECT_TABLE_1),
    check: checkResidual(tableResidual(CORRECT_TABLE_1)),
    notes: ['Read a cell as (row)·(column): the row k, column i entry is k·i.'],
    erratum: {
      id: 'E2',
      printedNote: String.raw`\mathbf{k}\mathbf{i} = -\mathbf{j},\ \mathbf{k}\mathbf{j} = \mathbf{i}`,
      printed: {
        symbolic: tableTex(PRINTED_TABLE_1),
        substituted: spelled(PRINTED_TABLE_1),
        check: checkResidual(tableResidual(PRINTED_TABLE_1)),
      },
    },
  };
}

/** A product of two quaternions; the math module's Hamilton product unless a test injects another. */
export type Product = (p: Quat, q: Quat) => Quat;

/**
 * Thm 2.1.1, properties of quaternion multiplication, for the scene's q, r, s:
 * associativity, distributivity, inverses (q ≠ 0) and cancellation (q ≠ 0). The check is the worst
 * of the four residuals. Cancellation is checked through the identity `r − s = q⁻¹(qr − qs)`, which
 * is what makes "qr = qs ⇒ r = s" true for q ≠ 0.
 *
 * The printed theorem (E3) states cancellation without `q ≠ 0`; with q = 0 and r ≠ s it fails by
 * |r − s|. `mul` lets a test supply another product (e.g. the printed Table 1's, which is not
 * associative) to see the check fail.
 */
export function thm211(q: Quat, r: Quat, s: Quat, mul: Product = multiply): EquationView {
  const rs = mul(r, s);
  const qr = mul(q, r);
  const qs = mul(q, s);
  const qRs = mul(q, rs);
  const qrS = mul(qr, s);
  const qRplusS = mul(q, add(r, s));
  const qrPlusQs = add(qr, qs);
  const scaleAll = Math.max(1, quatScale(qRs, qrS, qRplusS, qrPlusQs, q, r, s));
  const assoc = checkResidual(quatDistance(qRs, qrS), scaleAll);
  const distrib = checkResidual(quatDistance(qRplusS, qrPlusQs), scaleAll);
  const qIsZero = norm(q) === 0;

  let inv: Check;
  let cancel: Check;
  let inverseLine: string;
  let cancelLine: string;
  if (qIsZero) {
    inv = notApplicable('q = 0, so parts 3 and 4 do not apply');
    cancel = inv;
    inverseLine = String.raw`\mathbf{q} = 0: &\ \text{no inverse (part 3 needs } \mathbf{q} \neq 0\text{)}`;
    cancelLine = String.raw`\mathbf{q}\mathbf{r} - \mathbf{q}\mathbf{s} &= ${quatTex(sub(qr, qs))}, \quad \mathbf{r} - \mathbf{s} = ${quatTex(sub(r, s))}`;
  } else {
    const qInv = inverse(q);
    const qqInv = mul(q, qInv);
    inv = checkResidual(quatDistance(qqInv, identity));
    const recovered = mul(qInv, sub(qr, qs));
    const rMinusS = sub(r, s);
    cancel = checkResidual(quatDistance(recovered, rMinusS), scaleAll);
    inverseLine = String.raw`\mathbf{q}\,\mathbf{q}^{-1} &= ${quatTex(qqInv)}`;
    cancelLine = String.raw`\mathbf{q}^{-1}(\mathbf{q}\mathbf{r} - \mathbf{q}\mathbf{s}) &= ${quatTex(recovered)}, \quad \mathbf{r} - \mathbf{s} = ${quatTex(rMinusS)}`;
  }
  const applicable = qIsZero ? [assoc, distrib] : [assoc, distrib, inv, cancel];
  const lines = (cancelText: string) =>
    String.raw`\begin{aligned} \mathbf{q}(\mathbf{r}\mathbf{s}) &= ${quatTex(qRs)} \\ (\mathbf{q}\mathbf{r})\mathbf{s} &= ${quatTex(qrS)} \\ \mathbf{q}(\mathbf{r} + \mathbf{s}) &= ${quatTex(qRplusS)} \\ \mathbf{q}\mathbf{r} + \mathbf{q}\mathbf{s} &= ${quatTex(qrPlusQs)} \\ ${inverseLine} \\ ${cancelText} \end{aligned}`;

  // The printed cancellation, "qr = qs ⇒ r = s", checked as an implication on these numbers.
  const premise = checkResidual(quatDistance(qr, qs), scaleAll).status === 'holds';
  const gap = quatDistance(r, s);
  const printedCancel = checkResidual(premise ? gap : 0, scaleAll);
  const printedCancelLine = String.raw`\mathbf{q}\mathbf{r} - \mathbf{q}\mathbf{s} &= ${quatTex(sub(qr, qs))}, \quad \mathbf{r} - \mathbf{s} = ${quatTex(sub(r, s))}`;

  const symbolic = (cancellation: string) =>
    String.raw`\begin{aligned} &\text{1. Associativity:} && \mathbf{q}(\mathbf{r}\mathbf{s}) = (\mathbf{q}\mathbf{r})\mathbf{s} \\ &\text{2. Distributivity:} && \mathbf{q}(\mathbf{r} + \mathbf{s}) = \mathbf{q}\mathbf{r} + \mathbf{q}\mathbf{s} \\ &\text{3. Inverses:} && \forall\, \mathbf{q} \neq 0\ \exists\, \mathbf{r}:\ \mathbf{q}\mathbf{r} = 1 \\ &\text{4. Cancellation:} && ${cancellation} \end{aligned}`;

  const printed: EquationForm = {
    symbolic: symbolic(
      String.raw`\mathbf{q}\mathbf{r} = \mathbf{q}\mathbf{s} \Rightarrow \mathbf{r} = \mathbf{s}`,
    ),
    substituted: lines(printedCancelLine),
    check: worst(assoc, distrib, printedCancel),
  };
  return {
    id: 'thm211',
    label: 'Thm 2.1.1',
    title: 'Properties of quaternion multiplication',
    symbolic: symbolic(
      String.raw`\mathbf{q} \neq 0 \text{ and } \mathbf{q}\mathbf{r} = \mathbf{q}\mathbf{s} \Rightarrow \mathbf{r} = \mathbf{s}`,
    ),
    substituted: lines(cancelLine),
    check: worst(...applicable),
    ...(qIsZero
      ? { notes: ['q = 0: parts 3 and 4 need q ≠ 0, so only parts 1 and 2 are checked.'] }
      : {}),
    erratum: {
      id: 'E3',
      printedNote: String.raw`\mathbf{q}\mathbf{r} = \mathbf{q}\mathbf{s} \Rightarrow \mathbf{r} = \mathbf{s}\ \text{(without } \mathbf{q} \neq 0\text{)}`,
      printed,
    },
  };
}
