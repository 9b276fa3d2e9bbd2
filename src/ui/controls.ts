/**
 * Native, keyboard-accessible controls with visible labels (UI.md "Controls"): a slider that shows
 * its value and unit, a toggle button with aria-pressed, a plain button and a select.
 */
import { setText } from './text';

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
}

export interface Slider {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /** Sets the value without calling onInput (for state coming from elsewhere). */
  set(value: number): void;
  readonly value: number;
}

function decimalsOf(step: number): number {
  const text = String(step);
  const dot = text.indexOf('.');
  return dot < 0 ? 0 : text.length - dot - 1;
}

export function createSlider(options: SliderOptions): Slider {
  const id = uniqueId('slider');
  const element = document.createElement('div');
  element.className = 'control control-slider';
  const label = document.createElement('label');
  label.htmlFor = id;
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
  const digits = decimalsOf(options.step);
  const format = options.format ?? ((v: number) => v.toFixed(digits));
  const unit = options.unit ?? '';

  // Lessons set the slider back to the value it just reported: a rewrite of the same text would
  // still lay the row out again, on every step of a drag.
  const outside = (value: number): boolean => value < options.min || value > options.max;
  const show = (value: number): void => {
    const text = minus(format(value)) + unit + (outside(value) ? ' (beyond the slider)' : '');
    if (output.textContent === text) return;
    setText(output, text);
    input.setAttribute('aria-valuetext', text);
  };
  const set = (value: number): void => {
    const raw = String(value);
    if (input.value !== raw) input.value = raw;
    // Past the slider's end, where the thumb stops, the value itself: a value typed elsewhere
    // may lie there. Within, the thumb's value, as an input shows it.
    show(Number.isFinite(value) && outside(value) ? value : Number(input.value));
  };
  set(options.value);
  input.addEventListener('input', () => {
    const value = Number(input.value);
    show(value);
    options.onInput(value);
  });

  const head = document.createElement('div');
  head.className = 'control-head';
  head.append(label, output);
  element.append(head, input);
  return {
    element,
    input,
    set,
    get value() {
      return Number(input.value);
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
  const set = (pressed: boolean): void => element.setAttribute('aria-pressed', String(pressed));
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
      select.value = value;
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
