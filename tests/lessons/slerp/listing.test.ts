/// <reference types="node" />
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { quat } from '../../../src/math';
import {
  quatinterp,
  quatnormalize,
  quatrotate,
  quat2eul,
  replayPaperListing,
} from '../../../src/math/matlab';
import { buildPath } from '../../../src/lessons/slerp/paths';
import {
  LINE,
  buildTrace,
  listingLines,
  matlabExport,
  pythonExport,
} from '../../../src/lessons/slerp/listing';

const close = (a: readonly number[], b: readonly number[], tol = 1e-12) =>
  a.length === b.length && a.every((x, i) => Math.abs(x - b[i]!) <= tol);

describe('the paper’s MATLAB listing, replayed', () => {
  it('ends at [-1, 0.5, 1] after 100 iterations, because quatrotate is passive', () => {
    const replay = replayPaperListing(100);
    expect(close(replay.final, [-1, 0.5, 1], 1e-12)).toBe(true);
    expect(replay.vectors).toHaveLength(101);
  });

  it('ends at [1, 0.5, -1] with the active rotation q r q*', () => {
    expect(close(replayPaperListing(100, { active: true }).final, [1, 0.5, -1], 1e-12)).toBe(true);
  });

  it('matches the listing run statement by statement with the MATLAB functions, for every iteration count', () => {
    for (let n = 2; n <= 100; n++) {
      const pn = quatnormalize([1, 0, 0, 0]);
      const qn = quatnormalize([1, 0, 1, 0]);
      const qi = quatinterp(pn, qn, 1 / n, 'slerp');
      let r = quatrotate([1, 0, 0, 0], [1, 0.5, 1]);
      const replay = replayPaperListing(n);
      expect(close(replay.vectors[0]!, r)).toBe(true);
      for (let i = 1; i <= n; i++) {
        r = quatrotate(qi, r);
        expect(close(replay.vectors[i]!, r)).toBe(true);
      }
      // Every tip stays on the circle y = 0.5 of radius √2 (a turn about y).
      for (const v of replay.vectors) {
        expect(v[1]).toBeCloseTo(0.5, 12);
        expect(Math.hypot(v[0]!, v[2]!)).toBeCloseTo(Math.SQRT2, 12);
      }
    }
  });

  it('prints quat2eul([1 0 1 0]) = [0 π/2 0], exactly the ZYX gimbal lock', () => {
    const eul = quat2eul([1, 0, 1, 0]);
    expect(eul[1]).toBeCloseTo(Math.PI / 2, 14);
    expect(Math.abs(eul[0])).toBeLessThan(1e-12);
    expect(Math.abs(eul[2])).toBeLessThan(1e-12);
  });
});

describe('listing lines and trace', () => {
  it('shows the paper’s 18 lines with the iteration count substituted', () => {
    const lines = listingLines({ iterations: 7, active: false });
    expect(lines).toHaveLength(18);
    expect(lines[LINE.iterations]).toBe('iterations = 7;');
    expect(lines[LINE.v]).toBe('v = [1 .5 1]; % vector');
    expect(lines[LINE.q]).toBe('q = [1 0 1 0]; % Random Quaternion');
    expect(lines[LINE.rotate]!.trim()).toBe('r = quatrotate(qi, r);');
    expect(listingLines({ iterations: 7, active: true })[LINE.rotate]).toContain(
      'quatrotate(quatconj(qi), r)',
    );
  });

  it('draws N + 1 vectors for N iterations: 2 iterations give the 3 vectors of Figure 6', () => {
    const two = buildTrace(2);
    expect(two.at(-1)!.vectors).toBe(3);
    expect(buildTrace(100).at(-1)!.vectors).toBe(101);
  });

  it('executes 12 statements, then for / rotate / plot per pass, then rotate3d, never highlighting blank lines or end', () => {
    const trace = buildTrace(5);
    expect(trace).toHaveLength(12 + 3 * 5 + 1);
    const lines = listingLines({ iterations: 5, active: false });
    for (const step of trace) {
      expect(lines[step.line]!.trim()).not.toBe('');
      expect(step.line).not.toBe(LINE.end);
    }
    expect(trace.filter((s) => s.line === LINE.rotate).map((s) => s.i)).toEqual([1, 2, 3, 4, 5]);
    // quat2eul prints before the first vector is drawn.
    const printed = trace.findIndex((s) => s.printedEul);
    const drawn = trace.findIndex((s) => s.vectors > 0);
    expect(printed).toBeLessThan(drawn);
    // r exists from `r = quatrotate(p,v)` on, and holds the i-th vector after the i-th rotation.
    expect(trace.find((s) => s.line === LINE.rInit)!.r).toBe(0);
    expect(
      trace
        .slice(
          0,
          trace.findIndex((s) => s.line === LINE.rInit),
        )
        .every((s) => s.r === -1),
    ).toBe(true);
    for (const s of trace.filter((s) => s.line === LINE.rotate)) expect(s.r).toBe(s.i);
    expect(trace.at(-1)!.r).toBe(5);
    // The vector count never decreases.
    for (let k = 1; k < trace.length; k++)
      expect(trace[k]!.vectors).toBeGreaterThanOrEqual(trace[k - 1]!.vectors);
  });
});

describe('exports', () => {
  const options = {
    iterations: 100,
    active: false,
    q0: quat(1, 0, 0, 0),
    q1: quat(Math.cos(1.2), 0, Math.sin(1.2), 0),
    shortest: true,
  };

  it('MATLAB export contains the listing as shown, the keyframes and the shortest-path flip', () => {
    const code = matlabExport(options);
    for (const line of listingLines(options).filter((l) => !l.startsWith('rotate3d')))
      expect(code).toContain(line);
    expect(code).toContain('q0 = quatnormalize([1 0 0 0]);');
    expect(code).toContain(
      `q1 = quatnormalize([${Number(Math.cos(1.2).toPrecision(10))} 0 ${Number(Math.sin(1.2).toPrecision(10))} 0]);`,
    );
    expect(code).toContain('if dot(q0, q1) < 0, q1 = -q1; end');
    expect(matlabExport({ ...options, shortest: false })).not.toContain('q1 = -q1');
  });

  // The export is run by a real python3 with NumPy and SciPy (matplotlib is optional: the
  // script plots only if it can import it). Without them the test is skipped, and says why.
  const python = spawnSync('python3', ['-c', 'import numpy, scipy'], { encoding: 'utf8' });
  const missing =
    python.error !== undefined
      ? `no python3 on the PATH: ${python.error.message}`
      : python.status !== 0
        ? `python3 cannot import them: ${python.stderr.trim().split('\n').at(-1) || `exit ${python.status}`}`
        : null;
  it('NumPy/SciPy export runs and prints the same numbers as the lesson', (ctx) => {
    ctx.skip(missing !== null, `skipped: python3 with NumPy and SciPy not found (${missing})`);
    const dir = mkdtempSync(join(tmpdir(), 'slerp-export-'));
    const run = (opts: typeof options) => {
      const file = join(dir, 'listing.py');
      writeFileSync(file, pythonExport(opts));
      return execFileSync('python3', [file], {
        encoding: 'utf8',
        env: { ...process.env, MPLBACKEND: 'Agg' },
      });
    };
    const parse = (text: string, label: string) => {
      const line = text.split('\n').find((l) => l.startsWith(label))!;
      return line.slice(label.length).replace(/[[\]]/g, ' ').trim().split(/\s+/).map(Number);
    };
    const passive = run(options);
    expect(close(parse(passive, 'final r ='), replayPaperListing(100).final, 1e-9)).toBe(true);
    expect(close(parse(passive, 'quat2eul(q) ='), quat2eul([1, 0, 1, 0]), 1e-9)).toBe(true);
    const end = buildPath('slerp', options.q0, options.q1, true).trail.slice(-3);
    expect(close(parse(passive, 'lesson trail ends at'), [...end], 1e-9)).toBe(true);
    const active = run({ ...options, active: true, iterations: 2 });
    expect(
      close(parse(active, 'final r ='), replayPaperListing(2, { active: true }).final, 1e-9),
    ).toBe(true);
  }, 30000);
});
