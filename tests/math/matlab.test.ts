/**
 * The MATLAB functions behind the paper's §4.2.1 listing, against MathWorks' documented examples
 * (Aerospace Toolbox: quatnormalize, quatmultiply, quatconj, quatinv, quatrotate, quatinterp,
 * quat2dcm; Navigation/Robotics Toolbox: quat2eul). Documented outputs are printed to 4 decimals,
 * so they are compared to 5e-5.
 */
import { describe, expect, it } from 'vitest';
import { fromAxisAngle, rotateVector, vec3 } from '../../src/math/index';
import {
  quat2dcm,
  quat2eul,
  quatconj,
  quatinterp,
  quatinv,
  quatmultiply,
  quatnormalize,
  quatrotate,
  replayPaperListing,
} from '../../src/math/matlab';

const DOC = 5e-5;
const close = (actual: readonly number[], expected: readonly number[], tol = DOC) => {
  expect(actual.length).toBe(expected.length);
  actual.forEach((v, i) => expect(Math.abs(v - expected[i]!)).toBeLessThanOrEqual(tol));
};

describe('MathWorks documented examples', () => {
  it('quatnormalize([1 0 1 0]) = [0.7071 0 0.7071 0]', () => {
    close(quatnormalize([1, 0, 1, 0]), [0.7071, 0, 0.7071, 0]);
  });

  it('quatmultiply([1 0 1 0], [1 0.5 0.5 0.75]) = [0.5 1.25 1.5 0.25], and quatmultiply(q) = q q', () => {
    close(quatmultiply([1, 0, 1, 0], [1, 0.5, 0.5, 0.75]), [0.5, 1.25, 1.5, 0.25], 0);
    close(quatmultiply([1, 0, 1, 0]), [0, 0, 2, 0], 0);
    close(quatmultiply([1, 0, 1, 0], [2, 1, 0.1, 0.1]), [1.9, 1.1, 2.1, -0.9], 1e-15);
  });

  it('quatconj and quatinv of [1 0 1 0]', () => {
    close(quatconj([1, 0, 1, 0]), [1, -0, -1, -0], 0);
    close(quatinv([1, 0, 1, 0]), [0.5, 0, -0.5, 0], 1e-16);
  });

  it('quatrotate is passive: [1 0 1 0] takes [1 1 1] to [-1 1 1] and [2 3 4] to [-4 3 2]', () => {
    close(quatrotate([1, 0, 1, 0], [1, 1, 1]), [-1, 1, 1], 1e-15);
    close(quatrotate([1, 0, 1, 0], [2, 3, 4]), [-4, 3, 2], 1e-15);
    close(quatrotate([1, 0.5, 0.3, 0.1], [1, 1, 1]), [0.8519, 1.4741, 0.3185]);
    close(quatrotate([1, 0.5, 0.3, 0.1], [2, 3, 4]), [1.3333, 5.1333, 0.9333]);
  });

  it('quatrotate(q, r) equals the active rotation by q⁻¹ (n = q⁻¹ [0 r] q)', () => {
    const q = fromAxisAngle(vec3(1, -2, 0.5), 1.1);
    const n = quatrotate([q.w, q.x, q.y, q.z], [0.3, -0.7, 2]);
    const active = rotateVector({ w: q.w, x: -q.x, y: -q.y, z: -q.z }, vec3(0.3, -0.7, 2));
    close(n, [active.x, active.y, active.z], 1e-15);
  });

  it('quat2dcm([1 0 1 0]) = [0 0 -1; 0 1 0; 1 0 0], and matches the second documented matrix', () => {
    close(quat2dcm([1, 0, 1, 0]).flat(), [0, 0, -1, 0, 1, 0, 1, 0, 0], 1e-15);
    close(
      quat2dcm([1, 0.5, 0.3, 0.1]).flat(),
      [0.8519, 0.3704, -0.3704, 0.0741, 0.6148, 0.7852, 0.5185, -0.6963, 0.4963],
    );
  });

  it("quatinterp(quatnormalize([1 0 1 0]), quatnormalize([-1 0 1 0]), 0.5, 'slerp') = [0 0 1 0]", () => {
    close(
      quatinterp(quatnormalize([1, 0, 1, 0]), quatnormalize([-1, 0, 1, 0]), 0.5, 'slerp'),
      [0, 0, 1, 0],
      1e-15,
    );
  });

  it("quatinterp's 'lerp' is raw and 'nlerp' is normalised", () => {
    const p = [1, 0, 0, 0];
    const q = quatnormalize([1, 0, 1, 0]);
    close(quatinterp(p, q, 0.5, 'lerp'), [(1 + Math.SQRT1_2) / 2, 0, Math.SQRT1_2 / 2, 0], 1e-16);
    const n = quatinterp(p, q, 0.5, 'nlerp');
    expect(Math.hypot(...n)).toBeCloseTo(1, 15);
    close(n, quatinterp(p, q, 0.5, 'slerp'), 1e-15);
  });

  it("quat2eul([0.7071 0.7071 0 0]) = [0 0 1.5708], and 'ZYZ' gives [-1.5708 1.5708 1.5708]", () => {
    close(quat2eul([0.7071, 0.7071, 0, 0]), [0, 0, 1.5708]);
    close(quat2eul([0.7071, 0.7071, 0, 0], 'ZYZ'), [-1.5708, 1.5708, 1.5708]);
  });

  it('quat2eul([1 0 1 0]) = [0 π/2 0], exactly the ZYX gimbal lock', () => {
    expect(quat2eul([1, 0, 1, 0])).toEqual([0, Math.PI / 2, 0]);
  });

  it('rejects malformed input with messages naming the fix', () => {
    expect(() => quatrotate([1, 0, 1], [1, 1, 1])).toThrow(/4 finite numbers/);
    expect(() => quatrotate([1, 0, 1, 0], [1, 1])).toThrow(/3 finite numbers/);
    expect(() => quatnormalize([0, 0, 0, 0])).toThrow(RangeError);
    expect(() => quatinterp([1, 0, 0, 0], [1, 0, 0, 0], 0.5, 'cubic' as never)).toThrow(
      /'slerp', 'lerp' or 'nlerp'/,
    );
    expect(() => replayPaperListing(0)).toThrow(/positive whole number/);
  });
});

describe("replaying the paper's §4.2.1 listing", () => {
  it('steps by 0.9° about y and, with the passive quatrotate, ends at [-1 0.5 1] after 100 iterations', () => {
    const run = replayPaperListing(100);
    close(
      run.step,
      [Math.cos((0.9 * Math.PI) / 360), 0, Math.sin((0.9 * Math.PI) / 360), 0],
      1e-15,
    );
    expect(run.vectors.length).toBe(101);
    close(run.vectors[0]!, [1, 0.5, 1], 0);
    close(run.final, [-1, 0.5, 1], 1e-12);
    expect(run.eul).toEqual([0, Math.PI / 2, 0]);
  });

  it('turns each step by -0.9° about +y (active sense), with every tip on the circle y = 0.5', () => {
    const run = replayPaperListing(100);
    // Derived from the definition, not the code: one passive step by +θ about y is the active
    // rotation R_y(-θ), which maps (x, z) to (x cos θ - z sin θ, x sin θ + z cos θ).
    const theta = (0.9 * Math.PI) / 180;
    for (let i = 1; i < run.vectors.length; i++) {
      const [x, , z] = run.vectors[i - 1]!;
      close(
        run.vectors[i]!,
        [
          x! * Math.cos(theta) - z! * Math.sin(theta),
          0.5,
          x! * Math.sin(theta) + z! * Math.cos(theta),
        ],
        1e-13,
      );
      expect(Math.hypot(run.vectors[i]![0]!, run.vectors[i]![2]!)).toBeCloseTo(Math.SQRT2, 13);
    }
  });

  it("with the active rotation (the paper's intent) ends at [1 0.5 -1] instead", () => {
    close(replayPaperListing(100, { active: true }).final, [1, 0.5, -1], 1e-12);
    close(replayPaperListing(3, { active: true }).final, [1, 0.5, -1], 1e-14);
    close(replayPaperListing(3).final, [-1, 0.5, 1], 1e-14);
  });
});
