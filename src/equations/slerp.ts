/**
 * §4.2.1, slerp: Eq 5 (Shoemake's form) and Eq 6 (`(q1 q0⁻¹)^t q0`). They agree for unit
 * quaternions, and both take the long arc when `q0 · q1 < 0`.
 */
import {
  add,
  dot,
  inverse,
  multiply,
  norm,
  pow,
  scale,
  slerp,
  slerpPower,
  slerpShoemake,
} from '../math';
import type { Quat } from '../math';
import { checkResidual, notApplicable, quatDistance, quatScale } from './check';
import { angleTex, factor, num, quatParen, quatTex } from './format';
import type { Check, EquationView } from './types';

/** sin Ω below this makes Eq 5 a 0/0 (Ω = 0 or π). */
const SIN_OMEGA_MIN = 1e-9;

function slerpNotes(q0: Quat, q1: Quat): string[] {
  const notes = ['Eq 5 and Eq 6 agree for unit quaternions.'];
  const d = dot(q0, q1);
  if (d < 0) {
    notes.push(
      `q₀·q₁ = ${d.toFixed(3).replace('-', '−')} < 0: both forms take the long arc; shortest-path slerp first flips q₁ → −q₁.`,
    );
  }
  if (Math.abs(norm(q0) - 1) > 1e-9 || Math.abs(norm(q1) - 1) > 1e-9) {
    notes.push('q₀ or q₁ is not a unit quaternion here, so the two forms need not agree.');
  }
  return notes;
}

/** True when the shortest-path slerp goes the other way (the long-arc case of the note). */
export function takesLongArc(q0: Quat, q1: Quat): boolean {
  return dot(q0, q1) < 0;
}

function safe(f: () => Quat): Quat | null {
  try {
    const q = f();
    return Number.isFinite(q.w + q.x + q.y + q.z) ? q : null;
  } catch {
    return null;
  }
}

/**
 * Eq 5, Shoemake: `Slerp(p0, p1, t) = sin((1 − t)Ω)/sin Ω p0 + sin(tΩ)/sin Ω p1`, `cos Ω = p0·p1`.
 * Evaluated here from its weights and compared with Eq 6 from the math module (`slerpPower`).
 * Undefined when sin Ω = 0.
 */
export function eq5(p0: Quat, p1: Quat, t: number): EquationView {
  const cosO = Math.max(-1, Math.min(1, dot(p0, p1)));
  const omega = Math.acos(cosO);
  const sinO = Math.sin(omega);
  const symbolic = String.raw`\operatorname{Slerp}(p_0, p_1, t) = \frac{\sin[(1 - t)\Omega]}{\sin\Omega}\,p_0 + \frac{\sin[t\Omega]}{\sin\Omega}\,p_1, \qquad \cos\Omega = p_0 \cdot p_1`;
  const head = String.raw`t = ${num(t)}, \quad \Omega = \arccos(${num(cosO)}) = ${num(omega)}\ (${angleTex(omega)})`;
  const base = {
    id: 'eq5',
    label: 'Eq 5',
    title: 'Slerp, geometric form (Shoemake)',
    symbolic,
    notes: slerpNotes(p0, p1),
  };
  if (sinO < SIN_OMEGA_MIN) {
    return {
      ...base,
      substituted: String.raw`\begin{aligned} &${head} \\ &\sin\Omega = ${num(sinO)}: \text{ Eq 5 is } \tfrac{0}{0} \text{ here} \end{aligned}`,
      check: notApplicable(
        omega < 1
          ? 'sin Ω = 0 (p₀ = p₁): the formula is 0/0; its limit is p₀'
          : 'sin Ω = 0 (p₁ = −p₀): the formula is 0/0 and slerp is undefined',
      ),
    };
  }
  const w0 = Math.sin((1 - t) * omega) / sinO;
  const w1 = Math.sin(t * omega) / sinO;
  const value = add(scale(p0, w0), scale(p1, w1));
  const other = safe(() => slerpPower(p0, p1, t));
  const check: Check = other
    ? checkResidual(quatDistance(value, other), quatScale(value, other))
    : notApplicable('Eq 6 is undefined for these quaternions');
  return {
    ...base,
    substituted: String.raw`\begin{aligned} &${head} \\ \operatorname{Slerp} &= \frac{\sin[${factor(1 - t)} \cdot ${num(omega)}]}{\sin ${num(omega)}}\,p_0 + \frac{\sin[${factor(t)} \cdot ${num(omega)}]}{\sin ${num(omega)}}\,p_1 \\ &= ${num(w0)}\,p_0 ${w1 < 0 ? '-' : '+'} ${num(Math.abs(w1))}\,p_1 = ${quatTex(value)} \end{aligned}`,
    check,
  };
}

/**
 * Eq 6: `Slerp(q0, q1, t) = (q1 q0⁻¹)^t q0`, evaluated with the math module's `multiply`, `inverse`
 * and `pow`, and compared with Eq 5 (the math module's `slerpShoemake`). Undefined when q0 = 0 or
 * when q1 q0⁻¹ is a negative real (q1 = −q0: its axis, and so its power, is not unique).
 */
export function eq6(q0: Quat, q1: Quat, t: number): EquationView {
  const base = {
    id: 'eq6',
    label: 'Eq 6',
    title: 'Slerp, quaternion form',
    symbolic: String.raw`\operatorname{Slerp}(q_0, q_1, t) = (q_1 q_0^{-1})^t\, q_0`,
    notes: slerpNotes(q0, q1),
  };
  if (norm(q0) === 0) {
    return {
      ...base,
      substituted: String.raw`q_0 = 0: \ q_0^{-1} \text{ does not exist}`,
      check: notApplicable('q₀ = 0 has no inverse'),
    };
  }
  const ratio = multiply(q1, inverse(q0));
  const rv = Math.hypot(ratio.x, ratio.y, ratio.z);
  const head = String.raw`q_1 q_0^{-1} &= ${quatTex(ratio)}`;
  if (rv <= SIN_OMEGA_MIN * norm(ratio) && ratio.w < 0) {
    return {
      ...base,
      substituted: String.raw`\begin{aligned} ${head} \\ &\text{a negative real: its } t\text{-th power has no unique axis} \end{aligned}`,
      check: notApplicable('q₁ = −q₀: (q₁q₀⁻¹)^t has no unique axis'),
    };
  }
  const powered = pow(ratio, t);
  const value = multiply(powered, q0);
  const other = safe(() => slerpShoemake(q0, q1, t));
  const check: Check = other
    ? checkResidual(quatDistance(value, other), quatScale(value, other))
    : notApplicable('Eq 5 is undefined for these quaternions (sin Ω = 0)');
  return {
    ...base,
    substituted: String.raw`\begin{aligned} t &= ${num(t)} \\ ${head} \\ (q_1 q_0^{-1})^{t} &= ${quatParen(ratio)}^{${num(t)}} = ${quatTex(powered)} \\ (q_1 q_0^{-1})^t\, q_0 &= ${quatTex(value)} \end{aligned}`,
    check,
  };
}

/** Shortest-path slerp, for lessons that show where the two literal forms differ from it. */
export function shortestSlerp(q0: Quat, q1: Quat, t: number): Quat {
  return slerp(q0, q1, t);
}
