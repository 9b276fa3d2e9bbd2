/**
 * CONTRACT: a lesson's state mirrored in the URL hash, `#/<id>?t=0.35&axis=0,0,1`.
 * A lesson declares a schema of params; malformed or out-of-range ones are ignored (the default is
 * used) and the shell shows a visible notice naming them, while the rest still load.
 */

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
export type Values<S extends Schema> = { [K in keyof S]: S[K] extends ParamSpec<infer T> ? T : never };

export interface UrlState {
  /** Reads the schema's params from the hash. Invalid ones take their default and raise a notice. */
  read<S extends Schema>(schema: S): Values<S>;
  /** Mirrors values into the hash with history.replaceState; values equal to the default are omitted. */
  write<S extends Schema>(schema: S, values: Values<S>): void;
  /** The absolute URL of the current view, state included (for "copy link" and the Embed snippet). */
  href(): string;
}
