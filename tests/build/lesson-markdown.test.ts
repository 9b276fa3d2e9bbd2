import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import {
  compileLessonMarkdown,
  LessonMarkdownError,
  type CompileParts,
} from '../../build/lesson-markdown';
import type { EquationView } from '../../src/equations';

const view = (id: string, symbolic: string): EquationView => ({
  id,
  label: `Eq ${id}`,
  title: `Title of ${id}`,
  symbolic,
  substituted: symbolic,
  check: { status: 'holds', residual: 0, tolerance: 1e-9 },
});

const parts: CompileParts = {
  defaults: { n: 2 },
  panels: {
    case2: () => [view('eq2', 'u \\times q'), view('eq3', '\\cos 2\\theta')],
  },
  live: { norm: (s) => `|q| = ${(s as { n: number }).n}` },
  controls: ['theta'],
  figures: ['q8'],
};

const compile = (source: string) =>
  compileLessonMarkdown(source, { file: 'src/lessons/demo/lesson.md', parts });

/** The error a compile throws, for asserting on its parts. */
async function failure(source: string): Promise<LessonMarkdownError> {
  const error = await compile(source).then(
    () => null,
    (e: unknown) => e,
  );
  expect(error).toBeInstanceOf(LessonMarkdownError);
  return error as LessonMarkdownError;
}

describe('lesson Markdown', () => {
  it('renders inline and display TeX at build time, with MathML for screen readers', async () => {
    const { html } = await compile(
      'A quaternion $a + b\\mathbf{i}$ and\n\n$$\n\\mathbf{i}^2 = -1\n$$\n',
    );
    expect(html).toContain('class="katex"');
    expect(html).toContain('class="katex-display"');
    expect(html).toContain('<math');
    expect(html).not.toContain('$');
  });

  it('takes TeX as written: backslashes need no escaping', async () => {
    const { html } = await compile('Here $\\frac{\\pi}{2}$ is a right angle.');
    expect(html).toContain('mfrac');
  });

  it('draws the punctuation after a formula inside it, so no line starts with it', async () => {
    const { html } = await compile('The conjugate is $q^*$. Then (see $r$), next.');
    expect(html).toContain('math-punct');
    expect(html).not.toMatch(/<\/span>\. Then/);
  });

  it('turns ::panels into a placeholder showing each panel’s symbolic form', async () => {
    const out = await compile('::panels{build=case2}');
    expect(out.panels).toEqual(['case2']);
    expect(out.html).toContain('data-panels="case2"');
    expect(out.html.match(/data-preview=/g)).toHaveLength(2);
    expect(out.html).toContain('Title of eq2');
    expect(out.html).toContain('Working out the numbers');
  });

  it('turns ::controls and ::figure into boxes, with a block figure’s text as its caption', async () => {
    const out = await compile(
      '::controls{id=theta}\n\n:::figure{id=q8}\nFigure 1: *the* cycles.\n:::\n',
    );
    expect(out.controls).toEqual(['theta']);
    expect(out.figures).toEqual(['q8']);
    expect(out.html).toContain('<div class="inline-controls-slot" data-controls="theta"></div>');
    expect(out.html).toMatch(
      /<figure class="lesson-fig" data-figure="q8"><figcaption>Figure 1: <em>the<\/em> cycles.<\/figcaption><\/figure>/,
    );
  });

  it('fills :live[id] with its value for the default state', async () => {
    const out = await compile('So :live[norm] here.');
    expect(out.live).toEqual(['norm']);
    expect(out.html).toContain('<span class="live" data-live="norm">|q| = 2</span>');
  });

  it('marks a live value that is a whole paragraph as a block of prose', async () => {
    const out = await compile('Before.\n\n:live[norm]\n');
    expect(out.html).toContain('<p><span class="live live-block" data-live="norm">');
  });

  it('boxes a :::correction of the paper, and refuses an erratum id that ERRATA.md lacks', async () => {
    const { html } = await compile(
      ':::correction{erratum=E14}\n**Correction (E14).** It cannot.\n:::',
    );
    expect(html).toMatch(
      /<aside class="lesson-correction" data-erratum="E14"><p><strong>Correction \(E14\)\.<\/strong> It cannot\.<\/p>\s*<\/aside>/,
    );
    expect((await failure(':::correction{erratum=E99}\nNo.\n:::')).message).toMatch(
      /names no entry of ERRATA.md/,
    );
  });

  it('cuts the text into a section per ## heading, with the heading’s {#id}', async () => {
    const { html } = await compile('## One {#first}\n\nA.\n\n### Sub\n\nB.\n\n## Two\n\nC.');
    expect(html.match(/<section class="lesson-part">/g)).toHaveLength(2);
    expect(html).toContain('<h2 id="first">One</h2>');
    expect(html).toMatch(/<h3>Sub<\/h3>\s*<p>B.<\/p>\s*<\/section>/);
  });

  it('fails on TeX that KaTeX cannot parse, with the file, the line and KaTeX’s message', async () => {
    const error = await failure('Fine.\n\nThen $\\frac{1}{$ breaks.');
    expect(error.file).toBe('src/lessons/demo/lesson.md');
    expect(error.line).toBe(3);
    expect(error.message).toMatch(/^src\/lessons\/demo\/lesson\.md:3:\d+: KaTeX cannot render/);
    expect(error.message).toMatch(/KaTeX parse error/);
  });

  it('fails on a TeX error inside a panel’s symbolic form, at the directive’s line', async () => {
    const broken: CompileParts = { ...parts, panels: { bad: () => [view('x', '\\frac{')] } };
    const error: unknown = await compileLessonMarkdown('Text.\n\n::panels{build=bad}', {
      file: 'f.md',
      parts: broken,
    }).catch((e: unknown) => e);
    expect(error).toBeInstanceOf(LessonMarkdownError);
    expect((error as LessonMarkdownError).line).toBe(3);
  });

  it('fails on a panel group, control, figure or live value that parts.ts does not declare', async () => {
    const panel = await failure('A.\n\n::panels{build=case9}');
    expect(panel.line).toBe(3);
    expect(panel.message).toMatch(/names no panels of this lesson: use one of case2/);
    expect((await failure('::controls{id=phi}')).message).toMatch(/use one of theta/);
    expect((await failure('::figure{id=nope}')).message).toMatch(/use one of q8/);
    expect((await failure('B.\n\nso :live[nrm].')).message).toMatch(/:3:\d+: .*use one of norm/);
    expect((await failure('::panels')).message).toMatch(/needs build=/);
  });

  it('fails on a directive the format does not know, and says how to write a plain colon', async () => {
    const error = await failure('A note:here.');
    expect(error.message).toMatch(/unknown directive :here: this format knows ::panels/);
    expect(error.message).toMatch(/\\:/);
  });

  it('fails on a $ left unbalanced, at its line and column, and accepts an escaped \\$', async () => {
    const error = await failure('One.\n\nIt costs $5 and more.');
    expect([error.line, error.column]).toEqual([3, 10]);
    expect(error.message).toMatch(/unbalanced/);
    const { html } = await compile('It costs \\$5.');
    expect(html).toContain('It costs $5.');
  });
});

describe('every lesson’s lesson.md', () => {
  const lessonsDir = join(__dirname, '../../src/lessons');
  const ids = readdirSync(lessonsDir, { withFileTypes: true })
    .filter((d) => d.isDirectory())
    .map((d) => d.name);

  it.each(ids)(
    '%s builds, and places every part its parts.ts declares',
    async (id) => {
      const { parts: lessonParts } = (await import(`../../src/lessons/${id}/parts.ts`)) as {
        parts: CompileParts;
      };
      const source = readFileSync(join(lessonsDir, id, 'lesson.md'), 'utf8');
      const out = await compileLessonMarkdown(source, {
        file: `src/lessons/${id}/lesson.md`,
        parts: lessonParts,
      });
      expect(new Set(out.panels)).toEqual(new Set(Object.keys(lessonParts.panels)));
      expect(new Set(out.live)).toEqual(new Set(Object.keys(lessonParts.live)));
      expect(new Set(out.controls)).toEqual(new Set(lessonParts.controls));
      expect(new Set(out.figures)).toEqual(new Set(lessonParts.figures));
      expect(out.html.length).toBeGreaterThan(200);
      // A build step: algebra renders 72 formulas, which takes seconds on a busy 2-core machine.
    },
    30_000,
  );
});
