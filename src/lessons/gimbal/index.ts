/**
 * `#/gimbal`, §4.1 of the paper: the 3-axis gimbal (Figure 4), its matrix R(α, β, γ) (E10), the
 * β = π/2 substitution (E11) and gimbal lock, and the orientation's quaternion, which has no
 * singularity (P8). One {@link GimbalState} drives the rings, the controls and every panel.
 */
import { fromAxisAngle, multiply } from '../../math';
import type { Quat, Vec3 } from '../../math';
import {
  controlRow,
  createButton,
  createSlider,
  createToggle,
  type Slider,
} from '../../ui/controls';
import { mountEquationPanels, type EquationPanels } from '../../ui/equation-panel';
import type { LessonContext, MountedLesson } from '../types';
import { keyPanels } from './equations';
import { mountLessonText } from '../../ui/lesson-text';
import { parts } from './parts';
import { createGimbalScene } from './scene';
import {
  DEG,
  LOCKED_BELOW,
  NEAR_BELOW,
  followAngles,
  lockDistance,
  lostAxisOf,
  orientationOf,
  schema,
  type GimbalState,
} from './state';
import './style.css';

const degreesText = (v: number, digits = 1): string =>
  `${Number(v.toFixed(digits))}°`.replace(/^-/, '\u2212');
const angleFormat = (v: number): string =>
  `${degreesText(v)} (${(v * DEG).toFixed(3).replace(/^-/, '\u2212')} rad)`;

/** The demo: a turn about the lost axis, there and back, every 4 s (amplitude 30°). */
const DEMO_PERIOD = 4;
const DEMO_AMPLITUDE = 30 * DEG;

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url } = context;
  let state: GimbalState = url.read(schema);
  const groups: EquationPanels<GimbalState>[] = [];
  const cleanups: (() => void)[] = [];

  stage.setView([4.7, 3.3, 2.7]);
  const scene = createGimbalScene(stage);

  // The reading column is lesson.md; its panels follow the same state as the figure.
  const text = mountLessonText(slots.text, parts, state, { url });

  // ---------------------------------------------------------------- controls under the scene
  const sliderFor = (key: 'alpha' | 'beta' | 'gamma', label: string): Slider =>
    createSlider({
      label,
      min: -180,
      max: 180,
      step: 1,
      value: state[key],
      format: angleFormat,
      onInput: (value) => {
        stopDemo();
        update({ [key]: value } as Partial<GimbalState>);
      },
    });
  const sliders = {
    alpha: sliderFor('alpha', 'α: outer ring about x (roll)'),
    beta: sliderFor('beta', 'β: middle ring about y′ (pitch)'),
    gamma: sliderFor('gamma', 'γ: inner ring about z″ (yaw)'),
  };
  sliders.alpha.element.classList.add('ring-outer');
  sliders.beta.element.classList.add('ring-middle');
  sliders.gamma.element.classList.add('ring-inner');

  let unlockBeta = state.beta === 90 ? 30 : state.beta;
  const lockToggle = createToggle({
    label: 'Lock: β = 90°',
    pressed: state.beta === 90,
    onChange: (pressed) => {
      stopDemo();
      if (pressed) {
        unlockBeta = state.beta;
        update({ beta: 90 });
      } else {
        update({ beta: unlockBeta === 90 ? 30 : unlockBeta });
      }
    },
  });
  const demoToggle = createToggle({
    label: 'Turn about the lost axis',
    pressed: false,
    onChange: (pressed) => (pressed ? startDemo() : stopDemo()),
  });
  demoToggle.element.setAttribute('aria-describedby', 'gimbal-demo-hint');
  const resetButton = createButton('Reset', () => {
    stopDemo();
    update({ alpha: 20, beta: 30, gamma: 40 });
  });

  const meterBox = document.createElement('div');
  meterBox.className = 'lock-meter';
  const meterLabel = document.createElement('label');
  meterLabel.htmlFor = 'gimbal-lock-meter';
  meterLabel.textContent = 'Distance from gimbal lock';
  const meterValue = document.createElement('span');
  meterValue.className = 'lock-meter-value';
  const meterHead = document.createElement('div');
  meterHead.className = 'control-head';
  meterHead.append(meterLabel, meterValue);
  const meter = document.createElement('meter');
  meter.id = 'gimbal-lock-meter';
  meter.min = 0;
  meter.max = 90;
  meter.low = NEAR_BELOW;
  meter.high = NEAR_BELOW + 0.01;
  meter.optimum = 90;
  const meterText = document.createElement('p');
  meterText.className = 'lock-meter-text';
  meterText.setAttribute('aria-live', 'polite');
  meterBox.append(meterHead, meter, meterText);

  const demoHint = document.createElement('p');
  demoHint.id = 'gimbal-demo-hint';
  demoHint.className = 'lesson-status';
  demoHint.textContent =
    'Turns the airplane 30° each way about the lost axis and shows the ring angles that follow it.';

  slots.controls.append(
    sliders.alpha.element,
    sliders.beta.element,
    sliders.gamma.element,
    controlRow(lockToggle.element, demoToggle.element, resetButton),
    demoHint,
    meterBox,
  );
  cleanups.push(() => {
    Object.values(sliders).forEach((s) => s.element.remove());
    lockToggle.element.parentElement?.remove();
    demoHint.remove();
    meterBox.remove();
  });

  groups.push(mountEquationPanels(slots.keyPanels, keyPanels, state, { url }));

  // ---------------------------------------------------------------- the demo
  let stop: (() => void) | null = null;
  let swing = { alpha: 0, gamma: 0 };
  function startDemo(): void {
    stopDemo();
    const start = state;
    const q0: Quat = orientationOf(start);
    const n = lostAxisOf(start);
    let t = 0;
    let prev: [number, number, number] = [start.alpha, start.beta, start.gamma];
    let lo = { alpha: start.alpha, gamma: start.gamma };
    let hi = { ...lo };
    swing = { alpha: 0, gamma: 0 };
    demoToggle.set(true);
    stop = stage.animate((dt) => {
      t += dt;
      const phi = DEMO_AMPLITUDE * Math.sin((2 * Math.PI * t) / DEMO_PERIOD);
      const q = multiply(fromAxisAngle(n, phi), q0);
      const next = followAngles(q, prev);
      // Unwrap so the swing counts the rings' real travel, not a jump at ±180°.
      const unwrap = (a: number, b: number) => b + ((((a - b + 180) % 360) + 360) % 360) - 180;
      const alpha = unwrap(next[0], prev[0]);
      const gamma = unwrap(next[2], prev[2]);
      lo = { alpha: Math.min(lo.alpha, alpha), gamma: Math.min(lo.gamma, gamma) };
      hi = { alpha: Math.max(hi.alpha, alpha), gamma: Math.max(hi.gamma, gamma) };
      swing = { alpha: hi.alpha - lo.alpha, gamma: hi.gamma - lo.gamma };
      prev = [alpha, next[1], gamma];
      update({ alpha: next[0], beta: next[1], gamma: next[2] }, { lost: n });
      return true;
    });
  }
  function stopDemo(): void {
    if (!stop) return;
    stop();
    stop = null;
    demoToggle.set(false);
    update({});
  }

  // ---------------------------------------------------------------- one state, every view
  const round = (v: number) => Math.round(v * 100) / 100;
  const update = (patch: Partial<GimbalState>, options: { lost?: Vec3 } = {}): void => {
    state = { ...state, ...patch };
    // Slider-sized values in the URL and on screen (the demo produces long decimals).
    state = { alpha: round(state.alpha), beta: round(state.beta), gamma: round(state.gamma) };
    url.write(schema, state);
    sliders.alpha.set(state.alpha);
    sliders.beta.set(state.beta);
    sliders.gamma.set(state.gamma);
    lockToggle.set(state.beta === 90);
    render(options.lost);
  };

  const render = (demoAxis?: Vec3): void => {
    const distance = lockDistance(state);
    const near = distance < NEAR_BELOW;
    const locked = distance < LOCKED_BELOW;
    scene.update({
      alpha: state.alpha * DEG,
      beta: state.beta * DEG,
      gamma: state.gamma * DEG,
      lostAxis: demoAxis ?? (near ? lostAxisOf(state) : null),
    });
    text.update(state);
    for (const group of groups) group.update(state);
    meter.value = distance;
    meterValue.textContent = degreesText(distance);
    meterBox.dataset.state = locked ? 'locked' : near ? 'near' : 'free';
    const status = stop
      ? `The rings have swung α through ${degreesText(swing.alpha, 0)} and γ through ${degreesText(swing.gamma, 0)} to follow a 60° turn.`
      : locked
        ? 'Locked: α and γ now turn the airplane about the same axis.'
        : near
          ? 'Close to lock: the inner and outer axles are almost lined up.'
          : 'Free: the three rings turn the airplane about three different axes.';
    if (meterText.textContent !== status) meterText.textContent = status;
    stage.describe(
      `A 3-axis gimbal: the red outer ring at α = ${degreesText(state.alpha)}, the green middle ring at β = ${degreesText(state.beta)}, the blue inner ring at γ = ${degreesText(state.gamma)}, holding an airplane. ${locked ? 'The gimbal is locked: the inner and outer axles are aligned.' : `${degreesText(distance)} from gimbal lock.`}`,
    );
    stage.element.dataset.modelMatrix = scene
      .modelMatrix()
      .map((v) => (Math.abs(v) < 5e-8 ? 0 : v).toFixed(7))
      .join(',');
    stage.requestRender();
  };

  render();

  return {
    dispose() {
      stop?.();
      stop = null;
      text.dispose();
      for (const group of groups) group.dispose();
      scene.dispose();
      for (const cleanup of cleanups) cleanup();
    },
  };
}
