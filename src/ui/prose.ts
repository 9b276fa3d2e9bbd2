/**
 * Small DOM helpers for a lesson's reading column: paragraphs whose `$…$` parts are KaTeX
 * (inline), and section headings. Text is set as text, never parsed as HTML.
 */
import { renderTex } from './katex';

/** Appends text to `parent`, rendering each `$…$` span with KaTeX (inline). */
export function appendMath(parent: HTMLElement, text: string): void {
  const parts = text.split('$');
  parts.forEach((part, i) => {
    if (part === '') return;
    if (i % 2 === 1) {
      const span = document.createElement('span');
      span.className = 'inline-math';
      span.innerHTML = renderTex(part, { inline: true });
      parent.append(span);
    } else {
      parent.append(part);
    }
  });
}

/** A paragraph of prose with inline maths. Extra nodes (links, buttons) are appended after it. */
export function para(text: string, ...extra: (Node | string)[]): HTMLParagraphElement {
  const p = document.createElement('p');
  appendMath(p, text);
  p.append(...extra);
  return p;
}

export function heading(level: 2 | 3, text: string, id?: string): HTMLHeadingElement {
  const h = document.createElement(`h${level}`);
  appendMath(h, text);
  if (id) h.id = id;
  return h;
}

export function section(className: string, ...children: Node[]): HTMLElement {
  const s = document.createElement('section');
  s.className = className;
  s.append(...children);
  return s;
}

/** A box for controls placed inline in the text (they drive only that part's panels). */
export function inlineControls(label: string, ...children: HTMLElement[]): HTMLElement {
  const box = document.createElement('div');
  box.className = 'inline-controls';
  box.setAttribute('role', 'group');
  box.setAttribute('aria-label', label);
  box.append(...children);
  return box;
}
