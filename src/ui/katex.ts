/**
 * The one module that imports KaTeX and its CSS. Only lesson and errata chunks import it (through
 * equation-panel.ts or directly), so the home page never downloads KaTeX.
 *
 * Output is always `htmlAndMathml`: the HTML is drawn, the MathML is what screen readers read.
 */
import katex from 'katex';
import 'katex/dist/katex.min.css';
import { KATEX_OPTIONS } from './katex-options';

/** Every render's options; errors show in vermillion rather than throwing. */
const BASE = { ...KATEX_OPTIONS, throwOnError: false } as const;

/** Renders TeX to an HTML string (display style unless `inline`). Never throws: errors show in vermillion. */
export function renderTex(tex: string, options: { inline?: boolean } = {}): string {
  return katex.renderToString(tex, { ...BASE, displayMode: !options.inline });
}

/**
 * KaTeX's HTML alone for `tex` (display style unless `inline`), with an empty `.katex-mathml`
 * where the MathML goes: for a panel that draws a new shape at once and writes the screen-reader
 * tree ({@link renderMathml}) when the controls rest.
 */
export function renderTexHtml(tex: string, options: { inline?: boolean } = {}): string {
  return katex
    .renderToString(tex, { ...BASE, output: 'html', displayMode: !options.inline })
    .replace('<span class="katex">', '<span class="katex"><span class="katex-mathml"></span>');
}

/** Renders TeX into `element`, replacing its content. */
export function renderTexInto(
  element: HTMLElement,
  tex: string,
  options: { inline?: boolean } = {},
): void {
  element.innerHTML = renderTex(tex, options);
}

/** Throws KaTeX's ParseError for TeX it cannot parse (for tests and build-time checks). */
export function assertTex(tex: string): void {
  katex.renderToString(tex, { ...BASE, throwOnError: true, displayMode: true });
}

/**
 * KaTeX's MathML alone for `tex` (display style unless `inline`): the `<math>` element's markup,
 * for a panel whose drawn HTML was updated in place and whose screen-reader tree must follow.
 */
export function renderMathml(tex: string, options: { inline?: boolean } = {}): string {
  return katex.renderToString(tex, { ...BASE, output: 'mathml', displayMode: !options.inline });
}
