/**
 * String snapshots of the TeX builders, one scenario per paper equation, named after it. Each
 * scenario uses round numbers so the snapshot can be read and checked by hand against the paper.
 * Every form (symbolic, substituted, printed) must also parse in KaTeX.
 */
import { describe, expect, it } from 'vitest';
import {
  axisAngleQuat,
  axisMatrix,
  def201,
  eq1,
  eq2,
  eq3,
  eq4,
  eq5,
  eq6,
  lockedR,
  properEulerR,
  table1,
  taitBryanR,
  thm211,
  thm221,
  thm222,
  type EquationView,
} from '../../src/equations';
import { quat, vec3 } from '../../src/math';
import { assertTex } from '../../src/ui/katex';

const deg = (d: number) => (d * Math.PI) / 180;
const h = Math.SQRT1_2;

const scenarios: [string, EquationView][] = [
  ['Def 2.0.1 with q = 1 + 2i + 3j + 4k', def201(quat(1, 2, 3, 4))],
  ['Eq 1', eq1()],
  ['Table 1 with the cell k·i', table1({ row: 'k', col: 'i' })],
  [
    'Thm 2.1.1 with q = 1 + i, r = j, s = k',
    thm211(quat(1, 1, 0, 0), quat(0, 0, 1, 0), quat(0, 0, 0, 1)),
  ],
  ['Thm 2.1.1 with q = 0 (E3)', thm211(quat(0, 0, 0, 0), quat(1, 2, 0, 0), quat(0, 0, 3, 1))],
  ['Eq 2 with q = i + 2j + 3k, r = 4i + 5j + 6k', eq2(vec3(1, 2, 3), vec3(4, 5, 6))],
  ['Eq 3 with q = i, r = j', eq3(vec3(1, 0, 0), vec3(0, 1, 0))],
  ['Eq 3 with q = i + 2j + 3k, r = −2i + j + 0.5k', eq3(vec3(1, 2, 3), vec3(-2, 1, 0.5))],
  ['Eq 4 with q = i + 2j + 3k, r = −2i + j + 0.5k', eq4(vec3(1, 2, 3), vec3(-2, 1, 0.5))],
  ['Thm 2.2.1 with q = 1 + i + j + k', thm221(quat(1, 1, 1, 1))],
  ['Thm 2.2.2 with r = cos 45° + k sin 45°, q = i', thm222(quat(h, 0, 0, h), vec3(1, 0, 0))],
  ['§3.1 R_x(θ) at 30°', axisMatrix('x', deg(30))],
  ['§3.1 R_y(θ) at 30°', axisMatrix('y', deg(30))],
  ['§3.1 R_z(θ) at 30° (E7)', axisMatrix('z', deg(30))],
  ['§3.1 axis–angle quaternion, 90° about z (E8)', axisAngleQuat(vec3(0, 0, 1), deg(90))],
  ['§3.2 R at (φ, θ, ψ) = (30°, 50°, 70°) (E9)', properEulerR(deg(30), deg(50), deg(70))],
  ['§4.1 R at (α, β, γ) = (40°, 30°, 20°) (E10)', taitBryanR(deg(40), deg(30), deg(20))],
  ['§4.1 R at β = π/2 with α = 20°, γ = 30° (E11)', lockedR(deg(20), deg(30))],
  ['Eq 5 from 1 to j at t = 0.25', eq5(quat(1, 0, 0, 0), quat(h, 0, h, 0), 0.25)],
  ['Eq 6 from 1 to j at t = 0.25', eq6(quat(1, 0, 0, 0), quat(h, 0, h, 0), 0.25)],
];

describe('TeX builders', () => {
  for (const [name, view] of scenarios) {
    it(name, () => {
      const forms = {
        symbolic: view.symbolic,
        substituted: view.substituted,
        ...(view.erratum
          ? {
              printedNote: view.erratum.printedNote,
              printedSymbolic: view.erratum.printed.symbolic,
              printedSubstituted: view.erratum.printed.substituted,
            }
          : {}),
      };
      for (const tex of Object.values(forms)) expect(() => assertTex(tex)).not.toThrow();
      expect(forms).toMatchSnapshot();
    });
  }

  it('label every equation with its name in the paper', () => {
    expect(scenarios.map(([, v]) => v.label)).toEqual([
      'Def 2.0.1',
      'Eq 1',
      'Table 1',
      'Thm 2.1.1',
      'Thm 2.1.1',
      'Eq 2',
      'Eq 3',
      'Eq 3',
      'Eq 4',
      'Thm 2.2.1',
      'Thm 2.2.2',
      '§3.1 R_x(θ)',
      '§3.1 R_y(θ)',
      '§3.1 R_z(θ)',
      '§3.1 axis–angle',
      '§3.2 R',
      '§4.1 R',
      '§4.1 R, β = π/2',
      'Eq 5',
      'Eq 6',
    ]);
  });

  it('show the erratum of every equation ERRATA.md corrects', () => {
    const ids = Object.fromEntries(scenarios.map(([, v]) => [v.label, v.erratum?.id]));
    expect(ids).toMatchObject({
      'Def 2.0.1': 'E1',
      'Table 1': 'E2',
      'Thm 2.1.1': 'E3',
      'Eq 3': 'E6',
      '§3.1 R_z(θ)': 'E7',
      '§3.1 axis–angle': 'E8',
      '§3.2 R': 'E9',
      '§4.1 R': 'E10',
      '§4.1 R, β = π/2': 'E11',
    });
  });
});
