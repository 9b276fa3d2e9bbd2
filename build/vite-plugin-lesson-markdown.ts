/**
 * The Vite plugin for lesson Markdown: `import text from './lesson.md'` gives the reading
 * column's pre-rendered HTML and its placeholders (see ./lesson-markdown). The lesson's
 * `parts.ts` beside it is run with tsx to check each directive's id and to pre-render the panels'
 * symbolic forms and the live values. The module imports KaTeX's CSS (and its fonts) and the
 * panels' CSS, not KaTeX's JS: the text can be drawn before the lesson's code arrives.
 */
import { readdirSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { pathToFileURL } from 'node:url';
import { tsImport } from 'tsx/esm/api';
import type { Plugin } from 'vite';
import type { CompileParts, compileLessonMarkdown } from './lesson-markdown';

const LESSON_MD = /\/src\/lessons\/[^/]+\/lesson\.md$/;

/** Loads a lesson's `parts.ts` afresh (tsx gives every call its own module namespace). */
export async function loadParts(lessonDir: string): Promise<CompileParts> {
  const file = join(lessonDir, 'parts.ts');
  const module = (await tsImport(pathToFileURL(file).href, import.meta.url)) as {
    parts?: CompileParts;
  };
  if (!module.parts)
    throw new Error(`${file} must export \`parts\`, the ids its lesson.md may name`);
  return module.parts;
}

/**
 * The compiler, loaded with tsx like the parts: the config then imports this file alone, and the
 * modules it shares with the page (src/ui/math-text.ts, …) keep their extensionless imports.
 */
async function loadCompiler(): Promise<typeof compileLessonMarkdown> {
  const url = new URL('./lesson-markdown.ts', import.meta.url).href;
  const module = (await tsImport(url, import.meta.url)) as {
    compileLessonMarkdown: typeof compileLessonMarkdown;
  };
  return module.compileLessonMarkdown;
}

export function lessonMarkdown(): Plugin {
  let root = process.cwd();
  return {
    name: 'quaternion-lab:lesson-markdown',
    enforce: 'pre',
    configResolved(config) {
      root = config.root;
    },
    async transform(source, id) {
      const path = id.split('?')[0]!;
      if (!LESSON_MD.test(path)) return null;
      const dir = dirname(path);
      // The parts and what they import (any module of the lesson's folder) decide what the text
      // pre-renders: watch them too.
      for (const name of readdirSync(dir))
        if (name.endsWith('.ts')) this.addWatchFile(join(dir, name));
      const parts = await loadParts(dir);
      const compile = await loadCompiler();
      const compiled = await compile(source, {
        file: relative(root, path),
        parts,
      });
      return {
        code: [
          `import 'katex/dist/katex.min.css';`,
          `import '/src/ui/equation-panel.css';`,
          `export default ${JSON.stringify(compiled)};`,
        ].join('\n'),
        map: null,
      };
    },
  };
}
