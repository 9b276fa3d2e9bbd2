/**
 * Seeded benchmark inputs, identical in every child process: plain numbers that each library then
 * wraps in its own types before timing starts.
 */
export const SEED = 20261214;
export const COUNT = 1024;

/** mulberry32: a small, fast, well-mixed 32-bit PRNG, so every process sees the same inputs. */
export function rng(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

export interface Inputs {
  /** Non-unit quaternions [w, x, y, z], components in [-2, 2]. */
  raw: number[][];
  /** Unit quaternions [w, x, y, z]. */
  unitA: number[][];
  unitB: number[][];
  /** Vectors [x, y, z], components in [-10, 10]. */
  vectors: number[][];
  /** Interpolation parameters in [0, 1]. */
  ts: number[];
  /** Euler angles [x, y, z] in radians, in [-π, π]. */
  euler: number[][];
}

export function makeInputs(): Inputs {
  const r = rng(SEED);
  const u = () => 2 * r() - 1;
  const unit = () => {
    for (;;) {
      const q = [u(), u(), u(), u()];
      const n = Math.hypot(...q);
      if (n > 0.1 && n <= 1) return q.map((c) => c / n);
    }
  };
  const inputs: Inputs = { raw: [], unitA: [], unitB: [], vectors: [], ts: [], euler: [] };
  for (let i = 0; i < COUNT; i++) {
    inputs.raw.push([2 * u(), 2 * u(), 2 * u(), 2 * u()]);
    inputs.unitA.push(unit());
    inputs.unitB.push(unit());
    inputs.vectors.push([10 * u(), 10 * u(), 10 * u()]);
    inputs.ts.push(r());
    inputs.euler.push([Math.PI * u(), Math.PI * u(), Math.PI * u()]);
  }
  return inputs;
}

/** Vectors for the batch kernel: `n` xyz triples. */
export function makeVectorBatch(n: number): Float64Array {
  const r = rng(SEED + 1);
  const a = new Float64Array(3 * n);
  for (let i = 0; i < a.length; i++) a[i] = 20 * r() - 10;
  return a;
}
