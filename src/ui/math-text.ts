/**
 * Splits prose with `$…$` inline TeX into text and maths, binding punctuation that touches a
 * formula to it. KaTeX draws a formula as a row of inline blocks, and Chromium may break a line
 * on either side of an inline block even where the text rules forbid it: "q*" at a line's end
 * and ". Try" at the next line's start. Neither `white-space: nowrap` around both nor a word
 * joiner stops that, so the punctuation goes inside the formula's last block instead
 * (`punctuatedTex`), drawn in the prose's font. Pure: no DOM, for both prose helpers.
 */

/** One run of prose: plain text, or a formula with the punctuation that must stay on its line. */
export type MathTextPart =
  | { readonly kind: 'text'; readonly text: string }
  | {
      readonly kind: 'math';
      readonly tex: string;
      /** Opening brackets or quotes right before the `$`, with no space between. */
      readonly lead: string;
      /** Closing punctuation right after the closing `$`. */
      readonly trail: string;
    };

/** A formula of the prose, with the punctuation bound to it. */
export type MathPart = Extract<MathTextPart, { kind: 'math' }>;

// Opening marks before a formula and closing marks after it: a line must not end on the first
// kind, nor start with the second. A dash or a space between them and the maths may still break.
const OPENING = '(\\[‘“';
const CLOSING = '.,;:!?)\\]’”…';
const OPENING_AT_END = new RegExp(`[${OPENING}]+$`);
const CLOSING_AT_START = new RegExp(`^[${CLOSING}]+`);

/** A formula among a paragraph's children (see `bindPunctuation`). */
export class InlineTex {
  constructor(readonly tex: string) {}
}

/** The parts of `text` in order. An unmatched `$` stays in the text. */
export function splitMathText(text: string): MathTextPart[] {
  const pieces = text.split('$');
  // An odd number of `$`: the last has no partner, and it and what follows it are text.
  if (pieces.length % 2 === 0) pieces.splice(-2, 2, `${pieces.at(-2)}$${pieces.at(-1)}`);
  const children = pieces.map((piece, i) =>
    i % 2 === 0 ? piece : piece ? new InlineTex(piece) : '$$',
  );
  return bindPunctuation<never>(children).map((part) =>
    typeof part === 'string' ? { kind: 'text', text: part } : part,
  );
}

/**
 * A paragraph's children with each `InlineTex` as a math part, binding to it the punctuation that
 * touches it in the strings on either side (`splitMathText` does this within one string). Strings
 * left empty are dropped; other children pass through.
 */
export function bindPunctuation<T>(
  children: readonly (T | string | InlineTex)[],
): (T | string | MathPart)[] {
  const out: (T | string | MathPart)[] = [...children].map((child) =>
    child instanceof InlineTex ? { kind: 'math', tex: child.tex, lead: '', trail: '' } : child,
  );
  children.forEach((child, i) => {
    if (!(child instanceof InlineTex)) return;
    const before = out[i - 1];
    const after = out[i + 1];
    const lead = typeof before === 'string' ? (OPENING_AT_END.exec(before)?.[0] ?? '') : '';
    if (typeof before === 'string' && lead) out[i - 1] = before.slice(0, -lead.length);
    let trail = '';
    if (typeof after === 'string') [trail, out[i + 1]] = leadingClosers(after);
    out[i] = { kind: 'math', tex: child.tex, lead, trail };
  });
  return out.filter((child) => child !== '');
}

/** The class that draws a formula's bound punctuation in the prose's font (styles.css). */
export const PUNCT_CLASS = 'math-punct';

/**
 * The TeX of a formula with its bound punctuation as text at either end. KaTeX breaks a formula
 * only after a top-level relation or operator, so the marks share a block with the maths next to
 * them, and the MathML that screen readers read has them too. `tex` is not braced: a group would
 * stop the formula breaking where it may. TeX with an infix command or a comment is returned
 * without its marks (they would end up inside it), so its punctuation is left unbound.
 */
export function punctuatedTex(part: MathPart): string {
  // An infix command (`a \over b`) or a comment would take in a mark at the end.
  if (UNBINDABLE.test(part.tex)) return part.tex;
  // \mathopen and \mathclose, not plain symbols: a sign after "(" stays unary, with no line
  // break after it, and "(\cos" gets no thin space.
  const mark = (kind: 'open' | 'close', text: string): string =>
    text ? `\\math${kind}{\\htmlClass{${PUNCT_CLASS}}{\\text{${text}}}}` : '';
  return `${mark('open', part.lead)}${part.tex}${mark('close', part.trail)}`;
}

const UNBINDABLE = /\\(?:over|atop|choose|above|brace|brack)(?![a-zA-Z])|(?<!\\)%/;

/** The closing marks at the start of `text`, and the rest. */
export function leadingClosers(text: string): [marks: string, rest: string] {
  const marks = CLOSING_AT_START.exec(text)?.[0] ?? '';
  return [marks, text.slice(marks.length)];
}
