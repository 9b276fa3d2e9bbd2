/**
 * The errata data against ERRATA.md (copied to tests/fixtures/ from shared/paper/ERRATA.md): every
 * entry is there, in the paper's order, and every deep link opens a case where the printed form
 * visibly fails.
 */
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import {
  ERRATA,
  ERRATA_COUNTS,
  axisAngleQuat,
  axisMatrix,
  deepLink,
  def201,
  eq3,
  lockedR,
  properEulerR,
  table1,
  taitBryanR,
  thm211,
  thm212,
  type EquationView,
  type Imaginary,
} from '../../src/equations';
import { quat, vec3 } from '../../src/math';
import { case2View, case3View } from '../../src/lessons/rotation-proof/equations';
import { fromParams, schema as proofSchema } from '../../src/lessons/rotation-proof/state';
import { negativeView } from '../../src/lessons/euler-matrices/equations';
import {
  rotationOf,
  schema as eulerSchema,
  type EulerState,
} from '../../src/lessons/euler-matrices/state';
import { assertTex } from '../../src/ui/katex';
import { readParams } from '../../src/ui/url-state';

const errataMd = readFileSync(new URL('../fixtures/ERRATA.md', import.meta.url), 'utf8');
const section = (title: string) => {
  const start = errataMd.indexOf(`## ${title}`);
  const end = errataMd.indexOf('\n## ', start + 3);
  return errataMd.slice(start, end < 0 ? undefined : end);
};

const nums = (s: string) => s.split(',').map(Number);
const deg = (s: string | undefined) => (Number(s) * Math.PI) / 180;
const q4 = (s: string) => {
  const [w = 0, x = 0, y = 0, z = 0] = nums(s);
  return quat(w, x, y, z);
};
const v3 = (s: string) => {
  const [x = 0, y = 0, z = 0] = nums(s);
  return vec3(x, y, z);
};

/** Builds the linked panel from the link's params, as each lesson would (params per LESSON_PARAMS). */
function linkedView(equation: string, p: Readonly<Record<string, string>>): EquationView {
  switch (equation) {
    case 'def201':
      return def201(q4(p.q ?? '1,0,0,0'));
    case 'table1': {
      const cell = p.cell ?? 'ki';
      return table1({ row: cell[0] as Imaginary, col: cell[1] as Imaginary });
    }
    case 'thm212':
      return thm212();
    case 'thm211':
      return thm211(q4(p.q ?? '1,0,0,0'), q4(p.r ?? '1,0,0,0'), q4(p.s ?? '1,0,0,0'));
    case 'eq3':
      return eq3(v3(p.q ?? '1,0,0'), v3(p.r ?? '0,1,0'));
    case 's31-rz':
      return axisMatrix('z', deg(p.theta));
    case 's31-axis-angle':
      return axisAngleQuat(v3(p.axis ?? '0,0,1'), deg(p.alpha));
    case 's32-r':
      return properEulerR(deg(p.phi), deg(p.theta2), deg(p.psi));
    case 's41-r':
      return taitBryanR(deg(p.alpha), deg(p.beta), deg(p.gamma));
    case 's41-lock':
      return lockedR(deg(p.alpha), deg(p.gamma));
    case 'case2':
    case 'case3': {
      const proof = fromParams(readParams(proofSchema, new URLSearchParams(p)).values);
      return equation === 'case2' ? case2View(proof) : case3View(proof);
    }
    case 's33-neg': {
      const euler = readParams(eulerSchema, new URLSearchParams(p)).values as EulerState;
      return negativeView(rotationOf(euler));
    }
    default:
      throw new Error(`no builder mapped for ${equation}`);
  }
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
      const view = linkedView(e.link.equation!, e.link.params);
      expect(view.erratum?.id, e.id).toBe(e.id);
      expect(view.check.status, e.id).toBe('holds');
      expect(view.erratum?.printed.check.status, e.id).toBe('fails');
      expect(view.erratum!.printed.check.residual, e.id).toBeGreaterThan(0.05);
    }
  });
});
