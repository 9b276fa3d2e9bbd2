/**
 * The cross-product lesson's controls under the figure: the presets, a fieldset of three sliders
 * for each of q and r, the note for a degenerate pair, and the scalar parts that leave the pure
 * quaternions. They show a {@link CrossState} and hand every change to `set`.
 */
import { vec3 } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { COLORS } from './scene';
import {
  COMPONENT_MAX,
  COMPONENT_MIN,
  PRESETS,
  degenerateNote,
  isPure,
  type CrossState,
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
    b.addEventListener('click', () => set(preset.state));
    presetRow.append(b);
    return { preset, button: b };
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

  controls.append(presetRow, vectors, note, scalarBox);

  return {
    element: controls,
    setSliders(state) {
      for (const { key, axis, slider } of sliders) slider.set(snap(state[key][axis]));
      scalarSliders[0]!.set(snap(state.a1));
      scalarSliders[1]!.set(snap(state.a2));
    },
    show(state) {
      const text = degenerateNote(state);
      note.textContent = text ?? '';
      note.hidden = text === null;
      for (const { preset, button } of presetButtons)
        button.setAttribute('aria-pressed', String(sameState(preset.state, state)));
    },
  };
}
