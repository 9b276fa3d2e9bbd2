/**
 * The DOM-free half of the equation panel, unit-tested in Node: the check line's text, and the
 * "number slots" that let a panel update a rendered equation in place when only its numbers changed.
 */
import { residualText, type Check } from '../equations';

export interface CheckLine {
  readonly status: Check['status'];
  /** Always starts with its symbol (✓, ✗ or –), so colour is never the only signal. */
  readonly text: string;
}

/** `✓ holds (|lhs − rhs| = 2.2e−16)`, `✗ fails by 0.73`, or `– does not apply: sin Ω = 0`. */
export function checkLine(check: Check): CheckLine {
  switch (check.status) {
    case 'holds':
      return { status: 'holds', text: `✓ holds (|lhs − rhs| = ${residualText(check.residual)})` };
    case 'fails':
      return { status: 'fails', text: `✗ fails by ${residualText(check.residual)}` };
    default:
      return {
        status: 'undefined',
        text: `– does not apply here${check.reason ? `: ${check.reason}` : ''}`,
      };
  }
}

/**
 * A live number as the formatter writes it: `0.500`, `-0.500` or, in parentheses, `(-0.500)`, never
 * part of a TeX dimension (`0.5em`). Its sign and parentheses belong to the slot, so a number that
 * changes sign while a slider moves is still an in-place update. Symbolic digits (`x_1`, `^2`,
 * `\tfrac{\alpha}{2}`) have no decimal point and are never matched; parentheses after a letter
 * are a function's (`\arccos(-0.5)`), so only the number inside them is the slot. An angle in
 * degrees is a number with or without its point: with three significant digits, 99.0° is followed
 * by 100°, and a slider swept through ±100° would otherwise render its equation again at each step.
 * A control word ends at its first non-letter, so `\cdot0.300` is `\cdot` and a live number, and
 * `\cdot(-0.300)` a factor in parentheses: left unmarked, every step of a drag would change the
 * shape and render the whole equation again.
 */
const AFTER_COMMAND = String.raw`(?<=\\[a-zA-Z]+)`;
/** Parentheses after an operator's control word are a factor's, not a function's (`\arccos(`). */
const AFTER_OPERATOR = String.raw`(?<=\\(?:cdot|times))`;
const NUMBER = new RegExp(
  String.raw`(?:(?:(?<![\w.\\])|${AFTER_OPERATOR})\((?:-?\d+\.\d+|0)\)|(?:(?<![\w.\\])|${AFTER_COMMAND})(?:-?\d+\.\d+|-?\d+(?=\^\\circ)))(?![\d.]|\s*(?:em|ex|pt|mu|px|cm|mm|in)\b)`,
);
/**
 * The sign of a later term of a sum: ` + 0.500`, ` - 0.500` or ` + 0` (formatter `term()`), or the
 * plus before a factor in parentheses, ` + (-0.500)`, so that a term passing through 0 (where its
 * parentheses go and a sign slot would appear) keeps the equation's shape.
 */
const SIGN = /(?<= )[+-](?= (?:\d+\.\d+|0(?![\w.])|\())/;
/**
 * The formatter's exact zero, `0` (it never writes `0.000`): a number that passes through zero is
 * still a slot. Digits after a letter, `_`, `^` or another digit are symbolic (`p_0`, `q_{0}`, `10`).
 */
const ZERO = new RegExp(String.raw`(?:(?<![\w.\\^])|${AFTER_COMMAND})(?<!_\{)0(?![\w.])`);
const SLOT = new RegExp(`${NUMBER.source}|${SIGN.source}|${ZERO.source}`, 'g');

/** Attribute that tags a live slot in KaTeX's HTML (`\htmlData{qn=3}{…}` gives `data-qn="3"`). */
export const SLOT_ATTRIBUTE = 'data-qn';

/** A number (with its sign and parentheses), or the sign between two terms. */
export type SlotKind = 'number' | 'sign';

export interface PreparedTex {
  /** The TeX with every slot replaced by `#`: equal shapes differ only in their numbers and signs. */
  readonly shape: string;
  /** Each slot's TeX, in TeX order: `0.500`, `-0.120`, `(-0.300)`, `+`, `-`. */
  readonly values: readonly string[];
  readonly kinds: readonly SlotKind[];
  /** The TeX with each slot wrapped in `\htmlData{qn=<index>}{…}`, for rendering. */
  readonly marked: string;
}

export function prepareTex(tex: string): PreparedTex {
  const values: string[] = [];
  const kinds: SlotKind[] = [];
  const marked = tex.replace(SLOT, (m) => {
    const i = values.length;
    values.push(m);
    kinds.push(m === '+' || m === '-' ? 'sign' : 'number');
    return `\\htmlData{qn=${i}}{${m}}`;
  });
  const shape = tex.replace(SLOT, '#');
  return { shape, values, kinds, marked };
}

/** Indices of the slots that differ between two prepared forms of the same shape. */
export function changedSlots(previous: PreparedTex, next: PreparedTex): number[] {
  const out: number[] = [];
  for (let i = 0; i < next.values.length; i++)
    if (previous.values[i] !== next.values[i]) out.push(i);
  return out;
}

/** What KaTeX draws for a slot's TeX: math-mode `-` is the minus sign U+2212. */
export function slotText(value: string): string {
  return value.replace(/-/g, '\u2212');
}

/**
 * A slot's signs and parentheses without its digits (``, `-`, `(-)`, `+`). KaTeX's MathML spells
 * those out as separate elements, so a change here means new MathML, not new text in an `<mn>`.
 */
export function slotForm(value: string): string {
  return value.replace(/[\d.]/g, '');
}

/** The digits of a number slot, what its MathML `<mn>` holds: `(-0.300)` gives `0.300`. */
export function slotDigits(value: string): string {
  return value.replace(/[^\d.]/g, '');
}

/** What each of a slot's atoms shows: the sign, or `(`, `−`, the digits and `)` of a number. */
export function slotTexts(value: string): string[] {
  if (value === '+' || value === '-') return [slotText(value)];
  const paren = value.startsWith('(');
  return [
    paren ? '(' : '',
    value.includes('-') ? '\u2212' : '',
    slotDigits(value),
    paren ? ')' : '',
  ];
}

/** The atom classes KaTeX gives a number's four parts, in the order of {@link slotTexts}. */
export const NUMBER_ATOMS = ['mopen', 'mord', 'mord', 'mclose'] as const;

/** Relations a long formula may break before, at its top level. */
const RELATIONS = ['=', '\\approx', '\\neq', '\\ne', '\\equiv', '\\Rightarrow', '\\iff', '\\to'];

/** A cut of a TeX string at its top level: what matched there, and where. */
interface Cut {
  readonly at: number;
  readonly text: string;
}

/**
 * The places at the top level of `tex` (outside braces, `\left…\right` and environments) where
 * `match` matches, scanning token by token so that `\{` is no brace and `\leftarrow` no `\left`.
 */
function topLevelCuts(tex: string, match: (rest: string, prev: string) => string | null): Cut[] {
  const cuts: Cut[] = [];
  let depth = 0;
  let prev = '';
  for (let i = 0; i < tex.length;) {
    const rest = tex.slice(i);
    if (depth === 0) {
      const hit = match(rest, prev);
      if (hit) {
        cuts.push({ at: i, text: hit });
        i += hit.length;
        prev = hit;
        continue;
      }
    }
    const token = /^\\(?:[a-zA-Z]+|.)/.exec(rest)?.[0] ?? tex[i]!;
    if (token === '{' || token === '\\left' || token === '\\begin') depth++;
    else if (token === '}' || token === '\\right' || token === '\\end') depth--;
    // \begin{aligned} and \end{aligned}: the name's braces are not a group of their own.
    if (token === '\\begin' || token === '\\end') {
      const name = /^\{[a-zA-Z*]+\}/.exec(tex.slice(i + token.length))?.[0] ?? '';
      i += name.length;
    }
    i += token.length;
    if (token.trim()) prev = token;
  }
  return cuts;
}

const splitAt = (tex: string, cuts: readonly Cut[]): string[] => {
  const parts: string[] = [];
  let from = 0;
  for (const cut of cuts) {
    parts.push(tex.slice(from, cut.at));
    from = cut.at + cut.text.length;
  }
  parts.push(tex.slice(from));
  return parts;
};

const relationAt = (rest: string): string | null =>
  RELATIONS.find(
    (r) => rest.startsWith(r) && (r === '=' || !/^[a-zA-Z]/.test(rest.slice(r.length))),
  ) ?? null;
const separatorAt = (rest: string): string | null =>
  /^,?\s*\\q?quad(?![a-zA-Z])\s*/.exec(rest)?.[0] ?? null;
const lineBreakAt = (rest: string): string | null => (rest.startsWith('\\\\') ? '\\\\' : null);

/** One statement as aligned lines: `a = b = c` → `a &= b`, `&= c`. */
function statementLines(statement: string): string[] {
  const cuts = topLevelCuts(statement, relationAt);
  if (cuts.length === 0) return [statement.trim()];
  const parts = splitAt(statement, cuts);
  return cuts.map((cut, k) => {
    const lhs = k === 0 ? parts[0]!.trim() : '';
    return `${lhs ? `${lhs} ` : ''}&${cut.text} ${parts[k + 1]!.trim()}`;
  });
}

/** An aligned line `a &= b = c` as `a &= b` and `&= c`: each further relation on a line. */
function chainLines(line: string): string[] {
  const amp = topLevelCuts(line, (rest) => (rest[0] === '&' ? '&' : null))[0];
  if (!amp) return [line];
  const after = line.slice(amp.at + 1);
  const rel = relationAt(after.trimStart());
  if (!rel) return [line];
  const head = line.slice(0, amp.at + 1) + after.slice(0, after.indexOf(rel) + rel.length);
  const tail = after.slice(after.indexOf(rel) + rel.length);
  const cuts = topLevelCuts(tail, relationAt);
  if (cuts.length === 0) return [line];
  const parts = splitAt(tail, cuts);
  return [
    `${head} ${parts[0]!.trim()}`,
    ...cuts.map((cut, k) => `&${cut.text} ${parts[k + 1]!.trim()}`),
  ];
}

/** A line cut in two at the top-level + or − nearest its middle, the second half indented. */
function halve(line: string): string[] {
  const signs = topLevelCuts(line, (rest, prev) =>
    (rest[0] === '+' || rest[0] === '-') && prev !== '' && !/^[&=([{,]$|^\\(?:left|quad)/.test(prev)
      ? rest[0]
      : null,
  );
  const amp = line.indexOf('&');
  const usable = signs.filter((c) => c.at > amp + 2);
  if (usable.length === 0) return [line];
  const middle = line.length / 2;
  const cut = usable.reduce((a, b) => (Math.abs(b.at - middle) < Math.abs(a.at - middle) ? b : a));
  return [line.slice(0, cut.at).trimEnd(), `&\\quad ${line.slice(cut.at).trim()}`];
}

const ALIGNED = /^\s*\\begin\{aligned\}([\s\S]*)\\end\{aligned\}\s*$/;

/**
 * `tex` broken over lines so that a long formula fits a narrow panel, aligned on its relations.
 * - Level 1: `A = B = C` becomes `A &= B \\ &= C`, and statements that `\quad` separates get
 *   lines of their own.
 * - Level 2: the same inside a formula that is already an `aligned` block.
 * - Level 3: besides, each line is cut in two at the `+` or `−` nearest its middle.
 * Braces, `\left…\right` and environments are never broken into. A formula with nothing to
 * break is returned as it is.
 */
export function breakLines(tex: string, level: 1 | 2 | 3): string {
  const block = ALIGNED.exec(tex);
  let lines: string[];
  if (block) {
    if (level < 2) return tex;
    lines = splitAt(block[1]!, topLevelCuts(block[1]!, lineBreakAt)).flatMap((line) => {
      const statements = splitAt(line, topLevelCuts(line, separatorAt)).filter((x) => x.trim());
      // The first keeps its own alignment mark; the others align on their first relation.
      return [
        ...chainLines(statements[0]!.trim().replace(/,\s*$/, '')),
        ...statements.slice(1).flatMap((st) => statementLines(st.replace(/,\s*$/, ''))),
      ];
    });
  } else {
    if (topLevelCuts(tex, lineBreakAt).length > 0) return tex;
    const statements = splitAt(tex, topLevelCuts(tex, separatorAt)).filter((x) => x.trim());
    lines = statements.flatMap((st) => statementLines(st.replace(/,\s*$/, '')));
    if (lines.length < 2 && level < 3) return tex;
  }
  if (level === 3) {
    // Only the long lines: the length of their TeX is a fair guess at their width.
    const longest = Math.max(...lines.map((l) => l.length));
    lines = lines.flatMap((l) => (l.length > 0.6 * longest ? halve(l) : [l]));
  }
  if (lines.length < 2) return tex;
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}

/** {@link breakLines} at level 1. */
export function breakAtRelations(tex: string): string {
  return breakLines(tex, 1);
}
