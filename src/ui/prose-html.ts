/**
 * A lesson's reading column from trusted HTML strings: sections and paragraphs whose `$…$` spans
 * are rendered with KaTeX (inline). Only a lesson's own static strings pass through here, never
 * user input (for text that must not be parsed as HTML, use ./prose).
 */
import { renderTex } from './katex';
import { punctuatedTex, splitMathText } from './math-text';

/** Inline KaTeX for a TeX string. */
export function tex(source: string): string {
  return renderTex(source, { inline: true });
}

/**
 * Trusted HTML with each `$…$` rendered as inline TeX. Punctuation touching a formula is drawn
 * with it, so that no line starts with it (see ./math-text).
 */
export function mathHtml(html: string): string {
  return splitMathText(html)
    .map((part) => (part.kind === 'text' ? part.text : tex(punctuatedTex(part))))
    .join('');
}

/** A paragraph from trusted HTML in which `$…$` is inline TeX. */
export function para(html: string, className?: string): HTMLParagraphElement {
  const p = document.createElement('p');
  if (className) p.className = className;
  p.innerHTML = mathHtml(html);
  return p;
}

/** A `<section>` with an `<h2>`, appended to `host`. */
export function section(host: HTMLElement, title: string, id?: string): HTMLElement {
  const s = document.createElement('section');
  s.className = 'lesson-part';
  if (id) s.id = id;
  const h = document.createElement('h2');
  h.textContent = title;
  s.append(h);
  host.append(s);
  return s;
}
