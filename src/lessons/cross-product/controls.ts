/**
 * The cross-product lesson's controls under the figure: the presets, a fieldset of three sliders
 * for each of q and r, r by its length and its angle from q, the note for a degenerate pair, and
 * the scalar parts that leave the pure quaternions. They show a {@link CrossState} and hand every change to `set`.
 */
import { length, vec3 } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { markPart } from '../../ui/embed-parts';
import { setAttr, setHidden, setText } from '../../ui/text';
import { COLORS } from './scene';
import {
  COMPONENT_MAX,
  COMPONENT_MIN,
  PRESETS,
  degenerateNote,
  fromPolar,
  isPure,
  polarOf,
  type CrossState,
  type PolarR,
} from './state';

const SUB = ['₁', '₂'] as const;

function sameState(a: CrossState, b: CrossState): boolean {
  const same = (u: CrossState['q'], v: CrossState['q']) =>
    u.x === v.x && u.y === v.y && u.z === v.z;
  return same(a.q, b.q) && same(a.r, b.r) && a.a1 === b.a1 && a.a2 === b.a2;
}

/** Slider values snap to 0.1; a URL may carry finer numbers, which the sliders then show rounded. */
const snap = (v: number): number => Math.round(v * 1000) / 1000;

export interface CrossControls {
  /** `.cp-controls`, for the controls slot. */
  readonly element: HTMLElement;
  /** Moves every slider to `state` (after a preset or a change made elsewhere). */
  setSliders(state: CrossState): void;
  /** Shows what depends on `state` besides the sliders: the note and the pressed preset. */
  show(state: CrossState): void;
}

/**
 * Builds the controls for `initial`. `current` reads the lesson's state when a slider moves (a
 * slider changes one component of it); `set` receives the whole next state.
 */
export function createCrossControls(
  initial: CrossState,
  current: () => CrossState,
  set: (next: CrossState) => void,
): CrossControls {
  const controls = document.createElement('div');
  controls.className = 'cp-controls';

  const presetRow = document.createElement('div');
  presetRow.className = 'cp-presets';
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetButtons = PRESETS.map((preset) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = preset.label;
    b.dataset.preset = preset.id;
    // A preset sets the vectors; the figure keeps the order the student chose.
    b.addEventListener('click', () => set({ ...preset.state, flip: current().flip }));
    presetRow.append(b);
    return { preset, button: b };
  });

  const flip = document.createElement('button');
  flip.type = 'button';
  flip.className = 'control-toggle cp-flip';
  flip.textContent = 'Show r × q, the other order';
  flip.addEventListener('click', () => {
    const state = current();
    set({ ...state, flip: !state.flip });
  });

  const sliders: { key: 'q' | 'r'; axis: 'x' | 'y' | 'z'; slider: Slider }[] = [];
  const vectorFieldset = (key: 'q' | 'r', index: 0 | 1): HTMLFieldSetElement => {
    const fs = document.createElement('fieldset');
    fs.className = `cp-vector cp-vector-${key}`;
    const legend = document.createElement('legend');
    const sub = SUB[index];
    legend.innerHTML = `<span class="cp-dot" style="background:${key === 'q' ? COLORS.q : COLORS.r}"></span>${key} = x${sub}i + y${sub}j + z${sub}k`;
    fs.append(legend);
    for (const axis of ['x', 'y', 'z'] as const) {
      const slider = createSlider({
        label: `${axis}${sub}`,
        min: COMPONENT_MIN,
        max: COMPONENT_MAX,
        step: 0.1,
        value: initial[key][axis],
        name: `${key}-${axis}`,
        onInput: (value) => {
          const state = current();
          const v = state[key];
          set({
            ...state,
            [key]: vec3(
              axis === 'x' ? value : v.x,
              axis === 'y' ? value : v.y,
              axis === 'z' ? value : v.z,
            ),
          });
        },
      });
      sliders.push({ key, axis, slider });
      fs.append(slider.element);
    }
    return fs;
  };
  const vectors = document.createElement('div');
  vectors.className = 'cp-vectors';
  vectors.append(vectorFieldset('q', 0), vectorFieldset('r', 1));

  // r by length and angle from q, so that "length 2, 30° from q" can be set exactly. The values
  // the student set are kept while they drag, not read back from r: r is rounded to the link's
  // decimals, and reading φ back from it would move the thumb under the pointer.
  const polarBox = document.createElement('details');
  polarBox.className = 'cp-polar';
  const polarSummary = document.createElement('summary');
  polarSummary.textContent = 'Set r by its length and its angle from q';
  const polarHelp = document.createElement('p');
  polarHelp.className = 'cp-help';
  const polarHint =
    'φ is the angle between q and r; the turn is about q, starting from the side towards k.';
  polarHelp.textContent = polarHint;
  let polar: PolarR = polarOf(initial) ?? { length: 1, phi: 90, psi: 0 };
  let fromPolarSliders = false;
  let polarDisabled = false;
  const setPolar = (change: Partial<PolarR>): void => {
    const state = current();
    const next = { ...polar, ...change };
    const r = fromPolar(state.q, next);
    if (!r) return;
    polar = next;
    fromPolarSliders = true;
    try {
      set({ ...state, r });
    } finally {
      fromPolarSliders = false;
    }
  };
  const polarSliders = {
    length: createSlider({
      label: 'Length |r|',
      min: 0,
      max: COMPONENT_MAX,
      step: 0.1,
      value: Math.min(COMPONENT_MAX, polar.length),
      name: 'r-length',
      onInput: (length) => setPolar({ length }),
    }),
    phi: createSlider({
      label: 'Angle φ from q',
      min: 0,
      max: 180,
      step: 1,
      value: polar.phi,
      name: 'r-phi',
      format: (v) => `${v.toFixed(1)}°`,
      onInput: (phi) => setPolar({ phi }),
    }),
    psi: createSlider({
      label: 'Turn about q',
      min: -180,
      max: 180,
      step: 1,
      value: polar.psi,
      name: 'r-psi',
      format: (v) => `${v.toFixed(1)}°`,
      onInput: (psi) => setPolar({ psi }),
    }),
  };
  polarBox.append(
    polarSummary,
    polarHelp,
    ...Object.values(polarSliders).map((slider) => slider.element),
  );

  const note = document.createElement('p');
  note.className = 'cp-note';
  note.setAttribute('role', 'status');

  const scalarBox = document.createElement('details');
  scalarBox.className = 'cp-scalar';
  const summary = document.createElement('summary');
  summary.textContent = 'Leave the pure quaternions: add scalar parts';
  const scalarHelp = document.createElement('p');
  scalarHelp.className = 'cp-help';
  scalarHelp.textContent =
    'Eq 2, Eq 3 and Eq 4 assume a₁ = a₂ = 0. Give q or r a scalar part and watch Eq 3 and Eq 4 fail: the product gains a₁v₂ + a₂v₁ in its vector part. Eq 2 fails only once both have one, when the scalar part gains a₁a₂.';
  const scalarSliders = (['a1', 'a2'] as const).map((key, i) =>
    createSlider({
      label: `a${SUB[i]} (scalar part of ${i === 0 ? 'q' : 'r'})`,
      min: COMPONENT_MIN,
      max: COMPONENT_MAX,
      step: 0.1,
      value: initial[key],
      name: key,
      onInput: (value) => set({ ...current(), [key]: value }),
    }),
  );
  scalarBox.append(summary, scalarHelp, ...scalarSliders.map((s) => s.element));
  if (!isPure(initial)) scalarBox.open = true;

  // Each a part that an embed can leave out (`show=`).
  controls.append(
    markPart(presetRow, 'presets', 'Presets'),
    markPart(flip, 'swap', 'Swap q and r'),
    markPart(vectors, 'vectors', 'The sliders of q and r'),
    note,
    markPart(polarBox, 'polar', 'r by length and angle'),
    markPart(scalarBox, 'scalars', 'Scalar parts'),
  );

  return {
    element: controls,
    setSliders(state) {
      for (const { key, axis, slider } of sliders) slider.set(snap(state[key][axis]));
      scalarSliders[0]!.set(snap(state.a1));
      scalarSliders[1]!.set(snap(state.a2));
      if (fromPolarSliders) return;
      const read = polarOf(state);
      if (read) {
        // A zero r has no direction: keep the angles it had.
        polar = read.length === 0 ? { ...polar, length: 0 } : read;
        polarSliders.length.set(Math.round(Math.min(COMPONENT_MAX, polar.length) * 100) / 100);
        polarSliders.phi.set(Math.round(polar.phi * 10) / 10);
        polarSliders.psi.set(Math.round(polar.psi * 10) / 10);
      }
    },
    show(state) {
      const flipped = String(state.flip);
      if (flip.getAttribute('aria-pressed') !== flipped) flip.setAttribute('aria-pressed', flipped);
      // Angles from q need a q: say so at the sliders, which stay where they were.
      const noQ = length(state.q) === 0;
      if (noQ !== polarDisabled) {
        polarDisabled = noQ;
        for (const slider of Object.values(polarSliders))
          for (const input of slider.element.querySelectorAll('input')) input.disabled = noQ;
        polarHelp.textContent = noQ
          ? 'q is zero, so there is no angle from q: give q a direction first.'
          : polarHint;
        polarHelp.classList.toggle('is-warning', noQ);
      }
      const text = degenerateNote(state);
      setText(note, text ?? '');
      setHidden(note, text === null);
      for (const { preset, button } of presetButtons)
        setAttr(button, 'aria-pressed', String(sameState(preset.state, state)));
    },
  };
}
