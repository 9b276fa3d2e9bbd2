/**
 * The errata data against ERRATA.md (copied to tests/fixtures/ from shared/paper/ERRATA.md): every
 * entry is there, in the paper's order, and every deep link opens a case where the difference
 * shows. Each link's panel is built by its lesson's own code (parts.ts) from the link's params, as
 * the lesson reads them: its label is the one the link names, the printed form fails, a broken
 * precondition fails, and the numbers an entry quotes are the ones on screen.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  ERRATA,
  ERRATA_COUNTS,
  LESSON_PARAMS,
  deepLink,
  type EquationView,
  type LessonId,
  type LessonParts,
} from '../../src/equations';
import { PANEL_LABELS, type ErratumEntry } from '../../src/equations/errata';
import { linkText } from '../../src/app/errata-page';
import { parts as algebraParts } from '../../src/lessons/algebra/parts';
import { schema as algebraSchema } from '../../src/lessons/algebra/state';
import { parts as crossParts } from '../../src/lessons/cross-product/parts';
import { schema as crossSchema } from '../../src/lessons/cross-product/state';
import { parts as proofParts } from '../../src/lessons/rotation-proof/parts';
import {
  fromLink,
  fromParams as proofFromParams,
  schema as proofSchema,
} from '../../src/lessons/rotation-proof/state';
import { parts as eulerParts } from '../../src/lessons/euler-matrices/parts';
import {
  angleNamesSchema,
  schema as eulerSchema,
  withAngleNames,
} from '../../src/lessons/euler-matrices/state';
import { parts as gimbalParts } from '../../src/lessons/gimbal/parts';
import {
  fromParams as gimbalFromParams,
  schema as gimbalSchema,
} from '../../src/lessons/gimbal/state';
import { parts as slerpParts } from '../../src/lessons/slerp/parts';
import { fromUrl, schema as slerpSchema } from '../../src/lessons/slerp/state';
import { assertTex } from '../../src/ui/katex';
import { readParams, type Schema, type Values } from '../../src/ui/url-state';

const errataMd = readFileSync(new URL('../fixtures/ERRATA.md', import.meta.url), 'utf8');
const section = (title: string) => {
  const start = errataMd.indexOf(`## ${title}`);
  const end = errataMd.indexOf('\n## ', start + 3);
  return errataMd.slice(start, end < 0 ? undefined : end);
};

/** What a link's params open in its lesson: the params it rejected, and its panels and live values. */
interface Opened {
  readonly invalid: readonly string[];
  /** Every panel the lesson's text places (parts.panels), built from the link's state. */
  readonly views: readonly EquationView[];
  readonly live: Readonly<Record<string, string>>;
}

/** A lesson as its index.ts reads a link: its schema, the state it makes of it, and its parts. */
function lesson<S extends Schema, T>(
  schema: S,
  toState: (values: Values<S>) => T,
  parts: LessonParts<T>,
): { readonly keys: readonly string[]; open(params: Readonly<Record<string, string>>): Opened } {
  return {
    keys: Object.keys(schema),
    open(params) {
      const { values, invalid } = readParams(schema, new URLSearchParams(params));
      const state = toState(values);
      const live = Object.fromEntries(
        Object.entries(parts.live).map(([id, value]) => [id, value(state)]),
      );
      return {
        invalid: invalid.map((p) => p.key),
        views: Object.values(parts.panels).flatMap((build) => build(state)),
        live,
      };
    },
  };
}

const LESSONS: Readonly<Record<LessonId, ReturnType<typeof lesson>>> = {
  algebra: lesson(algebraSchema, (v) => v, algebraParts),
  'cross-product': lesson(crossSchema, (v) => v, crossParts),
  'rotation-proof': lesson(proofSchema, (v) => fromLink(proofFromParams(v)).state, proofParts),
  // Its angles also go by the names the sequence shows (yaw, pitch, roll for ZYX).
  'euler-matrices': lesson(
    { ...eulerSchema, ...angleNamesSchema },
    (v) => withAngleNames(v, v).state,
    eulerParts,
  ),
  gimbal: lesson(gimbalSchema, gimbalFromParams, gimbalParts),
  slerp: lesson(slerpSchema, fromUrl, slerpParts),
};

const open = (e: ErratumEntry): Opened => LESSONS[e.link.lesson].open(e.link.params);

/** The panel an entry's link opens, built by its lesson's own code from the link's state. */
function linkedView(e: ErratumEntry): EquationView {
  const view = open(e).views.find((v) => v.id === e.link.equation);
  if (!view) throw new Error(`${e.id}: ${e.link.lesson} has no panel ${e.link.equation}`);
  return view;
}

/** The `##` and `###` headings of a lesson's Markdown: `{ id, title }`, id '' where it has none. */
function headings(id: LessonId): { id: string; title: string }[] {
  const md = readFileSync(new URL(`../../src/lessons/${id}/lesson.md`, import.meta.url), 'utf8');
  return [...md.matchAll(/^#{2,3} (.+?)(?: \{#([\w-]+)\})?$/gm)].map((m) => ({
    title: m[1]!,
    id: m[2] ?? '',
  }));
}

describe('the errata data', () => {
  it('has as many entries of each kind as the home page says (ERRATA_COUNTS)', () => {
    const counts = { wrong: 0, typo: 0, precondition: 0, matlab: 0 };
    for (const entry of ERRATA) counts[entry.kind] += 1;
    expect(counts).toEqual(ERRATA_COUNTS);
  });

  it('has every "Wrong" entry E1–E14 of ERRATA.md', () => {
    const table = section('Wrong (the app must correct these)');
    const ids = [...table.matchAll(/^\| (E\d+) \|/gm)].map((m) => m[1]);
    expect(ids).toHaveLength(14);
    for (const id of ids) expect(ERRATA.map((e) => e.id)).toContain(id);
  });

  it('has as many typos, preconditions and MATLAB notes as ERRATA.md has bullets', () => {
    const bullets = (title: string) => (section(title).match(/^- /gm) ?? []).length;
    const count = (kind: string) => ERRATA.filter((e) => e.kind === kind).length;
    expect(count('typo')).toBe(bullets('Typos'));
    // The Eq 2 / Eq 4 bullet is two entries, one per equation.
    expect(count('precondition')).toBe(
      bullets('Correct, but needs a precondition or is misleading') + 1,
    );
    expect(count('matlab')).toBeGreaterThanOrEqual(2);
  });

  it('lists the entries in the paper’s order', () => {
    const ids = ERRATA.map((e) => e.id);
    const wrong = ids.filter((id) => id.startsWith('E'));
    // The E numbers of ERRATA.md follow the paper except E12–E14, which sit in §3.3 and §4.2.1.
    expect(wrong).toEqual([
      'E1',
      'E2',
      'E3',
      'E4',
      'E5',
      'E6',
      'E7',
      'E8',
      'E9',
      'E13',
      'E12',
      'E10',
      'E11',
      'E14',
    ]);
    const where = (id: string) => ids.indexOf(id);
    expect(where('T1')).toBe(0); // §1.2 comes first
    expect(where('T3')).toBeGreaterThan(where('E6')); // Thm 2.2.2 after Eq 3
    expect(where('P9')).toBeGreaterThan(where('E14')); // Eq 5 after the lerp remark
  });

  it('renders every printed and correct form in KaTeX', () => {
    for (const e of ERRATA) {
      expect(() => assertTex(e.printed), e.id).not.toThrow();
      expect(() => assertTex(e.correct), e.id).not.toThrow();
      expect(e.why.length, e.id).toBeGreaterThan(20);
    }
  });

  it('links every entry to a lesson route with its state in the hash', () => {
    const lessons = [
      'algebra',
      'cross-product',
      'rotation-proof',
      'euler-matrices',
      'gimbal',
      'slerp',
    ];
    for (const e of ERRATA) {
      const href = deepLink(e.link);
      expect(href, e.id).toMatch(/^#\/[a-z-]+(\?.*)?$/);
      expect(lessons).toContain(e.link.lesson);
      if (e.link.printed) expect(href).toContain('printed=1');
    }
    expect(deepLink(ERRATA.find((e) => e.id === 'E6')!.link)).toBe(
      '#/cross-product?q=1,0,0&r=0,1,0&eq=eq3&printed=1',
    );
  });

  it('opens each "as printed" link on numbers where the printed form fails and the correct one holds', () => {
    const printedLinks = ERRATA.filter((e) => e.link.printed);
    expect(printedLinks.map((e) => e.id)).toEqual([
      'E1',
      'E2',
      'E3',
      'E5',
      'E6',
      'T3',
      'T4',
      'E7',
      'E8',
      'E9',
      'E12',
      'E10',
      'E11',
    ]);
    for (const e of printedLinks) {
      const view = linkedView(e);
      expect(view.erratum?.id, e.id).toBe(e.id);
      expect(view.check.status, e.id).toBe('holds');
      expect(view.erratum?.printed.check.status, e.id).toBe('fails');
      expect(view.erratum!.printed.check.residual, e.id).toBeGreaterThan(0.05);
    }
  });

  it('opens every link on params its lesson reads, each valid, from the shared vocabulary', () => {
    for (const e of ERRATA) {
      const keys = Object.keys(e.link.params);
      for (const key of keys) {
        expect(LESSONS[e.link.lesson].keys, `${e.id}: ${key}`).toContain(key);
        expect(Object.keys(LESSON_PARAMS[e.link.lesson]), `${e.id}: ${key}`).toContain(key);
      }
      expect(open(e).invalid, e.id).toEqual([]);
    }
  });

  it('names every linked panel in its link by the label the panel itself shows', () => {
    const linked = ERRATA.filter((e) => e.link.equation);
    expect(linked.length).toBeGreaterThan(20);
    for (const e of linked) {
      const label: string | undefined = PANEL_LABELS[e.link.equation!];
      expect(label, `${e.id}: a label for ${e.link.equation}`).toBeTruthy();
      expect(linkedView(e).label, e.id).toBe(label);
      expect(linkText(e), e.id).toContain(`, ${label}`);
    }
    // Every label is used, and no link names both a panel and a section.
    expect(new Set(linked.map((e) => e.link.equation))).toEqual(new Set(Object.keys(PANEL_LABELS)));
    for (const e of ERRATA) expect(e.link.equation && e.link.section, e.id).toBeFalsy();
  });

  it('opens at the section to read where no panel shows an entry, by a heading its lesson has, and names it', () => {
    const sections = ERRATA.filter((e) => e.link.section);
    expect(sections.map((e) => e.id)).toEqual(['T2', 'P1', 'P6', 'M1', 'T5']);
    for (const e of sections) {
      expect(headings(e.link.lesson), e.id).toContainEqual(e.link.section);
      expect(linkText(e), e.id).toContain(`section “${e.link.section!.title}”`);
      expect(deepLink(e.link), e.id).toMatch(new RegExp(`[?&]at=${e.link.section!.id}(&|$)`));
    }
  });

  it('opens each linked panel on a check that says what the entry says: printed and broken preconditions fail, the rest hold', () => {
    const failing = ERRATA.filter((e) => e.link.fails);
    // Eq 2 and Eq 4 with scalar parts, and Thm 2.2.2 with a u that is not pure.
    expect(failing.map((e) => e.id)).toEqual(['P2', 'P3', 'P4']);
    for (const e of ERRATA.filter((x) => x.link.equation)) {
      const view = linkedView(e);
      expect(e.link.printed && e.link.fails, e.id).toBeFalsy();
      expect(view.check.status, e.id).toBe(e.link.fails ? 'fails' : 'holds');
      if (e.link.printed) expect(view.erratum?.printed.check.status, e.id).toBe('fails');
      if (e.link.fails) {
        expect(e.kind, e.id).toBe('precondition');
        expect(linkText(e), e.id).toContain('where it fails');
      }
    }
  });

  it('opens P2 and P3 on quaternions with scalar parts, and P4 on a u with one', () => {
    const params = (id: string) => ERRATA.find((e) => e.id === id)!.link.params;
    for (const id of ['P2', 'P3']) {
      expect(Number(params(id).a1), id).not.toBe(0);
      expect(Number(params(id).a2), id).not.toBe(0);
    }
    expect(params('P4')).toMatchObject({ nonpure: '1' });
    expect(Number(params('P4').s)).not.toBe(0);
  });

  it('quotes the live numbers its linked view shows (P6: 274° against 143° for the default keys)', () => {
    const quoting = ERRATA.filter((e) => e.link.live);
    expect(quoting.map((e) => e.id)).toEqual(['P6']);
    for (const e of quoting) {
      const shown = open(e).live;
      for (const [id, text] of Object.entries(e.link.live!)) {
        expect(shown[id], `${e.id}: :live[${id}]`).toBe(text);
        expect(e.why, e.id).toContain(text);
      }
    }
    expect(ERRATA.find((e) => e.id === 'P6')!.why).not.toMatch(/239|147/);
  });

  it('opens T5 on the MATLAB listing at 2 iterations, and M2 on quat2eul’s answer in ZYX', () => {
    const t5 = ERRATA.find((e) => e.id === 'T5')!.link;
    expect(readParams(slerpSchema, new URLSearchParams(t5.params)).values.n).toBe(2);
    const m2 = ERRATA.find((e) => e.id === 'M2')!;
    const view = linkedView(m2);
    // q = [1 0 1 0] normalised, and the angles (0, π/2, 0) back: the lock, said so.
    expect(view.substituted).toContain('0.707');
    expect(view.notes?.[0]).toMatch(/^Locked/);
  });
});
