import { describe, expect, it } from 'vitest';
import { multiply, quat } from '../../../src/math';
import { prepareTex } from '../../../src/ui/panel-model';
import { readParams } from '../../../src/ui/url-state';
import {
  CELLS,
  DEFAULT_STATE,
  PRESETS,
  Q8,
  commutator,
  commutingPairsInQ8,
  parallelVectorParts,
  schema,
  type AlgebraState,
} from '../../../src/lessons/algebra/state';
import {
  additionView,
  commuteView,
  conjugateView,
  panels,
  propertiesView,
  tableView,
} from '../../../src/lessons/algebra/equations';
import { productName, unitName } from '../../../src/lessons/algebra/table';
import { FIT, arrowScale } from '../../../src/lessons/algebra/scene';

const withQ = (q: AlgebraState['q'], over: Partial<AlgebraState> = {}): AlgebraState => ({
  ...DEFAULT_STATE,
  q,
  ...over,
});

describe('algebra state', () => {
  it('reads the errata page deep links for E1, E2, E3 and E4', () => {
    expect(readParams(schema, new URLSearchParams('q=1,2,3,4')).values.q).toEqual(quat(1, 2, 3, 4));
    expect(readParams(schema, new URLSearchParams('cell=ki')).values.cell).toBe('ki');
    const e3 = readParams(schema, new URLSearchParams('q=0,0,0,0&r=1,2,0,0&s=0,0,3,1'));
    expect(e3.invalid).toEqual([]);
    expect(e3.values.q).toEqual(quat(0, 0, 0, 0));
    const e4 = readParams(schema, new URLSearchParams('q=0,1,0,0&r=1,0,0,0'));
    expect(commutator(e4.values.q, e4.values.r).commute).toBe(true);
  });

  it('ignores a malformed quaternion or cell in the URL and keeps the default', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('q=1,2,x,4&cell=kl'));
    expect(values.q).toEqual(DEFAULT_STATE.q);
    expect(values.cell).toBe('ki');
    expect(invalid.map((p) => p.key).sort()).toEqual(['cell', 'q']);
  });

  it('finds that exactly 40 of the 64 ordered pairs of Q8 commute (E4)', () => {
    expect(Q8).toHaveLength(8);
    expect(commutingPairsInQ8()).toBe(40);
  });

  it('says a pair commutes exactly when its vector parts are parallel', () => {
    for (let n = 0; n < 200; n++) {
      const c = () => Math.round(Math.random() * 8 - 4);
      const q = quat(c(), c(), c(), c());
      const r = n % 3 === 0 ? quat(c(), 2 * q.x, 2 * q.y, 2 * q.z) : quat(c(), c(), c(), c());
      expect(commutator(q, r).commute).toBe(parallelVectorParts(q, r));
    }
  });

  it('has presets for a commuting pair and for q = 0', () => {
    const commute = PRESETS.find((p) => p.id === 'commute')!.apply(DEFAULT_STATE);
    expect(commutator(commute.q, commute.r).commute).toBe(true);
    expect(commutator(DEFAULT_STATE.q, DEFAULT_STATE.r).commute).toBe(false);
    const zero = PRESETS.find((p) => p.id === 'zero')!.apply(DEFAULT_STATE);
    expect(zero.q).toEqual(quat(0, 0, 0, 0));
  });
});

describe('algebra panels while a slider is dragged', () => {
  it('keep every panel’s shape as any coefficient of q sweeps its slider, so each step patches numbers', () => {
    const shapes = (q: AlgebraState['q']) =>
      panels(withQ(q)).map((v) => `${v.id}: ${prepareTex(v.substituted).shape}`);
    const first = shapes(DEFAULT_STATE.q);
    for (const key of ['w', 'x', 'y', 'z'] as const) {
      for (let k = -50; k <= 50; k++) {
        const q = { ...DEFAULT_STATE.q, [key]: k / 10 };
        expect(shapes(q), `${key} = ${k / 10}`).toEqual(first);
      }
    }
  });
});

describe('algebra panels', () => {
  it('hold for the default state, the presets and random quaternions', () => {
    const states = [DEFAULT_STATE, ...PRESETS.map((p) => p.apply(DEFAULT_STATE))];
    for (let n = 0; n < 40; n++) {
      const c = () => Math.round((Math.random() * 10 - 5) * 10) / 10;
      states.push({
        ...DEFAULT_STATE,
        q: quat(c(), c(), c(), c()),
        r: quat(c(), c(), c(), c()),
        s: quat(c(), c(), c(), c()),
        cell: CELLS[n % 9]!,
      });
    }
    for (const s of states) {
      for (const view of panels(s)) {
        const ok =
          view.check.status === 'holds' ||
          (view.check.status === 'undefined' &&
            s.q.w === 0 &&
            s.q.x === 0 &&
            s.q.y === 0 &&
            s.q.z === 0);
        expect(ok, `${view.id} for ${JSON.stringify(s)}: ${view.check.status}`).toBe(true);
      }
    }
  });

  it('matches the paper’s addition example', () => {
    expect(additionView(DEFAULT_STATE).substituted).toContain(
      '-1.00 + 5.00\\mathbf{i} + 2.00\\mathbf{j} + 8.00\\mathbf{k}',
    );
  });

  it('shows qr − rq = 2 (Vq × Vr) and names whether the pair commutes', () => {
    const view = commuteView({ ...DEFAULT_STATE, q: quat(0, 1, 0, 0), r: quat(0, 0, 1, 0) });
    expect(view.check.status).toBe('holds');
    expect(view.title).toMatch(/does not commute/);
    expect(view.substituted).toContain('2.00\\mathbf{k}');
    expect(
      commuteView({ ...DEFAULT_STATE, q: quat(0, 1, 0, 0), r: quat(1, 0, 0, 0) }).title,
    ).toMatch(/commutes/);
  });

  it('shows the printed Table 1 failing by 2 on row k (E2)', () => {
    const view = tableView({ ...DEFAULT_STATE, cell: 'ki' });
    expect(view.check.status).toBe('holds');
    expect(view.erratum!.printed.check.status).toBe('fails');
    expect(view.erratum!.printed.check.residual).toBeCloseTo(2, 12);
  });

  it('shows the printed cancellation failing for q = 0 and r ≠ s, and says q = 0 has no inverse (E3)', () => {
    const s = withQ(quat(0, 0, 0, 0), { r: quat(1, 2, 0, 0), s: quat(0, 0, 3, 1) });
    const thm = propertiesView(s);
    expect(thm.erratum!.printed.check.status).toBe('fails');
    expect(thm.check.status).not.toBe('fails');
    const conj = conjugateView(s);
    expect(conj.check.status).toBe('undefined');
    expect(conj.notes?.join(' ')).toMatch(/no inverse/);
    expect(conj.substituted).not.toMatch(/NaN|Infinity/);
  });
});

describe('Table 1 grid and scene scale', () => {
  it('computes every entry of the table from the math module, with k·i = j and k·j = −i', () => {
    expect(productName('k', 'i')).toBe('j');
    expect(productName('k', 'j')).toBe('−i');
    expect(productName('i', 'j')).toBe('k');
    expect(productName('j', 'i')).toBe('−k');
    expect(productName('1', 'k')).toBe('k');
    expect(unitName(multiply(quat(0, 0, 0, 1), quat(0, 0, 0, 1)))).toBe('−1');
  });

  it('draws each quaternion divided by its absolute value, and zero not at all', () => {
    expect(arrowScale(quat(0, 3, 4, 0))).toBeCloseTo(FIT / 5, 12);
    expect(arrowScale(quat(0, 0, 0, 0))).toBe(0);
  });
});
