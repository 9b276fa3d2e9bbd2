/**
 * Lesson Markdown, compiled at build time: `src/lessons/<id>/lesson.md` to the reading column's
 * HTML, with every formula already rendered by KaTeX and the live parts as placeholders that the
 * lesson's code fills. The toolchain is unified: remark-gfm for tables, remark-math for `$…$` and `$$…$$`,
 * remark-directive for the generic directives (`::panels{build=x}`, `::controls{id=x}`,
 * `::figure{id=x}`, `:live[x]`), rehype-katex for the formulas.
 *
 * Every mistake an author can make fails the build with the file, the line and what to do: TeX
 * that KaTeX cannot parse, a `$` left unbalanced, a directive this format does not know, or one
 * that names an id the lesson's `parts.ts` does not declare.
 */
import katex from 'katex';
import type { Element, ElementContent, Root as HastRoot, RootContent } from 'hast';
import type { Node as MdNode, Parent as MdParent, PhrasingContent, Root as MdRoot } from 'mdast';
import rehypeKatex from 'rehype-katex';
import rehypeStringify from 'rehype-stringify';
import remarkDirective from 'remark-directive';
import remarkGfm from 'remark-gfm';
import remarkMath from 'remark-math';
import remarkParse from 'remark-parse';
import remarkRehype from 'remark-rehype';
import { unified } from 'unified';
import { visit } from 'unist-util-visit';
import type { EquationView } from '../src/equations/types';
import type { LessonMarkdown, LessonParts, LessonTextIds } from '../src/equations/lesson-text';
import { PLACEHOLDER_ATTRIBUTE } from '../src/equations/lesson-text';
import { ERRATA } from '../src/equations/errata';
import { KATEX_OPTIONS } from '../src/ui/katex-options';
import { InlineTex, bindPunctuation, punctuatedTex } from '../src/ui/math-text';

/** An author's mistake in a lesson's Markdown, with where it is. */
export class LessonMarkdownError extends Error {
  constructor(
    readonly file: string,
    readonly line: number,
    readonly column: number,
    readonly reason: string,
  ) {
    super(`${file}:${line}:${column}: ${reason}`);
    this.name = 'LessonMarkdownError';
  }
}

/** The ids a lesson declares, with what the build pre-renders for each (see LessonParts). */
// `any`: the build never looks into a state, it hands `defaults` back to the lesson's builders.
// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type CompileParts = LessonParts<any>;

export interface CompileOptions {
  /** The file's path, for messages. */
  readonly file: string;
  /** The lesson's parts: the ids directives may name. */
  readonly parts: CompileParts;
}

interface Point {
  readonly line: number;
  readonly column: number;
  readonly offset?: number;
}

const DIRECTIVES =
  '::panels{build=…}, ::controls{id=…}, ::figure{id=…}, :live[…] and :::correction{erratum=…}';

type Directive = MdParent & {
  type: 'containerDirective' | 'leafDirective' | 'textDirective';
  name: string;
  attributes?: Record<string, string | null | undefined> | null;
  data?: { hName?: string; hProperties?: Record<string, unknown>; hChildren?: ElementContent[] };
};

const isDirective = (node: MdNode): node is Directive =>
  node.type === 'containerDirective' ||
  node.type === 'leafDirective' ||
  node.type === 'textDirective';

/** The plain text of a node's children (a text directive's label). */
function plainText(node: MdNode): string {
  if ('value' in node && typeof node.value === 'string') return node.value;
  if ('children' in node && Array.isArray(node.children))
    return (node.children as MdNode[]).map(plainText).join('');
  return '';
}

/** remark-math's inline formula. */
interface InlineMath extends MdNode {
  type: 'inlineMath';
  value: string;
}

const raw = (value: string): ElementContent =>
  ({ type: 'raw', value }) as unknown as ElementContent;

const escapeHtml = (text: string): string =>
  text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');

/**
 * A panel's symbolic form as the page shows it until the lesson's code has loaded: the same
 * label, title and formula as the live panel (src/ui/equation-panel.ts), without its tools.
 */
export function panelPreview(view: EquationView, render: (tex: string) => string): string {
  return (
    `<figure class="eqp eqp-preview" data-preview="${escapeHtml(view.id)}" aria-busy="true">` +
    `<figcaption class="eqp-head"><span class="eqp-label">${escapeHtml(view.label)}</span> ` +
    `<span class="eqp-title">${escapeHtml(view.title)}</span></figcaption>` +
    `<div class="eqp-math">${render(view.symbolic)}</div>` +
    `<p class="eqp-check eqp-pending">Working out the numbers…</p></figure>`
  );
}

/** Compiles one lesson's Markdown. Throws a {@link LessonMarkdownError} at the first mistake. */
export async function compileLessonMarkdown(
  source: string,
  options: CompileOptions,
): Promise<LessonMarkdown> {
  const { file, parts } = options;
  const fail = (at: Point | undefined, reason: string): never => {
    throw new LessonMarkdownError(file, at?.line ?? 1, at?.column ?? 1, reason);
  };
  const ids: { [K in keyof LessonTextIds]: string[] } = {
    panels: [],
    controls: [],
    figures: [],
    live: [],
  };
  const renderDisplay = (tex: string, at: Point | undefined): string => {
    try {
      return katex.renderToString(tex, { ...KATEX_OPTIONS, displayMode: true, throwOnError: true });
    } catch (error) {
      return fail(at, `KaTeX cannot render a formula: ${(error as Error).message}`);
    }
  };

  /** Checks the Markdown's own mistakes, then turns each directive into its placeholder. */
  const directives = () => (tree: MdRoot) => {
    visit(tree, 'text', (node) => {
      const start = node.position?.start;
      const end = node.position?.end;
      if (!node.value.includes('$') || start?.offset === undefined || end?.offset === undefined)
        return;
      // An escaped `\$` is a dollar sign; any other `$` left in the text opened no formula.
      const text = source.slice(start.offset, end.offset);
      const at = /(?<!\\)\$/.exec(text);
      if (at)
        fail(
          locate(source, start.offset + at.index),
          'a `$` is left unbalanced: close the formula with another `$`, or write `\\$` for a dollar sign',
        );
    });

    // Before punctuation is bound into a formula, so that KaTeX's message quotes the author's TeX.
    visit(tree, (node) => {
      if (node.type !== 'inlineMath' && node.type !== 'math') return;
      try {
        katex.renderToString((node as InlineMath).value, {
          ...KATEX_OPTIONS,
          displayMode: node.type === 'math',
          throwOnError: true,
        });
      } catch (error) {
        fail(node.position?.start, `KaTeX cannot render a formula: ${(error as Error).message}`);
      }
    });

    visit(tree, (node, _index, parentNode) => {
      if (!isDirective(node)) return;
      const at = node.position?.start;
      const attrs = node.attributes ?? {};
      const idOf = (key: string, kind: keyof LessonTextIds, known: readonly string[]): string => {
        const id = attrs[key];
        if (!id)
          fail(
            at,
            `::${node.name} needs ${key}=…, one of: ${known.join(', ') || '(none declared)'}`,
          );
        if (!known.includes(id!))
          fail(
            at,
            `::${node.name}{${key}=${id}} names no ${kind} of this lesson: use one of ${known.join(', ') || '(none declared)'}, or declare it in the lesson's parts.ts`,
          );
        ids[kind].push(id!);
        return id!;
      };
      const data = (node.data ??= {});
      const leafOnly = (): void => {
        if (node.type !== 'leafDirective')
          fail(at, `write ${node.name} as a line of its own, \`::${node.name}{…}\``);
      };
      switch (node.name) {
        case 'panels': {
          leafOnly();
          const id = idOf('build', 'panels', Object.keys(parts.panels));
          const views = parts.panels[id]!(parts.defaults);
          data.hName = 'div';
          data.hProperties = { className: ['lesson-panels'], [PLACEHOLDER_ATTRIBUTE.panels]: id };
          data.hChildren = [
            raw(
              `<div class="eqp-group">${views.map((v) => panelPreview(v, (tex) => renderDisplay(tex, at))).join('')}</div>`,
            ),
          ];
          return;
        }
        case 'controls': {
          leafOnly();
          const id = idOf('id', 'controls', parts.controls);
          data.hName = 'div';
          data.hProperties = {
            className: ['inline-controls-slot'],
            [PLACEHOLDER_ATTRIBUTE.controls]: id,
          };
          return;
        }
        case 'figure': {
          if (node.type === 'textDirective')
            fail(
              at,
              'write figure as `::figure{id=…}` on a line of its own, or as a `:::figure{id=…}` block with its caption',
            );
          const id = idOf('id', 'figures', parts.figures);
          data.hName = 'figure';
          data.hProperties = { className: ['lesson-fig'], [PLACEHOLDER_ATTRIBUTE.figures]: id };
          if (node.type === 'containerDirective') {
            // The block's text is the caption: a figcaption holding its paragraphs' content.
            const caption = {
              type: 'paragraph',
              children: node.children.flatMap((c) =>
                'children' in c ? ((c as MdParent).children as PhrasingContent[]) : [],
              ),
              data: { hName: 'figcaption' },
            };
            node.children = [caption as never];
          }
          return;
        }
        case 'live': {
          if (node.type !== 'textDirective')
            fail(at, 'live is inline: write `:live[id]` inside a sentence');
          const id = plainText(node).trim();
          attrs.id = id;
          idOf('id', 'live', Object.keys(parts.live));
          // A value that is a whole paragraph is prose, not a number to pick out.
          const parent = parentNode as MdNode | undefined;
          const whole =
            parent?.type === 'paragraph' &&
            (parent as MdParent).children.every(
              (c) => c === node || (c.type === 'text' && !(c as { value: string }).value.trim()),
            );
          data.hName = 'span';
          data.hProperties = {
            className: whole ? ['live', 'live-block'] : ['live'],
            [PLACEHOLDER_ATTRIBUTE.live]: id,
          };
          data.hChildren = [{ type: 'text', value: parts.live[id]!(parts.defaults) }];
          return;
        }
        case 'correction': {
          // A box that corrects the paper: `:::correction{erratum=E14}` … `:::`.
          if (node.type !== 'containerDirective')
            fail(
              at,
              'write a correction as a block: `:::correction{erratum=E…}`, its text, then `:::`',
            );
          const erratum = attrs.erratum;
          const known = ERRATA.map((e) => e.id);
          if (erratum && !known.includes(erratum))
            fail(
              at,
              `:::correction{erratum=${erratum}} names no entry of ERRATA.md: use one of ${known.join(', ')}`,
            );
          data.hName = 'aside';
          data.hProperties = {
            className: ['lesson-correction'],
            ...(erratum ? { 'data-erratum': erratum } : {}),
          };
          return;
        }
        default:
          fail(
            at,
            `unknown directive ${node.type === 'textDirective' ? ':' : '::'}${node.name}: this format knows ${DIRECTIVES}. For a colon before a word in prose, write \`\\:\``,
          );
      }
    });
  };

  /** `## Title {#id}` gives the heading an id (Pandoc's header attributes). */
  const headingIds = () => (tree: MdRoot) => {
    visit(tree, 'heading', (node) => {
      const last = node.children.at(-1);
      if (last?.type !== 'text') return;
      const match = /\s*\{#([A-Za-z][\w-]*)\}\s*$/.exec(last.value);
      if (!match) return;
      last.value = last.value.slice(0, match.index);
      node.data = { ...node.data, hProperties: { id: match[1]! } };
    });
  };

  /**
   * Punctuation touching a formula is drawn inside it, so that no line starts with it (see
   * src/ui/math-text.ts): the same binding the page's own prose helpers do.
   */
  const punctuation = () => (tree: MdRoot) => {
    visit(tree, (node) => {
      if (!('children' in node) || !Array.isArray(node.children)) return;
      const children = node.children as MdNode[];
      if (!children.some((c) => c.type === 'inlineMath')) return;
      const mathNodes = new Map<InlineTex, InlineMath>();
      const items = children.map((c): MdNode | string | InlineTex => {
        if (c.type === 'text') return (c as unknown as { value: string }).value;
        if (c.type === 'inlineMath') {
          const token = new InlineTex((c as InlineMath).value);
          mathNodes.set(token, c as InlineMath);
          return token;
        }
        return c;
      });
      const tokens = items.filter((i): i is InlineTex => i instanceof InlineTex);
      let k = 0;
      (node as MdParent).children = bindPunctuation(items).map((item) => {
        if (typeof item === 'string') return { type: 'text', value: item } as PhrasingContent;
        if ('kind' in item && item.kind === 'math') {
          const original = mathNodes.get(tokens[k++]!)!;
          const value = punctuatedTex(item);
          // remark-math hands its TeX to rehype as `hChildren`: the new TeX must go there too.
          const data = { ...original.data, hChildren: [{ type: 'text', value }] };
          return { ...original, value, data } as PhrasingContent;
        }
        return item as PhrasingContent;
      });
    });
  };

  /** Each `##` heading opens a `<section class="lesson-part">` that runs to the next one. */
  const sections = () => (tree: HastRoot) => {
    const out: RootContent[] = [];
    let current: Element | null = null;
    for (const child of tree.children) {
      if (child.type === 'element' && child.tagName === 'h2') {
        current = {
          type: 'element',
          tagName: 'section',
          properties: { className: ['lesson-part'] },
          children: [],
        };
        out.push(current);
      }
      if (current) current.children.push(child as ElementContent);
      else out.push(child);
    }
    tree.children = out;
  };

  const processor = unified()
    .use(remarkParse)
    // Tables (GFM), for comparisons such as §3.3's; `~` stays a tilde, not a strikethrough.
    .use(remarkGfm, { singleTilde: false })
    .use(remarkMath)
    .use(remarkDirective)
    .use(directives)
    .use(headingIds)
    .use(punctuation)
    .use(remarkRehype, { allowDangerousHtml: true })
    .use(rehypeKatex, { ...KATEX_OPTIONS })
    .use(sections)
    .use(rehypeStringify, { allowDangerousHtml: true });

  const result = await processor.process({ path: file, value: source });
  for (const message of result.messages) {
    const cause = message.cause instanceof Error ? message.cause.message : message.reason;
    fail(
      message.place && 'start' in message.place
        ? message.place.start
        : (message.place ?? undefined),
      `KaTeX cannot render a formula: ${cause}`,
    );
  }
  return { html: String(result), ...ids };
}

/** The line and column of `offset` in `source`. */
function locate(source: string, offset: number): Point {
  const before = source.slice(0, offset).split('\n');
  return { line: before.length, column: before.at(-1)!.length + 1, offset };
}
