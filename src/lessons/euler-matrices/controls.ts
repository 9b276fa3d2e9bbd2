/**
 * The lesson's controls, each a view of the state that its `set` brings back in line after any
 * change (presets and “Use the airplane’s rotation” set several values at once): the model's
 * sequence, three angles and −q under the figure, and §3.1's inline controls in the text (θ for
 * R_x, R_y, R_z; α and β for the axis–angle quaternion).
 */
import {
  controlRow,
  createButton,
  createSelect,
  createSlider,
  createStepper,
  createToggle,
} from '../../ui/controls';
import { createTextField } from '../../ui/text-field';
import { createAxisField } from '../../ui/axis-field';
import { inlineControls } from '../../ui/prose';
import { markPart } from '../../ui/embed-parts';
import { setAttr, setHidden, setText } from '../../ui/text';
import { signedAxisAngle } from './equations';
import {
  DEG,
  ORDERS,
  STEP_MAX,
  angleAxes,
  angleNames,
  degreesText,
  isExtrinsic,
  orderLabel,
  orderOf,
  radiansText,
  rotationOf,
  withConvention,
  type EulerState,
  type Focus,
  type Order,
  type Sequence,
} from './state';
import { anglesFromRotation, parseRotation } from './typed';

/**
 * Where a change came from: the axis field is never rewritten while the student types in it, and
 * a typed rotation's note stays until the angles change some other way.
 */
export type Source = 'field' | 'typed' | 'other';
export type Update = (patch: Partial<EulerState>, source?: Source) => void;

export interface ControlsView {
  set(state: EulerState, patch: Partial<EulerState>, source: Source): void;
}

const angleFormat = (v: number): string => `${degreesText(v)} (${radiansText(v)})`;

const ANGLE_KEYS = ['phi', 'theta2', 'psi'] as const;

/** What the model controls ask of the lesson beyond a state change. */
export interface ModelActions {
  /** Plays the three turns from none to all; returns a stop function. */
  playTurns(): () => void;
  /** A typed matrix or quaternion was accepted: the angles it gives, in the current sequence. */
  typed(patch: Partial<EulerState>): void;
}

/**
 * Under the figure: the order, the convention (intrinsic or extrinsic) and the view (active or
 * passive), the three angles, the turns one at a time, the swapped order, −q, a typed rotation,
 * a reset and the status line.
 */
export function createModelControls(
  host: HTMLElement,
  state: EulerState,
  update: Update,
  current: () => EulerState,
  actions: ModelActions,
): ControlsView & {
  readonly status: HTMLElement;
  setPlaying(playing: boolean): void;
  dispose(): void;
} {
  const orderSelect = createSelect<Order>({
    label: 'Order of the three turns',
    options: ORDERS.map((value) => ({ value, label: orderLabel(value) })),
    value: orderOf(state.seq),
    onChange: (order) =>
      update(switchSequence(current(), withConvention(order, isExtrinsic(current().seq)), false)),
  });
  const conventionSelect = createSelect<'intrinsic' | 'extrinsic'>({
    label: 'Turn about',
    options: [
      { value: 'intrinsic', label: 'the moving axes (intrinsic, uppercase)' },
      { value: 'extrinsic', label: 'the fixed axes (extrinsic, lowercase)' },
    ],
    value: isExtrinsic(state.seq) ? 'extrinsic' : 'intrinsic',
    // Keep the orientation: the airplane stays, the angles are rewritten for the other convention.
    onChange: (c) =>
      update(
        switchSequence(current(), withConvention(orderOf(current().seq), c === 'extrinsic'), true),
      ),
  });
  const viewSelect = createSelect<'active' | 'passive'>({
    label: 'What turns',
    options: [
      { value: 'active', label: 'the airplane (active)' },
      { value: 'passive', label: 'the frame (passive)' },
    ],
    value: state.passive ? 'passive' : 'active',
    onChange: (v) => update({ passive: v === 'passive' }),
  });
  const sliders = ANGLE_KEYS.map((key) =>
    createSlider({
      label: '',
      min: -180,
      max: 180,
      step: 1,
      value: state[key],
      format: angleFormat,
      onInput: (value) => update({ [key]: value } as Partial<EulerState>),
    }),
  );
  let labelled: Sequence | null = null;
  const labelAngles = (seq: Sequence): void => {
    if (seq === labelled) return;
    labelled = seq;
    const names = angleNames(seq);
    const axes = angleAxes(seq);
    sliders.forEach((slider, i) => {
      const label = slider.element.querySelector('label');
      if (label) setText(label, `${names[i]} about ${axes[i]}`);
    });
  };

  // The turns one at a time: the frames they pass through stay as ghosts in the figure.
  const stepper = createStepper((delta) => {
    stopPlay();
    const step = Math.min(STEP_MAX, Math.max(0, current().step + delta));
    update({ step });
  }, 'euler-turns');
  stepper.previous.textContent = '← Previous turn';
  stepper.next.textContent = 'Next turn →';
  let stop: (() => void) | null = null;
  const play = createButton(
    '▶ Play the three turns',
    () => {
      if (stop) return stopPlay();
      stop = actions.playTurns();
    },
    'control-toggle',
  );
  play.setAttribute('aria-pressed', 'false');
  const stopPlay = (): void => {
    stop?.();
    stop = null;
  };
  const swapToggle = createToggle({
    label: 'Swap the first two turns',
    pressed: state.swap,
    onChange: (swap) => update({ swap }),
  });
  const negToggle = createToggle({
    label: 'Apply −q',
    pressed: state.neg,
    onChange: (neg) => update({ neg }),
  });
  const reset = createButton('Reset angles', () =>
    update({ phi: 30, theta2: 50, psi: 70, step: STEP_MAX }),
  );

  // A rotation typed as a matrix or a quaternion, read into the current sequence's angles.
  const typedBox = document.createElement('details');
  typedBox.className = 'euler-typed';
  const typedSummary = document.createElement('summary');
  typedSummary.textContent = 'Type a rotation matrix or a quaternion';
  const typedField = createTextField({
    kind: 'rotation',
    label: 'Matrix (9 numbers, row by row) or quaternion (w, x, y, z)',
    hint: 'For example 0 −1 0, 1 0 0, 0 0 1 (90° about z), or 0.924, 0, 0, 0.383. Press Enter to use it.',
  });
  const typedNote = document.createElement('p');
  typedNote.className = 'euler-typed-note';
  typedNote.hidden = true;
  typedField.input.addEventListener('change', () => {
    const read = parseRotation(typedField.input.value);
    if (!read.ok) {
      typedField.showMessage(read.message);
      return;
    }
    typedField.showMessage(null);
    const { angles, note } = anglesFromRotation(read.q, current().seq);
    const [name0, name1, name2] = angleNames(current().seq);
    const text = `Read as a ${read.kind}: ${name0} = ${degreesText(angles[0], 2)}, ${name1} = ${degreesText(angles[1], 2)}, ${name2} = ${degreesText(angles[2], 2)} in ${current().seq}.${note ? ` ${note}` : ''}`;
    setText(typedNote, text);
    typedNote.hidden = false;
    actions.typed({
      phi: angles[0],
      theta2: angles[1],
      psi: angles[2],
      neg: false,
      step: STEP_MAX,
    });
  });
  typedBox.append(typedSummary, typedField.element, typedNote);

  const status = document.createElement('p');
  status.className = 'lesson-status';
  status.setAttribute('aria-live', 'polite');
  const playRow = controlRow(play);
  const row = controlRow(swapToggle.element, negToggle.element, reset);
  // Each a part that an embed can leave out (`show=`), named by place: their labels follow the order.
  const parts = [
    markPart(orderSelect.element, 'order', 'Order of the three turns'),
    markPart(conventionSelect.element, 'axes', 'Intrinsic or extrinsic'),
    markPart(viewSelect.element, 'turns', 'Active or passive'),
    ...sliders.map((s, i) =>
      markPart(s.element, `angle${i + 1}`, `${['First', 'Second', 'Third'][i]} angle`),
    ),
    markPart(stepper.element, 'steps', 'The turns one by one, and Play'),
    markPart(playRow, 'steps', 'The turns one by one, and Play'),
    markPart(row, 'swap', 'Swap, −q and reset'),
    markPart(typedBox, 'typed', 'Type a matrix or quaternion'),
    status,
  ];
  host.append(...parts);
  labelAngles(state.seq);
  stepper.set(state.step, STEP_MAX, 'Turns made:', 0);
  return {
    status,
    set(next, patch, source) {
      sliders.forEach((s, i) => s.set(next[ANGLE_KEYS[i]!]));
      orderSelect.set(orderOf(next.seq));
      conventionSelect.set(isExtrinsic(next.seq) ? 'extrinsic' : 'intrinsic');
      viewSelect.set(next.passive ? 'passive' : 'active');
      stepper.set(next.step, STEP_MAX, 'Turns made:', 0);
      swapToggle.set(next.swap);
      negToggle.set(next.neg);
      labelAngles(next.seq);
      // A typed rotation's note stays until the angles change some other way.
      const moved = ['phi', 'theta2', 'psi', 'seq'].some((k) => k in patch);
      if (source !== 'typed' && moved) setHidden(typedNote, true);
    },
    setPlaying(playing) {
      if (!playing) stop = null;
      setAttr(play, 'aria-pressed', String(playing));
      setText(play, playing ? '❚❚ Pause' : '▶ Play the three turns');
    },
    dispose() {
      stopPlay();
      for (const p of parts) p.remove();
    },
  };
}

/**
 * The state after choosing `seq`. With `keep`, the orientation stays and the angles are those of
 * the same rotation in `seq` (the intrinsic/extrinsic switch); otherwise the angles stay and the
 * airplane turns to what they mean in the new order.
 */
export function switchSequence(
  state: EulerState,
  seq: Sequence,
  keep: boolean,
): Partial<EulerState> {
  if (!keep || seq === state.seq) return { seq };
  const { angles } = anglesFromRotation(rotationOf(state), seq);
  return { seq, phi: angles[0], theta2: angles[1], psi: angles[2] };
}

/** §3.1's matrices: θ for R_x, R_y, R_z, and the paper's 180° example as a preset. */
export function createMatricesControls(
  box: HTMLElement,
  state: EulerState,
  update: Update,
): ControlsView {
  const slider = createSlider({
    label: 'θ, the angle of each one-axis matrix',
    min: -180,
    max: 180,
    step: 1,
    value: state.theta,
    format: angleFormat,
    // Moving θ shows its turn: R_z's ghost, unless another one has been picked.
    onInput: (theta) => update(focused ? { theta } : { theta, focus: 'z' }),
  });
  let focused = state.focus !== 'none';
  const paperExample = createButton('θ = 180° (the paper’s example)', () => update({ theta: 180 }));
  // The figure shows the one in focus as a ghost airplane turned by θ.
  const focus = createSelect<Focus>({
    label: 'Ghost in the figure',
    options: [
      { value: 'x', label: 'the airplane turned by Rx(θ)' },
      { value: 'y', label: 'the airplane turned by Ry(θ)' },
      { value: 'z', label: 'the airplane turned by Rz(θ)' },
      { value: 'none', label: 'none' },
    ],
    value: state.focus,
    onChange: (f) => {
      focused = true;
      update({ focus: f });
    },
  });
  box.append(
    inlineControls('§3.1 matrices', slider.element, focus.element, controlRow(paperExample)),
  );
  return {
    set(next) {
      slider.set(next.theta);
      focus.set(next.focus);
      if (next.focus !== 'none') focused = true;
    },
  };
}

/** §3.1's axis–angle quaternion: α, the axis β, and two ways to fill them in. */
export function createAxisAngleControls(
  box: HTMLElement,
  state: EulerState,
  update: Update,
  current: () => EulerState,
): ControlsView {
  const alphaSlider = createSlider({
    label: 'Angle α',
    min: -360,
    max: 360,
    step: 1,
    value: state.alpha,
    format: angleFormat,
    onInput: (alpha) => update({ alpha }),
  });
  const axisField = createAxisField({
    label: 'Axis β',
    value: state.axis,
    onChange: (axis) => update({ axis }, 'field'),
  });
  const fromModel = createButton('Use the airplane’s rotation', () => {
    const { axis, angle } = signedAxisAngle(rotationOf(current()));
    const round = (c: number) => Number(c.toFixed(4));
    update({
      alpha: Number((angle / DEG).toFixed(2)),
      axis: { x: round(axis.x), y: round(axis.y), z: round(axis.z) },
    });
  });
  const about180 = createButton('180° about z (the paper’s example)', () =>
    update({ alpha: 180, axis: { x: 0, y: 0, z: 1 } }),
  );
  box.append(
    inlineControls(
      '§3.1 axis–angle',
      alphaSlider.element,
      axisField.element,
      controlRow(fromModel, about180),
    ),
  );
  return {
    set(next, patch, source) {
      alphaSlider.set(next.alpha);
      if (patch.axis && source !== 'field') axisField.set(next.axis);
    },
  };
}
