/**
 * What the page says about the airplane's rotation, from the state and the signed axis–angle of
 * the applied quaternion: the status line under the controls, and the stage's description for
 * screen readers.
 */
import type { Vec3 } from '../../math';
import { DEG, angleNames, degreesText, type EulerState } from './state';

const axisText = (axis: Vec3): string =>
  [axis.x, axis.y, axis.z].map((c) => c.toFixed(2).replace(/^-/, '\u2212')).join(', ');

/** The status line: the turn q makes, or that −q leaves the airplane where it was (E12). */
export function statusText(state: EulerState, axis: Vec3, angle: number): string {
  const deg = (angle / DEG).toFixed(1);
  return state.neg
    ? `Applying −q: a ${deg}° turn about −u. The airplane has not moved.`
    : `q turns the airplane by ${deg}° about u = (${axisText(axis)}).`;
}

/** The figure's description: the sequence, its three angles and the turn they make. */
export function stageDescription(state: EulerState, axis: Vec3, angle: number): string {
  const names = angleNames(state.seq);
  const deg = (angle / DEG).toFixed(1);
  return `An airplane turned by the ${state.seq} angles ${names[0]} = ${degreesText(state.phi)}, ${names[1]} = ${degreesText(state.theta2)}, ${names[2]} = ${degreesText(state.psi)}: a turn of ${deg}° about the purple axis (${axisText(axis)}), with its body axes x′, y′, z′.`;
}
