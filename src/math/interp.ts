/**
 * Interpolation between rotations (§4.2 of Turner 2017): slerp, lerp, nlerp and the paper's two
 * literal slerp formulas (Eq 5 and Eq 6).
 */
import type { Quat } from './types';
import { inverse, multiply, normalize, pow } from './quat';

// Local names for slerp's common path: a call through a module constant is shorter bytecode than
// `Math.acos`, which helps keep slerp under V8's size limit for inlining into its caller.
const { acos, sqrt } = Math;

/**
 * `sin x` for `|x| ≤ π/4`, by fdlibm's kernel polynomial (`__kernel_sin`, coefficients S1 to S6),
 * accurate to < 1 ulp there. It is the polynomial V8's Math.sin evaluates for such `x`, without the
 * call into C and the range checks: slerp's common path, where `x ≤ π/4` always, calls it once.
 */
function sinQuarter(x: number): number {
  const z = x * x;
  const r =
    8.33333333332248946124e-3 +
    z *
      (-1.98412698298579493134e-4 +
        z *
          (2.75573137070700676789e-6 +
            z * (-2.50507602534068634195e-8 + z * 1.58969099521155010221e-10)));
  return x + z * x * (-1.66666666666666324348e-1 + z * r);
}

/** `sin Ω` of the last {@link arc} call (a module-level slot, so `arc` can return two numbers without allocating). */
let arcSin = 0;

/**
 * The arc `Ω ∈ [0, π]` between `a` and `b` on the unit 3-sphere, as `Ω = 2 atan2(|a - b|, |a + b|)`,
 * and its sine `sin Ω = 2 |a - b| |a + b| / (|a - b|² + |a + b|²)` (left in `arcSin`). Unlike
 * `acos(a · b)` this is accurate to the last bit when `Ω` is tiny (acos loses half the digits
 * there), and the sine is consistent with `Ω` without another trigonometric call.
 */
function arc(
  aw: number,
  ax: number,
  ay: number,
  az: number,
  bw: number,
  bx: number,
  by: number,
  bz: number,
): number {
  const mw = aw - bw,
    mx = ax - bx,
    my = ay - by,
    mz = az - bz;
  const pw = aw + bw,
    px = ax + bx,
    py = ay + by,
    pz = az + bz;
  const dm = mw * mw + mx * mx + my * my + mz * mz;
  const dp = pw * pw + px * px + py * py + pz * pz;
  const sum = dm + dp;
  // Squares that overflow or underflow (inputs far from unit) would poison Ω: report NaN so the
  // caller retries with normalised inputs.
  if (!(sum > 1e-290 && sum < 1e290)) {
    arcSin = NaN;
    return NaN;
  }
  const rm = Math.sqrt(dm);
  const rp = Math.sqrt(dp);
  arcSin = (2 * rm * rp) / sum;
  return 2 * Math.atan2(rm, rp);
}

/** `(sin((1-t)Ω) a + sin(tΩ) b) / sin Ω` given `s = sin Ω`, with the `Ω → 0` limit `(1-t) a + t b`. */
function sphericalBlend(
  aw: number,
  ax: number,
  ay: number,
  az: number,
  bw: number,
  bx: number,
  by: number,
  bz: number,
  t: number,
  omega: number,
  s: number,
): Quat {
  let ka: number, kb: number;
  if (s === 0) {
    ka = 1 - t;
    kb = t;
  } else {
    ka = Math.sin((1 - t) * omega) / s;
    kb = Math.sin(t * omega) / s;
  }
  return { w: ka * aw + kb * bw, x: ka * ax + kb * bx, y: ka * ay + kb * by, z: ka * az + kb * bz };
}

/**
 * Spherical linear interpolation along the **shortest** arc between the rotations `a` and `b`
 * (unit quaternions), at constant angular speed; `t ∈ [0, 1]` (other `t` extrapolate).
 * If `a · b < 0`, `b` is replaced by `-b` (the same rotation) first. `slerp(a, b, 0)` is exactly `a`
 * and `slerp(a, b, 1)` is exactly `±b`. Accurate for tiny arcs (the rotation angle of
 * `slerp(identity, rotZ(θ), t)` is `tθ` to ~1e-16 for θ down to 1e-9 and below) and never NaN,
 * including `b = ±a`. Throws a RangeError for a `t` that is not a finite number.
 */
export function slerp(a: Quat, b: Quat, t: number): Quat {
  const aw = a.w,
    ax = a.x,
    ay = a.y,
    az = a.z;
  const bw = b.w,
    bx = b.x,
    by = b.y,
    bz = b.z;
  let d = aw * bw + ax * bx + ay * by + az * bz;
  // a · b < 0: blend with -b (the same rotation); the sign goes on b's weight, sb.
  let sb = 1;
  if (d < 0) {
    d = -d;
    sb = -1;
  }
  // The common case, 0 < t < 1 and Ω = acos(d) > 0.31 rad (d ≥ 0 after the flip, so Ω ≤ π/2), with
  // one sine instead of two. h = tΩ/2 ≤ π/4, so s = sin h is the kernel polynomial alone, cos h =
  // √(1 - s²) has no cancellation (s² ≤ 1/2), and sin tΩ = 2 s cos h, cos tΩ = 1 - 2s². Then
  // kb = sin tΩ / sin Ω = 2s √((1 - s²) / sin²Ω) (one square root; 1 / sin²Ω does not wait for
  // the sine) and ka = sin((1-t)Ω) / sin Ω = cos tΩ - d kb. sin²Ω = (1 - d)(1 + d): 1 - d is
  // exact for d ≥ 1/2, where 1 - d² would cancel. Being a difference, ka has an absolute error of
  // ~2 ulp(1) as t → 1 rather than a relative one: the result is within ~4e-16 of the exact slerp
  // (against ~2.5e-16 for the two-sine form), and the Newton step below keeps it unit to ~2e-16.
  // The blend and the Newton step are blendUnit's, written out: the bytecode of this function
  // (445 bytes under Node 20's V8 11.3) must stay under V8's 460-byte limit for inlining into
  // the caller (max-inlined-bytecode-size), so everything else is in slerpGeneral.
  if (d < 0.95 && t > 0 && t < 1) {
    const s = sinQuarter(t * 0.5 * acos(d));
    const s2 = s * s;
    const q = 1 / ((1 - d) * (d + 1));
    const kb = 2 * s * sqrt((1 - s2) * q);
    const ka = 1 - 2 * s2 - d * kb;
    const kc = sb * kb;
    const w = ka * aw + kc * bw;
    const x = ka * ax + kc * bx;
    const y = ka * ay + kc * by;
    const z = ka * az + kc * bz;
    const e = w * w + x * x + y * y + z * z - 1;
    // |e| < 1e-6, as in blendUnit (false for NaN).
    if (e * e < 1e-12) {
      const f = 1 - 0.5 * e;
      return { w: w * f, x: x * f, y: y * f, z: z * f };
    }
  }
  // Far from unit (the inputs were not unit quaternions), the ends, extrapolation, small arcs.
  return slerpGeneral(a, b, t);
}

/**
 * slerp for everything {@link slerp}'s common path leaves out: `t` outside `(0, 1)` (the exact
 * ends and extrapolation), small arcs, and inputs that are not unit quaternions.
 */
function slerpGeneral(a: Quat, b: Quat, t: number): Quat {
  // A NaN or infinite t makes every blend NaN, and the retry with normalised inputs below would
  // retry for ever.
  if (!Number.isFinite(t)) throw new RangeError(`slerp: t must be a finite number, not ${t}`);
  const aw = a.w;
  const ax = a.x;
  const ay = a.y;
  const az = a.z;
  let bw = b.w;
  let bx = b.x;
  let by = b.y;
  let bz = b.z;
  let d = aw * bw + ax * bx + ay * by + az * bz;
  if (d < 0) {
    bw = -bw;
    bx = -bx;
    by = -by;
    bz = -bz;
    d = -d;
  }
  if (t === 0) return a;
  if (t === 1) return { w: bw, x: bx, y: by, z: bz };
  // Small arcs go to a separate function of their own.
  if (!(d < 0.95)) return slerpSmallArc(a, b, aw, ax, ay, az, bw, bx, by, bz, t);
  // Ω > 0.31 rad: acos is within 1.1e-16 / sin Ω ≤ 3.6e-16 of Ω here. An error in √(1 - d²)
  // scales ka and kb alike, and blendUnit removes any common scale.
  const omega = Math.acos(d);
  const inv = 1 / Math.sqrt(1 - d * d);
  const r = blendUnit(
    aw,
    ax,
    ay,
    az,
    bw,
    bx,
    by,
    bz,
    Math.sin((1 - t) * omega) * inv,
    Math.sin(t * omega) * inv,
  );
  // Null: the inputs were not unit quaternions; slerp is about directions, so normalise them.
  return r ?? slerp(normalize(a), normalize(b), t);
}

/** slerp for `a · b ≥ 0.95` (after the flip), where acos(a · b) would lose half the digits. */
function slerpSmallArc(
  a: Quat,
  b: Quat,
  aw: number,
  ax: number,
  ay: number,
  az: number,
  bw: number,
  bx: number,
  by: number,
  bz: number,
  t: number,
): Quat {
  // Ω = 2 atan2(|a - b|, |a + b|) keeps full relative precision for tiny arcs.
  const omega = arc(aw, ax, ay, az, bw, bx, by, bz);
  // NaN means squares overflowed or underflowed (inputs far from unit): slerp is about directions.
  if (omega !== omega) return slerp(normalize(a), normalize(b), t);
  const s = arcSin;
  const r =
    s === 0
      ? blendUnit(aw, ax, ay, az, bw, bx, by, bz, 1 - t, t)
      : blendUnit(
          aw,
          ax,
          ay,
          az,
          bw,
          bx,
          by,
          bz,
          Math.sin((1 - t) * omega) / s,
          Math.sin(t * omega) / s,
        );
  return r ?? slerp(normalize(a), normalize(b), t);
}

/**
 * `ka a + kb b`, pulled back onto the unit sphere. Rounding leaves |q| a few ulp from 1; one Newton
 * step for 1/|q|, `f = 1 - (|q|² - 1) / 2`, fixes that without a square root or a division.
 * Returns null when the result is far from unit, i.e. the inputs were not unit quaternions.
 */
function blendUnit(
  aw: number,
  ax: number,
  ay: number,
  az: number,
  bw: number,
  bx: number,
  by: number,
  bz: number,
  ka: number,
  kb: number,
): Quat | null {
  const w = ka * aw + kb * bw;
  const x = ka * ax + kb * bx;
  const y = ka * ay + kb * by;
  const z = ka * az + kb * bz;
  const e = w * w + x * x + y * y + z * z - 1;
  if (e < 1e-6 && e > -1e-6) {
    const f = 1 - 0.5 * e;
    return { w: w * f, x: x * f, y: y * f, z: z * f };
  }
  return null;
}

/**
 * The path from `a` to `-a` through `i a`: `a cos(tπ) + (i a) sin(tπ)`, where `i a = (-x, w, -z, y)`
 * is a unit quaternion orthogonal to `a`. It equals `(-1)^t a` with the principal power, whose axis
 * convention is `i` (see `log`).
 */
function antipodal(a: Quat, t: number): Quat {
  const c = Math.cos(t * Math.PI);
  const s = Math.sin(t * Math.PI);
  return { w: c * a.w - s * a.x, x: c * a.x + s * a.w, y: c * a.y - s * a.z, z: c * a.z + s * a.y };
}

/**
 * The paper's Eq 5 (Shoemake's formula), literally: `sin((1-t)Ω)/sin Ω · a + sin(tΩ)/sin Ω · b` with
 * `cos Ω = a · b`. There is **no** sign flip, so when `a · b < 0` it takes the **long** arc (the
 * lesson shows this). `Ω` is computed stably, and as `Ω → 0` it tends to the linear limit with no
 * NaN. At `b = -a` (Ω = π) every great circle joins them; it follows the one through `i a`, the same
 * path as {@link slerpPower}.
 */
export function slerpShoemake(a: Quat, b: Quat, t: number): Quat {
  const omega = arc(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z);
  if (omega === Math.PI) return antipodal(a, t);
  if (omega !== omega) return slerpShoemake(normalize(a), normalize(b), t);
  return sphericalBlend(a.w, a.x, a.y, a.z, b.w, b.x, b.y, b.z, t, omega, arcSin);
}

/**
 * The paper's Eq 6, literally: `(b a⁻¹)^t a`, with the principal power (see `pow`). No sign flip:
 * when `a · b < 0` the relative rotation `b a⁻¹` has a negative scalar part and this takes the
 * **long** arc, exactly like {@link slerpShoemake}. Stable for `Ω → 0`; at `b = -a` it follows the
 * path through `i a`.
 */
export function slerpPower(a: Quat, b: Quat, t: number): Quat {
  // b a⁻¹ would be -1 plus rounding noise, whose direction is arbitrary: take the documented path.
  if (a.w === -b.w && a.x === -b.x && a.y === -b.y && a.z === -b.z) return antipodal(a, t);
  const na = a.w * a.w + a.x * a.x + a.y * a.y + a.z * a.z;
  const nb = b.w * b.w + b.x * b.x + b.y * b.y + b.z * b.z;
  if (!(na > 1e-290 && na < 1e290 && nb > 1e-290 && nb < 1e290)) {
    return slerpPower(normalize(a), normalize(b), t);
  }
  return multiply(pow(multiply(b, inverse(a)), t), a);
}

/**
 * Raw linear interpolation `(1 - t) a + t b`, componentwise, **not** normalised and with no sign
 * flip (the paper's "lerp"; its result leaves the unit sphere). Exact at `t = 0` and `t = 1`.
 */
export function lerp(a: Quat, b: Quat, t: number): Quat {
  const s = 1 - t;
  return { w: s * a.w + t * b.w, x: s * a.x + t * b.x, y: s * a.y + t * b.y, z: s * a.z + t * b.z };
}

/**
 * Normalised linear interpolation: `lerp` then normalise, along the **shortest** arc (like
 * {@link slerp}, `b` is flipped to `-b` when `a · b < 0`), so it follows slerp's path but not at
 * constant speed. Never NaN: for the degenerate midpoint of `a` and `-a` it cannot occur after the
 * flip, and a zero blend falls back to `a`.
 */
export function nlerp(a: Quat, b: Quat, t: number): Quat {
  const k = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z < 0 ? -t : t;
  const s = 1 - t;
  const w = s * a.w + k * b.w;
  const x = s * a.x + k * b.x;
  const y = s * a.y + k * b.y;
  const z = s * a.z + k * b.z;
  const n2 = w * w + x * x + y * y + z * z;
  if (n2 > 1e-290 && n2 < 1e290) {
    const n = Math.sqrt(n2);
    return { w: w / n, x: x / n, y: y / n, z: z / n };
  }
  const m = Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z));
  if (m === 0 || !Number.isFinite(m)) return m === 0 ? a : nlerp(normalize(a), normalize(b), t);
  return normalize({ w, x, y, z });
}
