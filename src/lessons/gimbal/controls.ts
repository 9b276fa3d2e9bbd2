/**
 * The gimbal's controls under the figure: one slider per ring, the lock and demo switches, Reset,
 * and the meter that says how far the rings are from gimbal lock.
 */
import {
  controlRow,
  createButton,
  createSelect,
  createSlider,
  createToggle,
  type Slider,
  type Toggle,
} from '../../ui/controls';
import { markPart } from '../../ui/embed-parts';
import { setAttr, setText } from '../../ui/text';
import {
  CONVENTIONS,
  DEG,
  LOCKED_BELOW,
  NEAR_BELOW,
  ORDERS,
  conventionOf,
  defaultAngles,
  type Convention,
  type GimbalOrder,
  type GimbalState,
} from './state';

export const degreesText = (v: number, digits = 1): string =>
  `${Number(v.toFixed(digits))}°`.replace(/^-/, '\u2212');
const angleFormat = (v: number): string =>
  `${degreesText(v)} (${(v * DEG).toFixed(3).replace(/^-/, '\u2212')} rad)`;

/** The meter's fill: how many steps across, and its colour in each state (as the border's). */
const FILL_STEPS = 360;
// Each at least 3:1 against the bar's empty part, light and dark (the border keeps #c89100).
const FILL_COLOURS = { free: '#1f8a3b', near: '#a06f00', locked: '#d55e00' } as const;

/** What the lock meter reads for a distance from lock, in degrees. */
export type LockState = 'free' | 'near' | 'locked';
export const lockStateOf = (distance: number): LockState =>
  distance < LOCKED_BELOW ? 'locked' : distance < NEAR_BELOW ? 'near' : 'free';

export interface GimbalControls {
  readonly elements: readonly HTMLElement[];
  readonly demoToggle: Toggle;
  /** Shows `state` in the sliders and the lock switch. */
  sync(state: GimbalState): void;
  /** Shows the distance from lock, in degrees, the degrees of freedom, and the sentence under the meter. */
  meter(distance: number, text: string, freedom: { rank: 2 | 3; smallest: number }): void;
  dispose(): void;
}

export interface GimbalControlHandlers {
  /** A control changed the angles (the demo, if running, has already stopped). */
  readonly set: (patch: Partial<GimbalState>) => void;
  readonly startDemo: () => void;
  readonly stopDemo: () => void;
  /** The current state, for the lock switch's memory of β. */
  readonly state: () => GimbalState;
  /** The convention selector changed: the airplane keeps its orientation, the rings re-read it. */
  readonly order: (order: GimbalOrder) => void;
}

/** A slider's label: the angle, its ring, its axis and its role, as the convention names them. */
const sliderLabel = (c: Convention, i: 0 | 1 | 2): string =>
  `${c.names[i]}: ${['outer', 'middle', 'inner'][i]} ring about ${c.primed[i]} (${c.roles[i]})`;

export function createGimbalControls(
  initial: GimbalState,
  on: GimbalControlHandlers,
): GimbalControls {
  const sliderFor = (key: 'alpha' | 'beta' | 'gamma', label: string, ring: string): Slider => {
    const slider = createSlider({
      label,
      min: -180,
      max: 180,
      step: 1,
      value: initial[key],
      format: angleFormat,
      onInput: (value) => {
        on.stopDemo();
        on.set({ [key]: value });
      },
    });
    slider.element.classList.add(ring);
    return slider;
  };
  const initialConvention = conventionOf(initial);
  const sliders = {
    alpha: sliderFor('alpha', sliderLabel(initialConvention, 0), 'ring-outer'),
    beta: sliderFor('beta', sliderLabel(initialConvention, 1), 'ring-middle'),
    gamma: sliderFor('gamma', sliderLabel(initialConvention, 2), 'ring-inner'),
  };
  const orderSelect = createSelect<GimbalOrder>({
    label: 'Convention (the outer ring is the first turn)',
    options: ORDERS.map((order) => ({ value: order, label: CONVENTIONS[order].title })),
    value: initialConvention.order,
    onChange: (order) => {
      on.stopDemo();
      on.order(order);
    },
  });

  let unlockBeta = initial.beta === 90 ? 30 : initial.beta;
  const lockToggle = createToggle({
    label: `Lock: ${initialConvention.names[1]} = 90°`,
    pressed: initial.beta === 90,
    onChange: (pressed) => {
      on.stopDemo();
      if (pressed) {
        unlockBeta = on.state().beta;
        on.set({ beta: 90 });
      } else {
        on.set({ beta: unlockBeta === 90 ? 30 : unlockBeta });
      }
    },
  });
  const demoToggle = createToggle({
    label: 'Turn about the lost axis',
    pressed: false,
    onChange: (pressed) => (pressed ? on.startDemo() : on.stopDemo()),
  });
  demoToggle.element.setAttribute('aria-describedby', 'gimbal-demo-hint');
  const resetButton = createButton('Reset', () => {
    on.stopDemo();
    on.set(defaultAngles(conventionOf(on.state()).order));
  });

  const meterBox = document.createElement('div');
  meterBox.className = 'lock-meter';
  const meterLabel = document.createElement('span');
  meterLabel.id = 'gimbal-lock-meter-label';
  meterLabel.textContent = 'Distance from gimbal lock';
  const meterValue = document.createElement('span');
  meterValue.className = 'lock-meter-value';
  const meterHead = document.createElement('div');
  meterHead.className = 'control-head';
  meterHead.append(meterLabel, meterValue);
  // Not a <meter>: a native meter's new value resizes the bar inside it, and the browser then
  // rebuilds the page's layers on every flight step (0.3 ms, more than the rest of the meter). The
  // fill is drawn on a canvas the size of the bar, so a new value restyles and lays out nothing;
  // where a 2D canvas is missing, the bar's background shows it.
  const meter = document.createElement('div');
  meter.className = 'lock-meter-bar';
  meter.setAttribute('role', 'meter');
  meter.setAttribute('aria-labelledby', meterLabel.id);
  meter.setAttribute('aria-valuemin', '0');
  meter.setAttribute('aria-valuemax', '90');
  const fillCanvas = document.createElement('canvas');
  fillCanvas.width = FILL_STEPS;
  fillCanvas.height = 1;
  fillCanvas.setAttribute('aria-hidden', 'true');
  const fillPen = fillCanvas.getContext('2d');
  if (fillPen) meter.append(fillCanvas);
  else meter.dataset.fill = 'background';
  const drawFill = (fraction: number, state: LockState): void => {
    if (!fillPen) {
      const colour = FILL_COLOURS[state];
      meter.style.backgroundImage = `linear-gradient(${colour}, ${colour})`;
      meter.style.backgroundSize = `${(100 * fraction).toFixed(2)}% 100%`;
      return;
    }
    fillPen.clearRect(0, 0, FILL_STEPS, 1);
    fillPen.fillStyle = FILL_COLOURS[state];
    fillPen.fillRect(0, 0, Math.round(fraction * FILL_STEPS), 1);
  };
  const meterText = document.createElement('p');
  meterText.className = 'lock-meter-text';
  meterText.setAttribute('aria-live', 'polite');
  // The rank of the angles-to-rotation map, from the Jacobian's smallest singular value.
  const freedomLine = document.createElement('p');
  freedomLine.className = 'lock-meter-freedom';
  const freedomValue = document.createElement('strong');
  const freedomWhy = document.createElement('span');
  freedomLine.append('Degrees of freedom: ', freedomValue, ' ', freedomWhy);
  const margin = document.createElement('p');
  margin.className = 'lock-meter-margin';
  const marginText = (c: Convention): string =>
    `Locked means within ${LOCKED_BELOW}° of ${c.names[1]} = ±90°, here and in every panel.`;
  margin.textContent = marginText(initialConvention);
  meterBox.append(meterHead, meter, meterText, freedomLine, margin);

  const demoHint = document.createElement('p');
  demoHint.id = 'gimbal-demo-hint';
  demoHint.className = 'lesson-status';
  demoHint.textContent =
    'Turns the airplane 30° each way about the lost axis and shows the ring angles that follow it.';

  // Each a part that an embed can leave out (`show=`); the demo's hint goes with its buttons.
  const elements = [
    markPart(orderSelect.element, 'convention', 'Convention'),
    markPart(sliders.alpha.element, 'outer', 'Outer ring'),
    markPart(sliders.beta.element, 'middle', 'Middle ring'),
    markPart(sliders.gamma.element, 'inner', 'Inner ring'),
    markPart(
      controlRow(lockToggle.element, demoToggle.element, resetButton),
      'lock',
      'Lock, lost-axis demo and reset',
    ),
    markPart(demoHint, 'lock', 'Lock, lost-axis demo and reset'),
    markPart(meterBox, 'meter', 'Distance from gimbal lock'),
  ];
  let shownOrder = initialConvention.order;
  let shownFill: { steps: number; state: LockState | null } = { steps: -1, state: null };
  return {
    elements,
    demoToggle,
    sync(state) {
      const c = conventionOf(state);
      if (orderSelect.value !== c.order || shownOrder !== c.order) {
        shownOrder = c.order;
        orderSelect.set(c.order);
        sliders.alpha.setLabel(sliderLabel(c, 0));
        sliders.beta.setLabel(sliderLabel(c, 1));
        sliders.gamma.setLabel(sliderLabel(c, 2));
        setText(lockToggle.element, `Lock: ${c.names[1]} = 90°`);
        setText(margin, marginText(c));
      }
      sliders.alpha.set(state.alpha);
      sliders.beta.set(state.beta);
      sliders.gamma.set(state.gamma);
      lockToggle.set(state.beta === 90);
    },
    meter(distance, text, freedom) {
      const shown = degreesText(distance);
      // As shown (0.1°): a value that changes in the last digits only would be announced anew.
      setAttr(meter, 'aria-valuenow', String(Number(distance.toFixed(1))));
      setAttr(meter, 'aria-valuetext', shown);
      const state = lockStateOf(distance);
      const fraction = Math.min(1, Math.max(0, distance / 90));
      const steps = Math.round(fraction * FILL_STEPS);
      if (steps !== shownFill.steps || state !== shownFill.state) {
        shownFill = { steps, state };
        drawFill(fraction, state);
      }
      setText(meterValue, shown);
      setAttr(meterBox, 'data-state', state);
      setText(meterText, text);
      setText(freedomValue, String(freedom.rank));
      setText(
        freedomWhy,
        `(smallest singular value of the angle-rate Jacobian: ${freedom.smallest.toFixed(3)})`,
      );
      setAttr(freedomLine, 'data-rank', String(freedom.rank));
    },
    dispose() {
      for (const element of elements) element.remove();
    },
  };
}
