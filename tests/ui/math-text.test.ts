import { describe, expect, it } from 'vitest';
import { renderTex } from '../../src/ui/katex';
import {
  bindPunctuation,
  InlineTex,
  leadingClosers,
  PUNCT_CLASS,
  punctuatedTex,
  splitMathText,
} from '../../src/ui/math-text';

const math = (tex: string, lead = '', trail = '') => ({ kind: 'math', tex, lead, trail }) as const;
const text = (t: string) => ({ kind: 'text', text: t }) as const;

describe('splitting prose into text and maths', () => {
  it('keeps the text between formulas and binds the full stop after one to it', () => {
    expect(splitMathText('such as $\\mathbf{q}$ and $\\mathbf{q}^*$. Try the preset')).toEqual([
      text('such as '),
      math('\\mathbf{q}'),
      text(' and '),
      math('\\mathbf{q}^*', '', '.'),
      text(' Try the preset'),
    ]);
  });

  it('binds opening brackets and quotes before a formula, and closing ones after it', () => {
    expect(splitMathText('the case (“$R\\mathbf{u}$”), then')).toEqual([
      text('the case '),
      math('R\\mathbf{u}', '(“', '”),'),
      text(' then'),
    ]);
  });

  it('leaves punctuation alone when a space separates it from the formula', () => {
    expect(splitMathText('( $x$ ) and $y$ .')).toEqual([
      text('( '),
      math('x'),
      text(' ) and '),
      math('y'),
      text(' .'),
    ]);
  });

  it('does not bind a dash, which may start a line', () => {
    expect(splitMathText('$a$–$b$')).toEqual([math('a'), text('–'), math('b')]);
  });

  it('keeps an unmatched dollar sign as text', () => {
    expect(splitMathText('$x$ costs $5')).toEqual([math('x'), text(' costs $5')]);
  });

  it('returns plain text unchanged, and nothing for an empty string', () => {
    expect(splitMathText('no maths here.')).toEqual([text('no maths here.')]);
    expect(splitMathText('')).toEqual([]);
  });
});

describe('binding punctuation among a paragraph’s children', () => {
  it('moves the marks touching a formula from the strings around it into it', () => {
    const node = { element: 'em' };
    expect(
      bindPunctuation([
        'where ',
        new InlineTex('\\Omega'),
        ', with (',
        new InlineTex('x'),
        ').',
        node,
      ]),
    ).toEqual(['where ', math('\\Omega', '', ','), ' with ', math('x', '(', ').'), node]);
  });

  it('drops a string that was only punctuation, and leaves other children alone', () => {
    const node = { element: 'span' };
    expect(bindPunctuation([new InlineTex('a'), ',', node, '.'])).toEqual([
      math('a', '', ','),
      node,
      '.',
    ]);
  });

  it('binds a mark between two formulas to the first of them only', () => {
    expect(bindPunctuation([new InlineTex('a'), ',', new InlineTex('b')])).toEqual([
      math('a', '', ','),
      math('b'),
    ]);
  });
});

describe('a formula with its punctuation', () => {
  it('is the bare TeX when nothing is bound, so the formula renders as before', () => {
    expect(punctuatedTex(math('x + y'))).toBe('x + y');
  });

  it('puts bound marks at either end as opening and closing text, outside any group', () => {
    expect(punctuatedTex(math('x + y', '(', ').'))).toBe(
      `\\mathopen{\\htmlClass{${PUNCT_CLASS}}{\\text{(}}}x + y\\mathclose{\\htmlClass{${PUNCT_CLASS}}{\\text{).}}}`,
    );
  });

  it('keeps a sign after a bound bracket unary: one block, no binary minus to break after', () => {
    const html = renderTex(punctuatedTex(math('-1', '(', ').')), { inline: true });
    expect(html.split('class="katex-base"')).toHaveLength(2);
    expect(html).not.toContain('mbin');
  });

  it('leaves the marks off TeX with an infix command or a comment, which would take them in', () => {
    expect(punctuatedTex(math('a \\over b', '', '.'))).toBe('a \\over b');
    expect(punctuatedTex(math('x % note', '', ','))).toBe('x % note');
    expect(punctuatedTex(math('50\\% + x', '', ','))).toContain(PUNCT_CLASS);
    expect(punctuatedTex(math('\\overline{x}', '', ','))).toContain(PUNCT_CLASS);
  });

  it('splits the closing marks off the start of a text', () => {
    expect(leadingClosers(', not of the keys')).toEqual([',', ' not of the keys']);
    expect(leadingClosers('no marks')).toEqual(['', 'no marks']);
  });

  it('renders without error, with the mark inside the last block KaTeX draws', () => {
    const html = renderTex(punctuatedTex(math('z = |z|(\\cos\\theta + i\\sin\\theta)', '', ',')), {
      inline: true,
    });
    expect(html).not.toContain('katex-error');
    // Blocks are where KaTeX lets a line break: after the = and the +, and never before the comma.
    const blocks = html.split('class="katex-base"').slice(1);
    expect(blocks).toHaveLength(3);
    expect(blocks.at(-1)).toContain(`class="enclosing ${PUNCT_CLASS}"`);
    expect(blocks.slice(0, -1).join('')).not.toContain(PUNCT_CLASS);
  });

  it('keeps the mark in the MathML, which is what screen readers read', () => {
    const html = renderTex(punctuatedTex(math('\\mathbf{q}^*', '', '.')), { inline: true });
    const mathml = html.slice(html.indexOf('<math'), html.indexOf('</math>'));
    expect(mathml).toContain('<mtext>.</mtext>');
  });

  it('is the only HTML class KaTeX is trusted with', () => {
    const html = renderTex('\\htmlClass{evil}{x}', { inline: true });
    // KaTeX shows an untrusted command as its source, in the error colour.
    expect(html).toContain('#D55E00');
    expect(html).not.toContain('class="enclosing evil"');
  });
});
