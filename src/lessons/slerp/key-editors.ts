/**
 * The editors of the two keys, in a `<details>` under the controls: for each key an angle slider
 * and an axis field (axis–angle), and the key typed as a quaternion.
 */
import { fromAxisAngle, norm, normalize, toPolar } from '../../math';
import type { Quat, Vec3 } from '../../math';
import { createAxisField } from '../../ui/axis-field';
import { createSlider } from '../../ui/controls';
import { createQuatField, type QuatField } from '../../ui/quat-field';

const DEG = Math.PI / 180;

type Key = 'q0' | 'q1';

/** The rotation angle (0°–360°, sign of w kept) and axis of a unit key, from its polar form. */
function keyAxisAngle(q: Quat): { axis: Vec3; angleDeg: number } {
  const polar = toPolar(q);
  return { axis: polar.axis, angleDeg: (2 * polar.angle) / DEG };
}

export interface KeyEditors {
  readonly element: HTMLDetailsElement;
  /** Shows these keys (a field being typed in keeps its text). */
  sync(keys: Readonly<Record<Key, Quat>>): void;
  dispose(): void;
}

export function createKeyEditors(
  keys: Readonly<Record<Key, Quat>>,
  onChange: (key: Key, q: Quat) => void,
): KeyEditors {
  const editors = (['q0', 'q1'] as const).map((key) => {
    const name = key === 'q0' ? 'q₀' : 'q₁';
    const aa = keyAxisAngle(keys[key]);
    let axis = aa.axis;
    const angle = createSlider({
      label: `${name} angle`,
      min: 0,
      max: 360,
      step: 1,
      value: Math.round(aa.angleDeg),
      unit: '°',
      format: (v) => `${v.toFixed(0)}`,
      onInput: (deg) => onChange(key, fromAxisAngle(axis, deg * DEG)),
    });
    const axisField = createAxisField({
      label: `${name} axis`,
      value: axis,
      onChange: (a) => {
        axis = a;
        onChange(key, fromAxisAngle(axis, angle.value * DEG));
      },
    });
    const field: QuatField = createQuatField({
      label: `${name} as a quaternion`,
      value: keys[key],
      hint: 'a + bi + cj + dk or four numbers; normalised to unit length',
      validate: (q) =>
        // Any non-zero size will do: only the direction is kept, and normalize() scales tiny
        // and huge parts safely (1e-300 is as good a key as 1).
        norm(q) > 0
          ? null
          : 'A rotation needs a non-zero quaternion: 0 has no direction. Make one part non-zero.',
      onChange: (q) => onChange(key, normalize(q)),
    });
    field.input.dataset.testid = `slerp-${key}`;
    const box = document.createElement('fieldset');
    box.className = 'slerp-key';
    const legend = document.createElement('legend');
    legend.textContent = `Key ${name}`;
    box.append(legend, angle.element, axisField.element, field.element);
    return {
      key,
      box,
      sync(q: Quat) {
        const cur = keyAxisAngle(q);
        // Keep the typed axis while the student drags the angle (the polar axis flips at 0°).
        if (cur.angleDeg > 1e-9 && cur.angleDeg < 360 - 1e-9) axis = cur.axis;
        angle.set(Math.round(cur.angleDeg));
        // The field being typed in keeps its text (and its message, if the text is not an axis).
        if (document.activeElement !== axisField.input) axisField.set(axis);
        if (document.activeElement !== field.input) field.set(q);
      },
      dispose: () => field.dispose(),
    };
  });

  const element = document.createElement('details');
  element.className = 'slerp-keys';
  const summary = document.createElement('summary');
  summary.textContent = 'Edit the keys q₀ and q₁';
  element.append(summary, ...editors.map((k) => k.box));

  return {
    element,
    sync(next) {
      for (const k of editors) k.sync(next[k.key]);
    },
    dispose() {
      for (const k of editors) k.dispose();
    },
  };
}
