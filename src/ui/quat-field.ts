/**
 * A labelled text field for a quaternion (`1 + 2i - 3j + 4k`, `[1, 2, 3, 4]`, `1 2 3 4`, …), parsed
 * with the math module's `parseQuaternion`. Bad input shows the parser's message under the field
 * (`aria-invalid`, `aria-describedby`) and keeps the last valid value: the lesson never sees NaN.
 */
import { quatPlain as quatText } from '../equations';
import { parseQuaternion, type Quat } from '../math';
import { createTextField } from './text-field';

export interface QuatFieldOptions {
  readonly label: string;
  readonly value: Quat;
  /** Called with each new valid value (on input, so the scene follows typing). */
  readonly onChange: (value: Quat) => void;
  /** Extra validation after parsing, e.g. "must not be zero"; return a message or null. */
  readonly validate?: (value: Quat) => string | null;
  /** A hint under the label, e.g. "a + bi + cj + dk". */
  readonly hint?: string;
  /** Decimal places used when the field shows a value set from elsewhere (default 4). */
  readonly digits?: number;
  /**
   * The largest part accepted, e.g. the limit its lesson's link keeps (url-state's
   * QUAT_PART_LIMIT). Default: none, for a lesson that normalises what is typed.
   */
  readonly maxPart?: number;
}

export interface QuatField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /** The last valid value. */
  readonly value: Quat;
  /** The message on screen, or null when the text is valid. */
  readonly error: string | null;
  /** Sets the value from elsewhere (a preset, the URL) without calling onChange. */
  set(value: Quat): void;
  dispose(): void;
}

export function createQuatField(options: QuatFieldOptions): QuatField {
  const field = createTextField({
    kind: 'quat',
    label: options.label,
    hint: options.hint ?? 'a + bi + cj + dk, or four numbers',
  });
  const { element, input } = field;
  input.inputMode = 'text';
  let value = options.value;
  const digits = options.digits ?? 4;
  input.value = quatText(value, digits);

  const onInput = () => {
    const text = input.value;
    if (text.trim() === '') {
      field.showMessage(
        `Type a quaternion such as 1 + 2i − 3j + 4k; still using ${quatText(value, digits)}.`,
      );
      return;
    }
    const max = options.maxPart;
    const limit = max?.toLocaleString('en');
    const range = `Keep each part between −${limit} and ${limit}, so that a link can hold it. Still using ${quatText(value, digits)}.`;
    // Before parsing: 1e400 is too large for a double, and the parser would say "below 1e308",
    // which is not this field's limit.
    const numbers = text.match(/(?:\d+\.?\d*|\.\d+)(?:e[+-]?\d+)?/gi) ?? [];
    if (max !== undefined && numbers.some((n) => !(Math.abs(Number(n)) <= max))) {
      field.showMessage(range);
      return;
    }
    const parsed = parseQuaternion(text);
    if (!parsed.ok) {
      field.showMessage(`${parsed.error} Still using ${quatText(value, digits)}.`);
      return;
    }
    const { w, x, y, z } = parsed.value;
    if (max !== undefined && Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z)) > max) {
      field.showMessage(range);
      return;
    }
    const problem = options.validate?.(parsed.value) ?? null;
    if (problem) {
      field.showMessage(`${problem} Still using ${quatText(value, digits)}.`);
      return;
    }
    field.showMessage(null);
    value = parsed.value;
    options.onChange(value);
  };
  // The student's text stays as typed (so it can be fixed); the lesson keeps the last valid value.
  input.addEventListener('input', onInput);

  return {
    element,
    input,
    get value() {
      return value;
    },
    get error() {
      return field.message;
    },
    set(next) {
      value = next;
      input.value = quatText(next, digits);
      field.showMessage(null);
    },
    dispose() {
      input.removeEventListener('input', onInput);
      element.remove();
    },
  };
}
