/**
 * A labelled text field for a quaternion (`1 + 2i - 3j + 4k`, `[1, 2, 3, 4]`, `1 2 3 4`, …), parsed
 * with the math module's `parseQuaternion`. Bad input shows the parser's message under the field
 * (`aria-invalid`, `aria-describedby`) and keeps the last valid value: the lesson never sees NaN.
 */
import { quatPlain as quatText } from '../equations';
import { parseQuaternion, type Quat } from '../math';
import './quat-field.css';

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

let serial = 0;

export function createQuatField(options: QuatFieldOptions): QuatField {
  serial += 1;
  const id = `quat-field-${serial}`;
  const element = document.createElement('div');
  element.className = 'control control-quat';
  const label = document.createElement('label');
  label.htmlFor = id;
  label.className = 'control-label';
  label.textContent = options.label;
  const input = document.createElement('input');
  input.type = 'text';
  input.id = id;
  input.autocomplete = 'off';
  input.spellcheck = false;
  input.inputMode = 'text';
  input.className = 'control-input';
  const hint = document.createElement('p');
  hint.id = `${id}-hint`;
  hint.className = 'control-hint';
  hint.textContent = options.hint ?? 'a + bi + cj + dk, or four numbers';
  const error = document.createElement('p');
  error.id = `${id}-error`;
  error.className = 'control-error';
  error.setAttribute('role', 'alert');
  error.hidden = true;
  element.append(label, input, hint, error);

  let value = options.value;
  let message: string | null = null;
  const digits = options.digits ?? 4;
  input.value = quatText(value, digits);

  const describe = () => {
    input.setAttribute('aria-describedby', message ? `${error.id} ${hint.id}` : hint.id);
  };
  const showError = (text: string | null) => {
    message = text;
    error.textContent = text ?? '';
    error.hidden = text === null;
    if (text) input.setAttribute('aria-invalid', 'true');
    else input.removeAttribute('aria-invalid');
    describe();
  };
  describe();

  const onInput = () => {
    const text = input.value;
    if (text.trim() === '') {
      showError(
        `Type a quaternion such as 1 + 2i − 3j + 4k; still using ${quatText(value, digits)}.`,
      );
      return;
    }
    const parsed = parseQuaternion(text);
    if (!parsed.ok) {
      showError(`${parsed.error} Still using ${quatText(value, digits)}.`);
      return;
    }
    const { w, x, y, z } = parsed.value;
    const max = options.maxPart;
    if (max !== undefined && Math.max(Math.abs(w), Math.abs(x), Math.abs(y), Math.abs(z)) > max) {
      const limit = max.toLocaleString('en');
      showError(
        `Keep each part between −${limit} and ${limit}, so that a link can hold it. Still using ${quatText(value, digits)}.`,
      );
      return;
    }
    const problem = options.validate?.(parsed.value) ?? null;
    if (problem) {
      showError(`${problem} Still using ${quatText(value, digits)}.`);
      return;
    }
    showError(null);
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
      return message;
    },
    set(next) {
      value = next;
      input.value = quatText(next, digits);
      showError(null);
    },
    dispose() {
      input.removeEventListener('input', onInput);
      element.remove();
    },
  };
}
