/**
 * One benchmark child process: times one library's operations on the shared seeded inputs and
 * prints `{ library, results: { op: nsPerOp } }` as JSON. Run by ./run.ts, one process per library,
 * so that JIT state and inline caches never leak from one library into another.
 *
 * Usage: node --import tsx bench/math/worker.ts <ours|three|gl-matrix|ours-batch|inline-batch> [operation]
 */
import { COUNT, makeInputs, makeVectorBatch } from './inputs';

type Case = () => number;

const WARMUP_MS = 300;
// Many short samples rather than a few long ones: on a shared machine a sample that the scheduler
// interrupts is an outlier, and with samples far shorter than a time slice (~0.25 ms here) only a
// few are hit, so the median stays the cost of the code rather than of the machine's load.
const SAMPLES = 401;
const TARGET_SAMPLE_MS = 0.25;

/** Median ns per operation of `body`, which performs COUNT operations per call. */
function time(body: Case, opsPerCall = COUNT): number {
  let sink = 0;
  const warmEnd = performance.now() + WARMUP_MS;
  let calls = 0;
  while (performance.now() < warmEnd) {
    sink += body();
    calls++;
  }
  const perCallMs = WARMUP_MS / Math.max(1, calls);
  const reps = Math.max(1, Math.round(TARGET_SAMPLE_MS / perCallMs));
  const samples: number[] = [];
  for (let s = 0; s < SAMPLES; s++) {
    const t0 = process.hrtime.bigint();
    for (let k = 0; k < reps; k++) sink += body();
    const t1 = process.hrtime.bigint();
    samples.push(Number(t1 - t0) / (reps * opsPerCall));
  }
  if (Number.isNaN(sink)) console.error('sink is NaN'); // keeps the results observable
  samples.sort((a, b) => a - b);
  return samples[Math.floor(SAMPLES / 2)]!;
}

async function oursCases(): Promise<Record<string, Case>> {
  const M = await import('../../src/math/index');
  const inp = makeInputs();
  const raw = inp.raw.map(([w, x, y, z]) => M.quat(w!, x!, y!, z!));
  const a = inp.unitA.map(([w, x, y, z]) => M.quat(w!, x!, y!, z!));
  const b = inp.unitB.map(([w, x, y, z]) => M.quat(w!, x!, y!, z!));
  const v = inp.vectors.map(([x, y, z]) => M.vec3(x!, y!, z!));
  const e = inp.euler.map(([x, y, z]) => [x!, y!, z!] as [number, number, number]);
  const ts = inp.ts;
  const mOut = new Float64Array(9);
  return {
    multiply: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.multiply(raw[i]!, a[i]!).w;
      return s;
    },
    rotateVector: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.rotateVector(a[i]!, v[i]!).x;
      return s;
    },
    slerp: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.slerp(a[i]!, b[i]!, ts[i]!).w;
      return s;
    },
    toMatrix: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.toMatrix(a[i]!)[4];
      return s;
    },
    'toMatrix (out)': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.toMatrix(a[i]!, mOut)[4]!;
      return s;
    },
    'fromEuler XYZ': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.fromEuler(e[i]!, 'XYZ').w;
      return s;
    },
    normalize: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += M.normalize(raw[i]!).w;
      return s;
    },
  };
}

async function threeCases(): Promise<Record<string, Case>> {
  const { Quaternion, Vector3, Matrix4, Euler } = await import('three');
  const inp = makeInputs();
  const raw = inp.raw.map(([w, x, y, z]) => new Quaternion(x, y, z, w));
  const a = inp.unitA.map(([w, x, y, z]) => new Quaternion(x, y, z, w));
  const b = inp.unitB.map(([w, x, y, z]) => new Quaternion(x, y, z, w));
  const v = inp.vectors.map(([x, y, z]) => new Vector3(x, y, z));
  const e = inp.euler.map(([x, y, z]) => new Euler(x, y, z, 'XYZ'));
  const ts = inp.ts;
  const q = new Quaternion();
  const out = new Vector3();
  const m = new Matrix4();
  return {
    multiply: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += q.multiplyQuaternions(raw[i]!, a[i]!).w;
      return s;
    },
    rotateVector: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += out.copy(v[i]!).applyQuaternion(a[i]!).x;
      return s;
    },
    slerp: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += q.slerpQuaternions(a[i]!, b[i]!, ts[i]!).w;
      return s;
    },
    toMatrix: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += m.makeRotationFromQuaternion(a[i]!).elements[5]!;
      return s;
    },
    'toMatrix (out)': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += m.makeRotationFromQuaternion(a[i]!).elements[5]!;
      return s;
    },
    'fromEuler XYZ': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += q.setFromEuler(e[i]!).w;
      return s;
    },
    normalize: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += q.copy(raw[i]!).normalize().w;
      return s;
    },
  };
}

async function glCases(): Promise<Record<string, Case>> {
  const { quat, vec3, mat3 } = await import('gl-matrix');
  const inp = makeInputs();
  // gl-matrix's own default storage (Float32Array), as its users have it.
  const mk = ([w, x, y, z]: number[]) => quat.fromValues(x!, y!, z!, w!);
  const raw = inp.raw.map(mk);
  const a = inp.unitA.map(mk);
  const b = inp.unitB.map(mk);
  const v = inp.vectors.map(([x, y, z]) => vec3.fromValues(x!, y!, z!));
  const deg = 180 / Math.PI;
  const e = inp.euler.map(([x, y, z]) => [x! * deg, y! * deg, z! * deg]);
  const ts = inp.ts;
  const q = quat.create();
  const out = vec3.create();
  const m = mat3.create();
  return {
    multiply: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += quat.multiply(q, raw[i]!, a[i]!)[3]!;
      return s;
    },
    rotateVector: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += vec3.transformQuat(out, v[i]!, a[i]!)[0]!;
      return s;
    },
    slerp: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += quat.slerp(q, a[i]!, b[i]!, ts[i]!)[3]!;
      return s;
    },
    toMatrix: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += mat3.fromQuat(m, a[i]!)[4]!;
      return s;
    },
    'toMatrix (out)': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += mat3.fromQuat(m, a[i]!)[4]!;
      return s;
    },
    'fromEuler XYZ': () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) {
        const k = e[i]!;
        s += quat.fromEuler(q, k[0]!, k[1]!, k[2]!, 'xyz')[3]!;
      }
      return s;
    },
    normalize: () => {
      let s = 0;
      for (let i = 0; i < COUNT; i++) s += quat.normalize(q, raw[i]!)[3]!;
      return s;
    },
  };
}

export const BATCH = 10000;

async function batchCases(library: 'ours' | 'inline'): Promise<Record<string, Case>> {
  const src = makeVectorBatch(BATCH);
  const dst = new Float64Array(src.length);
  const [w, x, y, z] = makeInputs().unitA[0]!;
  if (library === 'ours') {
    const M = await import('../../src/math/index');
    const q = M.quat(w!, x!, y!, z!);
    return {
      rotateVectors: () => M.rotateVectors(q, src, dst)[7]!,
    };
  }
  const q = { w: w!, x: x!, y: y!, z: z! };
  return {
    // The practical limit: the rotation matrix hoisted by hand and a plain indexed loop.
    rotateVectors: () => {
      const xx = q.x * q.x,
        yy = q.y * q.y,
        zz = q.z * q.z,
        ww = q.w * q.w;
      const xy = q.x * q.y,
        xz = q.x * q.z,
        yz = q.y * q.z,
        wx = q.w * q.x,
        wy = q.w * q.y,
        wz = q.w * q.z;
      const m00 = ww + xx - yy - zz,
        m01 = 2 * (xy - wz),
        m02 = 2 * (xz + wy);
      const m10 = 2 * (xy + wz),
        m11 = ww - xx + yy - zz,
        m12 = 2 * (yz - wx);
      const m20 = 2 * (xz - wy),
        m21 = 2 * (yz + wx),
        m22 = ww - xx - yy + zz;
      const n = src.length;
      for (let i = 0; i < n; i += 3) {
        const vx = src[i]!,
          vy = src[i + 1]!,
          vz = src[i + 2]!;
        dst[i] = m00 * vx + m01 * vy + m02 * vz;
        dst[i + 1] = m10 * vx + m11 * vy + m12 * vz;
        dst[i + 2] = m20 * vx + m21 * vy + m22 * vz;
      }
      return dst[7]!;
    },
  };
}

async function main(): Promise<void> {
  const library = process.argv[2];
  let cases: Record<string, Case>;
  let opsPerCall = COUNT;
  if (library === 'ours') cases = await oursCases();
  else if (library === 'three') cases = await threeCases();
  else if (library === 'gl-matrix') cases = await glCases();
  else if (library === 'ours-batch' || library === 'inline-batch') {
    cases = await batchCases(library === 'ours-batch' ? 'ours' : 'inline');
    opsPerCall = BATCH;
  } else {
    throw new Error(
      `unknown library "${library}": use ours, three, gl-matrix, ours-batch or inline-batch`,
    );
  }
  // Optional third argument: run only that operation (run.ts measures one operation of one
  // library per process, so that the peers are timed back to back under the same machine load).
  const only = process.argv[3];
  const results: Record<string, number> = {};
  for (const [name, body] of Object.entries(cases)) {
    if (only === undefined || only === name) results[name] = time(body, opsPerCall);
  }
  process.stdout.write(JSON.stringify({ library, results }));
}

void main();
