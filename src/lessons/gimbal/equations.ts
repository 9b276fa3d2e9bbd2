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
} from '../../equations/forms';
import { fromEuler, gimbalLock, toEuler, toMatrix } from '../../math';
import type { Quat } from '../../math';
import {
  DEG,
  LOCKED_BELOW,
  SEQ,
  anglesOf,
  orientationOf,
  wrapDegrees,
  type GimbalState,
} from './state';

const T = String.raw;

const deg = (rad: number): string => `${Number((rad / DEG).toFixed(2))}°`.replace(/^-/, '\u2212');

/** §4.1 R(α, β, γ) = R_x(α) R_y(β) R_z(γ), corrected R21 (E10). */
export function rPanel(s: GimbalState): EquationView {
  const [alpha, beta, gamma] = anglesOf(s);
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
    ],
  };
}

/** §4.1 R at β = π/2 with the scene's α and γ (E11), and whether the scene is there now. */
export function lockPanel(s: GimbalState): EquationView {
  const [alpha, beta, gamma] = anglesOf(s);
  const view = lockedR(alpha, gamma);
  const here = Math.abs(Math.abs(beta) - Math.PI / 2) < 1e-9;
  const note =
    here && beta > 0
      ? 'β is 90° now: this is the airplane’s matrix. Move α or γ and only α + γ changes.'
      : here
        ? 'β is −90° now, the other lock: there R depends only on α − γ.'
        : `β is ${deg(beta)} now; this panel keeps β = 90° and uses the α and γ of the sliders. Press “Lock: β = 90°” to see it in the scene.`;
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
    notes: [note],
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
  recovered: readonly [number, number, number] = toEuler(q, SEQ),
): EquationView {
  const [alpha, beta, gamma] = anglesOf(s);
  const back = fromEuler(recovered, SEQ);
  const residual = Math.max(rotationDistance(back, q), matDistance(toMatrix(back), toMatrix(q)));
  const distance = gimbalLock(q, SEQ);
  const [ra, rb, rg] = recovered;
  const notes: string[] = [];
  if (distance / DEG < LOCKED_BELOW) {
    const same = [ra!, rb!, rg!].every(
      (r, i) => Math.abs(wrapDegrees((r - [alpha, beta, gamma][i]!) / DEG)) < 1e-6,
    );
    notes.push(
      `Locked (within ${LOCKED_BELOW}° of β = ±90°): q is an ordinary unit quaternion, but the angles that come back are (${deg(ra!)}, ${deg(rb!)}, ${deg(rg!)})${same ? ', and the least change of q would swing α and γ far from them' : ', not the ones you set'}. Only α ${beta > 0 ? '+' : '−'} γ = ${deg(beta > 0 ? alpha + gamma : alpha - gamma)} is well defined; the split is arbitrary.`,
    );
  } else {
    notes.push(
      `${deg(distance)} from lock (locked below ${LOCKED_BELOW}°): the angles come back (up to the equivalent set α + 180°, 180° − β, γ + 180°).`,
    );
  }
  notes.push(
    'The paper says gimbal lock is inherent to rotation matrices. It belongs to three-angle parametrisations and to physical gimbals: neither R nor q has a singularity; converting them to Euler angles brings it back.',
  );
  return {
    id: 's41-quat',
    label: '§4.1 q',
    title: 'The orientation as a quaternion: no singularity',
    symbolic: T`\begin{aligned} \mathbf{q} &= \mathbf{q}_x(\alpha)\,\mathbf{q}_y(\beta)\,\mathbf{q}_z(\gamma) \\ \to (\alpha, \beta, \gamma) &\to \mathbf{q}' = \mathbf{q}_x(\alpha)\,\mathbf{q}_y(\beta)\,\mathbf{q}_z(\gamma) = \pm\mathbf{q} \end{aligned}`,
    substituted: T`\begin{aligned} \mathbf{q} &= ${quatTex(q)} \\ \to (\alpha, \beta, \gamma) &= (${angleTex(ra!)}, ${angleTex(rb!)}, ${angleTex(rg!)}) \\ \to \mathbf{q}' &= ${quatTex(back)} \end{aligned}`,
    check: checkResidual(residual),
    notes,
  };
}

/** The reading column's panels, in the paper's order. */
export function textPanels(s: GimbalState): EquationView[] {
  return [rPanel(s), lockPanel(s), quaternionPanel(s)];
}

/**
 * The key panel beside the scene (and alone in embed mode): the airplane's matrix from the three
 * ring matrices, compared with the math module. It carries no erratum; §4.1 R in the text does.
 */
export function keyPanel(s: GimbalState): EquationView {
  const view = taitBryanR(...anglesOf(s));
  return {
    id: 'key-r',
    label: 'R(α, β, γ)',
    title: 'The airplane’s rotation',
    symbolic: T`R = R_x(\alpha)\,R_y(\beta)\,R_z(\gamma)`,
    substituted: T`R = ${matTex(toMatrix(orientationOf(s)))}`,
    check: view.check,
  };
}

export function keyPanels(s: GimbalState): EquationView[] {
  return [keyPanel(s)];
}
