/**
 * §2.2, rotation with quaternions: Thm 2.2.1 (polar form) and Thm 2.2.2 (`Rq = r q r*`).
 */
import {
  add,
  conjugate,
  cross,
  dot3,
  multiply,
  norm,
  pure,
  quat,
  scale,
  toPolar,
  vectorPart,
} from '../math';
import type { PolarForm, Quat, Vec3 } from '../math';
import { checkResidual, quatDistance, quatScale } from './check';
import { asQuat, type QuatLike } from './cross-product';
import { angleTex, num, pureTex, quatTex } from './format';
import type { EquationView } from './types';

/**
 * Thm 2.2.1: `q = |q|(cos θ + u sin θ)`. By default the polar form comes from the math module's
 * `toPolar`; the check rebuilds q from it. A test can pass another polar form (a wrong θ or a
 * non-unit u) to see the check fail.
 */
export function thm221(q: Quat, polar: PolarForm = toPolar(q)): EquationView {
  const { norm: n, angle: theta, axis: u } = polar;
  const rebuilt = scale(add(quat(Math.cos(theta), 0, 0, 0), scale(pure(u), Math.sin(theta))), n);
  return {
    id: 'thm221',
    label: 'Thm 2.2.1',
    title: 'Polar form',
    symbolic: String.raw`\mathbf{q} = |\mathbf{q}|\bigl(\cos(\theta) + \mathbf{u}\sin(\theta)\bigr)`,
    substituted: String.raw`\begin{aligned} \mathbf{q} &= ${quatTex(q)} \\ |\mathbf{q}| &= ${num(n)}, \quad \theta = ${num(theta)}\ (${angleTex(theta)}) \\ \mathbf{u} &= ${pureTex(u)} \\ |\mathbf{q}|\bigl(\cos(\theta) + \mathbf{u}\sin(\theta)\bigr) & \\ &= ${quatTex(rebuilt)} \end{aligned}`,
    check: checkResidual(quatDistance(rebuilt, q), quatScale(q)),
    notes: [
      'u is a pure unit quaternion and θ ∈ [0, π]; when q is real, u can be any unit vector.',
    ],
  };
}

/**
 * The rotation of `v` about the unit axis `u` by `phi` (Rodrigues): `cos φ v + sin φ (u × v) +
 * (1 − cos φ)(u·v) u`. For v ⟂ u this is the paper's Case 2 result `cos(2θ)q + sin(2θ)(u × q)`.
 */
function rodrigues(u: Vec3, v: Vec3, phi: number): Vec3 {
  const c = Math.cos(phi);
  const s = Math.sin(phi);
  const uxv = cross(u, v);
  const k = (1 - c) * dot3(u, v);
  return {
    x: c * v.x + s * uxv.x + k * u.x,
    y: c * v.y + s * uxv.y + k * u.y,
    z: c * v.z + s * uxv.z + k * u.z,
  };
}

/**
 * Thm 2.2.2: for a unit quaternion `r = cos θ + u sin θ` and a pure quaternion q, `Rq = r q r*` is q
 * rotated about u by 2θ. The left side is the math module's product `r q r*`; the right side is the
 * rotation by 2θ about u, written out (Rodrigues, the paper's Case 2 plus the part along u). The
 * check fails when r is not a unit quaternion (r q r* then also scales q by |r|²) or q is not pure.
 */
export function thm222(r: Quat, qIn: QuatLike): EquationView {
  const q = asQuat(qIn);
  const { angle: theta, axis: u } = toPolar(r);
  const rqr = multiply(multiply(r, q), conjugate(r));
  const rotated = rodrigues(u, vectorPart(q), 2 * theta);
  const rhs = pure(rotated);
  const rn = norm(r);
  const notes = [
    'r must be a unit quaternion and q a pure quaternion; u is a pure unit quaternion.',
  ];
  if (Math.abs(rn - 1) > 1e-9)
    notes.push(`|r| = ${rn.toPrecision(3)} here, so r q r* also scales q by |r|².`);
  return {
    id: 'thm222',
    label: 'Thm 2.2.2',
    title: 'Rotation by conjugation',
    symbolic: String.raw`R\mathbf{q} = \mathbf{r}\mathbf{q}\mathbf{r}^* \text{ rotates } \mathbf{q} \text{ about } \mathbf{u} \text{ by } 2\theta, \quad \mathbf{r} = \cos(\theta) + \mathbf{u}\sin(\theta)`,
    substituted: String.raw`\begin{aligned} \mathbf{r} &= ${quatTex(r)}, \quad \theta = ${num(theta)}\ (${angleTex(theta)}), \quad \mathbf{u} = ${pureTex(u)} \\ \mathbf{r}\mathbf{q}\mathbf{r}^* &= ${quatTex(rqr)} \\ \text{rotated by } 2\theta &= ${pureTex(rotated)} \end{aligned}`,
    check: checkResidual(quatDistance(rqr, rhs), quatScale(q, rqr)),
    notes,
  };
}
