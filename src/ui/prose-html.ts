/**
 * A lesson's reading column from trusted HTML strings: sections and paragraphs whose `$…$` spans
 * are rendered with KaTeX (inline). Only a lesson's own static strings pass through here, never
 * user input (for text that must not be parsed as HTML, use ./prose).
 */
import { renderTex } from './katex';

/** Inline KaTeX for a TeX string. */
export function tex(source: string): string {
  return renderTex(source, { inline: true });
}

/** A paragraph from trusted HTML in which `$…$` is inline TeX. */
export function para(html: string, className?: string): HTMLParagraphElement {
  const p = document.createElement('p');
  if (className) p.className = className;
  p.innerHTML = html.replace(/\$([^$]+)\$/g, (_m, t: string) => tex(t));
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
