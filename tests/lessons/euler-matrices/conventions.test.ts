/**
 * #/euler-matrices' conventions: the turns one at a time, intrinsic against extrinsic, active
 * against passive, the swapped order, and a typed matrix or quaternion.
 */
import { describe, expect, it } from 'vitest';
import {
  angleBetweenRotations,
  conjugate,
  fromAxisAngle,
  fromEuler,
  identity,
  multiply,
  toMatrix,
  transpose,
} from '../../../src/math';
import { switchSequence } from '../../../src/lessons/euler-matrices/controls';
import {
  conventionView,
  modelMatrix,
  orderView,
  turnByTurn,
} from '../../../src/lessons/euler-matrices/equations';
import { figureOf } from '../../../src/lessons/euler-matrices/figure';
import {
  ORDERS,
  SEQUENCES,
  angleAxes,
  partialRotation,
  rotationOf,
  schema,
  swappedRotation,
  type EulerState,
} from '../../../src/lessons/euler-matrices/state';
import { anglesFromRotation, parseRotation } from '../../../src/lessons/euler-matrices/typed';
import { readParams } from '../../../src/ui/url-state';
import '../../helpers/quat-matchers';

const DEG = Math.PI / 180;
const base: EulerState = readParams(schema, new URLSearchParams()).values;
const at = (patch: Partial<EulerState>): EulerState => ({ ...base, ...patch });
const rad = (s: EulerState): [number, number, number] => [s.phi * DEG, s.theta2 * DEG, s.psi * DEG];

describe('the turns one at a time', () => {
  it('makes none at step 0, the first two at step 2 and the whole rotation at step 3', () => {
    for (const seq of SEQUENCES) {
      const s = at({ seq, phi: 30, theta2: 50, psi: 70 });
      expect(partialRotation(s, 0)).toBeRotation(identity);
      expect(partialRotation(s, 2)).toBeRotation(fromEuler([30 * DEG, 50 * DEG, 0], seq));
      expect(partialRotation(s, 3)).toBeRotation(rotationOf(s));
    }
  });

  it('turns intrinsic sequences about the moved axis and extrinsic ones about the world axis', () => {
    const intrinsic = figureOf(at({ seq: 'ZXZ', phi: 90, theta2: 40, step: 1 }));
    // After 90° about z, x′ lies along y.
    expect(intrinsic.turnAxis!.dir.y).toBeCloseTo(1, 12);
    expect(intrinsic.turnAxis!.label).toBe('turn 2: θ about x′');
    const extrinsic = figureOf(at({ seq: 'zxz', phi: 90, theta2: 40, step: 1 }));
    expect(extrinsic.turnAxis!.dir.x).toBe(1);
    expect(extrinsic.turnAxis!.label).toBe('turn 2: θ about fixed x');
  });

  it('keeps each frame already left behind as a ghost, naming the axis the next turn used', () => {
    const f = figureOf(at({ seq: 'ZXZ', step: 2 }));
    expect(f.ghosts).toHaveLength(1);
    expect(f.ghosts[0]!.next).toEqual({ axis: 0, label: 'x′' });
    expect(f.showArc).toBe(false);
    expect(figureOf(at({ step: 3 })).ghosts).toHaveLength(0);
    expect(figureOf(at({ step: 3 })).showArc).toBe(true);
    // After a walk, the whole rotation keeps both ghosts.
    expect(figureOf(at({ step: 3 }), 3, true).ghosts).toHaveLength(2);
  });
});

describe('intrinsic and extrinsic', () => {
  it('names the axes as moving (x′, y″) or fixed', () => {
    expect(angleAxes('XYZ')).toEqual(['x', 'y′', 'z″']);
    expect(angleAxes('xyz')).toEqual(['fixed x', 'fixed y', 'fixed z']);
  });

  it('turns about moving axes as about fixed ones read backwards, for every sequence', () => {
    for (const seq of SEQUENCES) {
      const view = conventionView(seq, [0.3, -0.7, 1.9]);
      expect(view.check.status, seq).toBe('holds');
    }
  });

  it('is a real difference: the same letters, the other case, is another rotation', () => {
    for (const order of ORDERS) {
      const angles: [number, number, number] = [0.3, -0.7, 1.9];
      const turned = angleBetweenRotations(
        turnByTurn(order, angles),
        turnByTurn(order.toLowerCase() as typeof order, angles),
      );
      expect(turned, order).toBeGreaterThan(0.01);
    }
  });

  it('switching the convention keeps the orientation and rewrites the angles', () => {
    const s = at({ seq: 'XYZ', phi: 30, theta2: 50, psi: 70 });
    const patch = switchSequence(s, 'xyz', true);
    expect(patch.seq).toBe('xyz');
    const next = { ...s, ...patch };
    expect(angleBetweenRotations(rotationOf(next), rotationOf(s))).toBeLessThan(2e-4);
    expect(next.phi).not.toBe(30);
    // Another order keeps the angles instead: the airplane turns to what they mean there.
    expect(switchSequence(s, 'ZYX', false)).toEqual({ seq: 'ZYX' });
  });
});

describe('active and passive', () => {
  it('passive draws the airplane still and the frame turned, with the transpose beside it', () => {
    const s = at({ passive: true });
    const f = figureOf(s);
    expect(f.airplane).toBeRotation(identity);
    expect(f.frame).toBeRotation(rotationOf(s));
    const view = modelMatrix(s.seq, rad(s), rotationOf(s), true);
    expect(view.check.status).toBe('holds');
    expect(view.label).toContain('passive');
    expect(view.substituted).toContain('R^{\\mathsf{T}}');
  });

  it('the passive matrix is the transpose of the active one', () => {
    const q = rotationOf(base);
    const active = toMatrix(q);
    const passive = toMatrix(conjugate(q));
    const t = transpose(active);
    for (let i = 0; i < 9; i++) expect(passive[i]).toBeCloseTo(t[i]!, 14);
  });
});

describe('the swapped order', () => {
  it('swaps the first two turns in either convention', () => {
    const a = 30 * DEG;
    const b = 50 * DEG;
    const c = 70 * DEG;
    const qz = (t: number) => fromAxisAngle({ x: 0, y: 0, z: 1 }, t);
    const qx = (t: number) => fromAxisAngle({ x: 1, y: 0, z: 0 }, t);
    expect(swappedRotation(at({ seq: 'ZXZ', phi: 30, theta2: 50, psi: 70 }))).toBeRotation(
      multiply(multiply(qx(b), qz(a)), qz(c)),
    );
    expect(swappedRotation(at({ seq: 'zxz', phi: 30, theta2: 50, psi: 70 }))).toBeRotation(
      multiply(multiply(qz(c), qz(a)), qx(b)),
    );
  });

  it('reports the difference, and says when the turns commute', () => {
    const view = orderView(at({ phi: 30, theta2: 50, psi: 70 }));
    expect(view.check.status).toBe('holds');
    expect(view.notes?.[0]).toContain('away from where it was');
    expect(orderView(at({ phi: 0, theta2: 50, psi: 70 })).notes?.[0]).toContain('commute');
  });
});

describe('a typed rotation', () => {
  it('reads a rotation matrix row by row, and a quaternion in either form', () => {
    const m = parseRotation('0 -1 0, 1 0 0, 0 0 1');
    expect(m.ok && m.kind).toBe('matrix');
    if (m.ok) expect(m.q).toBeRotation(fromAxisAngle({ x: 0, y: 0, z: 1 }, Math.PI / 2));
    const q = parseRotation('[0.7071, 0.7071, 0, 0]');
    expect(q.ok && q.kind).toBe('quaternion');
    if (q.ok) expect(q.q).toBeRotation(fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI / 2), 1e-4);
    const written = parseRotation('0.7071 + 0.7071i');
    expect(written.ok).toBe(true);
  });

  it('refuses what is not a rotation and says how to fix it', () => {
    const mirror = parseRotation('1 0 0, 0 1 0, 0 0 -1');
    expect(mirror.ok).toBe(false);
    if (!mirror.ok) expect(mirror.message).toContain('det R = −1.000');
    const sheared = parseRotation('1 0.2 0, 0 1 0, 0 0 1');
    expect(sheared.ok).toBe(false);
    if (!sheared.ok) expect(sheared.message).toContain('RᵀR differs from I by up to 0.2000');
    // Not orthogonal at all: the entries need fixing, whatever the sign of det.
    const skew = parseRotation('1 2 3, 4 5 6, 7 8 10');
    expect(!skew.ok && skew.message).toContain('RᵀR differs from I');
    const short = parseRotation('1 2 3');
    expect(!short.ok && short.message).toContain('This has 3 numbers');
    const word = parseRotation('1, two, 0, 0');
    expect(!word.ok && word.message).toContain('“two” is not a number');
    const zero = parseRotation('0, 0, 0, 0');
    expect(!zero.ok && zero.message).toContain('q = 0 is no rotation');
  });

  it('gives the angles in the chosen sequence, and at the lock says which one is arbitrary', () => {
    const q = fromEuler([10 * DEG, 20 * DEG, 30 * DEG], 'ZXZ');
    expect(anglesFromRotation(q, 'ZXZ')).toEqual({ angles: [10, 20, 30], note: null });
    const locked = anglesFromRotation(fromEuler([0, Math.PI / 2, 0.3], 'XYZ'), 'XYZ');
    expect(locked.angles[1]).toBe(90);
    expect(locked.note).toContain('β is at gimbal lock');
    expect(locked.note).toContain('γ could be anything');
  });
});
