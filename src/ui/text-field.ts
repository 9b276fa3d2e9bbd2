/**
 * The labelled text field under the quaternion and axis fields: the input, a hint with the format,
 * and a message under it when the text is not valid (`aria-invalid`, announced with role=alert,
 * and read with the hint through `aria-describedby`).
 */
import { uniqueId } from './controls';
import { setAttr, setHidden, setText } from './text';
import './text-field.css';

export interface TextField {
  readonly element: HTMLElement;
  readonly input: HTMLInputElement;
  /** The message on screen, or null when the text is valid. */
  readonly message: string | null;
  /** Shows `text` under the field as what is wrong (null: the text is valid). */
  showMessage(text: string | null): void;
}

export function createTextField(options: {
  /** The field's kind, for its class (`control-quat`, `control-axis`) and its id. */
  readonly kind: string;
  readonly label: string;
  readonly hint: string;
}): TextField {
  const id = uniqueId(`${options.kind}-field`);
  const element = document.createElement('div');
  element.className = `control control-${options.kind}`;
  const label = document.createElement('label');
  label.htmlFor = id;
  label.className = 'control-label';
  label.textContent = options.label;
  const input = document.createElement('input');
  input.type = 'text';
  input.id = id;
  input.className = 'control-input';
  input.autocomplete = 'off';
  input.spellcheck = false;
  const hint = document.createElement('p');
  hint.id = `${id}-hint`;
  hint.className = 'control-hint';
  hint.textContent = options.hint;
  const error = document.createElement('p');
  error.id = `${id}-error`;
  error.className = 'control-error';
  error.setAttribute('role', 'alert');
  error.hidden = true;
  element.append(label, input, hint, error);
  input.setAttribute('aria-describedby', hint.id);

  let message: string | null = null;
  return {
    element,
    input,
    get message() {
      return message;
    },
    showMessage(text) {
      message = text;
      // A lesson clears the message on every valid update (every slider step): write only changes.
      setText(error, text ?? '');
      setHidden(error, text === null);
      if (text) setAttr(input, 'aria-invalid', 'true');
      else if (input.hasAttribute('aria-invalid')) input.removeAttribute('aria-invalid');
      // The message first: it is what the reader needs on coming back to the field.
      setAttr(input, 'aria-describedby', text ? `${error.id} ${hint.id}` : hint.id);
    },
  };
}
