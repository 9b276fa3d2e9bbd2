/**
 * The errata page (`#/errata`): every entry of ERRATA.md in the paper's order, each with what the
 * paper prints and the correct form (both in KaTeX), one sentence on why, and a deep link into the
 * lesson that shows it live on a case where the difference is visible.
 * `#/errata?entry=E6` scrolls to and highlights one entry (the equation panels link here).
 */
import { ERRATA, deepLink, type ErratumEntry, type ErratumKind } from '../equations';
import { PANEL_LABELS } from '../equations/errata';
import { lessons } from '../lessons/registry';
import { renderTex } from '../ui/katex';
import { bindPunctuation, InlineTex, punctuatedTex } from '../ui/math-text';
import { parseHash } from '../ui/url-state';
import { el } from './dom';
import './errata-page.css';

const KIND_LABEL: Record<ErratumKind, string> = {
  wrong: 'Wrong',
  typo: 'Typo',
  precondition: 'Needs a precondition',
  matlab: 'MATLAB example',
};

/**
 * The "see it live" link's text: the lesson, then where in it to look, by the label its panel
 * shows ({@link PANEL_LABELS}, so that no link can lack one), or by the section's heading where no
 * panel shows the entry; then what the panel shows there (the printed form, or a failing check).
 */
export function linkText(entry: ErratumEntry): string {
  const { link } = entry;
  const lesson = lessons.find((l) => l.id === link.lesson);
  const parts = [lesson ? `${lesson.title} (${lesson.section})` : link.lesson];
  if (link.equation) parts.push(PANEL_LABELS[link.equation]);
  else if (link.section) parts.push(`section “${link.section.title}”`);
  if (link.printed) parts.push('as printed');
  else if (link.fails) parts.push('where it fails');
  return `See it live: ${parts.join(', ')} →`;
}

/** Splits TeX at its top-level `\text{…}` groups: prose becomes HTML text so that it wraps. */
export function splitProse(tex: string): { prose: boolean; text: string }[] {
  const out: { prose: boolean; text: string }[] = [];
  let i = 0;
  let mathStart = 0;
  const pushMath = (end: number) => {
    // Trim, and drop a control space (`\ `) that the trim cut in half at either end.
    const t = tex
      .slice(mathStart, end)
      .trim()
      .replace(/(^|[^\\])\\$/, '$1');
    if (t && !/^(\\[ ,;:!]|\\quad|\\qquad|\s)*$/.test(t)) out.push({ prose: false, text: t });
  };
  let level = 0;
  while (i < tex.length) {
    const ch = tex[i];
    if (ch === '\\' && tex[i + 1] !== undefined && '{}'.includes(tex[i + 1] as string)) {
      i += 2;
    } else if (ch === '{' || ch === '}') {
      level += ch === '{' ? 1 : -1;
      i += 1;
    } else if (level === 0 && tex.startsWith('\\text{', i)) {
      let depth = 1;
      let j = i + 6;
      while (j < tex.length && depth > 0) {
        if (tex[j] === '{') depth += 1;
        else if (tex[j] === '}') depth -= 1;
        j += 1;
      }
      pushMath(i);
      out.push({ prose: true, text: tex.slice(i + 6, j - 1) });
      i = j;
      mathStart = j;
    } else i += 1;
  }
  pushMath(tex.length);
  return out;
}

function math(tex: string): HTMLElement {
  const box = el('div', { className: 'errata-math' });
  const parts = splitProse(tex);
  if (!parts.some((p) => p.prose)) {
    box.innerHTML = renderTex(tex);
    return box;
  }
  // Prose with inline mathematics: reads as a sentence and wraps on narrow screens. Closing marks
  // right after a formula go into it, so that no line starts with them (ui/math-text.ts).
  const line = el('p', { className: 'errata-prose' });
  const children = bindPunctuation<never>(
    parts.map((part) => (part.prose ? part.text.trim() : new InlineTex(part.text))),
  );
  children.forEach((child, n) => {
    if (typeof child === 'string') {
      const text = child.trim();
      if (text === '') return;
      if (n > 0 && !/^[,.;:)]/.test(text)) line.append(' ');
      line.append(text);
      return;
    }
    if (n > 0) line.append(' ');
    const span = el('span');
    span.innerHTML = renderTex(punctuatedTex(child), { inline: true });
    line.append(span);
  });
  box.append(line);
  return box;
}

function entryCard(entry: ErratumEntry): HTMLElement {
  const href = deepLink(entry.link);
  const card = el(
    'article',
    {
      className: `erratum erratum-${entry.kind}`,
      attrs: {
        id: `erratum-${entry.id}`,
        'aria-labelledby': `erratum-${entry.id}-title`,
        tabindex: '-1',
      },
    },
    el(
      'h2',
      { className: 'erratum-title', attrs: { id: `erratum-${entry.id}-title` } },
      el('span', { className: 'erratum-id', text: entry.id }),
      ' ',
      el('span', { text: entry.where }),
      ' ',
      el('span', { className: `erratum-kind kind-${entry.kind}`, text: KIND_LABEL[entry.kind] }),
    ),
    el(
      'div',
      { className: 'erratum-forms' },
      el(
        'div',
        { className: 'erratum-form erratum-printed' },
        el('p', {
          className: 'erratum-form-label',
          text: entry.kind === 'precondition' ? 'The paper says' : '✗ The paper prints',
        }),
        math(entry.printed),
      ),
      el(
        'div',
        { className: 'erratum-form erratum-correct' },
        el('p', {
          className: 'erratum-form-label',
          text: entry.kind === 'precondition' ? '✓ What it needs' : '✓ Correct',
        }),
        math(entry.correct),
      ),
    ),
    el('p', { className: 'erratum-why', text: entry.why }),
    el('p', { className: 'erratum-link' }, el('a', { attrs: { href }, text: linkText(entry) })),
  );
  return card;
}

export function mountErrata(host: HTMLElement): { dispose(): void } {
  const counts = ERRATA.reduce<Record<ErratumKind, number>>(
    (acc, e) => ({ ...acc, [e.kind]: acc[e.kind] + 1 }),
    { wrong: 0, typo: 0, precondition: 0, matlab: 0 },
  );
  const section = el(
    'section',
    { className: 'errata-page', attrs: { 'aria-labelledby': 'errata-title' } },
    el('h1', {
      attrs: { id: 'errata-title', tabindex: '-1' },
      text: 'Errata: what the paper gets wrong',
    }),
    el('p', {
      className: 'errata-intro',
      text: `Turner (2017) has ${counts.wrong} mistakes and ${counts.typo} typos, and ${counts.precondition} of its statements hold only under a condition it does not state; ${counts.matlab} more notes are about its MATLAB example. All ${ERRATA.length} are listed here in the paper's order, each checked numerically against an independent implementation. The lessons show the correct form, say what the paper printed, and prove the correction live; every link below opens a lesson on numbers where the difference shows.`,
    }),
  );
  const list = el('div', { className: 'errata-list' });
  for (const entry of ERRATA) list.append(entryCard(entry));
  section.append(list);
  host.append(section);

  const wanted = parseHash(location.hash).params.get('entry');
  if (wanted) {
    const target = section.querySelector<HTMLElement>(`#erratum-${CSS.escape(wanted)}`);
    if (target) {
      target.classList.add('is-target');
      requestAnimationFrame(() => {
        target.scrollIntoView({ block: 'start' });
        target.focus({ preventScroll: true });
      });
    }
  }

  return {
    dispose() {
      section.remove();
    },
  };
}
