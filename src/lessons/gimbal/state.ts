/**
 * The gimbal lesson's state (§4.1) and its URL schema: the three ring angles of a 3-axis gimbal,
 * outer, middle and inner, in one of two conventions. The outer ring is always the first turn of
 * the intrinsic sequence, the middle ring the second (about the turned axis), the inner ring the
 * third (about the twice-turned axis), carrying the airplane:
 * - the paper's XYZ (E10): outer α about x (roll), middle β about y′ (pitch), inner γ about z″
 *   (yaw); R = R_x(α) R_y(β) R_z(γ), scipy "XYZ";
 * - the aircraft's ZYX: outer ψ about z (yaw), middle θ about y′ (pitch), inner φ about x″ (roll);
 *   R = R_z(ψ) R_y(θ) R_x(φ), scipy "ZYX".
 *
 * URL params (LESSON_PARAMS in src/equations/errata.ts): `order` (XYZ or ZYX); the angles in
 * degrees under their own names, `alpha`, `beta`, `gamma` in XYZ and `yaw`, `pitch`, `roll` in
 * ZYX; `fly` (quaternion mode); and the panels' own `eq` / `printed`.
 */
import { LOCK_MARGIN_DEG, rotationDistance } from '../../equations';
import {
  eulerJacobian,
  fromAxisAngle,
  fromEuler,
  gimbalLock,
  rotateVector,
  singularValues,
  toEuler,
} from '../../math';
import type { EulerAngles, Quat, Vec3 } from '../../math';
import {
  boolParam,
  enumParam,
  numberParam,
  presentNumberParam,
  type ParamSpec,
  type Values,
} from '../../ui/url-state';

const angle = (value: number) => numberParam({ default: value, min: -180, max: 180 });

export const ORDERS = ['XYZ', 'ZYX'] as const;
export type GimbalOrder = (typeof ORDERS)[number];

/** What a convention calls its rings: outer, middle and inner, in that order. */
export interface Convention {
  readonly order: GimbalOrder;
  /** The world axis each ring turns about before the rings outside it turn it. */
  readonly axes: readonly ['x' | 'y' | 'z', 'x' | 'y' | 'z', 'x' | 'y' | 'z'];
  /** The angles' letters, as text and as TeX. */
  readonly names: readonly [string, string, string];
  readonly tex: readonly [string, string, string];
  /** The turned axes as the controls name them: x, y′, z″. */
  readonly primed: readonly [string, string, string];
  readonly roles: readonly ['roll' | 'pitch' | 'yaw', 'pitch', 'roll' | 'pitch' | 'yaw'];
  /** The URL's names for the three angles. */
  readonly params: readonly [string, string, string];
  /** As the selector and the status name it. */
  readonly title: string;
}

export const CONVENTIONS: Readonly<Record<GimbalOrder, Convention>> = {
  XYZ: {
    order: 'XYZ',
    axes: ['x', 'y', 'z'],
    names: ['α', 'β', 'γ'],
    tex: ['\\alpha', '\\beta', '\\gamma'],
    primed: ['x', 'y′', 'z″'],
    roles: ['roll', 'pitch', 'yaw'],
    params: ['alpha', 'beta', 'gamma'],
    title: 'The paper’s XYZ (α, β, γ)',
  },
  ZYX: {
    order: 'ZYX',
    axes: ['z', 'y', 'x'],
    names: ['ψ', 'θ', 'φ'],
    tex: ['\\psi', '\\theta', '\\phi'],
    primed: ['z', 'y′', 'x″'],
    roles: ['yaw', 'pitch', 'roll'],
    params: ['yaw', 'pitch', 'roll'],
    title: 'Aircraft ZYX (ψ, θ, φ)',
  },
};

export const schema = {
  /** Which ring turns about which axis (the outer ring is the sequence's first turn). */
  order: enumParam(ORDERS, 'XYZ'),
  /** XYZ: outer ring, about x (roll), degrees. */
  alpha: angle(20),
  /** XYZ: middle ring, about y′ (pitch), degrees; ±90° is gimbal lock. */
  beta: angle(30),
  /** XYZ: inner ring, about z″ (yaw), degrees. */
  gamma: angle(40),
  /** ZYX: outer ring, about z, degrees. */
  yaw: angle(40),
  /** ZYX: middle ring, about y′, degrees; ±90° is gimbal lock. */
  pitch: angle(30),
  /** ZYX: inner ring, about x″, degrees. */
  roll: angle(20),
  /** Quaternion mode: fly by body-frame increments; the rings follow the angles read back. */
  fly: boolParam(false),
};

export interface GimbalState {
  /** The convention (absent: the paper's XYZ). */
  readonly order?: GimbalOrder;
  /** The outer, middle and inner ring angles in degrees: α, β, γ in XYZ; ψ, θ, φ in ZYX. */
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
  /** Quaternion mode (absent: off). */
  readonly fly?: boolean;
}

export const orderOf = (s: GimbalState): GimbalOrder => s.order ?? 'XYZ';
export const conventionOf = (s: GimbalState): Convention => CONVENTIONS[orderOf(s)];

/** The ring angles a link with none gives, and Reset goes back to, in `order` (degrees). */
export function defaultAngles(order: GimbalOrder): Pick<GimbalState, 'alpha' | 'beta' | 'gamma'> {
  return order === 'ZYX'
    ? { alpha: schema.yaw.default, beta: schema.pitch.default, gamma: schema.roll.default }
    : { alpha: schema.alpha.default, beta: schema.beta.default, gamma: schema.gamma.default };
}

/** The state a link's params give: the angles come from the names of the link's order. */
export function fromParams(values: Values<typeof schema>): GimbalState {
  const zyx = values.order === 'ZYX';
  return {
    order: values.order,
    alpha: zyx ? values.yaw : values.alpha,
    beta: zyx ? values.pitch : values.beta,
    gamma: zyx ? values.roll : values.gamma,
    fly: values.fly,
  };
}

const given = () => presentNumberParam(-180, 180);
/**
 * Which angle names a link gives at all (NaN: absent) and whether it names its order: read beside
 * {@link schema}, whose defaults cannot tell "absent" from "at the default".
 */
export const givenSchema = {
  order: {
    default: '',
    parse: (raw: string) => raw,
    format: (value: string) => value,
    expects: 'XYZ or ZYX',
  } satisfies ParamSpec<string>,
  alpha: given(),
  beta: given(),
  gamma: given(),
  yaw: given(),
  pitch: given(),
  roll: given(),
};

/**
 * The state a link gives, and how it was read when that needs saying. A link that names no order
 * but gives only the aircraft's names (`yaw=30`) means ZYX, and is read so. Angles under the other
 * order's names than the one the link uses are not read, and the note says which and why.
 */
export function readLink(
  values: Values<typeof schema>,
  present: Values<typeof givenSchema>,
): { state: GimbalState; note: string | null } {
  const has = (keys: readonly (keyof typeof present)[]) =>
    keys.filter((k) => Number.isFinite(present[k]));
  const xyz = has(['alpha', 'beta', 'gamma']);
  const zyx = has(['yaw', 'pitch', 'roll']);
  if (!present.order && zyx.length > 0 && xyz.length === 0)
    return {
      state: fromParams({ ...values, order: 'ZYX' }),
      note: `Read as the aircraft’s order ZYX, since this link gives ${zyx.join(', ')}: add order=ZYX to say so.`,
    };
  const order = values.order;
  const unused = order === 'ZYX' ? xyz : zyx;
  const note =
    unused.length > 0
      ? `This link’s ${unused.join(', ')} ${unused.length > 1 ? 'are' : 'is'} not read: in ${order} the rings are ${CONVENTIONS[order].params.join(', ')}${order === 'XYZ' ? ' (add order=ZYX for yaw, pitch, roll)' : ''}.`
      : null;
  return { state: fromParams(values), note };
}

/** The params of `s`: the other order's names are left at their defaults, so not written. */
export function toParams(s: GimbalState): Values<typeof schema> {
  const d = {
    alpha: schema.alpha.default,
    beta: schema.beta.default,
    gamma: schema.gamma.default,
    yaw: schema.yaw.default,
    pitch: schema.pitch.default,
    roll: schema.roll.default,
  };
  const zyx = orderOf(s) === 'ZYX';
  return {
    ...d,
    order: orderOf(s),
    ...(zyx
      ? { yaw: s.alpha, pitch: s.beta, roll: s.gamma }
      : { alpha: s.alpha, beta: s.beta, gamma: s.gamma }),
    fly: Boolean(s.fly),
  };
}

/** The ring angles that give the airplane the orientation it has in `s`, in `order`. */
export function inOrder(s: GimbalState, order: GimbalOrder): GimbalState {
  if (orderOf(s) === order) return s;
  const [alpha, beta, gamma] = followAngles(orientationOf(s), [0, 0, 0], order).map(
    (a) => Math.round(a * 100) / 100,
  ) as [number, number, number];
  return { ...s, order, alpha, beta, gamma };
}

export const DEG = Math.PI / 180;

/** The ring angles in radians, (α, β, γ). */
export function anglesOf(s: GimbalState): [number, number, number] {
  return [s.alpha * DEG, s.beta * DEG, s.gamma * DEG];
}

/** The orientation of the model in the middle: `fromEuler([outer, middle, inner], order)`. */
export function orientationOf(s: GimbalState): Quat {
  return fromEuler(anglesOf(s), orderOf(s));
}

/** Distance from gimbal lock, degrees in [0, 90]: 0 means the inner and outer axes are aligned. */
export function lockDistance(s: GimbalState): number {
  return gimbalLock(orientationOf(s), orderOf(s)) / DEG;
}

/**
 * Below this distance from lock (degrees) the lesson calls the gimbal locked: the status, the
 * panels and the degrees-of-freedom meter all use this one margin (src/equations/euler.ts).
 */
export const LOCKED_BELOW = LOCK_MARGIN_DEG;
/** Below this (degrees) it warns that the gimbal is close to lock. */
export const NEAR_BELOW = 15;

/** `(a + 180) mod 360 − 180`, in (−180, 180]. */
export function wrapDegrees(a: number): number {
  const w = ((((a + 180) % 360) + 360) % 360) - 180;
  return w === -180 ? 180 : w;
}

function distance(a: readonly number[], b: readonly number[]): number {
  let s = 0;
  for (let i = 0; i < 3; i++) s += Math.abs(wrapDegrees((a[i] ?? 0) - (b[i] ?? 0)));
  return s;
}

/**
 * The ring angles (degrees) that give orientation `q` in `order` and are closest to `previous`:
 * what the gimbal's motors must do to follow `q`. Each orientation has two angle sets, (a, b, c)
 * and (a + 180°, 180° − b, c + 180°); at lock only a sum or a difference of the outer and inner
 * angles is fixed, and the outer angle is kept where it was.
 */
export function followAngles(
  q: Quat,
  previous: readonly [number, number, number],
  order: GimbalOrder = 'XYZ',
): [number, number, number] {
  const raw: EulerAngles = toEuler(q, order);
  const [a, b, g] = raw.map((r) => r / DEG) as [number, number, number];
  if (Math.abs(Math.abs(b) - 90) < 1e-7) {
    // Exactly locked: the outer and inner rings turn about one axis, so only a + s·g is fixed,
    // with s = ±1 by order and by the sign of b. (The tolerance is rounding's, not the lesson's
    // lock margin: within the margin the angles are still determined, only badly.) s is found
    // by trying it rather than by a table of the twelve sequences' signs.
    const keep = previous[0];
    const turned = fromEuler([(a + 10) * DEG, b * DEG, (g - 10) * DEG], order);
    const s = rotationDistance(turned, q) < 1e-6 ? 1 : -1;
    return [keep, b, wrapDegrees(g + s * (a - keep))];
  }
  const one: [number, number, number] = [wrapDegrees(a), b, wrapDegrees(g)];
  const two: [number, number, number] = [
    wrapDegrees(a + 180),
    wrapDegrees(180 - b),
    wrapDegrees(g + 180),
  ];
  return distance(one, previous) <= distance(two, previous) ? one : two;
}

/**
 * The world direction no ring can turn about at lock: perpendicular to the outer axle and the
 * middle axle (the outer turn of the second axis), i.e. the outer turn of the third axis. At lock
 * the inner axle lies along the outer one as well.
 */
export function lostAxisOf(s: GimbalState): Vec3 {
  const [outer, , third] = conventionOf(s).axes;
  return rotateVector(fromAxisAngle(UNIT[outer], s.alpha * DEG), UNIT[third]);
}

const UNIT: Readonly<Record<'x' | 'y' | 'z', Vec3>> = {
  x: { x: 1, y: 0, z: 0 },
  y: { x: 0, y: 1, z: 0 },
  z: { x: 0, y: 0, z: 1 },
};

/**
 * The degrees of freedom the three rings give at `s`: the rank of the map from the three angle
 * rates to the airplane's angular velocity (its 3×3 Jacobian, from the math module), counted
 * from its smallest singular value. That value is √2 sin(d/2) at a distance d from lock, so the
 * rank drops to 2 exactly where the status says locked. `smallest` is shown beside it.
 */
export function freedomOf(s: GimbalState): { rank: 2 | 3; smallest: number } {
  const smallest = singularValues(eulerJacobian(anglesOf(s), orderOf(s)))[2];
  const threshold = Math.SQRT2 * Math.sin((LOCKED_BELOW * DEG) / 2);
  return { rank: smallest < threshold ? 2 : 3, smallest };
}
