/**
 * Reading a quaternion that a student typed.
 */
import type { Quat } from './types';

/** The result of {@link parseQuaternion}: a value, or a message for the student. */
export type ParseResult = { ok: true; value: Quat } | { ok: false; error: string };

const HINT = 'use a + bi + cj + dk (e.g. 1 + 2i - 3j + 4k) or four numbers [w, x, y, z]';
const NUMBER = /^(?:\d+(?:\.\d*)?|\.\d+)(?:e[+-]?\d+)?/i;

function fail(text: string, why?: string): ParseResult {
  const shown = text.length > 40 ? `${text.slice(0, 37)}...` : text;
  return {
    ok: false,
    // A full sentence: the field shows "Still using …" after it.
    error: `"${shown}" is not a quaternion: ${why ?? HINT}.`,
  };
}

/** Reads a finite number at the start of `s`; returns [value, length] or null. */
function readNumber(s: string): [number, number] | null {
  const m = NUMBER.exec(s);
  if (!m) return null;
  return [Number(m[0]), m[0].length];
}

/**
 * Parses a quaternion typed by a student. Accepted forms (spaces optional, `−` and `*` allowed):
 * - algebraic: `1 + 2i - 3j + 4k`, `2i`, `-k`, `1e-3 + 2.5i`, `2*i + .5j`, with each of the real
 *   part, i, j and k given at most once, in any order (coefficients are decimal numbers, no fractions);
 * - four numbers `[w, x, y, z]`: `[1, 2, 3, 4]`, `(1, 2, 3, 4)`, `1 2 3 4`, `1,2,3,4` or MATLAB's `[1 0 1 0]`.
 *
 * Returns `{ ok: true, value }` or `{ ok: false, error }` with a message naming the fix, e.g.
 * `"2x + 3" is not a quaternion: use a + bi + cj + dk ...`. Never throws, and never returns NaN or
 * Infinity (numbers too large for a double are rejected).
 */
export function parseQuaternion(text: string): ParseResult {
  try {
    return parse(String(text));
  } catch {
    return fail(String(text));
  }
}

function parse(original: string): ParseResult {
  const text = original.trim();
  if (text === '') {
    return { ok: false, error: `Enter a quaternion: ${HINT}.` };
  }
  const s = text.replace(/[\u2212\u2013]/g, '-').replace(/\s+/g, ' ');
  if (/[ijk]/i.test(s)) return parseAlgebraic(text, s);
  return parseList(text, s);
}

function parseList(text: string, s: string): ParseResult {
  let body = s;
  const open = body[0];
  if (open === '[' || open === '(') {
    const close = open === '[' ? ']' : ')';
    if (body[body.length - 1] !== close)
      return fail(text, `the "${open}" has no matching "${close}"`);
    body = body.slice(1, -1).trim();
  }
  const parts = body.split(/\s*[,;]\s*|\s+/).filter((p) => p !== '');
  const values: number[] = [];
  for (const part of parts) {
    const m = /^([+-]?)(.*)$/.exec(part)!;
    const num = readNumber(m[2]!);
    if (!num || num[1] !== m[2]!.length) return fail(text);
    const v = (m[1] === '-' ? -1 : 1) * num[0];
    if (!Number.isFinite(v)) return fail(text, `${part} is too large; use numbers below 1e308`);
    values.push(v);
  }
  if (values.length !== 4) {
    if (values.length === 1) return { ok: true, value: { w: values[0]!, x: 0, y: 0, z: 0 } };
    return fail(
      text,
      `four numbers [w, x, y, z] are needed, but ${values.length} ${values.length === 1 ? 'was' : 'were'} given`,
    );
  }
  return { ok: true, value: { w: values[0]!, x: values[1]!, y: values[2]!, z: values[3]! } };
}

function parseAlgebraic(text: string, s: string): ParseResult {
  // Spaces are dropped below, so "1 2i" must not silently become 12i.
  if (/[\d.]\s+[\d.]/.test(s))
    return fail(text, 'put + or - between the terms, as in a + bi + cj + dk');
  const src = s.replace(/ /g, '');
  const parts: Record<'w' | 'i' | 'j' | 'k', number | undefined> = {
    w: undefined,
    i: undefined,
    j: undefined,
    k: undefined,
  };
  let pos = 0;
  let first = true;
  while (pos < src.length) {
    let sign = 1;
    const ch = src[pos];
    if (ch === '+' || ch === '-') {
      sign = ch === '-' ? -1 : 1;
      pos++;
    } else if (!first) {
      return fail(text);
    }
    first = false;
    let coef = 1;
    let hasNumber = false;
    const num = readNumber(src.slice(pos));
    if (num) {
      coef = num[0];
      pos += num[1];
      hasNumber = true;
      if (src[pos] === '*') {
        pos++;
        if (!/[ijk]/i.test(src[pos] ?? '')) return fail(text);
      }
    }
    const unit = (src[pos] ?? '').toLowerCase();
    let key: 'w' | 'i' | 'j' | 'k';
    if (unit === 'i' || unit === 'j' || unit === 'k') {
      key = unit;
      pos++;
    } else {
      if (!hasNumber) return fail(text);
      key = 'w';
    }
    const next = src[pos];
    if (next !== undefined && next !== '+' && next !== '-') return fail(text);
    const value = sign * coef;
    if (!Number.isFinite(value))
      return fail(text, 'a number is too large; use numbers below 1e308');
    if (parts[key] !== undefined) {
      const name = key === 'w' ? 'the real part' : `the ${key} part`;
      return fail(text, `${name} appears twice; write each part once, as a + bi + cj + dk`);
    }
    parts[key] = value;
  }
  return {
    ok: true,
    value: { w: parts.w ?? 0, x: parts.i ?? 0, y: parts.j ?? 0, z: parts.k ?? 0 },
  };
}
