/**
 * Flying by quaternion, and the presets (§4.1). In quaternion mode the airplane turns by small
 * body-frame increments, `q ← q · q_axis(±5°)`, with no angles in between: it flies straight
 * through the orientation that locks the gimbal. The rings only follow, at the angles read back
 * from q, and near the singularity they jump. The presets move the rings to a named attitude,
 * played as an animation (reduced motion: at once).
 */
import { fromAxisAngle, multiply, normalize, type Quat, type Vec3 } from '../../math';
import { createButton, controlRow } from '../../ui/controls';
import { setHidden, setText } from '../../ui/text';
import { DEG, orderOf, type GimbalState } from './state';

/** One press of a flight button: 5° about a body axis. */
export const FLIGHT_STEP_DEG = 5;

export type Maneuver =
  'pitch-up' | 'pitch-down' | 'roll-left' | 'roll-right' | 'yaw-left' | 'yaw-right';

const BODY: Readonly<Record<Maneuver, { axis: Vec3; sign: 1 | -1; label: string; key: string }>> = {
  // Nose along +x, wings along y, fin along +z: pitching the nose up (towards +z) is a negative
  // turn about y, rolling the right wing down a positive turn about x, yawing left positive about z.
  'pitch-up': { axis: { x: 0, y: 1, z: 0 }, sign: -1, label: 'Pitch up', key: 'w' },
  'pitch-down': { axis: { x: 0, y: 1, z: 0 }, sign: 1, label: 'Pitch down', key: 's' },
  'roll-left': { axis: { x: 1, y: 0, z: 0 }, sign: -1, label: 'Roll left', key: 'a' },
  'roll-right': { axis: { x: 1, y: 0, z: 0 }, sign: 1, label: 'Roll right', key: 'd' },
  'yaw-left': { axis: { x: 0, y: 0, z: 1 }, sign: 1, label: 'Yaw left', key: 'q' },
  'yaw-right': { axis: { x: 0, y: 0, z: 1 }, sign: -1, label: 'Yaw right', key: 'e' },
};

/** The orientation after one maneuver: a turn about the airplane's own axis, so on the right. */
export function fly(q: Quat, maneuver: Maneuver, degrees = FLIGHT_STEP_DEG): Quat {
  const m = BODY[maneuver];
  return normalize(multiply(q, fromAxisAngle(m.axis, m.sign * degrees * DEG)));
}

/** The presets' ring angles (degrees): pitch is the middle ring, and a climb raises the nose (< 0). */
export const PRESETS = [
  { id: 'level', label: 'Level flight', to: { alpha: 0, beta: 0, gamma: 0 } },
  { id: 'climb', label: '45° climb', to: { alpha: 0, beta: -45, gamma: 0 } },
  { id: 'vertical', label: 'Vertical climb (the lock)', to: { alpha: 0, beta: -90, gamma: 0 } },
  { id: 'barrel', label: 'Barrel roll', to: { alpha: 0, beta: -20, gamma: 0 }, roll: true },
] as const;
export type Preset = (typeof PRESETS)[number];

/**
 * The ring angles `t` (0 to 1) of the way through a preset from `from`: each angle straight to its
 * target, the short way round; the barrel roll also turns the roll ring through a whole 360° (the
 * outer ring in the paper's XYZ, the inner one in the aircraft's ZYX). The pitch ring is the middle
 * one in both.
 */
export function presetAt(from: GimbalState, preset: Preset, t: number): GimbalState {
  const short = (a: number, b: number) => a + ((((b - a + 180) % 360) + 360) % 360) - 180;
  const ease = t < 0.5 ? 2 * t * t : 1 - 2 * (1 - t) * (1 - t);
  const mix = (a: number, b: number) => a + (short(a, b) - a) * ease;
  const roll = 'roll' in preset ? 360 * ease : 0;
  const outerRolls = orderOf(from) === 'XYZ';
  const wrap = (a: number) => ((((a + 180) % 360) + 360) % 360) - 180;
  // The short way round can pass ±180°: every angle comes back into the sliders' (−180°, 180°].
  return {
    ...from,
    alpha: wrap(mix(from.alpha, preset.to.alpha) + (outerRolls ? roll : 0)),
    beta: wrap(mix(from.beta, preset.to.beta)),
    gamma: wrap(mix(from.gamma, preset.to.gamma) + (outerRolls ? 0 : roll)),
  };
}

export interface FlightControls {
  readonly element: HTMLElement;
  /** Shows or hides the flight buttons (quaternion mode on or off). */
  show(flying: boolean): void;
  /**
   * The read-back line under the buttons: the three angles read back from q (their names as the
   * convention has them, the values as shown), or, after a step that made the rings jump, what
   * the jump means.
   */
  readback(
    names: readonly [string, string, string],
    values: readonly [string, string, string],
    jump: string | null,
  ): void;
}

/** The flight buttons (and their keys, W/S, A/D, Q/E, while one of them has focus). */
export function createFlightControls(onFly: (m: Maneuver) => void): FlightControls {
  const element = document.createElement('div');
  element.className = 'gimbal-flight';
  element.setAttribute('role', 'group');
  element.setAttribute('aria-label', 'Fly by quaternion');
  const buttons = (Object.keys(BODY) as Maneuver[]).map((m) => {
    const b = createButton(`${BODY[m].label} (${BODY[m].key.toUpperCase()})`, () => onFly(m));
    b.setAttribute('aria-keyshortcuts', BODY[m].key.toUpperCase());
    return b;
  });
  element.append(
    controlRow(buttons[0]!, buttons[1]!),
    controlRow(buttons[2]!, buttons[3]!),
    controlRow(buttons[4]!, buttons[5]!),
  );
  // Each angle sits in a slot of one width, so a value with more digits never wraps the line: a
  // line that wraps moves everything under it, and that is a relayout and repaint of the column.
  const line = document.createElement('p');
  line.className = 'lesson-status gimbal-readback';
  line.setAttribute('aria-live', 'polite');
  line.setAttribute('aria-atomic', 'true');
  const angles = document.createElement('span');
  const nameSlots: HTMLElement[] = [];
  const valueSlots: HTMLElement[] = [];
  angles.append('Read back from q: ');
  for (let i = 0; i < 3; i++) {
    const slot = document.createElement('span');
    slot.className = 'gimbal-readback-angle';
    const name = document.createElement('span');
    const value = document.createElement('span');
    nameSlots.push(name);
    valueSlots.push(value);
    slot.append(name, ' = ', value, i < 2 ? ',' : '.');
    angles.append(slot, i < 2 ? ' ' : '');
  }
  const jumpText = document.createElement('span');
  jumpText.hidden = true;
  line.append(angles, jumpText);
  const hint = document.createElement('p');
  hint.className = 'lesson-status';
  hint.textContent = `Each button turns the airplane ${FLIGHT_STEP_DEG}° about its own axis.`;
  element.append(line, hint);
  element.addEventListener('keydown', (event) => {
    if (event.ctrlKey || event.metaKey || event.altKey) return;
    const m = (Object.keys(BODY) as Maneuver[]).find(
      (k) => BODY[k].key === event.key.toLowerCase(),
    );
    if (!m) return;
    event.preventDefault();
    onFly(m);
  });
  element.hidden = true;
  return {
    element,
    show(flying) {
      if (element.hidden === flying) element.hidden = !flying;
    },
    readback(names, values, jump) {
      for (let i = 0; i < 3; i++) {
        setText(nameSlots[i]!, names[i]!);
        setText(valueSlots[i]!, values[i]!);
      }
      setHidden(angles, jump !== null);
      setHidden(jumpText, jump === null);
      if (jump !== null) setText(jumpText, jump);
    },
  };
}
