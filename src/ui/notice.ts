/**
 * Visible, dismissible notices: ignored URL parameters, copied snippets, loading failures. A
 * notice names the problem and the fix, and is announced to screen readers.
 */

export type NoticeKind = 'info' | 'warning' | 'error';

export interface NoticeOptions {
  readonly kind?: NoticeKind;
  /** Short heading, e.g. "Some link settings were ignored". */
  readonly title?: string;
  /** One line each. */
  readonly lines: readonly string[];
  /** Show a "Dismiss" button (default true). */
  readonly dismissible?: boolean;
}

export interface Notice {
  readonly element: HTMLElement;
  dismiss(): void;
}

export function showNotice(container: HTMLElement, options: NoticeOptions): Notice {
  const kind = options.kind ?? 'info';
  const element = document.createElement('div');
  element.className = `notice notice-${kind}`;
  element.setAttribute('role', kind === 'error' ? 'alert' : 'status');
  if (options.title) {
    const title = document.createElement('p');
    title.className = 'notice-title';
    title.textContent = options.title;
    element.append(title);
  }
  if (options.lines.length === 1) {
    const p = document.createElement('p');
    p.textContent = options.lines[0] ?? '';
    element.append(p);
  } else if (options.lines.length > 1) {
    const ul = document.createElement('ul');
    for (const line of options.lines) {
      const li = document.createElement('li');
      li.textContent = line;
      ul.append(li);
    }
    element.append(ul);
  }
  const dismiss = (): void => element.remove();
  if (options.dismissible ?? true) {
    const button = document.createElement('button');
    button.type = 'button';
    button.className = 'notice-dismiss';
    button.textContent = 'Dismiss';
    button.addEventListener('click', dismiss);
    element.append(button);
  }
  container.append(element);
  return { element, dismiss };
}

/**
 * How a lesson read an older or mixed link, in a status line above its controls (`host`) until
 * the first change: null when the link needed no note. `remove()` takes it away.
 */
export function linkNote(
  host: HTMLElement,
  text: string | null,
  className: string,
): HTMLElement | null {
  if (!text) return null;
  const note = document.createElement('p');
  note.className = `lesson-status ${className}`;
  note.setAttribute('role', 'status');
  note.textContent = text;
  host.prepend(note);
  return note;
}
