/**
 * §3 and §4.1, matrices and Euler angles: §3.1 R_x, R_y, R_z and the axis–angle quaternion,
 * §3.2 R (proper Euler ZXZ), §4.1 R (Tait–Bryan XYZ) and its β = π/2 gimbal-lock form.
 * Every check compares the paper's formula with the math module's `toMatrix` / `fromEuler` /
 * `fromAxisAngle`, which are tested against scipy.
 */
import { fromAxisAngle, fromEuler, toMatrix, vec3 } from '../math';
import type { Mat3, Vec3 } from '../math';
import { checkResidual, matDistance, quatDistance } from './check';
import {
  correctAxisAngle,
  correctLockedR,
  correctProperEulerR,
  correctTaitBryanR,
  printedAxisAngle,
  printedLockedR,
  printedProperEulerR,
  printedRz,
  printedTaitBryanR,
  rxMatrix,
  ryMatrix,
  rzMatrix,
  simplifiedLockedR,
  transpose3,
} from './forms';
import { angleTex, matCells, matTex, num, quatTex } from './format';
import type { EquationView } from './types';

export type Axis = 'x' | 'y' | 'z';

const AXES: Record<Axis, Vec3> = { x: vec3(1, 0, 0), y: vec3(0, 1, 0), z: vec3(0, 0, 1) };

const SYMBOLIC_AXIS: Record<Axis, readonly string[]> = {
  x: [
    '1',
    '0',
    '0',
    '0',
    String.raw`\cos(\theta)`,
    String.raw`-\sin(\theta)`,
    '0',
    String.raw`\sin(\theta)`,
    String.raw`\cos(\theta)`,
  ],
  y: [
    String.raw`\cos(\theta)`,
    '0',
    String.raw`\sin(\theta)`,
    '0',
    '1',
    '0',
    String.raw`-\sin(\theta)`,
    '0',
    String.raw`\cos(\theta)`,
  ],
  z: [
    String.raw`\cos(\theta)`,
    String.raw`-\sin(\theta)`,
    '0',
    String.raw`\sin(\theta)`,
    String.raw`\cos(\theta)`,
    '0',
    '0',
    '0',
    '1',
  ],
};

const PRINTED_RZ_CELLS = [
  String.raw`\cos(\theta)`,
  String.raw`\sin(\theta)`,
  '0',
  String.raw`-\sin(\theta)`,
  String.raw`\cos(\theta)`,
  '0',
  '0',
  '0',
  '1',
];

/**
 * §3.1 `R_x(θ)`, `R_y(θ)` or `R_z(θ)`, active (`v' = R v`), compared with the math module's matrix
 * of the rotation by θ about that axis. The printed `R_z` (E7) is the passive matrix and fails by
 * 2√2 |sin θ| (it cannot fail at the paper's 180° example, where sin θ = 0).
 */
export function axisMatrix(axis: Axis, theta: number): EquationView {
  const name = `R_${axis}`;
  const formula = axis === 'x' ? rxMatrix(theta) : axis === 'y' ? ryMatrix(theta) : rzMatrix(theta);
  const reference = toMatrix(fromAxisAngle(AXES[axis], theta));
  const substituted = (m: Mat3) => String.raw`${name}(${angleTex(theta)}) = ${matTex(m)}`;
  const view: EquationView = {
    id: `s31-r${axis}`,
    label: `§3.1 ${name}(θ)`,
    title: `Rotation about the ${axis}-axis`,
    symbolic: String.raw`${name}(\theta) = ${matCells(SYMBOLIC_AXIS[axis])}`,
    substituted: substituted(formula),
    check: checkResidual(matDistance(formula, reference)),
  };
  if (axis !== 'z') return view;
  const printed = printedRz(theta);
  return {
    ...view,
    notes: [
      'Active: R_z(θ) turns a vector by +θ about z (right-handed), like the printed R_x and R_y.',
    ],
    erratum: {
      id: 'E7',
      printedNote: String.raw`R_z(\theta) = ${matCells(PRINTED_RZ_CELLS)}\ \text{(passive)}`,
      printed: {
        symbolic: String.raw`R_z(\theta) = ${matCells(PRINTED_RZ_CELLS)}`,
        substituted: substituted(printed),
        check: checkResidual(matDistance(printed, reference)),
      },
    },
  };
}

/**
 * §3.1, the quaternion of the rotation by α about the axis β = ⟨βx, βy, βz⟩ (E8, corrected):
 * `q = cos(α/2) + sin(α/2)(βx i + βy j + βz k)` with ‖β‖ = 1, compared with the math module's
 * `fromAxisAngle` (which normalises β, so a non-unit β fails the check). The printed form puts βx
 * on k and fails by sin(α/2)|βz − βx|.
 */
export function axisAngleQuat(beta: Vec3, alpha: number): EquationView {
  const formula = correctAxisAngle(beta, alpha);
  const wrong = printedAxisAngle(beta, alpha);
  const nonzero = beta.x !== 0 || beta.y !== 0 || beta.z !== 0;
  const reference = nonzero ? fromAxisAngle(beta, alpha) : null;
  const residual = (q: typeof formula) => (reference ? quatDistance(q, reference) : Number.NaN);
  const given = String.raw`\alpha = ${angleTex(alpha)}, \quad \beta = \langle ${num(beta.x)}, ${num(beta.y)}, ${num(beta.z)} \rangle`;
  const half = String.raw`\tfrac{\alpha}{2}`;
  const symbolic = (last: string) =>
    String.raw`\mathbf{q} = \cos\left(${half}\right) + \sin\left(${half}\right)\beta_x \mathbf{i} + \sin\left(${half}\right)\beta_y \mathbf{j} + \sin\left(${half}\right)${last} \mathbf{k}`;
  const substituted = (q: typeof formula) =>
    String.raw`\begin{aligned} &${given} \\ \mathbf{q} &= ${quatTex(q)} \end{aligned}`;
  return {
    id: 's31-axis-angle',
    label: '§3.1 axis–angle',
    title: 'Quaternion of a rotation by α about β',
    symbolic: `${symbolic(String.raw`\beta_z`)}, \\quad \\|\\beta\\| = 1`,
    substituted: substituted(formula),
    check: checkResidual(residual(formula)),
    notes: ['β must be a unit vector; the rotation turns by α, the quaternion uses α/2.'],
    erratum: {
      id: 'E8',
      printedNote: String.raw`\ldots + \sin\left(\tfrac{\alpha}{2}\right)\beta_x \mathbf{k}`,
      printed: {
        symbolic: symbolic(String.raw`\beta_x`),
        substituted: substituted(wrong),
        check: checkResidual(residual(wrong)),
      },
    },
  };
}

const c = (a: string) => String.raw`\cos ${a}`;
const s = (a: string) => String.raw`\sin ${a}`;
const [PHI, THETA, PSI] = [String.raw`\phi`, String.raw`\theta`, String.raw`\psi`];

const PROPER_CORRECT_CELLS = [
  `${c(PSI)} ${c(PHI)} - ${c(THETA)} ${s(PHI)} ${s(PSI)}`,
  `${c(PSI)} ${s(PHI)} + ${c(THETA)} ${c(PHI)} ${s(PSI)}`,
  `${s(PSI)} ${s(THETA)}`,
  `-${s(PSI)} ${c(PHI)} - ${c(THETA)} ${s(PHI)} ${c(PSI)}`,
  `-${s(PSI)} ${s(PHI)} + ${c(THETA)} ${c(PHI)} ${c(PSI)}`,
  `${c(PSI)} ${s(THETA)}`,
  `${s(THETA)} ${s(PHI)}`,
  `-${s(THETA)} ${c(PHI)}`,
  c(THETA),
];

const PROPER_PRINTED_CELLS = [
  `${c(PSI)} ${c(PHI)} - ${c(THETA)} ${s(PHI)} ${s(PSI)}`,
  `${c(PSI)} ${s(THETA)} + ${c(THETA)} ${c(PHI)} ${s(PSI)}`,
  `${s(PSI)} ${s(THETA)}`,
  `-${s(PSI)} ${c(PHI)} - ${c(THETA)} ${s(PHI)} ${c(PSI)}`,
  `-${s(PSI)} ${s(PHI)} + ${c(THETA)} ${c(PHI)} ${s(PSI)}`,
  `${c(PSI)} ${s(THETA)}`,
  `${s(THETA)} ${s(PHI)}`,
  `-${s(THETA)} ${c(THETA)}`,
  c(THETA),
];

/**
 * §3.2 R for proper Euler angles (φ, θ, ψ), corrected (E9): `R = x3 x2 x1`, the passive ZXZ matrix,
 * with the printed matrix's three slips fixed. Its transpose is the active `R_z(φ) R_x(θ) R_z(ψ)`,
 * so the check compares it with the transpose of the math module's `toMatrix(fromEuler(·, 'ZXZ'))`.
 */
export function properEulerR(phi: number, theta: number, psi: number): EquationView {
  const reference = transpose3(toMatrix(fromEuler([phi, theta, psi], 'ZXZ')));
  const formula = correctProperEulerR(phi, theta, psi);
  const wrong = printedProperEulerR(phi, theta, psi);
  const given = String.raw`(\phi, \theta, \psi) = (${angleTex(phi)}, ${angleTex(theta)}, ${angleTex(psi)})`;
  return {
    id: 's32-r',
    label: '§3.2 R',
    title: 'Proper Euler angles to a rotation matrix',
    symbolic: String.raw`R = x_3 x_2 x_1 = ${matCells(PROPER_CORRECT_CELLS)}`,
    substituted: String.raw`${given}: \quad R = ${matTex(formula)}`,
    check: checkResidual(matDistance(formula, reference)),
    notes: [
      'x₁, x₂, x₃ are passive (frame) rotations, so R = x₃x₂x₁ is passive; its transpose is the active R_z(φ) R_x(θ) R_z(ψ).',
    ],
    erratum: {
      id: 'E9',
      printedNote: String.raw`R = x_1 x_2 x_3 \text{ with } R_{12} = \cos\psi\sin\theta + \ldots,\ R_{22} = \ldots\cos\phi\sin\psi,\ R_{32} = -\sin\theta\cos\theta`,
      printed: {
        symbolic: String.raw`R = x_1 x_2 x_3 = ${matCells(PROPER_PRINTED_CELLS)}`,
        substituted: String.raw`${given}: \quad R = ${matTex(wrong)}`,
        check: checkResidual(matDistance(wrong, reference)),
      },
    },
  };
}

const [AL, BE, GA] = [String.raw`\alpha`, String.raw`\beta`, String.raw`\gamma`];

function taitBryanCells(r21: string): string[] {
  return [
    `${c(BE)} ${c(GA)}`,
    `-${s(GA)} ${c(BE)}`,
    s(BE),
    r21,
    `-${s(GA)} ${s(AL)} ${s(BE)} + ${c(AL)} ${c(GA)}`,
    `-${c(BE)} ${s(AL)}`,
    `-${s(BE)} ${c(GA)} ${c(AL)} + ${s(AL)} ${s(GA)}`,
    `${s(GA)} ${s(BE)} ${c(AL)} + ${s(AL)} ${c(GA)}`,
    `${c(AL)} ${c(BE)}`,
  ];
}

/**
 * §4.1 R for Tait–Bryan angles (α, β, γ), corrected (E10): `R = R_x(α) R_y(β) R_z(γ)` (active,
 * intrinsic X-Y′-Z″, scipy "XYZ") with `R21 = sin α sin β cos γ + cos α sin γ`, compared with the
 * math module's `toMatrix(fromEuler([α, β, γ], 'XYZ'))`. The printed R21 has cos α for sin α.
 */
export function taitBryanR(alpha: number, beta: number, gamma: number): EquationView {
  const reference = toMatrix(fromEuler([alpha, beta, gamma], 'XYZ'));
  const formula = correctTaitBryanR(alpha, beta, gamma);
  const wrong = printedTaitBryanR(alpha, beta, gamma);
  const given = String.raw`(\alpha, \beta, \gamma) = (${angleTex(alpha)}, ${angleTex(beta)}, ${angleTex(gamma)})`;
  return {
    id: 's41-r',
    label: '§4.1 R',
    title: 'Tait–Bryan angles to a rotation matrix',
    symbolic: String.raw`R = R_x(\alpha) R_y(\beta) R_z(\gamma) = ${matCells(taitBryanCells(`${s(AL)} ${s(BE)} ${c(GA)} + ${c(AL)} ${s(GA)}`))}`,
    substituted: String.raw`${given}: \quad R = ${matTex(formula)}`,
    check: checkResidual(matDistance(formula, reference)),
    erratum: {
      id: 'E10',
      printedNote: String.raw`R_{21} = \sin\beta\cos\alpha\cos\gamma + \cos\alpha\sin\gamma`,
      printed: {
        symbolic: String.raw`R = ${matCells(taitBryanCells(`${s(BE)} ${c(AL)} ${c(GA)} + ${c(AL)} ${s(GA)}`))}`,
        substituted: String.raw`${given}: \quad R = ${matTex(wrong)}`,
        check: checkResidual(matDistance(wrong, reference)),
      },
    },
  };
}

function lockedCells(r21: string): string[] {
  return [
    '0',
    '0',
    '1',
    r21,
    `-${s(GA)} ${s(AL)} + ${c(AL)} ${c(GA)}`,
    '0',
    `-${c(GA)} ${c(AL)} + ${s(AL)} ${s(GA)}`,
    `${s(GA)} ${c(AL)} + ${s(AL)} ${c(GA)}`,
    '0',
  ];
}

/**
 * §4.1, R at β = π/2 (gimbal lock), corrected (E11): `R21 = sin α cos γ + cos α sin γ`, which
 * simplifies to the paper's `[[0, 0, 1], [sin(α+γ), cos(α+γ), 0], [−cos(α+γ), sin(α+γ), 0]]`. The
 * check compares the line with the math module's matrix at β = π/2; the printed line (R21 =
 * cos α cos γ + cos α sin γ) fails, although the simplified matrix after it is right.
 */
export function lockedR(alpha: number, gamma: number): EquationView {
  const reference = toMatrix(fromEuler([alpha, Math.PI / 2, gamma], 'XYZ'));
  const formula = correctLockedR(alpha, gamma);
  const wrong = printedLockedR(alpha, gamma);
  const simple = simplifiedLockedR(alpha, gamma);
  const given = String.raw`\beta = \tfrac{\pi}{2},\ (\alpha, \gamma) = (${angleTex(alpha)}, ${angleTex(gamma)})`;
  const simplified = String.raw`\begin{bmatrix} 0 & 0 & 1 \\ \sin(\alpha + \gamma) & \cos(\alpha + \gamma) & 0 \\ -\cos(\alpha + \gamma) & \sin(\alpha + \gamma) & 0 \end{bmatrix}`;
  return {
    id: 's41-lock',
    label: '§4.1 R, β = π/2',
    title: 'Gimbal lock: only α + γ matters',
    symbolic: String.raw`R = ${matCells(lockedCells(`${s(AL)} ${c(GA)} + ${c(AL)} ${s(GA)}`))} = ${simplified}`,
    substituted: String.raw`${given}: \quad R = ${matTex(formula)}, \quad \alpha + \gamma = ${angleTex(alpha + gamma)}`,
    check: checkResidual(Math.max(matDistance(formula, reference), matDistance(simple, reference))),
    erratum: {
      id: 'E11',
      printedNote: String.raw`R_{21} = \cos\alpha\cos\gamma + \cos\alpha\sin\gamma`,
      printed: {
        symbolic: String.raw`R = ${matCells(lockedCells(`${c(AL)} ${c(GA)} + ${c(AL)} ${s(GA)}`))}`,
        substituted: String.raw`${given}: \quad R = ${matTex(wrong)}`,
        check: checkResidual(matDistance(wrong, reference)),
      },
    },
  };
}
