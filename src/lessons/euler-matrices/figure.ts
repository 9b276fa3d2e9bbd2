/**
 * What the §3 figure draws, as a pure function of the state: the airplane after the turns made so
 * far, the frames it passed through (ghosts), the axis of the turn in progress, the frame that
 * turns instead of the airplane when passive, and the two comparison ghosts (§3.1's one-axis turn
 * and the swapped order). scene.ts only draws this.
 */
import { fromAxisAngle, identity, negate, rotateVector, type Quat, type Vec3 } from '../../math';
import { signedAxisAngle } from './equations';
import {
  DEG,
  STEP_MAX,
  angleAxes,
  angleNames,
  appliedOf,
  isExtrinsic,
  orderOf,
  partialRotation,
  swappedRotation,
  turnsOf,
  type EulerState,
} from './state';

export interface GhostFrame {
  /** The frame's rotation after this many turns. */
  readonly q: Quat;
  /** The name of its axis that the next turn uses (intrinsic), or null (extrinsic). */
  readonly next: { readonly axis: 0 | 1 | 2; readonly label: string } | null;
}

export interface EulerFigure {
  /** The airplane's drawn rotation: the turns made so far, or the identity when passive. */
  readonly airplane: Quat;
  /** The rotation of the body axes x′, y′, z′ (the frame that turns when passive). */
  readonly frame: Quat;
  /** The whole rotation (q or −q), its axis and angle, for the axis–angle arc. */
  readonly applied: Quat;
  readonly axis: Vec3;
  readonly angle: number;
  /** Draw u and the arc: the whole rotation is made and no turn is being shown. */
  readonly showArc: boolean;
  /** The frames after turn 1 and turn 2, while the turns are shown one by one. */
  readonly ghosts: readonly GhostFrame[];
  /** The axis of the turn in progress (world frame, unit) and its label. */
  readonly turnAxis: { readonly dir: Vec3; readonly label: string } | null;
  /** The rotation with its first two turns swapped, when asked for. */
  readonly swapped: Quat | null;
  /** §3.1's one-axis turn by θ, as a ghost, unless switched off. */
  readonly focus: { readonly q: Quat; readonly label: string } | null;
}

const unitOf = (letter: string): Vec3 => ({
  x: letter === 'x' ? 1 : 0,
  y: letter === 'y' ? 1 : 0,
  z: letter === 'z' ? 1 : 0,
});

/**
 * The figure for `state`, with `made` turns made (state.step, or a fraction during playback) and
 * `walking` true while the turns are being shown one at a time (stepping or playing).
 */
export function figureOf(
  state: EulerState,
  made = state.step,
  walking = made < STEP_MAX,
): EulerFigure {
  const applied = appliedOf(state);
  const { axis, angle } = signedAxisAngle(applied);
  const whole = made >= STEP_MAX;
  // −q is the same rotation: the partial turns are drawn with q, and only the arc shows the sign.
  const partial = whole ? applied : partialRotation(state, made);
  const turned = state.passive ? identity : partial;
  const frame = partial;

  const letters = orderOf(state.seq).toLowerCase();
  const axes = angleAxes(state.seq);
  const names = angleNames(state.seq);
  const extrinsic = isExtrinsic(state.seq);
  const ghosts: GhostFrame[] = [];
  if (walking)
    for (let k = 1; k <= 2; k++)
      // Only frames already left behind: the current one is the airplane's own.
      if (made > k)
        ghosts.push({
          q: partialRotation(state, k),
          next: extrinsic
            ? null
            : { axis: 'xyz'.indexOf(letters[k]!) as 0 | 1 | 2, label: axes[k]! },
        });

  let turnAxis: EulerFigure['turnAxis'] = null;
  if (walking && !whole) {
    const i = Math.min(2, Math.floor(made));
    const base = unitOf(letters[i]!);
    const dir = extrinsic ? base : rotateVector(partialRotation(state, i), base);
    turnAxis = { dir, label: `turn ${i + 1}: ${names[i]} about ${axes[i]}` };
  }

  const focus =
    state.focus === 'none'
      ? null
      : {
          q: fromAxisAngle(unitOf(state.focus), state.theta * DEG),
          label: `R${state.focus}(θ), θ = ${Number(state.theta.toFixed(1))}°`,
        };

  return {
    airplane: turned,
    frame,
    applied,
    axis,
    angle,
    showArc: whole && !walking && !state.passive,
    ghosts,
    turnAxis,
    swapped: state.swap
      ? state.neg
        ? negate(swappedRotation(state))
        : swappedRotation(state)
      : null,
    focus,
  };
}

/** The three turns, for text: `φ = 30° about z`. */
export function turnsText(state: EulerState): string[] {
  const names = angleNames(state.seq);
  const axes = angleAxes(state.seq);
  return turnsOf(state).map(
    (t, i) => `${names[i]} = ${Number((t.angle / DEG).toFixed(1))}° about ${axes[i]}`,
  );
}
