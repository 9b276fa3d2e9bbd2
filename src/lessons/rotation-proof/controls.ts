/**
 * The rotation-proof controls: the walk through the proof (the case tabs, the line on show and
 * Previous / Next step, which the reading column holds), and under the figure θ with Play and the
 * −r switch, the axis u (presets, azimuth, elevation,
 * and the switch that makes it non-pure) and the three sliders of q. They show a
 * {@link ProofState} and report every change through `set`; the lesson owns the state.
 */
import { formatPlain } from '../../equations';
import { vec3 } from '../../math';
import type { Vec3 } from '../../math';
import {
  createButton,
  createSlider,
  createStepper,
  uniqueId,
  type Slider,
} from '../../ui/controls';
import { markPart } from '../../ui/embed-parts';
import { setAttr, setHidden, setText } from '../../ui/text';
import { COLORS } from './scene';
import {
  AXIS_PRESETS,
  CASES,
  LAMBDA_MAX,
  Q_MAX,
  Q_MIN,
  STEP_COUNTS,
  S_MAX,
  axisAngles,
  axisFromAngles,
  CASE_NOTES,
  caseNote,
  lambdaProblem,
  turnOf,
  type ProofCase,
  type ProofState,
} from './state';

/** The slider group the student is dragging: `show` leaves its thumbs where they are. */
export type KeepSlider = 'theta' | 'axis' | 'q' | 's';

export interface ProofControlsOptions {
  /** The lesson's current state. */
  readonly get: () => ProofState;
  /** Called with the new state on every change; `keep` names the group that made it. */
  readonly set: (next: ProofState, keep?: KeepSlider) => void;
  /** The stage's frame loop (Play): `frame` runs until the returned function is called. */
  readonly animate: (frame: (dtSeconds: number) => boolean) => () => void;
  /** `prefers-reduced-motion`: Play steps θ instead of sweeping it. */
  readonly reducedMotion: boolean;
  /** What the link said that had to be read another way (θ above 180°), shown at the θ slider. */
  readonly linkNote?: string | null;
}

export interface ProofControls {
  readonly element: HTMLElement;
  /** The case tabs, the note, Previous / Next step and the line's panel, for the lesson to place. */
  readonly walk: HTMLElement;
  /** The box in {@link walk} where the lesson mounts the panel of the line on show. */
  readonly stepHost: HTMLElement;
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

const toggle = (label: string, onClick: () => void): HTMLButtonElement =>
  createButton(label, onClick, 'control-toggle');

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

  // ---------------------------------------------------------------- the case tabs and the step
  const caseRow = document.createElement('div');
  caseRow.className = 'rp-cases';
  caseRow.setAttribute('role', 'tablist');
  caseRow.setAttribute('aria-label', 'Proof case shown in the figure');
  const panelId = uniqueId('rp-case-panel');
  const pick = (c: ProofCase): void => {
    const state = get();
    if (state.case !== c) set({ ...state, case: c, step: 1 });
  };
  const caseButtons = CASES.map((c, i) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = CASE_LABELS[c];
    b.id = `${panelId}-tab-${c}`;
    b.dataset.case = c;
    b.setAttribute('role', 'tab');
    b.setAttribute('aria-controls', panelId);
    b.addEventListener('click', () => pick(c));
    // The tab pattern: arrows move between the cases (and pick them), Home and End go to the ends.
    b.addEventListener('keydown', (event) => {
      const to =
        event.key === 'ArrowRight' || event.key === 'ArrowDown'
          ? (i + 1) % CASES.length
          : event.key === 'ArrowLeft' || event.key === 'ArrowUp'
            ? (i + CASES.length - 1) % CASES.length
            : event.key === 'Home'
              ? 0
              : event.key === 'End'
                ? CASES.length - 1
                : -1;
      if (to < 0) return;
      event.preventDefault();
      pick(CASES[to]!);
      caseButtons[to]!.focus();
    });
    caseRow.append(b);
    return b;
  });
  const casePanel = document.createElement('div');
  casePanel.className = 'rp-case-panel';
  casePanel.id = panelId;
  casePanel.setAttribute('role', 'tabpanel');
  // Every sentence the note can say, stacked in one grid cell with only the current one shown: the
  // box is as tall as the longest, so a new case does not move the walk and the text below it
  // (which then all had to be painted again).
  // The sentences on screen are hidden from assistive technology; a screen reader hears the one
  // live sentence, written as it changes (a visibility flip is not reliably announced).
  const note = document.createElement('p');
  note.className = 'rp-note';
  const spoken = document.createElement('span');
  spoken.className = 'control-sr';
  spoken.setAttribute('role', 'status');
  const noteLines = new Map(
    Object.values(CASE_NOTES).map((text) => {
      const line = document.createElement('span');
      line.className = 'rp-note-line';
      line.setAttribute('aria-hidden', 'true');
      line.textContent = text;
      note.append(line);
      return [text as string, line] as const;
    }),
  );
  note.append(spoken);
  let shownNote: HTMLElement | null = null;
  const showNote = (text: string): void => {
    setText(spoken, text);
    const line = noteLines.get(text);
    if (!line || line === shownNote) return;
    shownNote?.classList.remove('is-current');
    line.classList.add('is-current');
    shownNote = line;
  };
  const stepper = createStepper((delta) => {
    const state = get();
    const step = Math.min(STEP_COUNTS[state.case], Math.max(1, state.step + delta));
    if (step !== state.step) set({ ...state, step });
  });
  const stepRow = stepper.element;
  const stepHost = document.createElement('div');
  stepHost.className = 'rp-step-panel';
  casePanel.append(note, stepRow, stepHost);

  // ---------------------------------------------------------------- θ, and Play
  const thetaSlider = createSlider({
    label: 'θ in r = cos θ + u sin θ',
    min: 0,
    max: 180,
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
    // With reduced motion θ steps by 15° twice a second instead of sweeping.
    let held = 0;
    stopPlay = options.animate((dt) => {
      const state = get();
      let theta = state.theta;
      if (options.reducedMotion) {
        held += dt;
        if (held < 0.5) return true;
        held = 0;
        theta = Math.floor(theta / 15 + 1e-9) * 15 + 15;
      } else {
        theta += 20 * dt;
      }
      // Past 180°, r(θ) = −r(θ − 180°): go on with −r, so that r runs on smoothly and returns
      // to itself only after two whole turns of the figure.
      if (theta >= 180) set({ ...state, theta: theta - 180, neg: !state.neg });
      else set({ ...state, theta });
      return true;
    });
  });
  const negate = toggle('Use −r', () => set({ ...get(), neg: !get().neg }));
  negate.classList.add('rp-negate');
  const thetaRow = document.createElement('div');
  thetaRow.className = 'rp-theta';
  thetaRow.append(thetaSlider.element, play, negate);
  const linkNote = document.createElement('p');
  linkNote.className = 'rp-help';
  linkNote.setAttribute('role', 'status');
  linkNote.textContent = options.linkNote ?? '';
  linkNote.hidden = !options.linkNote;
  thetaRow.append(linkNote);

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
  const nonPure = toggle('Give u a scalar part (not pure)', () =>
    set({ ...get(), nonPure: !get().nonPure }),
  );
  nonPure.classList.add('rp-nonpure');
  const sSlider = createSlider({
    label: 's, the scalar part of u (|u| stays 1)',
    min: -S_MAX,
    max: S_MAX,
    step: 0.05,
    value: initial.s,
    name: 'u-scalar',
    onInput: (value) => set({ ...get(), s: value }, 's'),
  });
  axisBox.append(
    axisPresetRow,
    azimuthSlider.element,
    elevationSlider.element,
    nonPure,
    sSlider.element,
  );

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

  // The walk through the proof: the reading column places it beside its text.
  const walk = document.createElement('div');
  walk.className = 'rp-walk';
  walk.append(
    markPart(caseRow, 'cases', 'The three cases'),
    markPart(casePanel, 'steps', 'The proof line by line'),
  );
  // Each a part that an embed can leave out (`show=`).
  element.append(
    markPart(thetaRow, 'theta', 'θ, Play and −r'),
    markPart(axisBox, 'axis', 'The axis u'),
    markPart(qBox, 'q', 'q'),
  );

  const show = (state: ProofState, keep?: KeepSlider): void => {
    if (keep !== 'theta') thetaSlider.set(Math.round(state.theta));
    if (keep !== 'axis') {
      ({ azimuth, elevation } = axisAngles(state.u));
      azimuthSlider.set(Math.round(azimuth));
      elevationSlider.set(Math.round(elevation));
    }
    if (keep !== 'q') for (const { axis, slider } of qSliders) slider.set(state.q[axis]);
    showNote(caseNote(state));
    caseButtons.forEach((b, i) => {
      const on = CASES[i] === state.case;
      setAttr(b, 'aria-selected', String(on));
      if (b.tabIndex !== (on ? 0 : -1)) b.tabIndex = on ? 0 : -1;
    });
    setAttr(casePanel, 'aria-labelledby', `${panelId}-tab-${state.case}`);
    const steps = STEP_COUNTS[state.case];
    stepper.set(state.step, steps, 'Line');
    setAttr(negate, 'aria-pressed', String(state.neg));
    setAttr(nonPure, 'aria-pressed', String(state.nonPure));
    setHidden(sSlider.element, !state.nonPure);
    if (keep !== 's') sSlider.set(state.s);
    for (const { preset, button } of axisButtons)
      setAttr(button, 'aria-pressed', String(close(preset.u, state.u)));
    const inCase1 = state.case === '1';
    for (const { slider } of qSliders)
      if (slider.input.disabled !== inCase1) slider.input.disabled = inCase1;
    const hint = inCase1
      ? 'Case 1 uses q = u, so these sliders wait until you pick case 2 or 3.'
      : state.case === '2'
        ? 'Case 2 uses the part of this q perpendicular to u.'
        : '';
    setText(qHint, hint);
    setHidden(qHint, hint === '');
  };

  return {
    element,
    walk,
    stepHost,
    show,
    stop: () => {
      stop();
    },
  };
}

export interface LambdaControl {
  readonly element: HTMLElement;
  /** Shows λ (from the URL or elsewhere) without calling `set`. */
  show(lambda: number): void;
  /** The refusal on screen, or null. */
  readonly message: string | null;
}

/** λ as the messages say it: its own digits (up to 6), with a true minus sign. */
const lambdaText = (v: number): string => String(Number(v.toPrecision(6))).replace(/^-/, '−');

/** The slider's step: 0 is the only value on it that λ may not take. */
const LAMBDA_STEP = 0.05;

/**
 * λ for the P7 panel: a slider from −3 to 3 with its number field. λ = 0 is refused with a
 * message under the field and the last λ kept: a drag or an arrow key that lands on 0 steps over
 * it to ±0.05 (so the keys can still cross from positive to negative), a typed 0 (or any λ
 * closer to 0 than the URL takes) keeps the λ in use. The panel never sees 0, so never NaN.
 */
export function createLambdaControl(
  initial: number,
  options: { readonly get: () => number; readonly set: (lambda: number) => void },
): LambdaControl {
  const slider = createSlider({
    label: 'λ, the real number that scales r',
    min: -LAMBDA_MAX,
    max: LAMBDA_MAX,
    step: LAMBDA_STEP,
    value: initial,
    name: 'lambda',
    onInput: (value) => {
      const problem = lambdaProblem(value);
      if (problem === null) {
        refuse(null);
        options.set(value);
        return;
      }
      const before = options.get();
      // From the range itself (drag or keys): past 0, on the side it was heading to. A pointer
      // still on the 0 step after that sends 0 again: λ stays on the side it stepped to, rather
      // than flipping sign with every move.
      if (value === 0 && fromRange) {
        const over = steppedOver ? before : before > 0 ? -LAMBDA_STEP : LAMBDA_STEP;
        steppedOver = true;
        refuse(`${problem} The slider steps over it, to λ = ${lambdaText(over)}.`, false);
        slider.set(over);
        if (over !== before) options.set(over);
        return;
      }
      refuse(`${problem} Still using λ = ${lambdaText(before)}.`);
      slider.set(before);
    },
  });
  // Which element the input came from: the range (a drag, a key) or the number field. Captured
  // here, before the slider's own handlers call onInput; focus would not tell, since clicking a
  // range does not focus it in every browser.
  let fromRange = false;
  let steppedOver = false;
  for (const type of ['input', 'keydown', 'change'])
    slider.element.addEventListener(
      type,
      (event) => {
        fromRange = event.target === slider.input;
        if (!fromRange || Number(slider.input.value) !== 0) steppedOver = false;
      },
      true,
    );
  slider.element.classList.add('rp-lambda');
  const field = slider.element.querySelector<HTMLInputElement>('.control-number');
  const error = document.createElement('p');
  error.className = 'control-error rp-lambda-error';
  error.id = uniqueId('rp-lambda-error');
  error.setAttribute('role', 'alert');
  error.hidden = true;
  slider.element.append(error);
  let message: string | null = null;
  /**
   * Shows `text` under the field. `invalid`: a value refused (an alert, and the inputs marked
   * invalid); otherwise a note on a value that was adjusted and is in use (a status).
   */
  function refuse(text: string | null, invalid = true): void {
    message = text;
    setText(error, text ?? '');
    setHidden(error, text === null);
    setAttr(error, 'role', invalid ? 'alert' : 'status');
    for (const input of [slider.input, field]) {
      if (!input) continue;
      if (text) {
        if (invalid) setAttr(input, 'aria-invalid', 'true');
        else input.removeAttribute('aria-invalid');
        setAttr(input, 'aria-describedby', error.id);
      } else if (input.getAttribute('aria-describedby') === error.id) {
        input.removeAttribute('aria-invalid');
        input.removeAttribute('aria-describedby');
      }
    }
  }
  // Typing a new value takes the refusal away; the slider's own message (not a number, beyond
  // the slider) is its own.
  field?.addEventListener('input', () => refuse(null));
  return {
    element: slider.element,
    show: (lambda) => slider.set(lambda),
    get message() {
      return message;
    },
  };
}
