/**
 * The paper's formulas evaluated literally, both as corrected and as MISPRINTED, so that a panel can
 * show the printed form failing with the scene's own numbers ("show as printed"). The checks compare
 * these against src/math, which is the independent side; nothing outside src/equations and its
 * tests should use the printed forms.
 *
 * Each printed function names the ERRATA.md entry it reproduces.
 */
import type { Mat3, Quat, Vec3 } from '../math';

/** E1, Def 2.0.1 as printed: `a + b i + c j + c k` (the coefficient of k is c again, not d). */
export function printedDef201(a: number, b: number, c: number, _d: number): Quat {
  return { w: a, x: b, y: c, z: c };
}

/** A unit of the table: ±1, ±i, ±j, ±k. */
export type Unit = '1' | 'i' | 'j' | 'k' | '-1' | '-i' | '-j' | '-k';
export type Imaginary = 'i' | 'j' | 'k';

/**
 * E2, Table 1 as printed (row × column). Rows i and j are right; row k is wrong: it prints
 * `k·i = −j` and `k·j = i`, where the truth is `k·i = j` and `k·j = −i`.
 */
export const PRINTED_TABLE_1: Readonly<Record<Imaginary, Readonly<Record<Imaginary, Unit>>>> =
  Object.freeze({
    i: { i: '-1', j: 'k', k: '-j' },
    j: { i: '-k', j: '-1', k: 'i' },
    k: { i: '-j', j: 'i', k: '-1' },
  });

/** Table 1 with row k corrected (Hamilton's rules). */
export const CORRECT_TABLE_1: Readonly<Record<Imaginary, Readonly<Record<Imaginary, Unit>>>> =
  Object.freeze({
    i: { i: '-1', j: 'k', k: '-j' },
    j: { i: '-k', j: '-1', k: 'i' },
    k: { i: 'j', j: '-i', k: '-1' },
  });

/** A table unit as a quaternion. */
export function unitQuat(u: Unit): Quat {
  const s = u.startsWith('-') ? -1 : 1;
  const name = u.replace('-', '');
  return {
    w: name === '1' ? s : 0,
    x: name === 'i' ? s : 0,
    y: name === 'j' ? s : 0,
    z: name === 'k' ? s : 0,
  };
}

/**
 * The product that a multiplication table defines by bilinearity: `(Σ pₐ eₐ)(Σ q_b e_b) =
 * Σ pₐ q_b (eₐ e_b)`, with `1` the identity and the table giving `e_a e_b` for the imaginary units.
 * With {@link PRINTED_TABLE_1} this is the algebra the paper's table describes; it is **not
 * associative** (`(k i) i = −j i = k` but `k (i i) = −k`), which is how the Thm 2.1.1 check can
 * be shown to fail.
 */
export function multiplyByTable(
  table: Readonly<Record<Imaginary, Readonly<Record<Imaginary, Unit>>>>,
) {
  const basis: readonly ('1' | Imaginary)[] = ['1', 'i', 'j', 'k'];
  return (p: Quat, q: Quat): Quat => {
    const pc = [p.w, p.x, p.y, p.z];
    const qc = [q.w, q.x, q.y, q.z];
    const out = [0, 0, 0, 0];
    for (let a = 0; a < 4; a++) {
      for (let b = 0; b < 4; b++) {
        const ea = basis[a] as '1' | Imaginary;
        const eb = basis[b] as '1' | Imaginary;
        const coef = (pc[a] as number) * (qc[b] as number);
        let u: Quat;
        if (ea === '1') u = unitQuat(eb);
        else if (eb === '1') u = unitQuat(ea);
        else u = unitQuat(table[ea][eb]);
        out[0] = (out[0] as number) + coef * u.w;
        out[1] = (out[1] as number) + coef * u.x;
        out[2] = (out[2] as number) + coef * u.y;
        out[3] = (out[3] as number) + coef * u.z;
      }
    }
    return { w: out[0] as number, x: out[1] as number, y: out[2] as number, z: out[3] as number };
  };
}

/** The paper's Eq 3 right-hand side, term by term: `(y1 z2 − y2 z1, x1 z2 − x2 z1, x1 y2 − x2 y1)`. */
export function eq3Brackets(q: Vec3, r: Vec3): readonly [number, number, number] {
  return [q.y * r.z - r.y * q.z, q.x * r.z - r.x * q.z, q.x * r.y - r.x * q.y];
}

/** Eq 3 as corrected: `(…) i − (…) j + (…) k`. */
export function correctEq3(q: Vec3, r: Vec3): Vec3 {
  const [a, b, c] = eq3Brackets(q, r);
  return { x: a, y: -b, z: c };
}

/** E6, Eq 3 as printed: `(…) i − (…) j − (x1 y2 − x2 y1) k` (wrong sign on k). */
export function printedEq3(q: Vec3, r: Vec3): Vec3 {
  const [a, b, c] = eq3Brackets(q, r);
  return { x: a, y: -b, z: -c };
}

/** §3.1 `R_x(θ)`, as printed (active; correct). Row-major. */
export function rxMatrix(t: number): Mat3 {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [1, 0, 0, 0, c, -s, 0, s, c];
}

/** §3.1 `R_y(θ)`, as printed (active; correct). */
export function ryMatrix(t: number): Mat3 {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [c, 0, s, 0, 1, 0, -s, 0, c];
}

/** §3.1 `R_z(θ)`, corrected to the active form like the printed R_x and R_y. */
export function rzMatrix(t: number): Mat3 {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [c, -s, 0, s, c, 0, 0, 0, 1];
}

/** E7, §3.1 `R_z(θ)` as printed: the passive matrix `[[c, s, 0], [−s, c, 0], [0, 0, 1]]`. */
export function printedRz(t: number): Mat3 {
  const c = Math.cos(t);
  const s = Math.sin(t);
  return [c, s, 0, -s, c, 0, 0, 0, 1];
}

/** §3.1 axis–angle quaternion as corrected: `cos(α/2) + sin(α/2)(βx i + βy j + βz k)`. */
export function correctAxisAngle(beta: Vec3, alpha: number): Quat {
  const s = Math.sin(alpha / 2);
  return { w: Math.cos(alpha / 2), x: s * beta.x, y: s * beta.y, z: s * beta.z };
}

/** E8, the axis–angle quaternion as printed: `… + sin(α/2) β_x k` (β_x where β_z belongs). */
export function printedAxisAngle(beta: Vec3, alpha: number): Quat {
  const s = Math.sin(alpha / 2);
  return { w: Math.cos(alpha / 2), x: s * beta.x, y: s * beta.y, z: s * beta.x };
}

/**
 * §3.2 R as corrected: Goldstein's passive ZXZ matrix `x3 x2 x1` (φ, θ, ψ), i.e. the printed matrix
 * with its three slips fixed. It is the transpose of the active `R_z(φ) R_x(θ) R_z(ψ)`.
 */
export function correctProperEulerR(phi: number, theta: number, psi: number): Mat3 {
  const [cf, sf, ct, st, cp, sp] = [
    Math.cos(phi),
    Math.sin(phi),
    Math.cos(theta),
    Math.sin(theta),
    Math.cos(psi),
    Math.sin(psi),
  ];
  return [
    cp * cf - ct * sf * sp,
    cp * sf + ct * cf * sp,
    sp * st,
    -sp * cf - ct * sf * cp,
    -sp * sf + ct * cf * cp,
    cp * st,
    st * sf,
    -st * cf,
    ct,
  ];
}

/**
 * E9, §3.2 R as printed: `R12 = cos ψ sin θ + …` (sin θ for sin φ), `R22 = … cos φ sin ψ` (sin ψ for
 * cos ψ) and `R32 = −sin θ cos θ` (cos θ for cos φ).
 */
export function printedProperEulerR(phi: number, theta: number, psi: number): Mat3 {
  const [cf, sf, ct, st, cp, sp] = [
    Math.cos(phi),
    Math.sin(phi),
    Math.cos(theta),
    Math.sin(theta),
    Math.cos(psi),
    Math.sin(psi),
  ];
  return [
    cp * cf - ct * sf * sp,
    cp * st + ct * cf * sp,
    sp * st,
    -sp * cf - ct * sf * cp,
    -sp * sf + ct * cf * sp,
    cp * st,
    st * sf,
    -st * ct,
    ct,
  ];
}

/** §4.1 R as corrected: `R_x(α) R_y(β) R_z(γ)` (intrinsic X-Y′-Z″), entry by entry. */
export function correctTaitBryanR(a: number, b: number, g: number): Mat3 {
  const [ca, sa, cb, sb, cg, sg] = [
    Math.cos(a),
    Math.sin(a),
    Math.cos(b),
    Math.sin(b),
    Math.cos(g),
    Math.sin(g),
  ];
  return [
    cb * cg,
    -sg * cb,
    sb,
    sa * sb * cg + ca * sg,
    -sg * sa * sb + ca * cg,
    -cb * sa,
    -sb * cg * ca + sa * sg,
    sg * sb * ca + sa * cg,
    ca * cb,
  ];
}

/** E10, §4.1 R as printed: `R21 = sin β cos α cos γ + cos α sin γ` (cos α where sin α belongs). */
export function printedTaitBryanR(a: number, b: number, g: number): Mat3 {
  const m = [...correctTaitBryanR(a, b, g)];
  m[3] = Math.sin(b) * Math.cos(a) * Math.cos(g) + Math.cos(a) * Math.sin(g);
  return m as unknown as Mat3;
}

/** §4.1 R at β = π/2 as printed (E11): `R21 = cos α cos γ + cos α sin γ`. */
export function printedLockedR(a: number, g: number): Mat3 {
  const [ca, sa, cg, sg] = [Math.cos(a), Math.sin(a), Math.cos(g), Math.sin(g)];
  return [
    0,
    0,
    1,
    ca * cg + ca * sg,
    -sg * sa + ca * cg,
    0,
    -cg * ca + sa * sg,
    sg * ca + sa * cg,
    0,
  ];
}

/** §4.1 R at β = π/2, corrected: `R21 = sin α cos γ + cos α sin γ`. */
export function correctLockedR(a: number, g: number): Mat3 {
  const m = [...printedLockedR(a, g)];
  m[3] = Math.sin(a) * Math.cos(g) + Math.cos(a) * Math.sin(g);
  return m as unknown as Mat3;
}

/** The paper's simplified locked matrix `[[0,0,1],[sin(α+γ), cos(α+γ), 0],[−cos(α+γ), sin(α+γ), 0]]`. */
export function simplifiedLockedR(a: number, g: number): Mat3 {
  const s = Math.sin(a + g);
  const c = Math.cos(a + g);
  return [0, 0, 1, s, c, 0, -c, s, 0];
}

export function transpose3(m: Mat3 | readonly number[]): Mat3 {
  const v = (i: number) => m[i] as number;
  return [v(0), v(3), v(6), v(1), v(4), v(7), v(2), v(5), v(8)];
}
