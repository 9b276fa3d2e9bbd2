/**
 * §2.2, dot and cross product as parts of the quaternion product: Eq 2, Eq 3 and Eq 4.
 * Inputs are the scene's two quaternions q and r; a `Vec3` is taken as the pure quaternion.
 */
import { cross, dot3, multiply, pure, quat, vectorPart } from '../math';
import type { Quat, Vec3 } from '../math';
import { checkResidual, quatDistance, quatScale, vecDistance, vecScale } from './check';
import { correctEq3, eq3Brackets, printedEq3 } from './forms';
import { factor, num, pureTex, quatTex } from './format';
import type { EquationView } from './types';

/** A quaternion, or a vector standing for the pure quaternion `xi + yj + zk`. */
export type QuatLike = Quat | Vec3;

export function asQuat(v: QuatLike): Quat {
  return 'w' in v ? v : pure(v);
}

const PURE_NOTE =
  'Holds for pure quaternions only (a = 0); the general product is (a₁a₂ − v₁·v₂, a₁v₂ + a₂v₁ + v₁ × v₂).';

/**
 * The note for a pair with a scalar part: the equations are stated for pure quaternions, but a
 * check can still hold (Eq 2 does while a₁a₂ = 0), so the note follows the check, not the inputs.
 */
function scalarNote(eq: string, holds: boolean, gained: string): string {
  return holds
    ? `q or r has a scalar part here, yet ${eq} still holds: what the product gains, ${gained}, is 0 here.`
    : `q or r has a scalar part here, so ${eq}, stated for pure quaternions, fails: the product gains ${gained}.`;
}

function isPure(q: Quat): boolean {
  return q.w === 0;
}

/** `x_1 x_2 + y_1 y_2 + z_1 z_2` with numbers. */
function dotProducts(a: Vec3, b: Vec3): string {
  const pairs: [number, number][] = [
    [a.x, b.x],
    [a.y, b.y],
    [a.z, b.z],
  ];
  return pairs
    .map(([u, v], i) => (i === 0 ? '' : ' + ') + `${factor(u)} \\cdot ${factor(v)}`)
    .join('');
}

/**
 * Eq 2: `−S(qr) = x1 x2 + y1 y2 + z1 z2`. The left side is the math module's product, the right side
 * the paper's sum. It holds for pure quaternions; with a scalar part it fails (the note says so).
 */
export function eq2(qIn: QuatLike, rIn: QuatLike): EquationView {
  const q = asQuat(qIn);
  const r = asQuat(rIn);
  const qr = multiply(q, r);
  const lhs = -qr.w;
  const a = vectorPart(q);
  const b = vectorPart(r);
  const rhs = a.x * b.x + a.y * b.y + a.z * b.z;
  const pureBoth = isPure(q) && isPure(r);
  const check = checkResidual(Math.abs(lhs - rhs), Math.max(Math.abs(lhs), Math.abs(rhs)));
  return {
    id: 'eq2',
    label: 'Eq 2',
    title: 'Dot product from the quaternion product',
    symbolic: String.raw`-S(\mathbf{q}\mathbf{r}) = x_1 x_2 + y_1 y_2 + z_1 z_2`,
    substituted: String.raw`\begin{aligned} \mathbf{q}\mathbf{r} &= ${quatTex(qr)} \\ -S(\mathbf{q}\mathbf{r}) &= ${num(lhs)} \\ x_1 x_2 + y_1 y_2 + z_1 z_2 &= ${dotProducts(a, b)} = ${num(rhs)} \end{aligned}`,
    check,
    notes: pureBoth
      ? [PURE_NOTE]
      : [PURE_NOTE, scalarNote('Eq 2', check.status === 'holds', 'a₁a₂ in its scalar part')],
  };
}

/** `(y_1 z_2 - y_2 z_1)` with numbers, as one bracket. */
function bracket(p: number, q: number, r: number, s: number): string {
  return `(${factor(p)} \\cdot ${factor(q)} - ${factor(r)} \\cdot ${factor(s)})`;
}

/** One bracket of Eq 3 worked out: `y_1 z_2 - y_2 z_1 &= a \\cdot b - c \\cdot d = v`. */
function bracketLine(name: string, p: number, q: number, r: number, t: number): string {
  return `${name} &= ${bracket(p, q, r, t).slice(1, -1)} = ${num(p * q - r * t)}`;
}

/**
 * Eq 3, corrected (E6): `V(qr) = (y1 z2 − y2 z1) i − (x1 z2 − x2 z1) j + (x1 y2 − x2 y1) k`.
 * The left side is the vector part of the math module's product, the right side the paper's
 * formula. The printed form has `− (x1 y2 − x2 y1) k` and fails by 2|x1 y2 − x2 y1|.
 */
export function eq3(qIn: QuatLike, rIn: QuatLike): EquationView {
  const q = asQuat(qIn);
  const r = asQuat(rIn);
  const a = vectorPart(q);
  const b = vectorPart(r);
  const lhs = vectorPart(multiply(q, r));
  const right = correctEq3(a, b);
  const wrong = printedEq3(a, b);
  const scale = vecScale(lhs, right, wrong);
  const symbolic = (kSign: '+' | '-') =>
    String.raw`V(\mathbf{q}\mathbf{r}) = (y_1 z_2 - y_2 z_1)\mathbf{i} - (x_1 z_2 - x_2 z_1)\mathbf{j} ${kSign} (x_1 y_2 - x_2 y_1)\mathbf{k}`;
  const [bi, bj, bk] = eq3Brackets(a, b);
  // One line per bracket keeps the panel narrow, and the last line shows the sign of k.
  const lines = (kSign: '+' | '-', value: Vec3) =>
    [
      String.raw`\begin{aligned} V(\mathbf{q}\mathbf{r}) &= ${pureTex(lhs)}`,
      bracketLine('y_1 z_2 - y_2 z_1', a.y, b.z, b.y, a.z),
      bracketLine('x_1 z_2 - x_2 z_1', a.x, b.z, b.x, a.z),
      bracketLine('x_1 y_2 - x_2 y_1', a.x, b.y, b.x, a.y),
      String.raw`\text{Eq 3 gives} &= (${num(bi)})\mathbf{i} - (${num(bj)})\mathbf{j} ${kSign} (${num(bk)})\mathbf{k} = ${pureTex(value)} \end{aligned}`,
    ].join(' \\\\ ');
  const check = checkResidual(vecDistance(lhs, right), scale);
  const notes =
    isPure(q) && isPure(r)
      ? [PURE_NOTE]
      : [PURE_NOTE, scalarNote('Eq 3', check.status === 'holds', 'a₁v₂ + a₂v₁ in its vector part')];
  return {
    id: 'eq3',
    label: 'Eq 3',
    title: 'Cross product from the quaternion product',
    symbolic: symbolic('+'),
    substituted: lines('+', right),
    check,
    notes,
    erratum: {
      id: 'E6',
      printedNote: String.raw`\ldots - (x_1 y_2 - x_2 y_1)\mathbf{k}`,
      printed: {
        symbolic: symbolic('-'),
        substituted: lines('-', wrong),
        check: checkResidual(vecDistance(lhs, wrong), scale),
      },
    },
  };
}

/**
 * Eq 4: `qr = −(q·r) + (q × r)`, with the dot and cross product of the vector parts from the math
 * module and the left side its quaternion product. Pure quaternions only: with scalar parts the
 * check fails, and the note gives the general product.
 */
export function eq4(qIn: QuatLike, rIn: QuatLike): EquationView {
  const q = asQuat(qIn);
  const r = asQuat(rIn);
  const a = vectorPart(q);
  const b = vectorPart(r);
  const qr = multiply(q, r);
  const d = dot3(a, b);
  const c = cross(a, b);
  const rhs = quat(-d, c.x, c.y, c.z);
  const pureBoth = isPure(q) && isPure(r);
  const check = checkResidual(quatDistance(qr, rhs), quatScale(qr, rhs));
  return {
    id: 'eq4',
    label: 'Eq 4',
    title: 'Quaternion product from dot and cross product',
    symbolic: String.raw`\mathbf{q}\mathbf{r} = -(\mathbf{q} \cdot \mathbf{r}) + (\mathbf{q} \times \mathbf{r})`,
    substituted: String.raw`\begin{aligned} \mathbf{q}\mathbf{r} &= ${quatTex(qr)} \\ -(\mathbf{q} \cdot \mathbf{r}) + (\mathbf{q} \times \mathbf{r}) &= -(${num(d)}) + (${pureTex(c)}) \\ &= ${quatTex(rhs)} \end{aligned}`,
    check,
    notes: pureBoth
      ? [PURE_NOTE]
      : [PURE_NOTE, scalarNote('Eq 4', check.status === 'holds', 'a₁a₂ + a₁v₂ + a₂v₁')],
  };
}
