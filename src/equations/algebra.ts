/**
 * §2 and §2.1, algebra: Def 2.0.1, Eq 1, Table 1 and Thm 2.1.1.
 */
import { add, conjugate, identity, inverse, multiply, norm, quat, scale, sub } from '../math';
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
import { num, quatTex } from './format';
import type { Check, EquationForm, EquationView } from './types';

const I = quat(0, 1, 0, 0);
const J = quat(0, 0, 1, 0);
const K = quat(0, 0, 0, 1);

/** The Cartesian form rebuilt from four coefficients, with the math module's `add` and `scale`. */
function fromCoefficients(a: number, b: number, c: number, d: number): Quat {
  return add(add(add(scale(identity, a), scale(I, b)), scale(J, c)), scale(K, d));
}

/**
 * Def 2.0.1: `q = a + b i + c j + d k`. The check reads each coefficient back from q with a
 * product (b = S(q i*), the part of q along i), not by copying q's fields, rebuilds q with the
 * paper's form and compares; the printed form (E1, `… + c k`) misses by |d − c|.
 */
export function def201(q: Quat): EquationView {
  const coeffs = `(a, b, c, d) = (${num(q.w)}, ${num(q.x)}, ${num(q.y)}, ${num(q.z)})`;
  const along = (unit: Quat): number => multiply(q, conjugate(unit)).w;
  const [a, b, c, d] = [along(identity), along(I), along(J), along(K)];
  const correct = fromCoefficients(a, b, c, d);
  const printed = printedDef201(a, b, c, d);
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

/** An explanation the lesson adds under the worked product: TeX lines, each with its check. */
export interface TableExplanation {
  readonly tex: string;
  readonly check: Check;
}

/**
 * Table 1 (row × column). The check compares all nine entries with the math module's Hamilton
 * product; the printed table (E2, row k) fails by 2. `cell` picks the entry whose product the
 * substituted form spells out, under the table so that it fits the panel; `explain` adds how that
 * product follows from Eq 1, and its check joins the panel's.
 */
export function table1(
  cell: { row: Imaginary; col: Imaginary } = { row: 'k', col: 'i' },
  explain?: TableExplanation,
): EquationView {
  // The math module's product of the two units, beside the table's entry for them.
  const product = multiply(STANDARD_UNITS[cell.row], STANDARD_UNITS[cell.col]);
  const spelled = (table: typeof CORRECT_TABLE_1) =>
    String.raw`\begin{gathered} ${tableTex(table, cell)} \\[4pt] \mathbf{${cell.row}}\,\mathbf{${cell.col}} = ${quatTex(product)}, \ \text{table: } ${unitTex(table[cell.row][cell.col])}${explain ? String.raw` \\[4pt] ${explain.tex}` : ''} \end{gathered}`;
  const withExplanation = (check: Check): Check => (explain ? worst(check, explain.check) : check);
  const entry = (table: typeof CORRECT_TABLE_1): string =>
    table[cell.row][cell.col].replace('-', '\u2212');
  const note = `Read a cell as (row)·(column): row ${cell.row}, column ${cell.col} is ${cell.row}·${cell.col} = ${entry(CORRECT_TABLE_1)}.`;
  return {
    id: 'table1',
    label: 'Table 1',
    title: 'Quaternion characteristics (row × column)',
    symbolic: tableTex(CORRECT_TABLE_1),
    substituted: spelled(CORRECT_TABLE_1),
    check: withExplanation(checkResidual(tableResidual(CORRECT_TABLE_1))),
    notes: [note],
    erratum: {
      id: 'E2',
      printedNote: String.raw`\mathbf{k}\mathbf{i} = -\mathbf{j},\ \mathbf{k}\mathbf{j} = \mathbf{i}`,
      printed: {
        symbolic: tableTex(PRINTED_TABLE_1),
        substituted: spelled(PRINTED_TABLE_1),
        check: withExplanation(checkResidual(tableResidual(PRINTED_TABLE_1))),
      },
    },
  };
}

/**
 * Thm 2.1.2, corrected (E5): span{1, i, j} is not closed under multiplication. The panel tries to
 * write ij as a + bi + cj: the least-squares coefficients (each the part of ij along 1, i, j,
 * read with a product as in Def 2.0.1) leave ij − (a + bi + cj), whose size is checked against
 * the part of ij along k, read on its own; it is 1, so no real a, b, c will do. The printed
 * theorem says the quaternions themselves are not closed: with k in the basis the leftover is 0,
 * and the printed claim falls short by the whole leftover of the corrected one.
 */
export function thm212(): EquationView {
  const ij = multiply(I, J);
  const along = (unit: Quat): number => multiply(ij, conjugate(unit)).w;
  const [a, b, c] = [along(identity), along(I), along(J)];
  const best = fromCoefficients(a, b, c, 0);
  const leftover = norm(sub(ij, best));
  const kPart = Math.abs(along(K));
  const full = fromCoefficients(a, b, c, along(K));
  const leftoverAll = norm(sub(ij, full));
  const coefficients = String.raw`(a, b, c) = (${num(a)}, ${num(b)}, ${num(c)})`;
  return {
    id: 'thm212',
    label: 'Thm 2.1.2',
    title: 'span{1, i, j} is not closed under multiplication',
    symbolic: String.raw`\mathbf{i}, \mathbf{j} \in \operatorname{span}\{1, \mathbf{i}, \mathbf{j}\} \text{ but } \mathbf{i}\mathbf{j} \notin \operatorname{span}\{1, \mathbf{i}, \mathbf{j}\}`,
    substituted: String.raw`\begin{aligned} \mathbf{i}\mathbf{j} &= ${quatTex(ij)} \\ \text{best } a + b\mathbf{i} + c\mathbf{j} &: ${coefficients} \\ |\mathbf{i}\mathbf{j} - (a + b\mathbf{i} + c\mathbf{j})| &= ${num(leftover)} = |S(\mathbf{i}\mathbf{j}\,\mathbf{k}^*)| \end{aligned}`,
    check: checkResidual(Math.abs(leftover - kPart)),
    notes: [
      `The closest a + bi + cj (least squares) still misses ij by ${num(leftover)}, the k part: no real a, b, c will do, so 1, i, j are not closed and k is needed.`,
    ],
    erratum: {
      id: 'E5',
      printedNote: String.raw`\text{the quaternions are not closed under multiplication}`,
      printed: {
        symbolic: String.raw`\text{the quaternions are not closed under multiplication}`,
        substituted: String.raw`\begin{aligned} \mathbf{i}\mathbf{j} &= ${quatTex(ij)} \\ |\mathbf{i}\mathbf{j} - (a + b\mathbf{i} + c\mathbf{j} + d\mathbf{k})| &= ${num(leftoverAll)} \ \text{at } d = ${num(along(K))} \end{aligned}`,
        // With k in the basis nothing is left over: "not closed" falls short by all of it.
        check: checkResidual(leftover - leftoverAll),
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
