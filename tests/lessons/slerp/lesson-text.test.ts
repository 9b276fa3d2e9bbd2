import { describe, expect, it } from 'vitest';
import { fromAxisAngle, vec3 } from '../../../src/math';
import { arcText, keyPaths, liveText, takesLongArc } from '../../../src/lessons/slerp/equations';
import { parts } from '../../../src/lessons/slerp/parts';
import { DEFAULT_STATE, PRESETS } from '../../../src/lessons/slerp/state';

const preset = (id: string) => PRESETS.find((p) => p.id === id)!;

describe('slerp lesson text', () => {
  it('gives every live value of every preset a finite text, with the shortest path on or off', () => {
    for (const p of PRESETS)
      for (const shortest of [true, false])
        for (const t of [0, 0.35, 0.5, 1]) {
          const state = { ...DEFAULT_STATE, q0: p.q0, q1: p.q1, shortest, t };
          for (const [id, value] of Object.entries(parts.live)) {
            const text = value(state);
            expect(text, `${p.id} ${id}`).not.toBe('');
            expect(text, `${p.id} ${id}`).not.toMatch(/NaN|Infinity|\bundefined\b(?! at)|\[object/);
          }
        }
  });

  it('says the long-arc preset sweeps 250° the literal way and 110° with −q₁', () => {
    const long = { ...DEFAULT_STATE, q0: preset('long-arc').q0, q1: preset('long-arc').q1 };
    expect(arcText({ ...long, shortest: false })).toContain('slerp takes the long arc, 250°');
    expect(takesLongArc({ ...long, shortest: false })).toBe(true);
    expect(arcText({ ...long, shortest: true })).toContain('turns 110°');
    expect(takesLongArc({ ...long, shortest: true })).toBe(false);
    expect(liveText['long-arc-text']!({ ...long, shortest: false })).toContain('2Ω = 250.0°');
  });

  it('explains the regime the keys are in: near-equal keys use atan2, opposite keys have no circle', () => {
    const near = { ...DEFAULT_STATE, q0: preset('near-equal').q0, q1: preset('near-equal').q1 };
    expect(liveText['degenerate-text']!(near)).toContain('atan2 (accurate to the last digit)');
    const opposite = { ...DEFAULT_STATE, q0: preset('opposite').q0, q1: preset('opposite').q1 };
    expect(liveText['degenerate-text']!(opposite)).toContain('Here q₁ = −q₀');
    expect(liveText['eq-residual']!(opposite)).toContain('undefined at q₁ = −q₀');
  });

  it('builds the paths once per key pair: a step of t reuses them, a new key rebuilds them', () => {
    const first = keyPaths(DEFAULT_STATE);
    expect(keyPaths({ ...DEFAULT_STATE, t: 0.9 })).toBe(first);
    expect(keyPaths({ ...DEFAULT_STATE, q1: { ...DEFAULT_STATE.q1 } })).toBe(first);
    const moved = keyPaths({ ...DEFAULT_STATE, q1: fromAxisAngle(vec3(0, 0, 1), 1) });
    expect(moved).not.toBe(first);
    expect(keyPaths({ ...DEFAULT_STATE, shortest: !DEFAULT_STATE.shortest })).not.toBe(moved);
  });
});
