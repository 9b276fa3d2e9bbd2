/**
 * The rotation-proof controls under the figure: the case selector and its note, θ with Play, the
 * axis u (presets, azimuth, elevation) and the three sliders of q. They show a {@link ProofState}
 * and report every change through `set`; the lesson owns the state.
 */
import { formatPlain } from '../../equations';
import { vec3 } from '../../math';
import type { Vec3 } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { COLORS } from './scene';
import {
  AXIS_PRESETS,
  CASES,
  Q_MAX,
  Q_MIN,
  axisAngles,
  axisFromAngles,
  caseNote,
  turnOf,
  wrapDegrees,
  type ProofCase,
  type ProofState,
} from './state';

/** The slider group the student is dragging: `show` leaves its thumbs where they are. */
export type KeepSlider = 'theta' | 'axis' | 'q';

export interface ProofControlsOptions {
  /** The lesson's current state. */
  readonly get: () => ProofState;
  /** Called with the new state on every change; `keep` names the group that made it. */
  readonly set: (next: ProofState, keep?: KeepSlider) => void;
  /** The stage's frame loop (Play): `frame` runs until the returned function is called. */
  readonly animate: (frame: (dtSeconds: number) => boolean) => () => void;
}

export interface ProofControls {
  readonly element: HTMLElement;
  /** Shows `state`: thumbs (except the group in `keep`), pressed buttons, the note and hints. */
  show(state: ProofState, keep?: KeepSlider): void;
  /** Pauses Play. */
  stop(): void;
}

const CASE_LABELS: Record<ProofCase, string> = {
  '1': 'Case 1: q = u',
  '2': 'Case 2: q ⟂ u',
  '3': 'Case 3: any q',
};

const close = (a: Vec3, b: Vec3): boolean =>
  Math.abs(a.x - b.x) < 1e-9 && Math.abs(a.y - b.y) < 1e-9 && Math.abs(a.z - b.z) < 1e-9;

const toggle = (label: string, onClick: () => void): HTMLButtonElement => {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = 'control-toggle';
  b.textContent = label;
  b.addEventListener('click', onClick);
  return b;
};

const group = (color: string, legend: string): HTMLFieldSetElement => {
  const box = document.createElement('fieldset');
  box.className = 'rp-group';
  const title = document.createElement('legend');
  title.innerHTML = `<span class="rp-dot" style="background:${color}"></span>${legend}`;
  box.append(title);
  return box;
};

export function createProofControls(
  initial: ProofState,
  options: ProofControlsOptions,
): ProofControls {
  const { get, set } = options;
  const element = document.createElement('div');
  element.className = 'rp-controls';

  // ---------------------------------------------------------------- the case and its note
  const caseRow = document.createElement('div');
  caseRow.className = 'rp-cases';
  caseRow.setAttribute('role', 'group');
  caseRow.setAttribute('aria-label', 'Proof case shown in the figure');
  const caseButtons = CASES.map((c) => {
    const b = toggle(CASE_LABELS[c], () => set({ ...get(), case: c }));
    b.dataset.case = c;
    caseRow.append(b);
    return b;
  });
  const note = document.createElement('p');
  note.className = 'rp-note';
  note.setAttribute('role', 'status');

  // ---------------------------------------------------------------- θ, and Play
  const thetaSlider = createSlider({
    label: 'θ in r = cos θ + u sin θ',
    min: 0,
    max: 360,
    step: 1,
    value: Math.round(initial.theta),
    name: 'theta',
    format: (v) => `${formatPlain(v, 3)}° (rotation 2θ = ${formatPlain(turnOf(v), 3)}°)`,
    onInput: (theta) => set({ ...get(), theta }, 'theta'),
  });
  let stopPlay: (() => void) | null = null;
  const play = document.createElement('button');
  play.type = 'button';
  play.className = 'control-toggle rp-play';
  play.textContent = 'Play';
  play.setAttribute('aria-pressed', 'false');
  const stop = (): void => {
    stopPlay?.();
    stopPlay = null;
    play.setAttribute('aria-pressed', 'false');
    play.textContent = 'Play';
  };
  play.addEventListener('click', () => {
    if (stopPlay) return stop();
    play.setAttribute('aria-pressed', 'true');
    play.textContent = 'Pause';
    // 20° of θ (40° of rotation) per second: one full turn of R in 9 s.
    stopPlay = options.animate((dt) => {
      const state = get();
      set({ ...state, theta: wrapDegrees(state.theta + 20 * dt) });
      return true;
    });
  });
  const thetaRow = document.createElement('div');
  thetaRow.className = 'rp-theta';
  thetaRow.append(thetaSlider.element, play);

  // ---------------------------------------------------------------- the axis u
  const axisBox = group(COLORS.axis, 'Axis u (unit)');
  const axisPresetRow = document.createElement('div');
  axisPresetRow.className = 'rp-presets';
  const axisButtons = AXIS_PRESETS.map((preset) => {
    const button = toggle(preset.label, () => set({ ...get(), u: preset.u }));
    axisPresetRow.append(button);
    return { preset, button };
  });
  // The sliders' own angles: at the poles the azimuth is not a function of u, so keep the one set.
  let { azimuth, elevation } = axisAngles(initial.u);
  const setAxis = (): void => set({ ...get(), u: axisFromAngles(azimuth, elevation) }, 'axis');
  const azimuthSlider = createSlider({
    label: 'Azimuth (from i towards j)',
    min: -180,
    max: 180,
    step: 1,
    value: Math.round(azimuth),
    unit: '°',
    name: 'axis-azimuth',
    onInput: (value) => {
      azimuth = value;
      setAxis();
    },
  });
  const elevationSlider = createSlider({
    label: 'Elevation (towards k)',
    min: -90,
    max: 90,
    step: 1,
    value: Math.round(elevation),
    unit: '°',
    name: 'axis-elevation',
    onInput: (value) => {
      elevation = value;
      setAxis();
    },
  });
  axisBox.append(axisPresetRow, azimuthSlider.element, elevationSlider.element);

  // ---------------------------------------------------------------- the vector q
  const qBox = group(COLORS.q, 'q = xi + yj + zk');
  const qSliders: { axis: 'x' | 'y' | 'z'; slider: Slider }[] = (['x', 'y', 'z'] as const).map(
    (axis) => {
      const slider = createSlider({
        label: axis,
        min: Q_MIN,
        max: Q_MAX,
        step: 0.05,
        value: initial.q[axis],
        name: `q-${axis}`,
        onInput: (value) => {
          const state = get();
          const v = state.q;
          const q = vec3(
            axis === 'x' ? value : v.x,
            axis === 'y' ? value : v.y,
            axis === 'z' ? value : v.z,
          );
          set({ ...state, q }, 'q');
        },
      });
      qBox.append(slider.element);
      return { axis, slider };
    },
  );
  const qHint = document.createElement('p');
  qHint.className = 'rp-help';
  qBox.append(qHint);

  element.append(caseRow, note, thetaRow, axisBox, qBox);

  const show = (state: ProofState, keep?: KeepSlider): void => {
    if (keep !== 'theta') thetaSlider.set(Math.round(state.theta));
    if (keep !== 'axis') {
      ({ azimuth, elevation } = axisAngles(state.u));
      azimuthSlider.set(Math.round(azimuth));
      elevationSlider.set(Math.round(elevation));
    }
    if (keep !== 'q') for (const { axis, slider } of qSliders) slider.set(state.q[axis]);
    note.textContent = caseNote(state);
    caseButtons.forEach((b, i) => b.setAttribute('aria-pressed', String(CASES[i] === state.case)));
    for (const { preset, button } of axisButtons)
      button.setAttribute('aria-pressed', String(close(preset.u, state.u)));
    const inCase1 = state.case === '1';
    for (const { slider } of qSliders) slider.input.disabled = inCase1;
    qHint.textContent = inCase1
      ? 'Case 1 uses q = u, so these sliders wait until you pick case 2 or 3.'
      : state.case === '2'
        ? 'Case 2 uses the part of this q perpendicular to u.'
        : '';
    qHint.hidden = qHint.textContent === '';
  };

  return { element, show, stop };
}
