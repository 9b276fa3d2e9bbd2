import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { ERRATA, LOCK_MARGIN_DEG } from '../../../src/equations';
import {
  angleBetweenRotations,
  cross,
  dot3,
  fromAxisAngle,
  fromEuler,
  length,
  rotateVector,
} from '../../../src/math';
import { PRESETS, fly, presetAt } from '../../../src/lessons/gimbal/flight';
import {
  keyPanel,
  lockPanel,
  quaternionPanel,
  rPanel,
  textPanels,
} from '../../../src/lessons/gimbal/equations';
import {
  LOCKED_BELOW,
  followAngles,
  freedomOf,
  lockDistance,
  lostAxisOf,
  orientationOf,
  schema,
  wrapDegrees,
  fromParams,
  givenSchema,
  inOrder,
  readLink,
  toParams,
} from '../../../src/lessons/gimbal/state';
import rotations from '../../fixtures/rotations.json';
import { readParams, writeParams } from '../../../src/ui/url-state';

const DEG = Math.PI / 180;
const angle = fc.double({ min: -180, max: 180, noNaN: true });
const stateArb = fc.record({ alpha: angle, beta: angle, gamma: angle });

describe('the gimbal state', () => {
  it('round-trips α, β, γ and quaternion mode through the URL and ignores an out-of-range angle', () => {
    const s = { order: 'XYZ', alpha: -12.5, beta: 90, gamma: 179.25, fly: true } as const;
    const params = new URLSearchParams();
    writeParams(schema, toParams(s), params);
    expect(params.has('yaw') || params.has('pitch') || params.has('roll')).toBe(false);
    expect(fromParams(readParams(schema, params).values)).toEqual(s);
    const bad = readParams(schema, new URLSearchParams('beta=270&alpha=5'));
    expect(bad.invalid.map((p) => p.key)).toEqual(['beta']);
    expect(bad.values.alpha).toBe(5);
  });

  it('is the intrinsic X-Y′-Z″ rotation R_x(α) R_y(β) R_z(γ)', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const q = fromAxisAngle({ x: 1, y: 0, z: 0 }, s.alpha * DEG);
        const r = fromAxisAngle({ x: 0, y: 1, z: 0 }, s.beta * DEG);
        const t = fromAxisAngle({ x: 0, y: 0, z: 1 }, s.gamma * DEG);
        const v = { x: 0.3, y: -0.8, z: 0.5 };
        const nested = rotateVector(q, rotateVector(r, rotateVector(t, v)));
        expect(rotateVector(orientationOf(s), v)).toBeVec3(nested, 1e-12);
      }),
      { numRuns: 100 },
    );
  });

  it('measures the distance from lock: 0 at β = ±90°, 90° − |β| elsewhere', () => {
    expect(lockDistance({ alpha: 20, beta: 90, gamma: 30 })).toBeCloseTo(0, 6);
    expect(lockDistance({ alpha: 20, beta: -90, gamma: 30 })).toBeCloseTo(0, 6);
    expect(lockDistance({ alpha: 20, beta: 30, gamma: 40 })).toBeCloseTo(60, 9);
    expect(lockDistance({ alpha: 0, beta: 0, gamma: 0 })).toBeCloseTo(90, 9);
  });

  it('marks a lost axis perpendicular to every ring axle at lock', () => {
    fc.assert(
      fc.property(angle, angle, (alpha, gamma) => {
        const s = { alpha, beta: 90, gamma };
        const n = lostAxisOf(s);
        const outer = { x: 1, y: 0, z: 0 };
        const middle = rotateVector(fromAxisAngle(outer, alpha * DEG), { x: 0, y: 1, z: 0 });
        const inner = rotateVector(fromEuler([alpha * DEG, 90 * DEG, 0], 'XYZ'), {
          x: 0,
          y: 0,
          z: 1,
        });
        expect(Math.abs(dot3(n, outer))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(n, middle))).toBeLessThan(1e-12);
        expect(Math.abs(dot3(n, inner))).toBeLessThan(1e-12);
        // …and the inner axle lies along the outer one: that is the lock.
        expect(length(cross(inner, outer))).toBeLessThan(1e-12);
      }),
      { numRuns: 100 },
    );
  });

  it('follows any orientation with ring angles that produce it, choosing the set nearest the last one', () => {
    fc.assert(
      fc.property(stateArb, stateArb, (target, previous) => {
        const q = orientationOf(target);
        const next = followAngles(q, [previous.alpha, previous.beta, previous.gamma]);
        expect(orientationOf({ alpha: next[0], beta: next[1], gamma: next[2] })).toBeRotation(
          q,
          1e-9,
        );
      }),
      { numRuns: 200 },
    );
    // Near the start of a small move the nearest set is the one the rings are already in.
    const here: [number, number, number] = [20, 30, 40];
    const near = followAngles(orientationOf({ alpha: 20.5, beta: 30.2, gamma: 39.9 }), here);
    expect(near[0]).toBeCloseTo(20.5, 9);
    expect(near[1]).toBeCloseTo(30.2, 9);
    expect(near[2]).toBeCloseTo(39.9, 9);
  });

  it('keeps α where it was at lock and puts the whole of α + γ into γ', () => {
    const q = orientationOf({ alpha: 20, beta: 90, gamma: 30 });
    const next = followAngles(q, [20, 90, 30]);
    expect(next[0]).toBe(20);
    expect(next[1]).toBeCloseTo(90, 9);
    expect(wrapDegrees(next[0] + next[2])).toBeCloseTo(50, 7);
  });
});

describe('the aircraft order, ZYX', () => {
  const zyx = (alpha: number, beta: number, gamma: number) =>
    ({ order: 'ZYX', alpha, beta, gamma }) as const;

  it('is the intrinsic Z-Y′-X″ rotation R_z(ψ) R_y(θ) R_x(φ): outer yaw, middle pitch, inner roll', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const yaw = fromAxisAngle({ x: 0, y: 0, z: 1 }, s.alpha * DEG);
        const pitch = fromAxisAngle({ x: 0, y: 1, z: 0 }, s.beta * DEG);
        const roll = fromAxisAngle({ x: 1, y: 0, z: 0 }, s.gamma * DEG);
        const v = { x: 0.3, y: -0.8, z: 0.5 };
        const nested = rotateVector(yaw, rotateVector(pitch, rotateVector(roll, v)));
        expect(rotateVector(orientationOf(zyx(s.alpha, s.beta, s.gamma)), v)).toBeVec3(
          nested,
          1e-12,
        );
      }),
      { numRuns: 100 },
    );
  });

  it('agrees with scipy’s intrinsic "ZYX" for every fixture of that sequence', () => {
    const cases = rotations.fromEuler.filter((c) => c.seq === 'ZYX');
    expect(cases.length).toBeGreaterThan(0);
    for (const c of cases) {
      const [a, b, g] = c.angles.map((r) => r / DEG) as [number, number, number];
      const [w, x, y, z] = c.q as [number, number, number, number];
      expect(orientationOf(zyx(a, b, g))).toBeRotation({ w, x, y, z }, 1e-9);
    }
  });

  it('reads and writes yaw, pitch and roll in the link, and leaves α, β, γ out', () => {
    const s = { order: 'ZYX', alpha: 12, beta: -45.5, gamma: 170, fly: false } as const;
    const params = new URLSearchParams();
    writeParams(schema, toParams(s), params);
    expect(params.get('order')).toBe('ZYX');
    expect([params.get('yaw'), params.get('pitch'), params.get('roll')]).toEqual([
      '12',
      '-45.5',
      '170',
    ]);
    expect(params.has('alpha') || params.has('beta') || params.has('gamma')).toBe(false);
    expect(fromParams(readParams(schema, params).values)).toEqual(s);
  });

  const linkRead = (query: string) => {
    const params = new URLSearchParams(query);
    return readLink(readParams(schema, params).values, readParams(givenSchema, params).values);
  };

  it('reads a link that gives yaw, pitch or roll but no order as ZYX, and says so', () => {
    const { state, note } = linkRead('yaw=30&pitch=-10');
    expect(state).toMatchObject({ order: 'ZYX', alpha: 30, beta: -10, gamma: 20 });
    expect(note).toBe(
      'Read as the aircraft’s order ZYX, since this link gives yaw, pitch: add order=ZYX to say so.',
    );
  });

  it('does not read the other order’s names when the link names its order, and says which and why', () => {
    const xyz = linkRead('order=XYZ&yaw=30&beta=10');
    expect(xyz.state).toMatchObject({ order: 'XYZ', alpha: 20, beta: 10, gamma: 40 });
    expect(xyz.note).toBe(
      'This link’s yaw is not read: in XYZ the rings are alpha, beta, gamma (add order=ZYX for yaw, pitch, roll).',
    );
    const zyx = linkRead('order=ZYX&alpha=5&gamma=6&pitch=7');
    expect(zyx.state).toMatchObject({ order: 'ZYX', alpha: 40, beta: 7, gamma: 20 });
    expect(zyx.note).toBe(
      'This link’s alpha, gamma are not read: in ZYX the rings are yaw, pitch, roll.',
    );
    // A link in one order's names alone needs no note.
    expect(linkRead('order=ZYX&yaw=1').note).toBeNull();
    expect(linkRead('beta=80').note).toBeNull();
    expect(linkRead('').note).toBeNull();
  });

  it('keeps the airplane where it is when the convention changes, both ways', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        const paper = { order: 'XYZ', ...s } as const;
        const aircraft = inOrder(paper, 'ZYX');
        expect(aircraft.order).toBe('ZYX');
        // The angles are rounded to the sliders' hundredths of a degree.
        expect(orientationOf(aircraft)).toBeRotation(orientationOf(paper), 2e-4);
        expect(orientationOf(inOrder(aircraft, 'XYZ'))).toBeRotation(orientationOf(paper), 4e-4);
      }),
      { numRuns: 100 },
    );
  });

  it('locks at pitch ±90°, where the lost axis is perpendicular to every axle', () => {
    for (const beta of [90, -90]) {
      const s = zyx(35, beta, -20);
      expect(lockDistance(s)).toBeCloseTo(0, 6);
      expect(freedomOf(s).rank).toBe(2);
      const n = lostAxisOf(s);
      const outer = { x: 0, y: 0, z: 1 };
      const middle = rotateVector(fromAxisAngle(outer, 35 * DEG), { x: 0, y: 1, z: 0 });
      const inner = rotateVector(fromEuler([35 * DEG, beta * DEG, 0], 'ZYX'), { x: 1, y: 0, z: 0 });
      for (const axle of [outer, middle, inner])
        expect(Math.abs(dot3(n, axle))).toBeLessThan(1e-12);
      expect(length(cross(inner, outer))).toBeLessThan(1e-12);
    }
    expect(freedomOf(zyx(35, 30, -20)).rank).toBe(3);
  });

  it('follows an orientation through the lock in ZYX too, keeping the outer ring where it was', () => {
    for (const beta of [90, -90]) {
      const q = orientationOf(zyx(20, beta, 30));
      const next = followAngles(q, [50, beta, 0], 'ZYX');
      expect(next[0]).toBe(50);
      expect(orientationOf(zyx(...next))).toBeRotation(q, 1e-9);
    }
    fc.assert(
      fc.property(stateArb, stateArb, (target, previous) => {
        const q = orientationOf(zyx(target.alpha, target.beta, target.gamma));
        const next = followAngles(q, [previous.alpha, previous.beta, previous.gamma], 'ZYX');
        expect(orientationOf(zyx(...next))).toBeRotation(q, 1e-9);
      }),
      { numRuns: 200 },
    );
  });

  it('checks its key panel R = R_z(ψ) R_y(θ) R_x(φ) against the math module, and names ψ, θ, φ', () => {
    const view = keyPanel(zyx(40, 30, 20));
    expect(view.check?.status).toBe('holds');
    expect(view.symbolic).toContain('R_z(\\psi)');
    const locked = quaternionPanel(zyx(40, 90, 20));
    expect(locked.check?.status).toBe('holds');
    expect(locked.notes?.[0]).toMatch(/ψ [+−] φ/);
  });

  it('names the combination that survives within the lock margin too, not only at exact lock', () => {
    // β = 89.7° is locked by the lesson's 0.5° margin: there, as at 90°, only α + γ counts.
    expect(quaternionPanel({ alpha: 20, beta: 89.7, gamma: 30 }).notes?.[0]).toMatch(/α \+ γ/);
    expect(quaternionPanel({ alpha: 20, beta: -89.7, gamma: 30 }).notes?.[0]).toMatch(/α − γ/);
    const zyxPlus = quaternionPanel(zyx(40, 89.8, 20)).notes?.[0];
    const zyxExact = quaternionPanel(zyx(40, 90, 20)).notes?.[0];
    expect(zyxPlus?.match(/ψ [+−] φ/)?.[0]).toBe(zyxExact?.match(/ψ [+−] φ/)?.[0]);
  });

  it('rolls the inner ring, not the outer one, in the barrel roll', () => {
    const barrel = PRESETS.find((p) => p.id === 'barrel')!;
    const mid = presetAt(zyx(0, 0, 0), barrel, 0.5);
    expect(Math.abs(mid.gamma)).toBeCloseTo(180, 6);
    expect(mid.alpha).toBeCloseTo(0, 9);
    expect(mid.order).toBe('ZYX');
  });
});

describe('the gimbal panels', () => {
  it('every corrected form holds for any ring angles', () => {
    fc.assert(
      fc.property(stateArb, (s) => {
        for (const view of [...textPanels(s), keyPanel(s)])
          expect(view.check.status, view.id).toBe('holds');
      }),
      { numRuns: 150 },
    );
  });

  it('shows the printed R21 failing at the errata page’s case α = 40°, β = 30°, γ = 20° (E10)', () => {
    const view = rPanel({ alpha: 40, beta: 30, gamma: 20 });
    expect(view.erratum?.printed.check.status).toBe('fails');
  });

  it('shows the printed β = π/2 line failing while the simplified matrix holds (E11)', () => {
    const view = lockPanel({ alpha: 20, beta: 90, gamma: 30 });
    expect(view.check.status).toBe('holds');
    expect(view.erratum?.printed.check.status).toBe('fails');
    expect(view.notes?.[0]).toContain('only α + γ changes');
  });

  it('says when the scene is not at lock', () => {
    expect(lockPanel({ alpha: 20, beta: 30, gamma: 30 }).notes?.[0]).toContain('β is 30°');
  });

  it('brings the quaternion back through the angles at lock, where only α + γ survives (P8)', () => {
    const s = { alpha: 20, beta: 90, gamma: 30 };
    const view = quaternionPanel(s);
    expect(view.check.status).toBe('holds');
    expect(view.notes?.[0]).toContain('α + γ = 50°');
    // A wrong split whose sum differs is a different rotation: the check must fail.
    expect(quaternionPanel(s, orientationOf(s), [20 * DEG, 90 * DEG, 40 * DEG]).check.status).toBe(
      'fails',
    );
    // Any split with the same sum is the same rotation: the check holds, which is gimbal lock.
    expect(quaternionPanel(s, orientationOf(s), [0, 90 * DEG, 50 * DEG]).check.status).toBe(
      'holds',
    );
  });
});

describe('the errata page’s deep links into gimbal', () => {
  const links = ERRATA.filter((e) => e.link.lesson === 'gimbal');

  it('exist for E10, E11, P8 and M2', () => {
    expect(links.map((e) => e.id).sort()).toEqual(['E10', 'E11', 'M2', 'P8']);
  });

  for (const entry of links) {
    it(`${entry.id} opens on valid settings and a panel that shows the difference`, () => {
      const { values, invalid } = readParams(schema, new URLSearchParams(entry.link.params));
      expect(invalid).toEqual([]);
      const view = textPanels(values).find((v) => v.id === entry.link.equation);
      expect(view, `panel ${entry.link.equation}`).toBeDefined();
      expect(view!.check.status).toBe('holds');
      if (entry.link.printed) expect(view!.erratum?.printed.check.status).toBe('fails');
    });
  }
});

describe('the gimbal panels’ TeX', () => {
  it('parses with KaTeX in every form, at lock and away from it', async () => {
    const { assertTex } = await import('../../../src/ui/katex');
    for (const s of [
      { alpha: 20, beta: 90, gamma: 30 },
      { alpha: -170, beta: -90, gamma: 5 },
      { alpha: 20, beta: 30, gamma: 40 },
      { order: 'ZYX', alpha: 40, beta: 90, gamma: 20 },
      { order: 'ZYX', alpha: 40, beta: -30, gamma: 20 },
    ] as const) {
      for (const view of [...textPanels(s), keyPanel(s)]) {
        for (const tex of [
          view.symbolic,
          view.substituted,
          view.erratum?.printed.symbolic,
          view.erratum?.printed.substituted,
        ]) {
          if (tex !== undefined) expect(() => assertTex(tex), `${view.id}: ${tex}`).not.toThrow();
        }
      }
    }
  }, 30_000);

  it('stacks the β = π/2 form so it fits the reading column', () => {
    const view = lockPanel({ alpha: 20, beta: 90, gamma: 30 });
    expect(view.substituted).toContain('\\begin{aligned}');
    expect(view.symbolic).toContain('&= \\begin{bmatrix} 0 & 0 & 1 \\\\ \\sin(\\alpha + \\gamma)');
  });
});

describe('the degrees-of-freedom meter', () => {
  it('counts 3 away from lock and 2 within the lock margin, for both signs of pitch', () => {
    expect(freedomOf({ alpha: 20, beta: 30, gamma: 40 }).rank).toBe(3);
    for (const beta of [90, -90, 90 - LOCKED_BELOW / 2, -90 + LOCKED_BELOW / 2]) {
      expect(freedomOf({ alpha: 20, beta, gamma: 40 }).rank, `β = ${beta}`).toBe(2);
    }
    // Just outside the margin it is 3 again: the meter and the status use one margin.
    expect(freedomOf({ alpha: 20, beta: 90 - LOCKED_BELOW * 1.5, gamma: 40 }).rank).toBe(3);
    expect(freedomOf({ alpha: 20, beta: 90, gamma: 40 }).smallest).toBeLessThan(1e-12);
  });

  it('uses the margin the Euler lesson uses', () => {
    expect(LOCKED_BELOW).toBe(LOCK_MARGIN_DEG);
  });
});

describe('flying by quaternion', () => {
  it('turns about the airplane’s own axes: pitch up raises the nose, whatever the attitude', () => {
    const nose = (q: Parameters<typeof rotateVector>[0]) => rotateVector(q, { x: 1, y: 0, z: 0 });
    const level = fromEuler([0, 0, 0], 'XYZ');
    expect(nose(fly(level, 'pitch-up')).z).toBeGreaterThan(0);
    expect(nose(fly(level, 'yaw-left')).y).toBeGreaterThan(0);
    // Rolled 90° right, pitching up swings the nose towards the right wing's old place (−y).
    const rolled = fromEuler([90 * (Math.PI / 180), 0, 0], 'XYZ');
    expect(nose(fly(rolled, 'pitch-up')).y).toBeLessThan(0);
  });

  it('flies straight through the lock while the angles read back jump', () => {
    let q = fromEuler([0.3, -80 * (Math.PI / 180), 0.2], 'XYZ');
    let angles: [number, number, number] = [0.3 / (Math.PI / 180), -80, 0.2 / (Math.PI / 180)];
    let biggest = 0;
    for (let i = 0; i < 4; i++) {
      const next = fly(q, 'pitch-up');
      // Every step is the same 5° turn of the airplane...
      expect(angleBetweenRotations(q, next)).toBeCloseTo(5 * (Math.PI / 180), 12);
      q = next;
      const read = followAngles(q, angles);
      biggest = Math.max(biggest, ...read.map((a, k) => Math.abs(wrapDegrees(a - angles[k]!))));
      angles = read;
    }
    // ...but passing β = −90° the rings swing far further than 5°.
    expect(biggest).toBeGreaterThan(45);
  });

  it('plays a preset to its attitude, and the barrel roll turns the outer ring a whole turn', () => {
    const from = { alpha: 20, beta: 30, gamma: 40 };
    const vertical = PRESETS.find((p) => p.id === 'vertical')!;
    expect(presetAt(from, vertical, 1)).toEqual({ alpha: 0, beta: -90, gamma: 0 });
    expect(presetAt(from, vertical, 0)).toEqual(from);
    // The short way from β = 100° to −90° passes 180°: it still ends inside the slider's range.
    expect(presetAt({ alpha: 0, beta: 100, gamma: 0 }, vertical, 1).beta).toBe(-90);
    const barrel = PRESETS.find((p) => p.id === 'barrel')!;
    const mid = presetAt({ alpha: 0, beta: 0, gamma: 0 }, barrel, 0.5);
    expect(Math.abs(mid.alpha)).toBeCloseTo(180, 6);
  });
});
