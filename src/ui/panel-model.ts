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
 */
const NUMBER =
  /(?<![\w.\\])(?:\((?:-?\d+\.\d+|0)\)|-?\d+\.\d+|-?\d+(?=\^\\circ))(?![\d.]|\s*(?:em|ex|pt|mu|px|cm|mm|in)\b)/;
/** The sign of a later term of a sum, ` + 0.500` or ` - 0.500` (formatter `term()`). */
const SIGN = /(?<= )[+-](?= \d+\.\d+)/;
/**
 * The formatter's exact zero, `0` (it never writes `0.000`): a number that passes through zero is
 * still a slot. Digits after a letter, `_`, `^` or another digit are symbolic (`p_0`, `q_{0}`, `10`).
 */
const ZERO = /(?<![\w.\\^])(?<!_\{)0(?![\w.])/;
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
/** Separators between two statements of one formula (`r = …, \quad θ = …`). */
const SEPARATOR = /^,?\s*\\q?quad(?![a-zA-Z])/;

/**
 * `tex` broken over lines at its top-level relations, aligned on them: `A = B = C` becomes
 * `\begin{aligned} A &= B \\ &= C \end{aligned}`, and statements that `\quad` separates each get
 * lines of their own. A formula with no more than one relation, or already on several lines,
 * is returned as it is. Braces, `\left…\right` and environments are not broken into.
 */
export function breakAtRelations(tex: string): string {
  if (
    /\\\\|\\begin\{(?:aligned|gathered|array|cases)\}/.test(
      tex.replace(/\\begin\{[pbBvV]?matrix\}[\s\S]*?\\end\{[pbBvV]?matrix\}/g, ''),
    )
  )
    return tex;
  const statements: { lhs: string; rest: { rel: string; rhs: string }[] }[] = [];
  let current = { lhs: '', rest: [] as { rel: string; rhs: string }[] };
  let buffer = '';
  let depth = 0;
  const flushPart = (rel?: string): void => {
    if (current.rest.length === 0 && rel === undefined) current.lhs = buffer;
    else if (current.rest.length === 0) current.lhs = buffer;
    else current.rest[current.rest.length - 1]!.rhs = buffer;
    buffer = '';
  };
  for (let i = 0; i < tex.length;) {
    const rest = tex.slice(i);
    if (rest.startsWith('\\left') && !/^\\left[a-zA-Z]/.test(rest.slice(5))) depth++;
    else if (rest.startsWith('\\right') && !/^[a-zA-Z]/.test(rest.slice(6))) depth--;
    else if (rest.startsWith('\\begin{')) depth++;
    else if (rest.startsWith('\\end{')) depth--;
    if (depth === 0) {
      const sep = SEPARATOR.exec(rest);
      if (sep && (current.rest.length > 0 || buffer.trim())) {
        flushPart();
        statements.push(current);
        current = { lhs: '', rest: [] };
        i += sep[0].length;
        continue;
      }
      const rel = RELATIONS.find(
        (r) => rest.startsWith(r) && (r === '=' || !/^[a-zA-Z]/.test(rest.slice(r.length))),
      );
      if (rel && !(rel === '=' && tex[i - 1] === '\\')) {
        flushPart(rel);
        current.rest.push({ rel, rhs: '' });
        i += rel.length;
        continue;
      }
    }
    const ch = tex[i]!;
    if (ch === '\\') {
      // A command or an escaped character moves as one token, so `\{` is not a brace.
      const command = /^\\(?:[a-zA-Z]+|.)/.exec(rest)![0];
      buffer += command;
      i += command.length;
      continue;
    }
    if (ch === '{') depth++;
    if (ch === '}') depth--;
    buffer += ch;
    i++;
  }
  flushPart();
  statements.push(current);
  const relations = statements.reduce((n, s) => n + s.rest.length, 0);
  if (relations < 2 && statements.length < 2) return tex;
  const lines = statements.flatMap((s) =>
    s.rest.length === 0
      ? [s.lhs.trim()]
      : s.rest.map(
          ({ rel, rhs }, k) =>
            `${k === 0 && s.lhs.trim() ? `${s.lhs.trim()} ` : ''}&${rel} ${rhs.trim()}`,
        ),
  );
  return `\\begin{aligned} ${lines.join(' \\\\ ')} \\end{aligned}`;
}
