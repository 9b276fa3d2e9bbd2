import { describe, expect, it } from 'vitest';
import { angleBetween, cross, dot3, multiply, vec3, type Quat } from '../../../src/math';
import { readParams, writeParams } from '../../../src/ui/url-state';
import {
  DEFAULT_STATE,
  PRESETS,
  degenerateNote,
  fromPolar,
  geometry,
  polarOf,
  schema,
  type CrossState,
} from '../../../src/lessons/cross-product/state';
import {
  expandedProduct,
  eq2View,
  eq3View,
  eq4View,
  generalProduct,
  geometricForms,
  panels,
} from '../../../src/lessons/cross-product/equations';
import { sceneScale } from '../../../src/lessons/cross-product/scene';
import { prepareTex } from '../../../src/ui/panel-model';

const pureState = (q: [number, number, number], r: [number, number, number]): CrossState => ({
  q: vec3(...q),
  r: vec3(...r),
  a1: 0,
  a2: 0,
  flip: false,
});

describe('cross-product state', () => {
  it('reads the errata page deep link for E6 (q = i, r = j)', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('q=1,0,0&r=0,1,0'));
    expect(invalid).toEqual([]);
    expect(values.q).toEqual({ x: 1, y: 0, z: 0 });
    expect(values.r).toEqual({ x: 0, y: 1, z: 0 });
    expect(values.a1).toBe(0);
  });

  it('reads the errata page links for Eq 2 and Eq 4 (components up to 6)', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('q=1,2,3&r=4,5,6'));
    expect(invalid).toEqual([]);
    expect(values.r).toEqual({ x: 4, y: 5, z: 6 });
  });

  it('ignores a malformed vector and keeps the default for it', () => {
    const { values, invalid } = readParams(schema, new URLSearchParams('q=1,abc,3&r=0,1,0'));
    expect(values.q).toEqual(DEFAULT_STATE.q);
    expect(values.r).toEqual({ x: 0, y: 1, z: 0 });
    expect(invalid.map((p) => p.key)).toEqual(['q']);
  });

  it('round-trips a state through the URL and omits defaults', () => {
    const state: CrossState = {
      q: vec3(1, -2.5, 0),
      r: vec3(0.1, 0, 3),
      a1: 0.5,
      a2: 0,
      flip: false,
    };
    const params = new URLSearchParams();
    writeParams(schema, state, params);
    expect(params.has('a2')).toBe(false);
    expect(readParams(schema, params).values).toEqual(state);
  });

  it('calls parallel and zero vectors degenerate with a message that has no NaN', () => {
    const parallel = pureState([1, 0.5, 0.5], [2, 1, 1]);
    expect(geometry(parallel).kind).toBe('parallel');
    expect(degenerateNote(parallel)).toMatch(/parallel.*q × r = 0/);
    const opposite = pureState([1, 2, 3], [-2, -4, -6]);
    expect(degenerateNote(opposite)).toMatch(/opposite/);
    const zero = pureState([0, 0, 0], [1, 0, 0]);
    expect(geometry(zero)).toEqual({ kind: 'zero', which: 'q' });
    for (const s of [parallel, opposite, zero]) expect(degenerateNote(s)).not.toMatch(/NaN/);
    expect(degenerateNote(DEFAULT_STATE)).toBeNull();
  });

  it('has presets whose parallel case really has a zero cross product', () => {
    const parallel = PRESETS.find((p) => p.id === 'parallel')!;
    expect(cross(parallel.state.q, parallel.state.r)).toEqual({ x: 0, y: 0, z: 0 });
    const perpendicular = PRESETS.find((p) => p.id === 'perpendicular')!;
    expect(dot3(perpendicular.state.q, perpendicular.state.r)).toBe(0);
  });
});

describe('cross-product panels', () => {
  it('prove every equation for pure quaternions, including random ones', () => {
    const states = [DEFAULT_STATE, ...PRESETS.map((p) => p.state)];
    for (let i = 0; i < 50; i++) {
      const c = () => Math.round((Math.random() * 12 - 6) * 10) / 10;
      states.push(pureState([c(), c(), c()], [c(), c(), c()]));
    }
    for (const s of states) {
      for (const view of panels(s)) {
        if (view.id === 'geometric' && geometry(s).kind === 'zero') continue;
        expect(view.check.status, `${view.id} for ${JSON.stringify(s)}`).toBe('holds');
      }
    }
  });

  it('shows the printed Eq 3 (E6) failing by 2 for q = i, r = j, where it gives −k', () => {
    const view = eq3View(pureState([1, 0, 0], [0, 1, 0]));
    expect(view.erratum?.id).toBe('E6');
    expect(view.check.status).toBe('holds');
    expect(view.erratum!.printed.check.status).toBe('fails');
    expect(view.erratum!.printed.check.residual).toBeCloseTo(2, 12);
    expect(view.erratum!.printed.substituted).toContain(
      '= 0\\mathbf{i} + 0\\mathbf{j} - 1.00\\mathbf{k}',
    );
  });

  it('lets the printed Eq 3 pass when the k component is zero (so E6 needs a case like i, j)', () => {
    const view = eq3View(pureState([0, 1, 0], [0, 0, 1]));
    expect(view.erratum!.printed.check.status).toBe('holds');
  });

  it('shows Eq 2, Eq 3 and Eq 4 failing once q and r have scalar parts, with the pure-only note', () => {
    const s: CrossState = { ...DEFAULT_STATE, a1: 1.5, a2: -0.5 };
    for (const view of [eq2View(s), eq3View(s), eq4View(s)]) {
      expect(view.check.status).toBe('fails');
      expect(view.notes?.join(' ')).toMatch(/pure quaternions only/);
    }
    // The term-by-term panel multiplies the vector parts only, so it still holds and says so.
    const expanded = expandedProduct(s);
    expect(expanded.check.status).toBe('holds');
    expect(expanded.notes?.join(' ')).toMatch(/vector parts only/);
  });

  it('says Eq 2 still holds with one scalar part, and that it fails with two, as its check shows', () => {
    const one: CrossState = { ...DEFAULT_STATE, a1: 2.2, a2: 0 };
    const eq2One = eq2View(one);
    expect(eq2One.check.status).toBe('holds');
    expect(eq2One.notes?.join(' ')).toMatch(/still holds/);
    expect(eq2One.notes?.join(' ')).not.toMatch(/fails|does not apply/);
    // Eq 3 and Eq 4 gain a₁v₂ in the vector part, so they fail with one scalar part already.
    for (const view of [eq3View(one), eq4View(one)]) {
      expect(view.check.status).toBe('fails');
      expect(view.notes?.join(' ')).toMatch(/fails: the product gains/);
    }
    const both: CrossState = { ...DEFAULT_STATE, a1: 1.5, a2: -0.5 };
    expect(eq2View(both).notes?.join(' ')).toMatch(/Eq 2, stated for pure quaternions, fails/);
  });

  it('gives parallel vectors a zero cross product and an undefined u, never NaN', () => {
    const s = pureState([1, 0.5, 0.5], [2, 1, 1]);
    for (const view of panels(s)) {
      expect(view.substituted).not.toMatch(/NaN|Infinity/);
      expect(view.check.status).toBe('holds');
    }
    expect(geometricForms(s).substituted).toContain('\\mathbf{u} \\text{ is undefined}');
  });

  it('says the angle is undefined for a zero vector instead of showing a number', () => {
    const view = geometricForms(pureState([0, 0, 0], [1, 2, 3]));
    expect(view.check.status).toBe('undefined');
    expect(view.substituted).toContain('undefined');
    expect(view.substituted).not.toMatch(/NaN/);
  });
});

describe('cross-product degenerate pairs and presets', () => {
  it('calls a same-direction pair parallel at φ = 0°, even when its cross product is rounding noise', () => {
    const s = pureState([0.1, 0.2, 0.3], [0.3, 0.6, 0.9]);
    expect(geometry(s).kind).toBe('parallel');
    expect(degenerateNote(s)).toContain('parallel (φ = 0°)');
    expect(degenerateNote(pureState([0.1, 0.2, 0.3], [-0.3, -0.6, -0.9]))).toContain(
      'opposite (φ = 180°)',
    );
  });

  it('shows the Parallel preset across the default view, not along it', () => {
    const preset = PRESETS.find((p) => p.id === 'parallel')!.state;
    expect(geometry(preset).kind).toBe('parallel');
    // The default camera looks from (3.6, 2.7, 2.3) towards (0.2, 0.2, 0.35).
    const view = vec3(3.4, 2.5, 1.95);
    const fromView = (v: typeof preset.q) =>
      (Math.acos(Math.abs(dot3(v, view)) / Math.hypot(v.x, v.y, v.z) / Math.hypot(3.4, 2.5, 1.95)) *
        180) /
      Math.PI;
    expect(fromView(preset.q)).toBeGreaterThan(45);
  });
});

describe('r by its length and its angle from q', () => {
  it('sets “length 2, 30° from q” exactly, to the link’s decimals, for any q', () => {
    for (const q of [vec3(1.4, 0.4, 0.2), vec3(0, 0, 2), vec3(0, 0, -1), vec3(-3, 1, 0)]) {
      for (const psi of [-120, 0, 45, 180]) {
        const r = fromPolar(q, { length: 2, phi: 30, psi })!;
        expect(Math.hypot(r.x, r.y, r.z)).toBeCloseTo(2, 2);
        expect((angleBetween(q, r) * 180) / Math.PI).toBeCloseTo(30, 1);
        for (const c of [r.x, r.y, r.z]) expect(Math.round(c * 1000) / 1000).toBe(c);
        const back = polarOf({ ...DEFAULT_STATE, q, r })!;
        expect(back.phi).toBeCloseTo(30, 1);
        expect(back.length).toBeCloseTo(2, 2);
        // ψ = ±180 is one turn: compare on the circle.
        expect(Math.cos(((back.psi - psi) * Math.PI) / 180)).toBeCloseTo(1, 4);
      }
    }
  });

  it('has no angle from a zero q, and a zero r has length 0 with no NaN', () => {
    expect(polarOf({ ...DEFAULT_STATE, q: vec3(0, 0, 0) })).toBeNull();
    expect(fromPolar(vec3(0, 0, 0), { length: 1, phi: 10, psi: 0 })).toBeNull();
    expect(polarOf({ ...DEFAULT_STATE, r: vec3(0, 0, 0) })).toEqual({ length: 0, phi: 0, psi: 0 });
    const along = polarOf({ ...DEFAULT_STATE, r: vec3(2.8, 0.8, 0.4) })!;
    expect(along.phi).toBeCloseTo(0, 6);
    expect(Number.isNaN(along.psi)).toBe(false);
  });
});

describe('the general product', () => {
  it('matches the Hamilton product with scalar parts, where Eq 4 fails', () => {
    for (let i = 0; i < 50; i++) {
      const c = () => Math.round((Math.random() * 12 - 6) * 10) / 10;
      const s = { ...pureState([c(), c(), c()], [c(), c(), c()]), a1: c() || 1, a2: c() || 2 };
      expect(generalProduct(s).check.status).toBe('holds');
      expect(eq4View(s).check.status).toBe('fails');
    }
    expect(generalProduct(DEFAULT_STATE).notes?.[0]).toContain('this is Eq 4');
  });

  it('fails against a product that drops the scalar parts, as Eq 4 does', () => {
    const s = { ...DEFAULT_STATE, a1: 1.5, a2: -0.5 };
    const pureOnly = (p: Quat, q: Quat) => multiply({ ...p, w: 0 }, { ...q, w: 0 });
    expect(generalProduct(s, pureOnly).check.status).toBe('fails');
    expect(generalProduct({ ...s, a1: 0, a2: 0 }, pureOnly).check.status).toBe('holds');
  });
});

describe('cross-product panels while a slider is dragged', () => {
  it('keep every panel’s shape as any component sweeps its range, through 0, so each step patches numbers', () => {
    const shapes = (s: CrossState) =>
      panels(s).map((v) => `${v.id}: ${prepareTex(v.substituted).shape}`);
    const first = shapes(DEFAULT_STATE);
    for (const which of ['q', 'r'] as const) {
      for (const axis of ['x', 'y', 'z'] as const) {
        for (let k = -60; k <= 60; k++) {
          const s = { ...DEFAULT_STATE, [which]: { ...DEFAULT_STATE[which], [axis]: k / 10 } };
          expect(shapes(s), `${which}.${axis} = ${k / 10}`).toEqual(first);
        }
      }
    }
  });
});

describe('cross-product scene scale', () => {
  it('fits the longest arrow and stays finite for zero vectors', () => {
    expect(sceneScale(pureState([0, 0, 0], [0, 0, 0]))).toBe(1);
    const s = pureState([1, 2, 3], [4, 5, 6]);
    const longest = Math.max(Math.hypot(1, 2, 3), Math.hypot(4, 5, 6), Math.hypot(-3, 6, -3));
    expect(sceneScale(s) * longest).toBeCloseTo(1.45, 12);
  });
});
