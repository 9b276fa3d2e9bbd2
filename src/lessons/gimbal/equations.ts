/**
 * The §4.1 lesson's panels, in the paper's order: the Tait–Bryan R(α, β, γ) (E10), R at β = π/2
 * (E11) with its simplified α + γ form, and the orientation as a quaternion, which has no
 * singularity: converting it back to angles is what brings gimbal lock back (P8).
 */
import {
  angleTex,
  checkResidual,
  lockedR,
  matDistance,
  matTex,
  quatTex,
  rotationDistance,
  taitBryanR,
  type EquationView,
} from '../../equations';
import {
  correctLockedR,
  correctTaitBryanR,
  printedLockedR,
  printedTaitBryanR,
  rxMatrix,
  ryMatrix,
  rzMatrix,
} from '../../equations/forms';
import { fromEuler, gimbalLock, multiplyMatrices, toEuler, toMatrix } from '../../math';
import type { Mat3, Quat } from '../../math';
import {
  DEG,
  LOCKED_BELOW,
  anglesOf,
  conventionOf,
  orderOf,
  orientationOf,
  wrapDegrees,
  type GimbalState,
} from './state';

const T = String.raw;

const deg = (rad: number): string => `${Number((rad / DEG).toFixed(2))}°`.replace(/^-/, '\u2212');

/**
 * The paper's (α, β, γ), radians: the rings' own angles in its XYZ order; in the aircraft's ZYX,
 * the XYZ angles of the same orientation, which §4.1's panels then read.
 */
function paperAngles(s: GimbalState): [number, number, number] {
  return orderOf(s) === 'XYZ' ? anglesOf(s) : toEuler(orientationOf(s), 'XYZ');
}

/** In ZYX, the note that says the panel reads the rings in the paper's order. */
function readAs(s: GimbalState): string[] {
  if (orderOf(s) === 'XYZ') return [];
  const [a, b, g] = paperAngles(s);
  return [
    `The rings are in the aircraft’s ZYX order; this panel is the paper’s XYZ reading of the same orientation: (α, β, γ) = (${deg(a)}, ${deg(b)}, ${deg(g)}).`,
  ];
}
/** §4.1 R(α, β, γ) = R_x(α) R_y(β) R_z(γ), corrected R21 (E10). */
export function rPanel(s: GimbalState): EquationView {
  const [alpha, beta, gamma] = paperAngles(s);
  const view = taitBryanR(alpha, beta, gamma);
  // Stacked rather than on one line, so the panel fits a phone without scrolling.
  const given = T`(\alpha, \beta, \gamma) = (${angleTex(alpha)}, ${angleTex(beta)}, ${angleTex(gamma)})`;
  const stacked = (m: readonly number[]) =>
    T`\begin{aligned} &${given} \\ R &= ${matTex(m)} \end{aligned}`;
  return {
    ...view,
    substituted: stacked(correctTaitBryanR(alpha, beta, gamma)),
    erratum: view.erratum && {
      ...view.erratum,
      printed: {
        ...view.erratum.printed,
        substituted: stacked(printedTaitBryanR(alpha, beta, gamma)),
      },
    },
    notes: [
      'Active and intrinsic: the outer ring turns by α about x, the middle ring by β about the turned y′, the inner ring by γ about the twice-turned z″ (scipy “XYZ”).',
      ...readAs(s),
    ],
  };
}

/** §4.1 R at β = π/2 with the scene's α and γ (E11), and whether the scene is there now. */
export function lockPanel(s: GimbalState): EquationView {
  const [alpha, beta, gamma] = paperAngles(s);
  const view = lockedR(alpha, gamma);
  const here = Math.abs(Math.abs(beta) - Math.PI / 2) < 1e-9;
  const note =
    here && beta > 0
      ? 'β is 90° now: this is the airplane’s matrix. Move α or γ and only α + γ changes.'
      : here
        ? 'β is −90° now, the other lock: there R depends only on α − γ.'
        : orderOf(s) === 'XYZ'
          ? `β is ${deg(beta)} now; this panel keeps β = 90° and uses the α and γ of the sliders. Press “Lock: β = 90°” to see it in the scene.`
          : `β is ${deg(beta)} now; this panel keeps β = 90° and uses the α and γ of the paper’s reading of the airplane. The aircraft gimbal locks at θ = ±90°: press “Lock: θ = 90°”.`;
  // Stacked rather than on one line, so the panel fits the reading column without scrolling.
  const given = T`\beta = \tfrac{\pi}{2},\ (\alpha, \gamma) = (${angleTex(alpha)}, ${angleTex(gamma)})`;
  const stacked = (m: readonly number[], sum: boolean) =>
    T`\begin{aligned} &${given} \\ R &= ${matTex(m)}${sum ? T` \\ \alpha + \gamma &= ${angleTex(alpha + gamma)}` : ''} \end{aligned}`;
  const [head, simplified] = splitSymbolic(view.symbolic);
  return {
    ...view,
    symbolic: simplified
      ? T`\begin{aligned} ${head} \\ &= ${simplified} \end{aligned}`
      : view.symbolic,
    substituted: stacked(correctLockedR(alpha, gamma), true),
    notes: [note, ...readAs(s)],
    erratum: view.erratum && {
      ...view.erratum,
      printed: {
        ...view.erratum.printed,
        substituted: stacked(printedLockedR(alpha, gamma), false),
      },
    },
  };
}

/** Splits `R = A = B` at its last top-level ` = \begin{bmatrix}` into `R &= A` and `B`. */
function splitSymbolic(tex: string): [string, string | null] {
  const cut = tex.lastIndexOf(' = \\begin{bmatrix}');
  const first = tex.indexOf(' = ');
  if (cut <= first) return [tex, null];
  return [`${tex.slice(0, first)} &= ${tex.slice(first + 3, cut)}`, tex.slice(cut + 3)];
}

/**
 * The orientation as a quaternion, and the angles recovered from it. The round trip always holds,
 * at lock too: the quaternion (like the matrix) has no singularity. At lock only α + γ comes back,
 * which is a property of the three angles, not of q or R. `recovered` defaults to the math module's
 * `toEuler`; a test passes wrong angles to see the check fail.
 */
export function quaternionPanel(
  s: GimbalState,
  q: Quat = orientationOf(s),
  recovered: readonly [number, number, number] = toEuler(q, orderOf(s)),
): EquationView {
  const order = orderOf(s);
  const { axes, names, tex } = conventionOf(s);
  const [n1, n2, n3] = names;
  const angles = anglesOf(s);
  const back = fromEuler(recovered, order);
  const residual = Math.max(rotationDistance(back, q), matDistance(toMatrix(back), toMatrix(q)));
  const distance = gimbalLock(q, order);
  const [ra, rb, rg] = recovered;
  const notes: string[] = [];
  if (distance / DEG < LOCKED_BELOW) {
    const same = [ra!, rb!, rg!].every(
      (r, i) => Math.abs(wrapDegrees((r - angles[i]!) / DEG)) < 1e-6,
    );
    // Which combination survives: turn the outer ring one way and the inner ring the same way or
    // the other, and see which leaves q nearer where it was (near lock, neither leaves it exactly).
    const here = fromEuler(angles, order);
    const sum =
      rotationDistance(fromEuler([angles[0] + 0.1, angles[1], angles[2] - 0.1], order), here) <
      rotationDistance(fromEuler([angles[0] + 0.1, angles[1], angles[2] + 0.1], order), here);
    const combined = sum ? angles[0] + angles[2] : angles[0] - angles[2];
    notes.push(
      `Locked (within ${LOCKED_BELOW}° of ${n2} = ±90°): q is an ordinary unit quaternion, but the angles that come back are (${deg(ra!)}, ${deg(rb!)}, ${deg(rg!)})${same ? `, and the least change of q would swing ${n1} and ${n3} far from them` : ', not the ones you set'}. Only ${n1} ${sum ? '+' : '−'} ${n3} = ${deg(combined)} is well defined; the split is arbitrary.`,
    );
  } else {
    notes.push(
      `${deg(distance)} from lock (locked below ${LOCKED_BELOW}°): the angles come back (up to the equivalent set ${n1} + 180°, 180° − ${n2}, ${n3} + 180°).`,
    );
  }
  notes.push(
    'The paper says gimbal lock is inherent to rotation matrices. It belongs to three-angle parametrisations and to physical gimbals: neither R nor q has a singularity; converting them to Euler angles brings it back.',
  );
  const [t1, t2, t3] = tex;
  const product = T`\mathbf{q}_${axes[0]}(${t1})\,\mathbf{q}_${axes[1]}(${t2})\,\mathbf{q}_${axes[2]}(${t3})`;
  const triple = T`(${t1}, ${t2}, ${t3})`;
  return {
    id: 's41-quat',
    label: '§4.1 q',
    title: 'The orientation as a quaternion: no singularity',
    symbolic: T`\begin{aligned} \mathbf{q} &= ${product} \\ \to ${triple} &\to \mathbf{q}' = ${product} = \pm\mathbf{q} \end{aligned}`,
    substituted: T`\begin{aligned} \mathbf{q} &= ${quatTex(q)} \\ \to ${triple} &= (${angleTex(ra!)}, ${angleTex(rb!)}, ${angleTex(rg!)}) \\ \to \mathbf{q}' &= ${quatTex(back)} \end{aligned}`,
    check: checkResidual(residual),
    notes,
  };
}

/** The reading column's panels, in the paper's order. */
export function textPanels(s: GimbalState): EquationView[] {
  return [rPanel(s), lockPanel(s), quaternionPanel(s)];
}

const ONE_AXIS: Readonly<Record<'x' | 'y' | 'z', (t: number) => Mat3>> = {
  x: rxMatrix,
  y: ryMatrix,
  z: rzMatrix,
};

/**
 * The key panel beside the scene (and alone in embed mode): the airplane's matrix as the product
 * of the three ring matrices in the order in use, checked against the math module's matrix of the
 * orientation. It carries no erratum; §4.1 R in the text does.
 */
export function keyPanel(s: GimbalState): EquationView {
  const { axes, tex, order } = conventionOf(s);
  const angles = anglesOf(s);
  const rings = axes.map((axis, i) => ONE_AXIS[axis](angles[i]!));
  const product = multiplyMatrices(multiplyMatrices(rings[0]!, rings[1]!), rings[2]!);
  const reference = toMatrix(orientationOf(s));
  return {
    id: 'key-r',
    label: order === 'XYZ' ? 'R(α, β, γ)' : 'R(ψ, θ, φ)',
    title: order === 'XYZ' ? 'The airplane’s rotation' : 'The airplane’s rotation, aircraft order',
    symbolic: T`R = R_${axes[0]}(${tex[0]})\,R_${axes[1]}(${tex[1]})\,R_${axes[2]}(${tex[2]})`,
    substituted: T`R = ${matTex(product)}`,
    check: checkResidual(matDistance(product, reference)),
  };
}

export function keyPanels(s: GimbalState): EquationView[] {
  return [keyPanel(s)];
}
