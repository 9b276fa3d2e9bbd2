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
  createToggle,
} from '../../ui/controls';
import { createAxisField } from '../../ui/axis-field';
import { inlineControls } from '../../ui/prose';
import { signedAxisAngle } from './equations';
import {
  ANGLE_AXES,
  ANGLE_NAMES,
  DEG,
  SEQUENCES,
  SEQUENCE_LABELS,
  degreesText,
  radiansText,
  rotationOf,
  type EulerState,
  type Sequence,
} from './state';
import { setText } from '../../ui/text';

/** Where a change came from: the axis field is never rewritten while the student types in it. */
export type Source = 'field' | 'other';
export type Update = (patch: Partial<EulerState>, source?: Source) => void;

export interface ControlsView {
  set(state: EulerState, patch: Partial<EulerState>, source: Source): void;
}

const angleFormat = (v: number): string => `${degreesText(v)} (${radiansText(v)})`;

const ANGLE_KEYS = ['phi', 'theta2', 'psi'] as const;

/** Under the figure: the sequence, its three angles, −q, a reset and the status line. */
export function createModelControls(
  host: HTMLElement,
  state: EulerState,
  update: Update,
): ControlsView & { readonly status: HTMLElement; dispose(): void } {
  const seqSelect = createSelect<Sequence>({
    label: 'Euler sequence (intrinsic)',
    options: SEQUENCES.map((value) => ({ value, label: SEQUENCE_LABELS[value] })),
    value: state.seq,
    onChange: (seq) => update({ seq }),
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
    sliders.forEach((slider, i) => {
      const label = slider.element.querySelector('label');
      if (label) setText(label, `${ANGLE_NAMES[seq][i]} about ${ANGLE_AXES[seq][i]}`);
    });
  };
  const negToggle = createToggle({
    label: 'Apply −q',
    pressed: state.neg,
    onChange: (neg) => update({ neg }),
  });
  const reset = createButton('Reset angles', () => update({ phi: 30, theta2: 50, psi: 70 }));
  const status = document.createElement('p');
  status.className = 'lesson-status';
  status.setAttribute('aria-live', 'polite');
  const row = controlRow(negToggle.element, reset);
  host.append(seqSelect.element, ...sliders.map((s) => s.element), row, status);
  labelAngles(state.seq);
  return {
    status,
    set(next) {
      sliders.forEach((s, i) => s.set(next[ANGLE_KEYS[i]!]));
      seqSelect.set(next.seq);
      negToggle.set(next.neg);
      labelAngles(next.seq);
    },
    dispose() {
      seqSelect.element.remove();
      sliders.forEach((s) => s.element.remove());
      row.remove();
      status.remove();
    },
  };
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
    onInput: (theta) => update({ theta }),
  });
  const paperExample = createButton('θ = 180° (the paper’s example)', () => update({ theta: 180 }));
  box.append(inlineControls('§3.1 matrices', slider.element, controlRow(paperExample)));
  return { set: (next) => slider.set(next.theta) };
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
