import { readdirSync, readFileSync, statSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';

/** Every file under `dir` whose name ends with one of `exts`. */
function files(dir: string, exts: readonly string[]): string[] {
  return readdirSync(dir).flatMap((name) => {
    const path = join(dir, name);
    if (statSync(path).isDirectory()) return files(path, exts);
    return exts.some((e) => name.endsWith(e)) ? [path] : [];
  });
}

describe('the source text', () => {
  it('holds no control characters: a TeX string written through an escaping step keeps \\t, \\b and \\\\', () => {
    // A tab where "\times" was meant, a backspace for "\begin": KaTeX parses both without a
    // word (the panel then shows "imes" and no line breaks), so only this check catches them.
    const bad = files('src', ['.ts', '.md', '.css'])
      .concat(files('build', ['.ts']))
      .flatMap((path) =>
        readFileSync(path, 'utf8')
          .split('\n')
          .flatMap((line, i) =>
            [...line].some((c) => {
              const code = c.charCodeAt(0);
              return (code < 0x20 && code !== 0x0d) || code === 0x7f;
            })
              ? [`${path}:${i + 1}`]
              : [],
          ),
      );
    expect(bad).toEqual([]);
  });
});
