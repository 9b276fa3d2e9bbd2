/**
 * The slerp lesson's equation panels and live text, pure functions of {@link SlerpState} (the
 * build runs them in Node through parts.ts to pre-render the text):
 * - the panels: Eq 5 (Shoemake's form) and Eq 6 (`(q1 q0⁻¹)^t q0`), both with the keys exactly as
 *   given (the literal forms, no flip) at the current t, each with its live check against the other;
 * - the live numbers and sentences of the reading column (see lesson.md), and the long-arc status
 *   under the chart, which says the same as the text.
 *
 * The key-dependent data (every method's path) is built once per key pair and shared with the
 * scene and the chart: {@link keyPaths}.
 */
import { eq5, eq6, type EquationView } from '../../equations';
import { determinant, norm, toMatrix, type Quat } from '../../math';
import {
  buildPath,
  effectiveKeys,
  interpolator,
  literalForms,
  type Interpolator,
  type LiteralForms,
  type MethodPath,
} from './paths';
import { METHODS, type Method, type SlerpState } from './state';

export const eq5Panel = (s: SlerpState): EquationView[] => [eq5(s.q0, s.q1, s.t)];
export const eq6Panel = (s: SlerpState): EquationView[] => [eq6(s.q0, s.q1, s.t)];

const DEG = Math.PI / 180;

/** A number with a true minus sign, and no "−0.000" for what rounds to zero. */
export const fmt = (x: number, digits = 3): string =>
  (Math.abs(x) < 0.5 * 10 ** -digits ? (0).toFixed(digits) : x.toFixed(digits)).replace(
    /^-/,
    '\u2212',
  );
export const fmtDeg = (x: number, digits = 0): string => `${fmt(x, digits)}°`;

/** Every method's path and interpolator for one key pair and shortest-path choice. */
export interface KeyPaths {
  readonly q0: Quat;
  readonly q1: Quat;
  readonly shortest: boolean;
  /** In {@link METHODS} order. */
  readonly paths: readonly MethodPath[];
  readonly interps: readonly Interpolator[];
  readonly byMethod: ReadonlyMap<Method, MethodPath>;
}

const sameQuat = (a: Quat, b: Quat): boolean =>
  a.w === b.w && a.x === b.x && a.y === b.y && a.z === b.z;

let lastPaths: KeyPaths | null = null;

/**
 * The paths for the state's keys, rebuilt only when the keys or the switch change (the same
 * object is returned until then): a step of t costs nothing here.
 */
export function keyPaths(s: SlerpState): KeyPaths {
  const c = lastPaths;
  if (c && c.shortest === s.shortest && sameQuat(c.q0, s.q0) && sameQuat(c.q1, s.q1)) return c;
  const paths = METHODS.map((method) => buildPath(method, s.q0, s.q1, s.shortest));
  lastPaths = {
    q0: s.q0,
    q1: s.q1,
    shortest: s.shortest,
    paths,
    interps: METHODS.map((method) => interpolator(method, s.q0, s.q1, s.shortest)),
    byMethod: new Map(paths.map((p) => [p.method, p])),
  };
  return lastPaths;
}

const pathOf = (s: SlerpState, method: Method): MethodPath => keyPaths(s).byMethod.get(method)!;

let lastForms: { q0: Quat; q1: Quat; t: number; forms: LiteralForms } | null = null;

/** Eq 5 and Eq 6's numbers for the keys as given at t (several live texts read them). */
function formsOf(s: SlerpState): LiteralForms {
  const c = lastForms;
  if (c && c.t === s.t && sameQuat(c.q0, s.q0) && sameQuat(c.q1, s.q1)) return c.forms;
  const forms = literalForms(s.q0, s.q1, s.t);
  lastForms = { q0: s.q0, q1: s.q1, t: s.t, forms };
  return forms;
}

/** The lerp quaternion's norm at t: the rotated vector is its square times as long. */
export const lerpNorm = (s: SlerpState): number =>
  norm(keyPaths(s).interps[METHODS.indexOf('lerp')]!.at(s.t));

/** Whether slerp takes the long arc: the switch is off, q0·q1 < 0 and the keys are not opposite. */
export function takesLongArc(s: SlerpState): boolean {
  return !s.shortest && effectiveKeys(s.q0, s.q1, true).dot < 0 && formsOf(s).regime !== 'opposite';
}

/** Which way slerp goes round for these keys and this switch, and how far. */
export function arcText(s: SlerpState): string {
  const keys = effectiveKeys(s.q0, s.q1, true);
  const lf = formsOf(s);
  const d = fmt(keys.dot);
  if (lf.regime === 'opposite')
    return s.shortest
      ? `q₁ = −q₀: the same orientation. The shortest path flips q₁ to −q₁ = q₀, so nothing moves.`
      : `q₁ = −q₀ and the shortest path is off: the literal slerp makes a full 360° turn back to the start.`;
  if (keys.dot < 0)
    return s.shortest
      ? `q₀·q₁ = ${d} < 0: the shortest path uses −q₁ (the same rotation) and turns ${fmtDeg(lf.otherTurnDeg)}; Eq 5 and Eq 6 as written would turn ${fmtDeg(lf.literalTurnDeg)}.`
      : `q₀·q₁ = ${d} < 0 and the shortest path is off: slerp takes the long arc, ${fmtDeg(lf.literalTurnDeg)}; the faint trail is the short way, ${fmtDeg(lf.otherTurnDeg)}, with −q₁.`;
  return `q₀·q₁ = ${d} ≥ 0: Eq 5 and Eq 6 already take the short way, ${fmtDeg(lf.literalTurnDeg)}.`;
}

/** The paragraph on Ω → 0 and Ω = π, for the regime the keys are in. */
function degenerateText(s: SlerpState): string {
  const lf = formsOf(s);
  if (lf.regime === 'near-equal')
    return `Here Ω = ${lf.omega.toExponential(2).replace('-', '−')} rad, so sin Ω is almost 0 and Eq 5 is close to 0/0. The app computes Ω as the polar angle of q₁q₀*, with atan2 (accurate to the last digit), not acos(q₀·q₁), which loses half its digits near 1. Then sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω are accurate, and they tend to 1 − t and t: at Ω = 0 exactly the app uses those limits, so slerp becomes lerp of two equal keys, and every number on screen stays finite.`;
  if (lf.regime === 'opposite')
    return 'Here q₁ = −q₀: Ω = π and sin Ω = 0, so Eq 5 is 0/0 and every great circle through q₀ and −q₀ would do; q₁q₀⁻¹ = −1 has no unique axis for Eq 6 either. The app’s literal forms follow the circle through i q₀ (a full 360° turn), and the shortest path flips q₁ to q₀: no motion, and every number stays finite. The equation panels say the formulas do not apply.';
  return `Eq 5 needs sin Ω ≠ 0. At Ω → 0 (near-equal keys) it becomes 0/0; the app computes Ω with atan2 and uses the limits 1 − t and t at Ω = 0. At Ω = π (q₁ = −q₀) the keys are the same orientation but no great circle is preferred. Try the “Near-equal keys” and “Opposite keys” presets: here Ω = ${fmtDeg(lf.omega / DEG, 1)}.`;
}

/** The reading column's live values (`:live[…]` in lesson.md), by id. */
export const liveText: Readonly<Record<string, (s: SlerpState) => string>> = {
  'euler-swept': (s) => fmtDeg(pathOf(s, 'euler').sweptDeg),
  'slerp-swept': (s) => fmtDeg(pathOf(s, 'slerp').sweptDeg),
  'lerp-min': (s) => fmt(pathOf(s, 'lerp').minNorm),
  'lerp-now': (s) => {
    const n = lerpNorm(s);
    return `|q| = ${fmt(n)} and |q v q*|/|v| = ${fmt(n * n)} at t = ${s.t.toFixed(3)}`;
  },
  'nlerp-speed': (s) => {
    const nlerp = pathOf(s, 'nlerp');
    return `${fmtDeg(nlerp.minSpeed)} to ${fmtDeg(nlerp.maxSpeed)} per unit of t`;
  },
  'slerp-speed': (s) => `${fmtDeg(pathOf(s, 'slerp').maxSpeed)} per unit of t`,
  'mat-det': (s) => {
    const r0 = toMatrix(s.q0);
    const r1 = toMatrix(s.q1);
    const mixed = r0.map((a, i) => (1 - s.t) * a + s.t * r1[i]!) as unknown as typeof r0;
    return fmt(determinant(mixed));
  },
  'eq-residual': (s) => {
    const lf = formsOf(s);
    return lf.regime === 'opposite'
      ? '— (both formulas are undefined at q₁ = −q₀)'
      : lf.residual.toExponential(1).replace('-', '−');
  },
  'long-arc-text': (s) => {
    const lf = formsOf(s);
    const d = fmt(effectiveKeys(s.q0, s.q1, true).dot);
    return `For the keys on screen: q₀·q₁ = ${d}, Ω = ${fmtDeg(lf.omega / DEG, 1)}, so the literal forms turn 2Ω = ${fmtDeg(lf.literalTurnDeg, 1)} and the other way round is ${fmtDeg(lf.otherTurnDeg, 1)}. ${arcText(s)}`;
  },
  'degenerate-text': degenerateText,
};
