/**
 * A box for controls placed inline in a lesson's text (a `::controls{id=…}` box of its
 * lesson.md): they drive only that part's panels. The text itself is built from Markdown
 * (build/lesson-markdown.ts), not here.
 */

/** A labelled group of controls, for a place in the text. */
export function inlineControls(label: string, ...children: HTMLElement[]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'inline-controls';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', label);
  box.append(...children);
  return box;
}
