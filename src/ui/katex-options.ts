/**
 * The KaTeX options every render shares, in the page (./katex) and at build time (the lesson
 * Markdown plugin), so that a formula pre-rendered by the build is the one the page would draw.
 * No import of KaTeX here: the build and the reading column's chunk need the options, not KaTeX.
 */
import { PUNCT_CLASS } from './math-text';

/**
 * `trust` admits only `\htmlData`, which the equation panel uses to tag live numbers so that it
 * can update them in place, and `\htmlClass{math-punct}`, which marks prose punctuation bound to a
 * formula (./math-text); `strict` silences the warning that these are HTML extensions, and keeps
 * every other warning.
 */
export const KATEX_OPTIONS = {
  output: 'htmlAndMathml',
  errorColor: '#D55E00',
  trust: (context: { command: string; class?: string }) =>
    context.command === '\\htmlData' ||
    (context.command === '\\htmlClass' && context.class === PUNCT_CLASS),
  strict: (errorCode: string) => (errorCode === 'htmlExtension' ? 'ignore' : 'warn'),
} as const;
