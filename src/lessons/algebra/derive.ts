/**
 * Products of the units derived from Eq 1 alone, one line at a time. A line is written once, as
 * plain text (`−ijk²`), and that one string is both what the student reads (as TeX) and what the
 * math module multiplies out: a slip in a line changes its value, and its check fails.
 * - {@link DERIVATION}: the "Next step" walk of §2.1, ij = k (the paper's chain, from Eq 1), then
 *   ji = −k in the same way;
 * - {@link cellDerivation}: how each entry of Table 1 follows from Eq 1, for the picked cell.
 */
import { STANDARD_UNITS as UNIT, checkResidual, quatDistance, type Check } from '../../equations';
import { identity, multiply, scale, type Quat } from '../../math';
// Types only: the state's URL schema counts this module's steps.
import type { Cell } from './state';

/**
 * The value of a product written in the units: `i`, `j`, `k`, `1`, a `−` (or `-`) that negates
 * what follows, `²` that squares the unit before it, and parentheses, which only group (the
 * product is associative, Thm 2.1.1). `−(−1)k` is k; `ijk²` is −ij.
 */
export function evaluateWord(word: string): Quat {
  let value = identity;
  let last: Quat | null = null;
  for (const c of word) {
    if (c === 'i' || c === 'j' || c === 'k') {
      last = UNIT[c];
      value = multiply(value, last);
    } else if (c === '1') {
      last = identity;
    } else if (c === '−' || c === '-') {
      value = scale(value, -1);
    } else if (c === '²') {
      if (!last) throw new Error(`evaluateWord: "²" with nothing to square in "${word}"`);
      value = multiply(value, last);
    } else if (c !== '(' && c !== ')' && c !== ' ') {
      throw new Error(`evaluateWord: unexpected "${c}" in "${word}"`);
    }
  }
  return value;
}

/** The same word as TeX: bold units, `²` as a power, `−` as a minus. */
export function wordTex(word: string): string {
  let out = '';
  for (const c of word) {
    if (c === 'i' || c === 'j' || c === 'k') out += String.raw`\mathbf{${c}}`;
    else if (c === '²') out += '^2';
    else if (c === '−') out += '-';
    else out += c;
  }
  return out;
}

/** One line: `= rhs`, and why it follows from the line before. */
export interface DerivationLine {
  /** The line's right side, in {@link evaluateWord}'s words: `−ijk²`. */
  readonly rhs: string;
  /** Why: `k² = −1 (Eq 1), so −k² = 1`. */
  readonly why: string;
}

export interface Derivation {
  /** What is derived, as a word: `ij`. */
  readonly lhs: string;
  /** Its heading: `ij = k`. */
  readonly title: string;
  readonly lines: readonly DerivationLine[];
}

/**
 * §2.1's walk. ij = k is the paper's chain, corrected nowhere; ji = −k follows the same pattern,
 * using ik = −j (Eq 1 multiplied on the left by i, then on the right by k).
 */
export const DERIVATION: readonly Derivation[] = [
  {
    lhs: 'ij',
    title: 'ij = k',
    lines: [
      { rhs: '−ij(−1)', why: 'Multiplying by −1 twice changes nothing: −(−1) = 1.' },
      { rhs: '−ijk²', why: 'k² = −1 (Eq 1): put k² in place of −1.' },
      { rhs: '−(ijk)k', why: 'Regroup: the product is associative (Thm 2.1.1).' },
      { rhs: '−(−1)k', why: 'ijk = −1 (Eq 1).' },
      { rhs: 'k', why: '−(−1) = 1. So ij = k.' },
    ],
  },
  {
    lhs: 'ji',
    title: 'ji = −k',
    lines: [
      { rhs: '−jik²', why: 'k² = −1 (Eq 1), so −k² = 1: multiply on the right by it.' },
      { rhs: '−j(ik)k', why: 'Regroup: the product is associative.' },
      { rhs: '−j(−j)k', why: 'ik = −j, the Table 1 entry i·k, which follows from Eq 1 below.' },
      { rhs: 'j²k', why: 'The two minus signs cancel.' },
      { rhs: '−k', why: 'j² = −1 (Eq 1). So ji = −k: the order matters.' },
    ],
  },
];

/** How many steps the walk has: one per line of every derivation. */
export const STEP_TOTAL = DERIVATION.reduce((n, d) => n + d.lines.length, 0);

/** A line's check: its value against the left side's, each multiplied out by the math module. */
export function lineCheck(lhs: string, rhs: string): Check {
  return checkResidual(quatDistance(evaluateWord(lhs), evaluateWord(rhs)));
}

/** Where step `step` (1 … STEP_TOTAL) falls: which derivation, and how many of its lines show. */
export function stepPosition(step: number): { derivation: number; shown: number } {
  let left = Math.min(STEP_TOTAL, Math.max(1, Math.round(step)));
  for (let d = 0; d < DERIVATION.length; d++) {
    const n = DERIVATION[d]!.lines.length;
    if (left <= n) return { derivation: d, shown: left };
    left -= n;
  }
  return { derivation: DERIVATION.length - 1, shown: DERIVATION.at(-1)!.lines.length };
}

/** One relation of a cell's derivation: `lhs = rhs`, and what was done to get it. */
export interface Relation {
  readonly lhs: string;
  readonly rhs: string;
  /** Words only, with the units as single letters: `multiply on the right by k`. */
  readonly why: string;
  /** The rule it uses, as a word relation: `k² = −1`. */
  readonly uses?: string;
}

/** A relation's justification as TeX: its words as text, its units bold, its rule as maths. */
export function whyTex(r: Relation): string {
  const words = String.raw`\text{${r.why.replace(/\b([ijk])\b/g, '}\\mathbf{$1}\\text{')}}`;
  return r.uses ? String.raw`${words}\ (${wordTex(r.uses)})` : words;
}

/**
 * How the product of Table 1's cell follows from Eq 1 (i² = j² = k² = ijk = −1), in at most three
 * relations, the last of which is the cell's product. Each relation is checked on its own.
 */
export function cellDerivation(cell: Cell): readonly Relation[] {
  const [row, col] = [cell[0], cell[1]];
  if (row === col) return [{ lhs: `${row}²`, rhs: '−1', why: 'Eq 1' }];
  const fromIJ = { lhs: 'ij', rhs: 'k', why: 'the entry i·j, from Eq 1' };
  const fromJK = { lhs: 'jk', rhs: 'i', why: 'the entry j·k, from Eq 1' };
  const table: Record<string, readonly Relation[]> = {
    ij: [
      { lhs: 'ijk', rhs: '−1', why: 'Eq 1' },
      { lhs: 'ijk²', rhs: '−k', why: 'multiply on the right by k' },
      { lhs: 'ij', rhs: 'k', why: 'negate both sides', uses: 'k² = −1' },
    ],
    jk: [
      { lhs: 'ijk', rhs: '−1', why: 'Eq 1' },
      { lhs: 'i²jk', rhs: '−i', why: 'multiply on the left by i' },
      { lhs: 'jk', rhs: 'i', why: 'negate both sides', uses: 'i² = −1' },
    ],
    ki: [
      fromIJ,
      { lhs: 'kij', rhs: '−1', why: 'multiply on the left by k', uses: 'k² = −1' },
      { lhs: 'ki', rhs: 'j', why: 'multiply on the right by j, negate', uses: 'j² = −1' },
    ],
    ji: [
      fromJK,
      { lhs: 'j²k', rhs: 'ji', why: 'multiply on the left by j' },
      { lhs: 'ji', rhs: '−k', why: 'Eq 1', uses: 'j² = −1' },
    ],
    kj: [
      fromIJ,
      { lhs: 'ij²', rhs: 'kj', why: 'multiply on the right by j' },
      { lhs: 'kj', rhs: '−i', why: 'Eq 1', uses: 'j² = −1' },
    ],
    ik: [
      fromJK,
      { lhs: 'jk²', rhs: 'ik', why: 'multiply on the right by k' },
      { lhs: 'ik', rhs: '−j', why: 'Eq 1', uses: 'k² = −1' },
    ],
  };
  return table[cell] ?? [];
}
