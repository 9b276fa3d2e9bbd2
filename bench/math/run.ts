/**
 * `npm run bench`: the math module against three.js's Quaternion and gl-matrix's quat.
 *
 * Each library runs in its own child process (fresh JIT, no shared inline caches) on the same
 * seeded inputs (./inputs.ts), with a warm-up, 401 short timed samples and the median taken. This
 * repeats ROUNDS times (`--rounds=N`, or BENCH_ROUNDS; default 3) and the best median of each
 * operation is kept, which filters out noise from other work on the machine. The table gives median
 * ns/op and the ratio of ours to the fastest peer (≤ 1.0 means ours is at least as fast), both from
 * those best medians and as the median over the rounds of each round's own ratio (the libraries of
 * one round run back to back, so a round's ratio compares them under the same load).
 *
 * Usage: npm run bench [-- --rounds=5]
 */
import { execFileSync } from 'node:child_process';
import { fileURLToPath } from 'node:url';

const roundsArg = process.argv.find((arg) => arg.startsWith('--rounds='));
const ROUNDS = Number(roundsArg?.slice('--rounds='.length) ?? process.env.BENCH_ROUNDS ?? 3);
if (!Number.isInteger(ROUNDS) || ROUNDS < 1) throw new Error(`rounds must be a positive integer`);
const worker = fileURLToPath(new URL('./worker.ts', import.meta.url));
const OPS = [
  'multiply',
  'rotateVector',
  'slerp',
  'toMatrix',
  'toMatrix (out)',
  'fromEuler XYZ',
  'normalize',
];
const PEERS = ['ours', 'three', 'gl-matrix'] as const;
type Library = (typeof PEERS)[number] | 'ours-batch' | 'inline-batch';

function runChild(library: Library): Record<string, number> {
  const out = execFileSync(process.execPath, ['--import', 'tsx', worker, library], {
    encoding: 'utf8',
    stdio: ['ignore', 'pipe', 'inherit'],
  });
  return (JSON.parse(out) as { results: Record<string, number> }).results;
}

// best[library][op] = lowest median over the rounds. The processes run back to back, in an order
// that rotates every round, so that machine load affects the libraries alike.
// byRound[round][library][op] = that round's median, for the per-round ratios.
const best: Record<string, Record<string, number>> = {};
const byRound: Record<string, Record<string, number>>[] = [];
const LIBRARIES: Library[] = [...PEERS, 'ours-batch', 'inline-batch'];
for (let round = 0; round < ROUNDS; round++) {
  const thisRound: Record<string, Record<string, number>> = {};
  for (let k = 0; k < LIBRARIES.length; k++) {
    const library = LIBRARIES[(k + round) % LIBRARIES.length]!;
    const slot = (best[library] ??= {});
    const results = runChild(library);
    thisRound[library] = results;
    for (const [op, ns] of Object.entries(results)) slot[op] = Math.min(slot[op] ?? Infinity, ns);
  }
  byRound.push(thisRound);
  process.stderr.write(`round ${round + 1}/${ROUNDS} done\n`);
}

const median = (xs: number[]) => {
  const s = [...xs].sort((x, y) => x - y);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
};
/** Each round's ratio of ours to the fastest peer for `op`, in round order. */
const roundRatios = (op: string) =>
  byRound.map(
    (r) => r.ours![op]! / Math.min(r.three![op] ?? Infinity, r['gl-matrix']![op] ?? Infinity),
  );

const fmt = (ns: number | undefined) => (ns === undefined ? '-' : ns.toFixed(2));
const pad = (s: string, n: number) => s.padStart(n);
const ops = OPS;
const header = `| operation       | ours ns/op | three ns/op | gl-matrix ns/op | ratio ours / fastest peer | median per-round ratio |`;
const lines = [
  header,
  '|-----------------|-----------:|------------:|----------------:|--------------------------:|-----------------------:|',
];
for (const op of ops) {
  const ours = best.ours![op]!;
  const three = best.three![op];
  const gl = best['gl-matrix']![op];
  const fastest = Math.min(three ?? Infinity, gl ?? Infinity);
  lines.push(
    `| ${op.padEnd(15)} | ${pad(fmt(ours), 10)} | ${pad(fmt(three), 11)} | ${pad(fmt(gl), 15)} | ${pad((ours / fastest).toFixed(2), 25)} | ${pad(median(roundRatios(op)).toFixed(2), 22)} |`,
  );
}
console.log(
  `\nQuaternion ops: median ns/op, best of ${ROUNDS} rounds, 1024 seeded inputs, one process per library`,
);
console.log(lines.join('\n'));
console.log(
  `\nPer-round ratio ours / fastest peer, round by round (the rounds interleave the libraries)`,
);
for (const op of ops) {
  console.log(
    `| ${op.padEnd(15)} | ${roundRatios(op)
      .map((r) => r.toFixed(3))
      .join(' | ')} |`,
  );
}

const batchOurs = best['ours-batch']!.rotateVectors!;
const batchInline = best['inline-batch']!.rotateVectors!;
console.log(`\nBatch kernel: ns per vector, 10000 xyz triples in a Float64Array`);
console.log('| kernel                              | ns/vector | ratio to inlined loop |');
console.log('|-------------------------------------|----------:|----------------------:|');
console.log(
  `| rotateVectors(q, src, out)          | ${pad(fmt(batchOurs), 9)} | ${pad((batchOurs / batchInline).toFixed(2), 21)} |`,
);
console.log(
  `| hand-inlined Float64Array loop      | ${pad(fmt(batchInline), 9)} | ${pad('1.00', 21)} |`,
);
