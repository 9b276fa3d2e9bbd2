/**
 * The algebra lesson's state and URL schema: three quaternions q, r, s (the names of Thm 2.1.1) and
 * the Table 1 entry the student picked. The scene, the table, the readout and the panels are all
 * views of one `AlgebraState`.
 */
import { cross, length, multiply, norm, quat, sub, vectorPart } from '../../math';
import type { Quat } from '../../math';
import { enumParam, intParam, quatParam } from '../../ui/url-state';
import { STEP_TOTAL } from './derive';

export const IMAGINARY = ['i', 'j', 'k'] as const;
export type Imaginary = (typeof IMAGINARY)[number];
export const CELLS = ['ii', 'ij', 'ik', 'ji', 'jj', 'jk', 'ki', 'kj', 'kk'] as const;
export type Cell = (typeof CELLS)[number];

export interface AlgebraState {
  readonly q: Quat;
  readonly r: Quat;
  readonly s: Quat;
  /** Table 1 entry, row then column: `ki` is k·i. */
  readonly cell: Cell;
  /** How far the walk through ij = k and ji = −k has gone, from 1 (see ./derive). */
  readonly step: number;
}

/** The paper's addition example (§2.1): (1 + 2i + 3j + 4k) + (−2 + 3i − j + 4k). */
export const DEFAULT_Q: Quat = quat(1, 2, 3, 4);
export const DEFAULT_R: Quat = quat(-2, 3, -1, 4);
export const DEFAULT_S: Quat = quat(0.5, -1, 2, 0);

export const schema = {
  q: quatParam({ default: DEFAULT_Q }),
  r: quatParam({ default: DEFAULT_R }),
  s: quatParam({ default: DEFAULT_S }),
  cell: enumParam(CELLS, 'ki'),
  step: intParam({ default: 1, min: 1, max: STEP_TOTAL }),
};

export const DEFAULT_STATE: AlgebraState = {
  q: DEFAULT_Q,
  r: DEFAULT_R,
  s: DEFAULT_S,
  cell: 'ki',
  step: 1,
};

export function cellParts(cell: Cell): { row: Imaginary; col: Imaginary } {
  return { row: cell[0] as Imaginary, col: cell[1] as Imaginary };
}

export const UNIT: Readonly<Record<'1' | Imaginary, Quat>> = {
  '1': quat(1, 0, 0, 0),
  i: quat(0, 1, 0, 0),
  j: quat(0, 0, 1, 0),
  k: quat(0, 0, 0, 1),
};

/**
 * Whether q and r commute, and by how much they fail to: qr − rq = 2 (V q × V r), so they commute
 * exactly when their vector parts are parallel (or one of them is zero).
 */
export function commutator(q: Quat, r: Quat): { difference: Quat; commute: boolean } {
  const difference = sub(multiply(q, r), multiply(r, q));
  const size = Math.max(1, norm(q) * norm(r));
  return { difference, commute: norm(difference) <= 1e-12 * size };
}

/** The eight elements of the quaternion group Q8, named. */
export const Q8: readonly { readonly name: string; readonly q: Quat }[] = [
  { name: '1', q: quat(1, 0, 0, 0) },
  { name: '−1', q: quat(-1, 0, 0, 0) },
  { name: 'i', q: quat(0, 1, 0, 0) },
  { name: '−i', q: quat(0, -1, 0, 0) },
  { name: 'j', q: quat(0, 0, 1, 0) },
  { name: '−j', q: quat(0, 0, -1, 0) },
  { name: 'k', q: quat(0, 0, 0, 1) },
  { name: '−k', q: quat(0, 0, 0, -1) },
];

/** Ordered pairs (a, b) of Q8 with ab = ba, counted with the math module's product. */
export function commutingPairsInQ8(): number {
  let count = 0;
  for (const a of Q8) for (const b of Q8) if (commutator(a.q, b.q).commute) count += 1;
  return count;
}

/** The vector parts' lengths, used to scale the scene and to explain commuting pairs. */
export function vectorLength(q: Quat): number {
  return length(vectorPart(q));
}

/** True when the vector parts are parallel (or one is zero): exactly the commuting pairs. */
export function parallelVectorParts(q: Quat, r: Quat): boolean {
  const c = length(cross(vectorPart(q), vectorPart(r)));
  return c <= 1e-12 * Math.max(1, vectorLength(q) * vectorLength(r));
}

export interface Preset {
  readonly id: string;
  readonly label: string;
  readonly apply: (s: AlgebraState) => AlgebraState;
}

export const PRESETS: readonly Preset[] = [
  {
    id: 'paper',
    label: 'Paper’s example',
    apply: (s) => ({ ...s, q: DEFAULT_Q, r: DEFAULT_R, s: DEFAULT_S }),
  },
  {
    id: 'commute',
    label: 'A pair that commutes',
    // Parallel vector parts: r's is −q's, scaled.
    apply: (s) => ({ ...s, q: DEFAULT_Q, r: quat(3, -1, -1.5, -2) }),
  },
  {
    id: 'zero',
    label: 'q = 0 (cancellation)',
    apply: (s) => ({ ...s, q: quat(0, 0, 0, 0), r: quat(1, 2, 0, 0), s: quat(0, 0, 3, 1) }),
  },
];
