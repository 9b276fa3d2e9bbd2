/** Every slerp preset's equation panels are valid TeX: a degenerate pair must not show a KaTeX error. */
import { describe, expect, it } from 'vitest';
import { eq5Panel, eq6Panel } from '../../../src/lessons/slerp/equations';
import { DEFAULT_STATE, PRESETS } from '../../../src/lessons/slerp/state';
import { assertTex } from '../../../src/ui/katex';

describe('the slerp presets', () => {
  for (const preset of PRESETS)
    it(`give Eq 5 and Eq 6 panels KaTeX can render: ${preset.label}`, () => {
      for (const t of [0, 0.25, 0.5, 1]) {
        const state = { ...DEFAULT_STATE, q0: preset.q0, q1: preset.q1, t };
        for (const view of [...eq5Panel(state), ...eq6Panel(state)])
          for (const tex of [view.symbolic, view.substituted])
            expect(() => assertTex(tex), `${view.id} at t = ${t}: ${tex}`).not.toThrow();
      }
    });
});
