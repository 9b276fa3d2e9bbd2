/**
 * The §3 lesson's equation panels, in the paper's order, as pure functions of the lesson state.
 * The paper's own equations come from src/equations (§3.1 R_x, R_y, R_z with E7, the axis–angle
 * quaternion with E8, §3.2 R with E9); the lesson adds the views the paper only states in words
 * (the 180° example, the active ZXZ product, recovering the angles, R⁻¹ = Rᵀ, −q), each with a
 * check that compares the formula with the math module and can fail.
 */
import {
  formatPlain,
  num,
  angleTex,
  axisAngleQuat,
  axisMatrix,
  checkResidual,
  matDistance,
  matTex,
  properEulerR,
  pureTex,
  quatDistance,
  quatTex,
  rotationDistance,
  worst,
  type EquationView,
} from '../../equations';
import {
  correctProperEulerR,
  printedProperEulerR,
  rxMatrix,
  ryMatrix,
  rzMatrix,
} from '../../equations/forms';
import {
  angleBetweenRotations,
  conjugate,
  fromAxisAngle,
  fromEuler,
  fromMatrix,
  length,
  multiply,
  multiplyMatrices,
  negate,
  normalize3,
  otherConvention,
  rotateVector,
  toEuler,
  toMatrix,
  transpose,
  vectorPart,
} from '../../math';
import type { EulerAngles, Mat3, Quat, Vec3 } from '../../math';
import {
  DEG,
  angleNames,
  anglesOf,
  isExtrinsic,
  orderOf,
  rotationOf,
  swappedRotation,
  type EulerState,
  type Sequence,
} from './state';

const T = String.raw;
const IDENTITY: Mat3 = [1, 0, 0, 0, 1, 0, 0, 0, 1];
const TWO_PI = 2 * Math.PI;

/** The paper's active single-axis matrix (§3.1, R_z corrected) for one axis letter. */
export function axisMatrixOf(axis: 'x' | 'y' | 'z', angle: number): Mat3 {
  return axis === 'x' ? rxMatrix(angle) : axis === 'y' ? ryMatrix(angle) : rzMatrix(angle);
}

/**
 * The axis and angle of a quaternion *with its sign*: `fromAxisAngle(axis, angle)` is exactly `q`
 * (not −q), with angle in [0, 2π]. So q gives (u, α) and −q gives (−u, 2π − α).
 */
export function signedAxisAngle(q: Quat): { axis: Vec3; angle: number } {
  const v = vectorPart(q);
  const r = length(v);
  // The identity (and −1) have no axis; any axis will do, and k keeps the arc readable.
  if (r < 1e-15) return { axis: { x: 0, y: 0, z: 1 }, angle: q.w >= 0 ? 0 : TWO_PI };
  return { axis: normalize3(v), angle: 2 * Math.atan2(r, q.w) };
}

// -------------------------------------------------------------------------------------------
// §3.1
// -------------------------------------------------------------------------------------------

/**
 * The paper's 180° example: `R_x(0) R_y(0) R_z(180°) = R_x(180°) R_y(180°) R_z(0)`, both sides
 * multiplied out from the paper's matrices. At 180° the printed (passive) R_z agrees with the
 * corrected one, which is why this example cannot reveal E7.
 */
export function example180(): EquationView {
  const left = multiplyMatrices(multiplyMatrices(rxMatrix(0), ryMatrix(0)), rzMatrix(Math.PI));
  const right = multiplyMatrices(
    multiplyMatrices(rxMatrix(Math.PI), ryMatrix(Math.PI)),
    rzMatrix(0),
  );
  return {
    id: 's31-example',
    label: '§3.1 example',
    title: 'Two sets of angles, one rotation',
    symbolic: T`R_x(0^\circ)\,R_y(0^\circ)\,R_z(180^\circ) = R_x(180^\circ)\,R_y(180^\circ)\,R_z(0^\circ)`,
    substituted: T`\begin{aligned} R_x(0^\circ)R_y(0^\circ)R_z(180^\circ) &= ${matTex(left)} \\ R_x(180^\circ)R_y(180^\circ)R_z(0^\circ) &= ${matTex(right)} \end{aligned}`,
    check: checkResidual(matDistance(left, right)),
    notes: [
      'At 180° the paper’s printed R_z and the corrected one are the same matrix (sin 180° = 0), so this example cannot reveal E7: set θ away from 0° and 180° to see them differ.',
    ],
  };
}

/**
 * §3.1 R_x(θ) and R_y(θ) in one panel, as the paper prints them on one line; both are right as
 * printed. The check is the worse of the two.
 */
export function rxyPanel(theta: number): EquationView {
  const x = axisMatrix('x', theta);
  const y = axisMatrix('y', theta);
  return {
    id: 's31-rxy',
    label: '§3.1 R_x(θ), R_y(θ)',
    title: 'Rotations about the x- and y-axes',
    symbolic: T`\begin{aligned} ${x.symbolic.replace('=', '&=')} \\ ${y.symbolic.replace('=', '&=')} \end{aligned}`,
    substituted: T`\begin{aligned} ${x.substituted.replace('=', '&=')} \\ ${y.substituted.replace('=', '&=')} \end{aligned}`,
    check: worst(x.check, y.check),
  };
}

/** The two products of the 180° example, each as `product \\ = matrix` (for a static display). */
export function exampleProducts(): [string, string] {
  const left = multiplyMatrices(multiplyMatrices(rxMatrix(0), ryMatrix(0)), rzMatrix(Math.PI));
  const right = multiplyMatrices(
    multiplyMatrices(rxMatrix(Math.PI), ryMatrix(Math.PI)),
    rzMatrix(0),
  );
  return [
    T`\begin{gathered} R_x(0^\circ)\,R_y(0^\circ)\,R_z(180^\circ) \\ = ${matTex(left)} \end{gathered}`,
    T`\begin{gathered} R_x(180^\circ)\,R_y(180^\circ)\,R_z(0^\circ) \\ = ${matTex(right)} \end{gathered}`,
  ];
}

/** §3.1: R_x(θ) and R_y(θ), then R_z(θ) (E7), at the lesson's θ. */
export function axisPanels(s: EulerState): EquationView[] {
  const t = s.theta * DEG;
  return [rxyPanel(t), axisMatrix('z', t)];
}

/** The unit axis β of the axis–angle section (the typed axis, normalised). */
export function unitAxis(s: EulerState): Vec3 {
  return normalize3(s.axis);
}

/** §3.1 axis–angle quaternion (E8) at the lesson's α and (normalised) β. */
export function axisAnglePanels(s: EulerState): EquationView[] {
  const beta = unitAxis(s);
  const view = axisAngleQuat(beta, s.alpha * DEG);
  const typed = s.axis;
  const n = Math.hypot(typed.x, typed.y, typed.z);
  if (Math.abs(n - 1) < 1e-12) return [view];
  return [
    {
      ...view,
      notes: [
        ...(view.notes ?? []),
        `The axis you typed, (${[typed.x, typed.y, typed.z].map((c) => Number(c.toFixed(4))).join(', ')}), has length ${Number(n.toFixed(4))}; it is normalised before it goes into the formula.`,
      ],
    },
  ];
}

// -------------------------------------------------------------------------------------------
// §3.2
// -------------------------------------------------------------------------------------------

/** The model's rotation as ZXZ angles (φ, θ, ψ), radians: the sliders' when the sequence is ZXZ. */
export function zxzAngles(s: EulerState): EulerAngles {
  return s.seq === 'ZXZ' ? anglesOf(s) : toEuler(rotationOf(s), 'ZXZ');
}

/**
 * §3.2's active form: `R_z(φ) R_x(θ) R_z(ψ)`, multiplied out from the paper's (corrected) matrices
 * and compared with the math module's matrix of `fromEuler([φ, θ, ψ], 'ZXZ')`.
 */
export function activeZxz(angles: readonly [number, number, number]): EquationView {
  const [phi, theta, psi] = angles;
  const product = multiplyMatrices(multiplyMatrices(rzMatrix(phi), rxMatrix(theta)), rzMatrix(psi));
  const reference = toMatrix(fromEuler([phi, theta, psi], 'ZXZ'));
  return {
    id: 's32-active',
    label: '§3.2 active R',
    title: 'The same matrix, turning vectors',
    symbolic: T`R^{\mathsf{T}} = R_z(\phi)\,R_x(\theta)\,R_z(\psi), \qquad \mathbf{v}' = R^{\mathsf{T}}\mathbf{v}`,
    substituted: T`\begin{gathered} R_z(${angleTex(phi)})\,R_x(${angleTex(theta)})\,R_z(${angleTex(psi)}) \\ = ${matTex(product)} \end{gathered}`,
    check: checkResidual(matDistance(product, reference)),
    notes: [
      'x₁, x₂, x₃ turn the frame, so R turns the frame; its transpose turns the airplane by +φ about z, then +θ about the new x′, then +ψ about the new z″ (scipy “ZXZ”).',
    ],
  };
}

/** Two angles equal modulo 2π. */
function sameAngle(a: number, b: number): boolean {
  const d = Math.atan2(Math.sin(a - b), Math.cos(a - b));
  return Math.abs(d) < 1e-9;
}

/**
 * After §3.2, "not possible to unambiguously find which angles produced it" (P5): the ZXZ angles
 * recovered from the rotation. For θ ∈ (0, π) they are unique (mod 2π) and equal the angles set;
 * at θ = 0 or π only φ ± ψ is determined. `recovered` defaults to the math module's `toEuler`; a
 * test passes wrong angles to see the check fail.
 */
export function recoverZxz(
  angles: readonly [number, number, number],
  recovered: readonly [number, number, number] = toEuler(fromEuler(angles, 'ZXZ'), 'ZXZ'),
): EquationView {
  const [phi, theta, psi] = angles;
  const q = fromEuler(angles, 'ZXZ');
  const roundTrip = checkResidual(rotationDistance(fromEuler(recovered, 'ZXZ'), q));
  const st = Math.sin(theta);
  const interior = theta > 1e-9 && theta < Math.PI - 1e-9;
  const atLock = Math.abs(st) < 1e-9;
  const matches = recovered.every((r, i) => sameAngle(r, angles[i]!));
  const [rf, rt, rp] = recovered;
  const notes: string[] = [];
  let check = roundTrip;
  if (interior) {
    check = worst(
      roundTrip,
      checkResidual(
        matches ? 0 : Math.abs(rf! - phi) + Math.abs(rt! - theta) + Math.abs(rp! - psi),
      ),
    );
    notes.push(
      `θ = ${Number((theta / DEG).toFixed(2))}° is inside (0°, 180°): the angles are unique (mod 360°), and they come back exactly.`,
    );
  } else if (atLock) {
    const cosT = Math.cos(theta);
    const combo = cosT > 0 ? phi + psi : phi - psi;
    notes.push(
      `θ = ${Number((theta / DEG).toFixed(2))}°: the two z-rotations share one axis, so only φ ${cosT > 0 ? '+' : '−'} ψ = ${Number((((combo / DEG + 540) % 360) - 180).toFixed(2))}° (mod 360°) is determined. The split that comes back is one of infinitely many; the rotation is the same.`,
    );
  } else {
    notes.push(
      `θ = ${Number((theta / DEG).toFixed(2))}° is outside the paper’s range [0°, 180°]: the same rotation has θ = ${Number((rt! / DEG).toFixed(2))}°, with φ and ψ turned by 180°.`,
    );
  }
  notes.push('So the angles are ambiguous only where ZXZ locks (θ = 0° or 180°), not in general.');
  return {
    id: 's32-recover',
    label: '§3.2 inverse',
    title: 'Recovering the angles from R',
    symbolic: T`R \;\mapsto\; (\phi, \theta, \psi), \qquad \text{unique (mod } 2\pi) \text{ for } \theta \in (0, \pi)`,
    substituted: T`\begin{aligned} \text{set: } (\phi, \theta, \psi) &= (${angleTex(phi)}, ${angleTex(theta)}, ${angleTex(psi)}) \\ \text{recovered: } (\phi, \theta, \psi) &= (${angleTex(rf!)}, ${angleTex(rt!)}, ${angleTex(rp!)}) \end{aligned}`,
    check,
    notes,
  };
}

/** §3.2: the printed/corrected R (E9), its active transpose, and recovering the angles. */
export function properEulerPanels(s: EulerState): EquationView[] {
  const angles = zxzAngles(s);
  const built = properEulerR(...angles);
  // Stacked rather than on one line, so the panel fits a phone without scrolling.
  const [phi, theta, psi] = angles;
  const given = T`(\phi, \theta, \psi) = (${angleTex(phi)}, ${angleTex(theta)}, ${angleTex(psi)})`;
  const stacked = (m: Mat3) => T`\begin{aligned} &${given} \\ R &= ${matTex(m)} \end{aligned}`;
  const r: EquationView = {
    ...built,
    substituted: stacked(correctProperEulerR(phi, theta, psi)),
    erratum: built.erratum && {
      ...built.erratum,
      printed: {
        ...built.erratum.printed,
        substituted: stacked(printedProperEulerR(phi, theta, psi)),
      },
    },
  };
  const extra =
    s.seq === 'ZXZ'
      ? []
      : [
          `The model’s angles are ${s.seq}; here they are converted to ZXZ, so this R is the airplane’s rotation too.`,
        ];
  return [{ ...r, notes: [...(r.notes ?? []), ...extra] }, activeZxz(angles), recoverZxz(angles)];
}

// -------------------------------------------------------------------------------------------
// §3.3
// -------------------------------------------------------------------------------------------

/** R, q and (u, α) for the model's rotation: three descriptions of one rotation, checked against each other. */
export function sameRotation(q: Quat): EquationView {
  const R = toMatrix(q);
  const { axis, angle } = signedAxisAngle(q);
  const residual = Math.max(
    rotationDistance(fromMatrix(R), q),
    angle === 0 || angle === TWO_PI ? 0 : quatDistance(fromAxisAngle(axis, angle), q),
  );
  return {
    id: 's33-forms',
    label: '§3.3',
    title: 'One rotation, three descriptions',
    symbolic: T`R \in \mathbb{R}^{3 \times 3} \;\longleftrightarrow\; \mathbf{q} = \cos\tfrac{\alpha}{2} + \sin\tfrac{\alpha}{2}\,\mathbf{u} \;\longleftrightarrow\; (\mathbf{u}, \alpha)`,
    substituted: T`\begin{aligned} R &= ${matTex(R)} \\ \mathbf{q} &= ${quatTex(q)} \\ \mathbf{u} &= ${pureTex(axis)}, \quad \alpha = ${angleTex(angle)} \end{aligned}`,
    check: checkResidual(residual),
    notes: [
      'Nine numbers (with six constraints), four numbers (with one), or an axis and an angle: the same rotation.',
    ],
  };
}

/** E13: a rotation matrix's inverse is its transpose: `R Rᵀ = I`, and `Rᵀ` is the matrix of q*. */
export function inverseView(q: Quat, transposed: Mat3 = transpose(toMatrix(q))): EquationView {
  const R = toMatrix(q);
  const product = multiplyMatrices(R, transposed);
  const residual = Math.max(
    matDistance(product, IDENTITY),
    matDistance(transposed, toMatrix(conjugate(q))),
  );
  return {
    id: 's33-inverse',
    label: '§3.3.1 R⁻¹',
    title: 'The inverse of a rotation matrix',
    symbolic: T`R^{-1} = R^{\mathsf{T}}, \qquad R\,R^{\mathsf{T}} = I, \qquad R^{\mathsf{T}} = R(\mathbf{q}^*)`,
    substituted: T`\begin{aligned} R^{\mathsf{T}} &= ${matTex(transposed)} \\ R\,R^{\mathsf{T}} &= ${matTex(product)} \end{aligned}`,
    check: checkResidual(residual),
    notes: [
      'The paper says a rotation matrix has “no unambiguous inverse” (E13). It has exactly one, its transpose: read it sideways.',
    ],
  };
}

/**
 * E12: −q is the same rotation as q (2π − α about −u), not "the opposite rotation about the
 * opposite axis". The printed claim, read as R(−q) = R(q)⁻¹, fails for every rotation that is not
 * its own inverse.
 */
export function negativeView(q: Quat): EquationView {
  const n = negate(q);
  const R = toMatrix(q);
  const Rn = toMatrix(n);
  const { axis, angle } = signedAxisAngle(q);
  const back = { x: -axis.x, y: -axis.y, z: -axis.z };
  const residual = Math.max(
    matDistance(Rn, R),
    quatDistance(fromAxisAngle(back, TWO_PI - angle), n),
  );
  const Rt = transpose(R);
  return {
    id: 's33-neg',
    label: '§3.3.4 −q',
    title: '−q is the same rotation',
    symbolic: T`(-\mathbf{q})\,\mathbf{v}\,(-\mathbf{q})^* = \mathbf{q}\,\mathbf{v}\,\mathbf{q}^*, \qquad -\mathbf{q} = \cos\tfrac{2\pi - \alpha}{2} + \sin\tfrac{2\pi - \alpha}{2}\,(-\mathbf{u})`,
    substituted: T`\begin{aligned} -\mathbf{q} &= ${quatTex(n)} \\ &= ${angleTex(TWO_PI - angle)} \text{ about } {-\mathbf{u}} \\ R(-\mathbf{q}) &= ${matTex(Rn)} \\ &= R(\mathbf{q}) \end{aligned}`,
    check: checkResidual(residual),
    notes: ['The sign cancels: (−q) v (−q)* = q v q*, so both turn every vector the same way.'],
    erratum: {
      id: 'E12',
      printedNote: T`-\mathbf{q} \text{ is “the opposite rotation about the opposite axis”}`,
      printed: {
        symbolic: T`R(-\mathbf{q}) = R(\mathbf{q})^{-1} = R(\mathbf{q})^{\mathsf{T}}`,
        substituted: T`\begin{aligned} R(-\mathbf{q}) &= ${matTex(Rn)} \\ R(\mathbf{q})^{\mathsf{T}} &= ${matTex(Rt)} \end{aligned}`,
        check: checkResidual(matDistance(Rn, Rt)),
      },
    },
  };
}

/** §3.3: the same rotation three ways, R⁻¹ = Rᵀ (E13), and −q (E12). */
export function comparisonPanels(s: EulerState): EquationView[] {
  const q = rotationOf(s);
  return [sameRotation(q), inverseView(q), negativeView(q)];
}

// -------------------------------------------------------------------------------------------
// Key panel (beside the scene, and alone in embed mode)
// -------------------------------------------------------------------------------------------

type Letter = 'x' | 'y' | 'z';

/** The letters of a sequence, lowercase, in the order of its angles. */
const lettersOf = (seq: Sequence): [Letter, Letter, Letter] =>
  orderOf(seq).toLowerCase().split('') as [Letter, Letter, Letter];

const TEX_GREEK: Readonly<Record<string, string>> = {
  φ: T`\phi`,
  θ: T`\theta`,
  ψ: T`\psi`,
  α: T`\alpha`,
  β: T`\beta`,
  γ: T`\gamma`,
};
const texNames = (seq: Sequence): [string, string, string] =>
  angleNames(seq).map((n) => TEX_GREEK[n] ?? n) as [string, string, string];

/**
 * The matrix product of a sequence, from the paper's one-axis matrices: intrinsic `ABC` is
 * `R_A(a) R_B(b) R_C(c)` (each later turn about a moved axis multiplies on the right), extrinsic
 * `abc` is `R_c(c) R_b(b) R_a(a)` (each later turn about a fixed axis multiplies on the left).
 */
export function sequenceMatrix(seq: Sequence, angles: readonly [number, number, number]): Mat3 {
  const [a, b, c] = lettersOf(seq);
  const [ra, rb, rc] = [
    axisMatrixOf(a, angles[0]),
    axisMatrixOf(b, angles[1]),
    axisMatrixOf(c, angles[2]),
  ];
  return isExtrinsic(seq)
    ? multiplyMatrices(multiplyMatrices(rc, rb), ra)
    : multiplyMatrices(multiplyMatrices(ra, rb), rc);
}

/** `R_x(\phi)\,R_z(\psi)…` in the order the product is written for `seq`. */
function productTex(seq: Sequence, symbol: 'R' | '\\mathbf{q}'): string {
  const letters = lettersOf(seq);
  const names = texNames(seq);
  const factors = [0, 1, 2].map((i) => `${symbol}_${letters[i]}(${names[i]})`);
  return (isExtrinsic(seq) ? factors.reverse() : factors).join(T`\,`);
}

/** `R_z(φ) R_x(θ) R_z(ψ)` as plain text, in the order the product is written. */
function plainProduct(seq: Sequence): string {
  const letters = lettersOf(seq);
  const names = angleNames(seq);
  const factors = [0, 1, 2].map((i) => `R${letters[i]}(${names[i]})`);
  return (isExtrinsic(seq) ? factors.reverse() : factors).join(' ');
}

/**
 * The model's matrix for any of the 24 sequences, multiplied out from the paper's matrices and
 * compared with the math module's `toMatrix(fromEuler(·, seq))`. Passive, the frame turns
 * instead of the airplane, and the matrix that maps coordinates is the transpose (§3.2's x₁, x₂, x₃).
 */
export function modelMatrix(
  seq: Sequence,
  angles: readonly [number, number, number],
  q: Quat = fromEuler(angles, seq),
  passive = false,
): EquationView {
  const product = sequenceMatrix(seq, angles);
  const kind = isExtrinsic(seq) ? 'extrinsic (fixed axes)' : 'intrinsic (moving axes)';
  if (passive) {
    const Rt = transpose(product);
    return {
      id: 'key-r',
      label: `${seq}, passive`,
      title: `The frame’s rotation, ${kind}`,
      symbolic: T`\begin{aligned} R &= ${productTex(seq, 'R')} \\ \mathbf{x}_\text{frame} &= R^{\mathsf{T}}\,\mathbf{x} \end{aligned}`,
      substituted: T`\begin{aligned} R^{\mathsf{T}} &= ${matTex(Rt)} \\ \mathbf{q}^* &= ${quatTex(conjugate(q))} \end{aligned}`,
      check: checkResidual(matDistance(Rt, toMatrix(conjugate(q)))),
      notes: [
        'Passive: the airplane stays and the frame turns by R, so the airplane’s coordinates in the turned frame are Rᵀ times the old ones: the same numbers, transposed.',
      ],
    };
  }
  return {
    id: 'key-r',
    label: seq,
    title: `The airplane’s rotation, ${kind}`,
    symbolic: T`\begin{aligned} R &= ${productTex(seq, 'R')} \\ \mathbf{q} &= ${productTex(seq, '\\mathbf{q}')} \end{aligned}`,
    substituted: T`\begin{aligned} R &= ${matTex(product)} \\ \mathbf{q} &= ${quatTex(q)} \end{aligned}`,
    check: checkResidual(matDistance(product, toMatrix(q))),
  };
}

/**
 * The turns made one after another about the axes as they are at each moment: intrinsic, each
 * about the axis the earlier turns have moved (`R_1 e_B`, then `R_2 R_1 e_C`); extrinsic, each
 * about its fixed world axis. Every turn is applied on the left, about a world-frame axis, so
 * this does not use the products the math module is checked against.
 */
export function turnByTurn(seq: Sequence, angles: readonly [number, number, number]): Quat {
  const axes = lettersOf(seq).map((l) => ({
    x: l === 'x' ? 1 : 0,
    y: l === 'y' ? 1 : 0,
    z: l === 'z' ? 1 : 0,
  }));
  let q: Quat = { w: 1, x: 0, y: 0, z: 0 };
  for (let i = 0; i < 3; i++) {
    const axis = isExtrinsic(seq) ? axes[i]! : rotateVector(q, axes[i]!);
    q = multiply(fromAxisAngle(axis, angles[i]!), q);
  }
  return q;
}

/**
 * Intrinsic `ABC(a, b, c)` is extrinsic `cba(c, b, a)`: the same rotation, with the turns read in
 * the other order. Both sides are turned one turn at a time about their own axes and compared.
 */
export function conventionView(
  seq: Sequence,
  angles: readonly [number, number, number],
): EquationView {
  const other = otherConvention(seq, angles);
  const here = turnByTurn(seq, angles);
  const there = turnByTurn(other.seq as Sequence, other.angles);
  const names = texNames(seq);
  const otherNames = [names[2], names[1], names[0]];
  const side = (s: string, n: readonly string[]) => T`\text{${s}}(${n.join(', ')})`;
  const intrinsicFirst = !isExtrinsic(seq);
  return {
    id: 'convention',
    label: 'Intrinsic = extrinsic reversed',
    title: intrinsicFirst
      ? 'Turning about the moving axes is turning about the fixed axes in reverse'
      : 'Turning about the fixed axes is turning about the moving axes in reverse',
    symbolic: T`${side(seq, names)} = ${side(other.seq, otherNames)}`,
    substituted: T`\begin{aligned} \mathbf{q} &= ${side(
      seq,
      angles.map((a) => angleTex(a)),
    )} \\ &= ${quatTex(here)} \\ \mathbf{q}' &= ${side(
      other.seq,
      other.angles.map((a) => angleTex(a)),
    )} \\ &= ${quatTex(there)} \end{aligned}`,
    check: checkResidual(rotationDistance(here, there)),
    notes: [
      intrinsicFirst
        ? `Here each turn is about an axis the earlier turns moved; on the right, each is about a world axis, last letter first. Both multiply out to ${plainProduct(seq)}.`
        : `Here each turn is about a world axis; on the right, each is about an axis the earlier turns moved, last letter first. Both multiply out to ${plainProduct(seq)}.`,
    ],
  };
}

/**
 * Order matters: the rotation with its first two turns swapped, both matrices and their
 * difference. The check compares each matrix product with the math module's quaternion.
 */
export function orderView(s: EulerState): EquationView {
  const angles = anglesOf(s);
  const [a, b, c] = lettersOf(s.seq);
  const [na, nb, nc] = texNames(s.seq);
  const [ra, rb, rc] = [
    axisMatrixOf(a, angles[0]),
    axisMatrixOf(b, angles[1]),
    axisMatrixOf(c, angles[2]),
  ];
  const extrinsic = isExtrinsic(s.seq);
  const R = sequenceMatrix(s.seq, angles);
  const swapped = extrinsic
    ? multiplyMatrices(multiplyMatrices(rc, ra), rb)
    : multiplyMatrices(multiplyMatrices(rb, ra), rc);
  const diff = R.map((v, i) => v - swapped[i]!) as unknown as Mat3;
  const norm = Math.sqrt(diff.reduce((sum, v) => sum + v * v, 0));
  const turned = angleBetweenRotations(rotationOf(s), swappedRotation(s));
  const first = extrinsic
    ? T`R_${c}(${nc})\,R_${b}(${nb})\,R_${a}(${na})`
    : T`R_${a}(${na})\,R_${b}(${nb})\,R_${c}(${nc})`;
  const second = extrinsic
    ? T`R_${c}(${nc})\,R_${a}(${na})\,R_${b}(${nb})`
    : T`R_${b}(${nb})\,R_${a}(${na})\,R_${c}(${nc})`;
  return {
    id: 'order',
    label: 'Order matters',
    title: `R′: the first two turns swapped, ${b} first, then ${a}`,
    symbolic: T`\begin{aligned} R &= ${first} \\ R' &= ${second} \end{aligned}`,
    substituted: T`\begin{aligned} R &= ${matTex(R)} \\ R' &= ${matTex(swapped)} \\ \lVert R - R' \rVert &= ${num(norm, 3)} \end{aligned}`,
    check: checkResidual(
      Math.max(
        matDistance(R, toMatrix(rotationOf(s))),
        matDistance(swapped, toMatrix(swappedRotation(s))),
      ),
    ),
    notes: [
      norm < 1e-9
        ? 'Here the two turns commute: one of them is zero, or they share an axis. Move both first angles to see the order matter.'
        : `Swapping them leaves the airplane ${formatPlain((turned * 180) / Math.PI)}° away from where it was (the ghost).`,
    ],
  };
}

export function keyPanels(s: EulerState): EquationView[] {
  return [modelMatrix(s.seq, anglesOf(s), rotationOf(s), s.passive)];
}

/** The convention panels: the identity between intrinsic and extrinsic, and the swapped order. */
export function conventionPanels(s: EulerState): EquationView[] {
  return [conventionView(s.seq, anglesOf(s)), orderView(s)];
}

/** Every panel the lesson shows, in order (for tests). */
export function allPanels(s: EulerState): EquationView[] {
  return [
    ...axisPanels(s),
    ...axisAnglePanels(s),
    ...conventionPanels(s),
    ...properEulerPanels(s),
    ...comparisonPanels(s),
    ...keyPanels(s),
  ];
}
