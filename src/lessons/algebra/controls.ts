/**
 * The algebra lesson's controls under the figure: the presets, the text fields for q, r and s,
 * and one slider per coefficient of q. `sync` shows a new state in all of them except the one the
 * student is using, which keeps the text as typed.
 */
import type { Quat } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { createQuatField, type QuatField } from '../../ui/quat-field';
import { QUAT_PART_LIMIT } from '../../ui/url-state';
import { markPart } from '../../ui/embed-parts';
import { setAttr } from '../../ui/text';
import { COLORS } from './scene';
import { PRESETS, type AlgebraState } from './state';

/** The control a change came from: its own display is left alone. */
export type ChangeSource = 'q' | 'r' | 's' | 'slider';

export interface AlgebraControls {
  readonly element: HTMLElement;
  /** Shows `state` in every control but `from`, and which preset (if any) it is. */
  sync(state: AlgebraState, from?: ChangeSource): void;
  dispose(): void;
}

const COEFFS = [
  { key: 'w', name: 'a', unit: '' },
  { key: 'x', name: 'b', unit: 'i' },
  { key: 'y', name: 'c', unit: 'j' },
  { key: 'z', name: 'd', unit: 'k' },
] as const;

const same = (a: Quat, b: Quat): boolean =>
  a.w === b.w && a.x === b.x && a.y === b.y && a.z === b.z;

const dot = (colour: string): HTMLSpanElement => {
  const d = document.createElement('span');
  d.className = 'al-dot';
  d.style.background = colour;
  return d;
};

/**
 * `state()` is the lesson's current state; `set(next, from)` makes a control's change the new
 * state.
 */
export function createAlgebraControls(
  initial: AlgebraState,
  state: () => AlgebraState,
  set: (next: AlgebraState, from?: ChangeSource) => void,
): AlgebraControls {
  const element = document.createElement('div');
  element.className = 'al-controls';

  const presetRow = document.createElement('div');
  presetRow.className = 'al-presets';
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetButtons = PRESETS.map((preset) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = preset.label;
    b.addEventListener('click', () => set(preset.apply(state())));
    presetRow.append(b);
    return { preset, button: b };
  });

  const field = (key: 'q' | 'r' | 's', label: string): QuatField =>
    createQuatField({
      label,
      value: initial[key],
      maxPart: QUAT_PART_LIMIT,
      onChange: (value) => set({ ...state(), [key]: value }, key),
    });
  const fields: Record<'q' | 'r' | 's', QuatField> = {
    q: field('q', 'q'),
    r: field('r', 'r'),
    s: field('s', 's (for Thm 2.1.1)'),
  };
  fields.q.element.querySelector('label')?.prepend(dot(COLORS.q));
  fields.r.element.querySelector('label')?.prepend(dot(COLORS.r));

  const coeffBox = document.createElement('fieldset');
  coeffBox.className = 'al-coeffs';
  const legend = document.createElement('legend');
  legend.textContent = 'q = a + bi + cj + dk';
  coeffBox.append(legend);
  const coeffSliders: { key: 'w' | 'x' | 'y' | 'z'; slider: Slider }[] = COEFFS.map(
    ({ key, name, unit }) => {
      const slider = createSlider({
        label: unit ? `${name} (coefficient of ${unit})` : `${name} (scalar part)`,
        min: -5,
        max: 5,
        step: 0.1,
        value: initial.q[key],
        name: `q-${name}`,
        onInput: (value) => {
          const now = state();
          set({ ...now, q: { ...now.q, [key]: value } }, 'slider');
        },
      });
      coeffBox.append(slider.element);
      return { key, slider };
    },
  );

  // Each a part that an embed can leave out (`show=`).
  element.append(
    markPart(presetRow, 'presets', 'Presets'),
    markPart(fields.q.element, 'q', 'q'),
    markPart(coeffBox, 'coefficients', 'The sliders of q'),
    markPart(fields.r.element, 'r', 'r'),
    markPart(fields.s.element, 's', 's'),
  );

  const markPresets = (next: AlgebraState): void => {
    for (const { preset, button } of presetButtons) {
      const applied = preset.apply(next);
      setAttr(
        button,
        'aria-pressed',
        String(same(applied.q, next.q) && same(applied.r, next.r) && same(applied.s, next.s)),
      );
    }
  };
  markPresets(initial);

  return {
    element,
    sync(next, from) {
      for (const key of ['q', 'r', 's'] as const) if (from !== key) fields[key].set(next[key]);
      if (from !== 'slider') for (const { key, slider } of coeffSliders) slider.set(next.q[key]);
      markPresets(next);
    },
    dispose() {
      for (const f of Object.values(fields)) f.dispose();
      element.remove();
    },
  };
}
