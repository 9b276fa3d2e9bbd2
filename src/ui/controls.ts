/**
 * Native, keyboard-accessible controls with visible labels (UI.md "Controls"): a slider that shows
 * its value and unit, a toggle button with aria-pressed, a plain button and a select.
 */
import { displayDecimals, keyStep, parseTyped, stepBy } from './slider-model';
import { setAttr, setText } from './text';

/**
 * How long the sliders must rest (a drag of one, or a control that moves them) before the number
 * fields show their new values, in ms.
 */
const FIELD_SETTLE_MS = 200;

/**
 * The number fields still to be written. Every field waits for the same pause of all the sliders,
 * with one timer for the page, restarted once per update however many sliders it sets: a timer
 * per slider, cleared and set again on every step, cost more than the field writes it put off.
 * (A timer that waits out a moving deadline instead fires on every step of a drag that is slower
 * than the pause, which costs a task each time.)
 */
const lateFields = new Set<() => void>();
let lateTimer: ReturnType<typeof setTimeout> | undefined;
let lateArmedAt = -Infinity;
function writeLater(write: () => void): void {
  lateFields.add(write);
  const now = performance.now();
  // Sliders set in the same update (a flight step sets three) restart the timer once.
  if (lateTimer !== undefined && now - lateArmedAt < 5) return;
  clearTimeout(lateTimer);
  lateArmedAt = now;
  lateTimer = setTimeout(() => {
    lateTimer = undefined;
    const writes = [...lateFields];
    lateFields.clear();
    for (const w of writes) w();
  }, FIELD_SETTLE_MS);
}

let uid = 0;
/** A document-unique id for label/description wiring. */
export function uniqueId(prefix: string): string {
  uid += 1;
  return `${prefix}-${uid}`;
}

/** A proper minus sign (−), never a hyphen, for numbers shown to students. */
export function minus(text: string): string {
  return text.replace(/^-/, '\u2212').replace(/([\s(,=])-/g, '$1\u2212');
}

export interface SliderOptions {
  readonly label: string;
  readonly min: number;
  readonly max: number;
  readonly step: number;
  readonly value: number;
  /** Shown after the value: `°`, ` rad`, `` … */
  readonly unit?: string;
  /** Value text (default: the value with the step's decimals). */
  readonly format?: (value: number) => string;
  /** Called on every input (drag or key). */
  readonly onInput: (value: number) => void;
  /** Extra hint under the label, e.g. "in radians: 0.785". */
  readonly name?: string;
  /**
   * A number field beside the range for typing an exact value (default true). Off for a slider
   * whose readout is not its value, such as "statement 3 of 10" for the value 2.
   */
  readonly field?: boolean;
}

export interface Slider {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /**
   * Sets the value without calling onInput (for state coming from elsewhere). The thumb and the
   * readout follow at once; the number field once every slider rests (FIELD_SETTLE_MS), or when
   * it is focused.
   */
  set(value: number): void;
  /** Renames it (a lesson's convention switch renames its angles); its value is kept. */
  setLabel(text: string): void;
  readonly value: number;
}

/**
 * A range slider with a number field beside it: drag it, move it with the arrow keys (Shift for
 * a finer step, see ./slider-model), or type an exact value such as 89.9. The value shown, in the
 * field and the readout, is the lesson's value, not where the thumb stopped: a typed 89.9 on a 1°
 * slider reads 89.9, and the thumb sits at 90.
 */
export function createSlider(options: SliderOptions): Slider {
  const id = uniqueId('slider');
  const element = document.createElement('div');
  element.className = 'control control-slider';
  const label = document.createElement('label');
  label.htmlFor = id;
  label.id = `${id}-label`;
  label.className = 'control-label';
  label.textContent = options.label;
  const output = document.createElement('output');
  output.htmlFor.add(id);
  output.className = 'control-value';
  const input = document.createElement('input');
  input.type = 'range';
  input.id = id;
  if (options.name) input.name = options.name;
  input.min = String(options.min);
  input.max = String(options.max);
  input.step = String(options.step);
  const unit = options.unit ?? '';
  const plain = (v: number): string => v.toFixed(displayDecimals(v, options.step));
  const format = options.format ?? plain;

  const field = document.createElement('input');
  field.type = 'text';
  field.inputMode = 'decimal';
  field.className = 'control-number';
  field.autocomplete = 'off';
  field.spellcheck = false;
  // Named after the label, which a lesson may rewrite (euler's φ, θ, ψ follow the sequence).
  const fieldName = document.createElement('span');
  fieldName.id = `${id}-field-name`;
  fieldName.className = 'control-sr';
  fieldName.textContent = '(exact value)';
  field.setAttribute('aria-labelledby', `${label.id} ${fieldName.id}`);
  const withField = options.field !== false;
  const errorId = uniqueId('slider-error');
  const error = document.createElement('p');
  error.className = 'control-error';
  error.id = errorId;
  error.setAttribute('role', 'alert');
  error.hidden = true;

  let current = options.value;
  // Lessons set the slider back to the value it just reported: a rewrite of the same text would
  // still lay the row out again, on every step of a drag.
  const outside = (value: number): boolean => value < options.min || value > options.max;
  const show = (value: number): void => {
    const text = minus(format(value)) + unit + (outside(value) ? ' (beyond the slider)' : '');
    const typed = minus(plain(value));
    if (output.textContent !== text) {
      setText(output, text);
      input.setAttribute('aria-valuetext', text);
      // A readout that says no more than the field beside it is for screen readers only.
      const same = withField && text === typed + unit;
      if (output.classList.contains('control-value-same') !== same)
        output.classList.toggle('control-value-same', same);
    }
    if (fieldLater) syncFieldLater(typed);
    else writeField(typed);
  };
  // Never under the student's hands: a field being typed in keeps what was typed.
  const writeField = (typed: string): void => {
    if (withField && document.activeElement !== field && field.value !== typed) field.value = typed;
  };
  // While the range itself is dragged, or another control moves it (a drag elsewhere, a run of
  // flight steps), the field beside it catches up once the sliders rest: a text field's new
  // value is a layout of its own on every step. The readout and the thumb follow at once.
  let fieldLater = false;
  const late = (): void => writeField(minus(plain(current)));
  const syncFieldLater = (typed: string): void => {
    // Lessons set every slider on every change: one that did not move has nothing to catch up.
    if (!lateFields.has(late) && (!withField || field.value === typed)) return;
    writeLater(late);
  };
  const set = (value: number, later = true): void => {
    current = value;
    const raw = String(value);
    if (input.value !== raw) input.value = raw;
    fieldLater = later;
    show(value);
    fieldLater = false;
  };
  set(options.value, false);
  const report = (value: number): void => {
    current = value;
    show(value);
    options.onInput(value);
  };
  input.addEventListener('input', () => {
    fieldLater = true;
    report(Number(input.value));
    fieldLater = false;
  });
  input.addEventListener('keydown', (event) => {
    const dir =
      event.key === 'ArrowRight' || event.key === 'ArrowUp'
        ? 1
        : event.key === 'ArrowLeft' || event.key === 'ArrowDown'
          ? -1
          : event.key === 'PageUp'
            ? 10
            : event.key === 'PageDown'
              ? -10
              : 0;
    if (dir === 0 || event.altKey || event.ctrlKey || event.metaKey) return;
    event.preventDefault();
    const delta = dir * keyStep(options.min, options.max, options.step, event.shiftKey);
    const next = Math.min(options.max, Math.max(options.min, stepBy(current, delta)));
    if (next === current) return;
    input.value = String(next);
    fieldLater = true;
    report(next);
    fieldLater = false;
  });

  const clearError = (): void => {
    if (error.hidden) return;
    error.hidden = true;
    field.removeAttribute('aria-invalid');
    field.removeAttribute('aria-describedby');
  };
  const commit = (): void => {
    const typed = parseTyped(field.value, options.min, options.max, unit);
    if (!typed.ok) {
      error.textContent = typed.message;
      error.hidden = false;
      field.setAttribute('aria-invalid', 'true');
      field.setAttribute('aria-describedby', errorId);
      return;
    }
    clearError();
    if (typed.value === current) return show(current);
    input.value = String(typed.value);
    report(typed.value);
  };
  field.addEventListener('change', commit);
  field.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') commit();
    if (event.key === 'Escape') {
      clearError();
      field.value = minus(plain(current));
    }
  });
  // Focused before a late write came: it shows the value in use, or Enter would commit an old one.
  field.addEventListener('focus', () => {
    if (!lateFields.has(late) || !error.hidden) return;
    lateFields.delete(late);
    field.value = minus(plain(current));
  });
  field.addEventListener('blur', () => {
    // A refused value stays for the student to fix; an accepted one reads as the slider shows it.
    if (error.hidden) field.value = minus(plain(current));
  });

  const head = document.createElement('div');
  head.className = 'control-head';
  head.append(label, output);
  // After the range in the tab order, beside the label on screen (a grid, app/styles.css).
  const box = document.createElement('span');
  box.className = 'control-field';
  if (withField) box.append(field, fieldName);
  if (withField && unit.trim()) {
    const u = document.createElement('span');
    u.className = 'control-unit';
    u.setAttribute('aria-hidden', 'true');
    u.textContent = unit.trim();
    box.append(u);
  }
  element.append(head, input, box, error);
  return {
    element,
    input,
    set,
    setLabel: (text) => setText(label, text),
    get value() {
      return current;
    },
  };
}

export interface ToggleOptions {
  readonly label: string;
  readonly pressed: boolean;
  readonly onChange: (pressed: boolean) => void;
}

export interface Toggle {
  readonly element: HTMLButtonElement;
  set(pressed: boolean): void;
  readonly pressed: boolean;
}

/** A switch as a button with aria-pressed (play/pause, show/hide, presets). */
export function createToggle(options: ToggleOptions): Toggle {
  const element = document.createElement('button');
  element.type = 'button';
  element.className = 'control-toggle';
  element.textContent = options.label;
  const set = (pressed: boolean): void => setAttr(element, 'aria-pressed', String(pressed));
  set(options.pressed);
  element.addEventListener('click', () => {
    const pressed = element.getAttribute('aria-pressed') !== 'true';
    set(pressed);
    options.onChange(pressed);
  });
  return {
    element,
    set,
    get pressed() {
      return element.getAttribute('aria-pressed') === 'true';
    },
  };
}

export function createButton(
  label: string,
  onClick: () => void,
  className = 'control-button',
): HTMLButtonElement {
  const element = document.createElement('button');
  element.type = 'button';
  element.className = className;
  element.textContent = label;
  element.addEventListener('click', onClick);
  return element;
}

export interface Stepper {
  /** The row: "← Previous step", the count ("Line 2 of 5"), "Next step →". */
  readonly element: HTMLElement;
  readonly previous: HTMLButtonElement;
  readonly next: HTMLButtonElement;
  /** Shows step `step` of `total`, counted as `noun` ("Line", "Step"), the first being `first`. */
  set(step: number, total: number, noun?: string, first?: number): void;
}

/**
 * Previous / Next step buttons around a count, for a walk through the lines of a proof or a
 * derivation. `onStep(±1)` asks for the neighbouring step; the caller clamps and calls `set`.
 */
export function createStepper(onStep: (delta: -1 | 1) => void, className = ''): Stepper {
  const element = document.createElement('div');
  element.className = `stepper ${className}`.trim();
  const previous = createButton(
    '← Previous step',
    () => onStep(-1),
    'control-button stepper-button',
  );
  const next = createButton('Next step →', () => onStep(1), 'control-button stepper-button');
  const count = document.createElement('span');
  count.className = 'stepper-count';
  count.setAttribute('aria-live', 'polite');
  element.append(previous, count, next);
  return {
    element,
    previous,
    next,
    set(step, total, noun = 'Step', start = 1) {
      setText(count, `${noun} ${step} of ${total}`);
      // aria-disabled, not disabled: a disabled button drops the keyboard focus on the last step.
      // Written only on a change: lessons call this on every update, a slider's too.
      const first = String(step <= start);
      const last = String(step >= total);
      if (previous.getAttribute('aria-disabled') !== first)
        previous.setAttribute('aria-disabled', first);
      if (next.getAttribute('aria-disabled') !== last) next.setAttribute('aria-disabled', last);
    },
  };
}

export interface SelectOptions<T extends string> {
  readonly label: string;
  readonly options: readonly { readonly value: T; readonly label: string }[];
  readonly value: T;
  readonly onChange: (value: T) => void;
}

export interface Select<T extends string> {
  readonly element: HTMLElement;
  readonly select: HTMLSelectElement;
  set(value: T): void;
  readonly value: T;
}

export function createSelect<T extends string>(options: SelectOptions<T>): Select<T> {
  const id = uniqueId('select');
  const element = document.createElement('div');
  element.className = 'control control-select';
  const label = document.createElement('label');
  label.htmlFor = id;
  label.id = `${id}-label`;
  label.className = 'control-label';
  label.textContent = options.label;
  const select = document.createElement('select');
  select.id = id;
  for (const option of options.options) {
    const el = document.createElement('option');
    el.value = option.value;
    el.textContent = option.label;
    select.append(el);
  }
  select.value = options.value;
  select.addEventListener('change', () => options.onChange(select.value as T));
  element.append(label, select);
  return {
    element,
    select,
    set(value) {
      if (select.value !== value) select.value = value;
    },
    get value() {
      return select.value as T;
    },
  };
}

/** A row that groups controls (wraps on narrow screens). */
export function controlRow(...children: HTMLElement[]): HTMLElement {
  const row = document.createElement('div');
  row.className = 'control-row';
  row.append(...children);
  return row;
}
