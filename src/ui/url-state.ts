/**
 * CONTRACT: a lesson's state mirrored in the URL hash, `#/<id>?t=0.35&axis=0,0,1`.
 * A lesson declares a schema of params; malformed or out-of-range ones are ignored (the default is
 * used) and the shell shows a visible notice naming them, while the rest still load.
 */
import { atDeadline } from './rest';

export interface ParamSpec<T> {
  readonly default: T;
  /** Returns undefined for malformed or out-of-range text. Never throws. */
  parse(raw: string): T | undefined;
  /** Short text for a URL, round-tripping through parse. */
  format(value: T): string;
  /** What a valid value looks like, for the notice: "a number from 0 to 1". */
  readonly expects: string;
}

// eslint-disable-next-line @typescript-eslint/no-explicit-any
export type Schema = Record<string, ParamSpec<any>>;
export type Values<S extends Schema> = {
  [K in keyof S]: S[K] extends ParamSpec<infer T> ? T : never;
};

export interface UrlState {
  /** Reads the schema's params from the hash. Invalid ones take their default and raise a notice. */
  read<S extends Schema>(schema: S): Values<S>;
  /** Mirrors values into the hash with history.replaceState; values equal to the default are omitted. */
  write<S extends Schema>(schema: S, values: Values<S>): void;
  /** The absolute URL of the current view, state included (for "copy link" and the Embed snippet). */
  href(): string;
}

/** A parameter the URL carried that could not be used. */
export interface InvalidParam {
  readonly key: string;
  readonly raw: string;
  /** What a valid value looks like; undefined for a parameter the lesson does not know. */
  readonly expects: string | undefined;
  /** For a setting given again: the value used instead (the first one given that reads). */
  readonly instead?: string;
}

/** The notice text for one ignored parameter: `Ignored t=abc: expected a number from 0 to 1`. */
export function describeInvalid(param: InvalidParam): string {
  const shown = param.raw.length > 40 ? `${param.raw.slice(0, 40)}…` : param.raw;
  if (param.instead !== undefined) {
    const used = param.instead.length > 40 ? `${param.instead.slice(0, 40)}…` : param.instead;
    return `Ignored ${param.key}=${shown}: this link already sets ${param.key}=${used}, which is used. Remove one of them`;
  }
  return param.expects === undefined
    ? `Ignored ${param.key}=${shown}: this lesson has no setting called “${param.key}”`
    : `Ignored ${param.key}=${shown}: expected ${param.expects}`;
}

// ---------------------------------------------------------------------------------------------
// Parameter factories
// ---------------------------------------------------------------------------------------------

const NUMBER = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

function parseNumber(raw: string): number | undefined {
  const text = raw.trim().replace(/\u2212/g, '-');
  if (!NUMBER.test(text)) return undefined;
  const value = Number(text);
  return Number.isFinite(value) ? value : undefined;
}

/** Shortest decimal text with at most `digits` decimals; never `-0`, never exponent notation. */
export function formatNumber(value: number, digits: number): string {
  const fixed = value.toFixed(digits);
  const trimmed = fixed.includes('.') ? fixed.replace(/\.?0+$/, '') : fixed;
  return trimmed === '-0' ? '0' : trimmed;
}

/**
 * A number as a link writes it: the shortest text that reads back as the same double (so a link
 * reproduces the view exactly, 1e-7 included), and no longer. Never `-0`.
 */
export function linkNumber(value: number): string {
  return Object.is(value, -0) ? '0' : String(value);
}

function range(min: number, max: number): string {
  return `from ${formatNumber(min, 6)} to ${formatNumber(max, 6)}`;
}

export interface NumberParamOptions {
  readonly default: number;
  readonly min: number;
  readonly max: number;
}

/** A real number in [min, max], written exactly (see {@link linkNumber}). */
export function numberParam(options: NumberParamOptions): ParamSpec<number> {
  return {
    default: options.default,
    expects: `a number ${range(options.min, options.max)}`,
    parse(raw) {
      const value = parseNumber(raw);
      if (value === undefined || value < options.min || value > options.max) return undefined;
      return value;
    },
    format: (value) => linkNumber(value),
  };
}

/**
 * A number param whose absence shows: NaN when the link does not give it, so that a lesson can
 * tell "not in the link" from "at the default" (a link in another convention's names, say).
 */
export const presentNumberParam = (min: number, max: number): ParamSpec<number> =>
  numberParam({ default: Number.NaN, min, max });

/** A whole number in [min, max]. */
export function intParam(options: {
  default: number;
  min: number;
  max: number;
}): ParamSpec<number> {
  return {
    default: options.default,
    expects: `a whole number ${range(options.min, options.max)}`,
    parse(raw) {
      const value = parseNumber(raw);
      if (value === undefined || !Number.isInteger(value)) return undefined;
      return value >= options.min && value <= options.max ? value : undefined;
    },
    format: (value) => String(Math.round(value)),
  };
}

/** An on/off switch, written `1` or `0` (also accepts true/false, on/off, yes/no). */
export function boolParam(defaultValue: boolean): ParamSpec<boolean> {
  return {
    default: defaultValue,
    expects: '1 or 0',
    parse(raw) {
      const text = raw.trim().toLowerCase();
      if (['1', 'true', 'on', 'yes'].includes(text)) return true;
      if (['0', 'false', 'off', 'no'].includes(text)) return false;
      return undefined;
    },
    format: (value) => (value ? '1' : '0'),
  };
}

/** One of a fixed list of words (case-insensitive when read). */
export function enumParam<const T extends string>(
  values: readonly T[],
  defaultValue: T,
): ParamSpec<T> {
  return {
    default: defaultValue,
    expects: `one of ${values.join(', ')}`,
    parse(raw) {
      // An exact match first: where case matters (scipy's `XYZ` intrinsic, `xyz` extrinsic) it
      // decides; otherwise any case will do.
      const exact = values.find((v) => v === raw.trim());
      if (exact !== undefined) return exact;
      const text = raw.trim().toLowerCase();
      return values.find((v) => v.toLowerCase() === text);
    },
    format: (value) => value,
  };
}

/**
 * A comma-separated list of items, e.g. a quaternion `1,0,0,0` or keyframes. `length` fixes the
 * count; otherwise `minLength`/`maxLength` bound it.
 */
export function listParam<T>(
  item: ParamSpec<T>,
  options: { default: readonly T[]; length?: number; minLength?: number; maxLength?: number },
): ParamSpec<readonly T[]> {
  const min = options.length ?? options.minLength ?? 0;
  const max = options.length ?? options.maxLength ?? 64;
  const count = options.length !== undefined ? `${options.length}` : `${min} to ${max}`;
  const itemExpects = item.expects.replace(/^an? /, '');
  return {
    default: options.default,
    expects: `${count} comma-separated values, each ${itemExpects}`,
    parse(raw) {
      if (raw.trim() === '') return min === 0 ? [] : undefined;
      const parts = raw.split(',');
      if (parts.length < min || parts.length > max) return undefined;
      const out: T[] = [];
      for (const part of parts) {
        const value = item.parse(part);
        if (value === undefined) return undefined;
        out.push(value);
      }
      return out;
    },
    format: (value) => value.map((v) => item.format(v)).join(','),
  };
}

export interface Vec3 {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/**
 * A 3-vector written `x,y,z`, each component in [min, max] (default ±1000). With `nonZero`, the
 * zero vector is rejected (an axis needs a direction).
 */
export function vec3Param(options: {
  default: Vec3;
  min?: number;
  max?: number;
  nonZero?: boolean;
}): ParamSpec<Vec3> {
  const min = options.min ?? -1000;
  const max = options.max ?? 1000;
  const list = listParam(numberParam({ default: 0, min, max }), {
    default: [options.default.x, options.default.y, options.default.z],
    length: 3,
  });
  return {
    default: options.default,
    expects: `three numbers ${range(min, max)} separated by commas${options.nonZero ? ', not all zero' : ''}`,
    parse(raw) {
      const v = list.parse(raw);
      if (!v) return undefined;
      const [x = 0, y = 0, z = 0] = v;
      if (options.nonZero && x === 0 && y === 0 && z === 0) return undefined;
      return { x, y, z };
    },
    format: (v) => list.format([v.x, v.y, v.z]),
  };
}

/**
 * The largest part of a quaternion a link carries. A lesson's quaternion fields that write to the
 * link accept no more (`maxPart`), so that a link to what was typed loads again (to the link's
 * decimals), and products stay far from overflow.
 */
export const QUAT_PART_LIMIT = 1e6;

/** A quaternion written `w,x,y,z` (scalar first, like the paper's a + bi + cj + dk). */
export function quatParam(options: {
  default: { w: number; x: number; y: number; z: number };
  nonZero?: boolean;
}): ParamSpec<{ w: number; x: number; y: number; z: number }> {
  const d = options.default;
  const list = listParam(
    numberParam({
      default: 0,
      min: -QUAT_PART_LIMIT,
      max: QUAT_PART_LIMIT,
    }),
    {
      default: [d.w, d.x, d.y, d.z],
      length: 4,
    },
  );
  return {
    default: d,
    expects: `four numbers w,x,y,z ${range(-QUAT_PART_LIMIT, QUAT_PART_LIMIT)} separated by commas${options.nonZero ? ', not all zero' : ''}`,
    parse(raw) {
      const v = list.parse(raw);
      if (!v) return undefined;
      const [w = 0, x = 0, y = 0, z = 0] = v;
      if (options.nonZero && w === 0 && x === 0 && y === 0 && z === 0) return undefined;
      return { w, x, y, z };
    },
    format: (q) => list.format([q.w, q.x, q.y, q.z]),
  };
}

// ---------------------------------------------------------------------------------------------
// Pure hash helpers (unit-tested without a DOM)
// ---------------------------------------------------------------------------------------------

export interface ParsedHash {
  /** The route after `#/`, e.g. `slerp`, `errata`, or `` for home. */
  readonly route: string;
  readonly params: URLSearchParams;
}

/** Splits `#/slerp?t=0.35` into `{ route: 'slerp', params: t=0.35 }`. */
export function parseHash(hash: string): ParsedHash {
  const text = hash.replace(/^#/, '');
  const q = text.indexOf('?');
  const path = q >= 0 ? text.slice(0, q) : text;
  const query = q >= 0 ? text.slice(q + 1) : '';
  let route = path.replace(/^\/+/, '').replace(/\/+$/, '');
  try {
    route = decodeURIComponent(route);
  } catch {
    // A malformed escape is simply an unknown route.
  }
  return { route, params: new URLSearchParams(query) };
}

/** Builds `#/route?k=v` with readable commas (`axis=0,0,1`, not `0%2C0%2C1`). */
export function buildHash(route: string, params: URLSearchParams): string {
  const query = params.toString().replace(/%2C/gi, ',');
  return `#/${route}${query ? `?${query}` : ''}`;
}

/** Reads a schema from params: valid values, defaults for the rest, and what was ignored. */
export function readParams<S extends Schema>(
  schema: S,
  params: URLSearchParams,
): { values: Values<S>; invalid: InvalidParam[] } {
  const values: Record<string, unknown> = {};
  const invalid: InvalidParam[] = [];
  for (const [key, spec] of Object.entries(schema)) {
    const given = params.getAll(key);
    values[key] = spec.default;
    // A link edited by hand can give a setting twice: the first value that reads counts, and
    // every other one is named (a bad one with what was expected).
    let used: string | undefined;
    for (const raw of given) {
      if (raw === used) continue;
      if (used !== undefined) {
        invalid.push({ key, raw, expects: spec.expects, instead: used });
        continue;
      }
      let value: unknown;
      try {
        value = spec.parse(raw);
      } catch {
        value = undefined;
      }
      if (value === undefined) {
        invalid.push({ key, raw, expects: spec.expects });
      } else {
        values[key] = value;
        used = raw;
      }
    }
  }
  return { values: values as Values<S>, invalid };
}

/** The values a link with none of the schema's params gives: every default. */
export function defaultsOf<S extends Schema>(schema: S): Values<S> {
  return readParams(schema, new URLSearchParams()).values;
}

function same(a: unknown, b: unknown, format: (v: unknown) => string): boolean {
  return Object.is(a, b) || format(a) === format(b);
}

/** Writes a schema's values into params, omitting defaults; other keys are left alone. */
export function writeParams<S extends Schema>(
  schema: S,
  values: Values<S>,
  params: URLSearchParams,
): void {
  for (const [key, spec] of Object.entries(schema)) {
    const value = (values as Record<string, unknown>)[key];
    const format = (v: unknown): string => spec.format(v);
    if (value === undefined || same(value, spec.default, format)) params.delete(key);
    else params.set(key, spec.format(value));
  }
}

// ---------------------------------------------------------------------------------------------
// The browser implementation the shell hands to a lesson
// ---------------------------------------------------------------------------------------------

export interface BrowserUrlState extends UrlState {
  /** Keys the lesson's schemas have read so far (the shell reports the others as unknown). */
  readonly knownKeys: ReadonlySet<string>;
  /** Writes any pending change now. */
  flush(): void;
  /** Stops writing (the lesson is being unmounted). */
  dispose(): void;
}

/** How long the controls must rest before the URL is written, ms. */
export const URL_REST_MS = 250;

/**
 * The UrlState for lesson `route`. The URL is written once the controls rest, not on every step of
 * a drag: each history.replaceState costs the page a same-document navigation (Chromium even
 * fetches the favicon again), and browsers throttle it when a slider fires it on every input.
 * A pending write goes out at once on `pagehide` or when `href()` is asked for, and never
 * touches the URL once the route has changed.
 */
export function createUrlState(
  route: string,
  onInvalid: (params: InvalidParam[]) => void,
  /** After each write to the address bar (an embed's "Open full lesson" link follows it). */
  onWrite?: () => void,
): BrowserUrlState {
  const knownKeys = new Set<string>();
  const schemas = new WeakSet<Schema>();
  // The latest values of each schema, turned into params only when they are needed: a drag calls
  // write on every step, and formatting every value each time was a tenth of a millisecond a step.
  const queued = new Map<Schema, Values<Schema>>();
  let pending: URLSearchParams | null = null;
  let cancelTimer: (() => void) | null = null;
  let last = 0;
  let disposed = false;

  const current = (): URLSearchParams => {
    const parsed = parseHash(location.hash);
    return parsed.route === route ? parsed.params : new URLSearchParams();
  };
  const know = (schema: Schema): void => {
    if (schemas.has(schema)) return;
    schemas.add(schema);
    for (const key of Object.keys(schema)) knownKeys.add(key);
  };
  /** The params as written so far, the queued values included. */
  const params = (): URLSearchParams | null => {
    if (queued.size === 0) return pending;
    const next = pending ?? current();
    queued.forEach((values, schema) => writeParams(schema, values, next));
    queued.clear();
    pending = next;
    return next;
  };

  function flush(): void {
    cancelTimer?.();
    cancelTimer = null;
    const next = params();
    if (!next || disposed) return;
    pending = null;
    if (parseHash(location.hash).route !== route) return;
    const hash = buildHash(route, next);
    if (hash !== location.hash) {
      history.replaceState(history.state, '', `${location.pathname}${location.search}${hash}`);
      onWrite?.();
    }
  }
  // A reload or a closed tab right after a drag keeps the last values.
  addEventListener('pagehide', flush);

  return {
    knownKeys,
    read(schema) {
      know(schema);
      const { values, invalid } = readParams(schema, params() ?? current());
      if (invalid.length > 0) onInvalid(invalid);
      return values;
    },
    write(schema, values) {
      if (disposed) return;
      know(schema);
      // Copied: the values are formatted later. Queued again, it is the latest write that wins
      // where two schemas share a key.
      queued.delete(schema);
      queued.set(schema, { ...values });
      last = performance.now();
      // One timer for a whole drag, not one set and cleared on every step.
      cancelTimer ??= atDeadline(() => last + URL_REST_MS, flush);
    },
    href() {
      flush();
      return location.href;
    },
    flush,
    dispose() {
      cancelTimer?.();
      cancelTimer = null;
      pending = null;
      queued.clear();
      disposed = true;
      removeEventListener('pagehide', flush);
    },
  };
}
