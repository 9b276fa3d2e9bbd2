/**
 * `#/gimbal`, §4.1 of the paper: the 3-axis gimbal (Figure 4), its matrix R(α, β, γ) (E10), the
 * β = π/2 substitution (E11) and gimbal lock, and the orientation's quaternion, which has no
 * singularity (P8). One {@link GimbalState} drives the rings, the controls and every panel; the
 * reading column is lesson.md.
 */
import type { Vec3 } from '../../math';
import { markPart } from '../../ui/embed-parts';
import { mountEquationPanels } from '../../ui/equation-panel';
import { controlRow, createButton, createToggle } from '../../ui/controls';
import { mountLessonText } from '../../ui/lesson-text';
import { linkNote } from '../../ui/notice';
import type { LessonContext, MountedLesson } from '../types';
import { createGimbalControls, degreesText, lockStateOf } from './controls';
import { RING_SPEED, createLostAxisDemo } from './demo';
import { keyPanels } from './equations';
import { parts } from './parts';
import { createGimbalScene } from './scene';
import { FLIGHT_STEP_DEG, PRESETS, createFlightControls, fly, presetAt } from './flight';
import {
  DEG,
  conventionOf,
  followAngles,
  freedomOf,
  givenSchema,
  readLink,
  inOrder,
  lockDistance,
  lostAxisOf,
  orderOf,
  orientationOf,
  schema,
  toParams,
  wrapDegrees,
  type GimbalState,
} from './state';
import './style.css';

/** The sentence under the meter, naming the convention's outer and inner angles. */
function meterText(s: GimbalState, lock: 'free' | 'near' | 'locked'): string {
  const [outer, , inner] = conventionOf(s).names;
  return lock === 'locked'
    ? `Locked: ${outer} (the red outer ring) and ${inner} (the blue inner ring) now turn the airplane about the same axis, and no ring turns it about the purple lost axis.`
    : lock === 'near'
      ? `Close to lock: the inner and outer axles are almost lined up, so ${outer} and ${inner} nearly do the same thing.`
      : 'Free: the three rings turn the airplane about three different axes.';
}

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, reducedMotion } = context;
  const read = readLink(url.read(schema), url.read(givenSchema));
  let state: GimbalState = read.state;

  stage.setView([4.7, 3.3, 2.7]);
  const scene = createGimbalScene(stage);
  const text = mountLessonText(slots.text, parts, state, { url });
  const key = mountEquationPanels(slots.keyPanels, keyPanels, state, { url });

  let stopPreset: (() => void) | null = null;
  const demo = createLostAxisDemo(stage, (angles, axis) => update(angles, axis), {
    reducedMotion,
    ended: () => {
      controls.demoToggle.set(false);
      update({});
    },
  });
  const stopDemo = (): void => {
    if (!demo.stop()) return;
    controls.demoToggle.set(false);
    update({});
  };
  const controls = createGimbalControls(state, {
    set: (patch) => update(patch),
    startDemo: () => {
      stopPreset?.();
      stopPreset = null;
      demo.start(state);
      controls.demoToggle.set(true);
    },
    // Any control stops what is playing, a preset as well as the demo.
    stopDemo: () => stopAll(),
    state: () => state,
    // The airplane stays where it is: the new rings take the angles that give its orientation.
    order: (order) => update(inOrder(state, order)),
  });
  slots.controls.append(...controls.elements);

  // ---------------------------------------------------------------- quaternion mode, presets
  // The orientation itself while flying: kept exact, while the angles (and the link) round.
  let flyQ = orientationOf(state);
  const flight = createFlightControls((m) => {
    stopAll();
    const before = [state.alpha, state.beta, state.gamma];
    flyQ = fly(flyQ, m);
    const [alpha, beta, gamma] = followAngles(
      flyQ,
      [state.alpha, state.beta, state.gamma],
      orderOf(state),
    );
    const jump = Math.max(
      ...[alpha, beta, gamma].map((a, i) => Math.abs(wrapDegrees(a - before[i]!))),
    );
    readback =
      jump > 3 * FLIGHT_STEP_DEG
        ? `The rings jumped ${degreesText(jump, 0)} for a ${FLIGHT_STEP_DEG}° turn of the airplane: near the lock, the angles read back from q change abruptly although q turned smoothly. The singularity belongs to the three-angle chart, not to the rotation.`
        : null;
    update({ alpha, beta, gamma }, undefined, true);
  });
  let readback: string | null = null;
  const flyToggle = createToggle({
    label: 'Fly by quaternion',
    pressed: Boolean(state.fly),
    onChange: (on) => {
      stopAll();
      flyQ = orientationOf(state);
      readback = null;
      update({ fly: on });
    },
  });
  const stopAll = (): void => {
    stopPreset?.();
    stopPreset = null;
    stopDemo();
  };
  const presetRow = controlRow(
    ...PRESETS.map((preset) =>
      createButton(preset.label, () => {
        stopAll();
        const from: GimbalState = { ...state };
        if (reducedMotion) return update(presetAt(from, preset, 1));
        let t = 0;
        stopPreset = stage.animate((dt) => {
          t = Math.min(1, t + dt / ('roll' in preset ? 2.5 : 1.2));
          update(presetAt(from, preset, t));
          if (t < 1) return true;
          stopPreset = null;
          return false;
        });
      }),
    ),
  );
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets, played as a flight');
  slots.controls.append(
    markPart(presetRow, 'presets', 'Presets'),
    markPart(controlRow(flyToggle.element), 'fly', 'Fly by quaternion'),
    markPart(flight.element, 'fly', 'Fly by quaternion'),
  );

  // How a link that mixes the two orders' names was read: above the controls until a change.
  const note = linkNote(slots.controls, read.note, 'gimbal-link-note');

  // ---------------------------------------------------------------- one state, every view
  const round = (v: number) => Math.round(v * 100) / 100;
  function update(patch: Partial<GimbalState>, demoAxis?: Vec3, flying = false): void {
    const next = { ...state, ...patch };
    note?.remove();
    // Slider-sized values in the URL and on screen (the demo produces long decimals).
    state = {
      order: orderOf(next),
      alpha: round(next.alpha),
      beta: round(next.beta),
      gamma: round(next.gamma),
      fly: Boolean(next.fly),
    };
    // Anything but a flight step sets the orientation from the angles, and the read-back line
    // goes back to the angles.
    if (!flying) {
      flyQ = orientationOf(state);
      readback = null;
    }
    url.write(schema, toParams(state));
    controls.sync(state);
    render(demoAxis);
  }

  function render(demoAxis?: Vec3): void {
    const distance = lockDistance(state);
    const lock = lockStateOf(distance);
    scene.update({
      order: orderOf(state),
      alpha: state.alpha * DEG,
      beta: state.beta * DEG,
      gamma: state.gamma * DEG,
      lostAxis: demoAxis ?? (lock === 'free' ? null : lostAxisOf(state)),
      lock,
    });
    text.update(state);
    key.update(state);
    const { swing } = demo;
    const [n1, n2, n3] = conventionOf(state).names;
    controls.meter(
      distance,
      demo.running
        ? demo.lag > 1
          ? `The rings are swinging as fast as their motors can (${RING_SPEED}° a second) and are still ${degreesText(demo.lag, 0)} behind: near the lock, following a slow turn asks ${n1} and ${n3} to change almost at once.`
          : `The rings have swung ${n1} through ${degreesText(swing.alpha, 0)} and ${n3} through ${degreesText(swing.gamma, 0)} to follow a 60° turn.`
        : meterText(state, lock),
      freedomOf(state),
    );
    stage.describe(
      `A 3-axis gimbal, ${conventionOf(state).title}: the red outer ring at ${n1} = ${degreesText(state.alpha)}, the green middle ring at ${n2} = ${degreesText(state.beta)}, the blue inner ring at ${n3} = ${degreesText(state.gamma)}, holding an airplane. ${lock === 'locked' ? 'The gimbal is locked: the inner and outer axles are aligned.' : `${degreesText(distance)} from gimbal lock.`}`,
    );
    flight.show(Boolean(state.fly));
    flyToggle.set(Boolean(state.fly));
    flight.readback(
      [n1, n2, n3],
      [degreesText(state.alpha), degreesText(state.beta), degreesText(state.gamma)],
      readback,
    );
    stage.element.dataset.modelMatrix = scene
      .modelMatrix()
      .map((v) => (Math.abs(v) < 5e-8 ? 0 : v).toFixed(7))
      .join(',');
    stage.requestRender();
  }

  render();

  return {
    dispose() {
      stopPreset?.();
      demo.stop();
      text.dispose();
      key.dispose();
      scene.dispose();
      controls.dispose();
    },
  };
}
