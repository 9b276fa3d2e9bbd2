/**
 * What a lesson's Markdown (`src/lessons/<id>/lesson.md`) may name, and how each name is computed
 * from the lesson's state. A lesson declares this in its `parts.ts`, which imports only its state
 * and equations, so that the build can run it too: it checks every directive of the Markdown
 * against these names and pre-renders the panels' symbolic forms and the live values for
 * `defaults`, which the page shows until the lesson's code has loaded.
 *
 * The Markdown places them with the generic directives syntax (remark-directive):
 * - `::panels{build=case2}`: the panels that `panels.case2(state)` returns;
 * - `::controls{id=theta}` and `::figure{id=q8}`: a box the lesson's code fills with DOM;
 * - `:live[norm]`: inline text that `live.norm(state)` returns.
 */
import type { EquationView } from './types';

export interface LessonParts<S> {
  /** The state a first visit starts in (the URL's defaults): what the build pre-renders. */
  readonly defaults: S;
  /** Panel groups by id, each a pure builder, in the paper's order within the group. */
  readonly panels: Readonly<Record<string, (state: S) => readonly EquationView[]>>;
  /** Inline live values by id: plain text from the state. */
  readonly live: Readonly<Record<string, (state: S) => string>>;
  /** Ids of the boxes for controls that the lesson's code places in the text. */
  readonly controls: readonly string[];
  /** Ids of the boxes for figures (DOM, not three.js) that the lesson's code draws. */
  readonly figures: readonly string[];
}

/** The placeholders a compiled lesson text holds, by kind, in the order they appear. */
export interface LessonTextIds {
  readonly panels: readonly string[];
  readonly controls: readonly string[];
  readonly figures: readonly string[];
  readonly live: readonly string[];
}

/** What `import text from './lesson.md'` gives: the pre-rendered HTML and its placeholders. */
export interface LessonMarkdown extends LessonTextIds {
  /** The reading column's HTML: sections, prose, formulas already rendered by KaTeX. */
  readonly html: string;
}

/** The data attribute that marks each kind of placeholder in the HTML. */
export const PLACEHOLDER_ATTRIBUTE = {
  panels: 'data-panels',
  controls: 'data-controls',
  figures: 'data-figure',
  live: 'data-live',
} as const satisfies Record<keyof LessonTextIds, string>;

/** The attribute the shell sets on the reading column once the lesson's HTML is in it. */
export const TEXT_READY_ATTRIBUTE = 'data-lesson-text';
