/**
 * Small DOM helpers for a lesson's reading column: paragraphs whose `$…$` parts are KaTeX
 * (inline), and section headings. Text is set as text, never parsed as HTML.
 */
import { renderTex } from './katex';
import { type MathPart, punctuatedTex, splitMathText } from './math-text';

/** A formula of the prose as inline KaTeX, with the punctuation bound to it (see ./math-text). */
export function inlineMath(part: MathPart): HTMLSpanElement {
  const span = document.createElement('span');
  span.className = 'inline-math';
  span.innerHTML = renderTex(punctuatedTex(part), { inline: true });
  return span;
}

/**
 * Appends text to `parent`, rendering each `$…$` span with KaTeX (inline). Punctuation touching a
 * formula is drawn with it, so that no line starts with it (see ./math-text).
 */
export function appendMath(parent: HTMLElement, text: string): void {
  for (const part of splitMathText(text))
    parent.append(part.kind === 'text' ? part.text : inlineMath(part));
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
