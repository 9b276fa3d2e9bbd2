/**
 * The paper's §4.2.1 MATLAB listing as data: its lines (with the iteration count and the active
 * switch substituted), the order in which MATLAB executes them (for the highlighted line), and the
 * "Copy as MATLAB" / "Copy as NumPy/SciPy" exports. Pure: strings and numbers only.
 */
import type { Quat } from '../../math';

export interface ListingOptions {
  /** The listing's `iterations`, 2 to 100. */
  readonly iterations: number;
  /** Active rotation: replace `quatrotate(qi, r)` by `quatrotate(quatconj(qi), r)`, i.e. `qi r qi*`. */
  readonly active: boolean;
}

/** Line indexes of the statements the trace and the highlight refer to. */
export const LINE = {
  v: 0,
  iterations: 1,
  p: 2,
  q: 3,
  quat2eul: 4,
  pn: 6,
  qn: 7,
  qi: 8,
  plotInitial: 9,
  grid: 10,
  hold: 11,
  rInit: 12,
  for: 13,
  rotate: 14,
  plotLoop: 15,
  end: 16,
  rotate3d: 17,
} as const;

/** The listing exactly as the paper prints it (its `for … end` re-joined), 18 lines. */
export function listingLines(options: ListingOptions): string[] {
  return [
    'v = [1 .5 1]; % vector',
    `iterations = ${options.iterations};`,
    'p = [1 0 0 0]; % initial quaternion, does not rotate',
    'q = [1 0 1 0]; % Random Quaternion',
    'quat2eul(q) %Makes visualization easier, return euler angles in ZYX',
    '',
    'pn = quatnormalize(p); % normalization to unit quaternions',
    'qn = quatnormalize(q);',
    "qi = quatinterp(pn,qn,1/iterations,'slerp'); % performs interpolation between extremes",
    'plot3([0 v(1)], [0 v(2)], [0 v(3)]); % plot initial vector',
    'grid on;',
    'hold on;',
    "r = quatrotate(p,v); % doesn't rotate, but initializes r",
    'for i = 1:iterations % loops over iterations and applies rotation about quaternion',
    options.active
      ? '    r = quatrotate(quatconj(qi), r); % active: qi r qi*, not the paper'
      : '    r = quatrotate(qi, r);',
    '    plot3([0 r(1)], [0 r(2)], [0 r(3)]);',
    'end',
    'rotate3d; % allows for click and drag in 3d plot',
  ];
}

/** One statement as MATLAB executes it. */
export interface TraceStep {
  /** Index into `listingLines`. */
  readonly line: number;
  /** How many vectors the figure shows after this statement (0 until the first plot3). */
  readonly vectors: number;
  /** The loop counter i during the loop, else 0. */
  readonly i: number;
  /** True once `quat2eul(q)` has printed its answer. */
  readonly printedEul: boolean;
  /** Which vector r holds after this statement (index into the replay's vectors), −1 before r exists. */
  readonly r: number;
}

/**
 * The execution order of the listing for `iterations` passes of the loop:
 * 12 statements before the loop, then `for`, the rotation and the plot for each i, then `rotate3d`.
 * Blank lines and `end` are not statements and are never highlighted.
 */
export function buildTrace(iterations: number): TraceStep[] {
  const steps: TraceStep[] = [];
  const before = [
    LINE.v,
    LINE.iterations,
    LINE.p,
    LINE.q,
    LINE.quat2eul,
    LINE.pn,
    LINE.qn,
    LINE.qi,
    LINE.plotInitial,
    LINE.grid,
    LINE.hold,
    LINE.rInit,
  ];
  let vectors = 0;
  let printedEul = false;
  let r = -1;
  for (const line of before) {
    if (line === LINE.plotInitial) vectors = 1;
    if (line === LINE.quat2eul) printedEul = true;
    if (line === LINE.rInit) r = 0;
    steps.push({ line, vectors, i: 0, printedEul, r });
  }
  for (let i = 1; i <= iterations; i++) {
    steps.push({ line: LINE.for, vectors, i, printedEul, r: i - 1 });
    steps.push({ line: LINE.rotate, vectors, i, printedEul, r: i });
    vectors += 1;
    steps.push({ line: LINE.plotLoop, vectors, i, printedEul, r: i });
  }
  steps.push({ line: LINE.rotate3d, vectors, i: iterations, printedEul, r: iterations });
  return steps;
}

/** A number as MATLAB or Python source: up to 10 significant digits, no exponent for ordinary sizes. */
export function sourceNumber(value: number): string {
  if (Object.is(value, -0) || Math.abs(value) < 1e-15) return '0';
  return Number(value.toPrecision(10)).toString();
}

function matlabQuat(q: Quat): string {
  return `[${[q.w, q.x, q.y, q.z].map(sourceNumber).join(' ')}]`;
}

function pythonQuat(q: Quat): string {
  return `[${[q.w, q.x, q.y, q.z].map(sourceNumber).join(', ')}]`;
}

export interface ExportOptions extends ListingOptions {
  /** The lesson's current keyframes. */
  readonly q0: Quat;
  readonly q1: Quat;
  /** The lesson's shortest-path switch: flip q1 to −q1 when q0·q1 < 0 before interpolating. */
  readonly shortest: boolean;
}

/**
 * Runnable MATLAB (R2019a+, Aerospace Toolbox for quatrotate/quatinterp, Robotics or Navigation
 * Toolbox for quat2eul): the paper's listing as shown, then the lesson's keyframes interpolated
 * with the same functions.
 */
export function matlabExport(options: ExportOptions): string {
  const lines = listingLines(options);
  return [
    "% Quaternion Lab, slerp lesson: the paper's listing (Turner 2017, section 4.2.1), as replayed.",
    '% Needs the Aerospace Toolbox (quatnormalize, quatinterp, quatrotate) and the Robotics or',
    '% Navigation Toolbox (quat2eul). quatrotate is a passive (frame) rotation: n = q^-1 [0 r] q.',
    ...lines.map((line) =>
      line === 'rotate3d; % allows for click and drag in 3d plot' ? 'axis equal;' : line,
    ),
    'disp(r) % the final vector',
    '',
    "% The lesson's keyframes (scalar first [w x y z]), interpolated with quatinterp and turned",
    "% actively (q v q*, as in the lesson's scene) at t = 0, 1/iterations, ..., 1.",
    `q0 = quatnormalize(${matlabQuat(options.q0)});`,
    `q1 = quatnormalize(${matlabQuat(options.q1)});`,
    ...(options.shortest
      ? ['if dot(q0, q1) < 0, q1 = -q1; end % shortest path: -q1 is the same rotation']
      : ['% shortest path is off: q1 is used as given, so q0*q1 < 0 takes the long arc']),
    'figure; grid on; hold on;',
    'for k = 0:iterations',
    "    qk = quatinterp(q0, q1, k/iterations, 'slerp');",
    '    rk = quatrotate(quatconj(qk), v); % active rotation qk v qk*',
    '    plot3([0 rk(1)], [0 rk(2)], [0 rk(3)]);',
    'end',
    'axis equal; rotate3d;',
    '',
  ].join('\n');
}

/**
 * Runnable Python (NumPy; SciPy for the Euler angles): MATLAB's functions written out with the
 * Aerospace Toolbox semantics, the paper's loop, then the lesson's keyframes. Prints the same
 * numbers as the lesson.
 */
export function pythonExport(options: ExportOptions): string {
  const n = options.iterations;
  return [
    "# Quaternion Lab, slerp lesson: the paper's MATLAB listing (Turner 2017, section 4.2.1) in NumPy.",
    '# Quaternions are scalar first [w, x, y, z], as in MATLAB and the paper.',
    'import numpy as np',
    'from scipy.spatial.transform import Rotation',
    '',
    'np.set_printoptions(precision=12, suppress=True)',
    '',
    'def quatnormalize(q):',
    '    q = np.asarray(q, dtype=float)',
    '    return q / np.linalg.norm(q)',
    '',
    'def quatmultiply(a, b):',
    '    a0, a1, a2, a3 = a',
    '    b0, b1, b2, b3 = b',
    '    return np.array([a0*b0 - a1*b1 - a2*b2 - a3*b3,',
    '                     a0*b1 + a1*b0 + a2*b3 - a3*b2,',
    '                     a0*b2 - a1*b3 + a2*b0 + a3*b1,',
    '                     a0*b3 + a1*b2 - a2*b1 + a3*b0])',
    '',
    'def quatconj(q):',
    '    return np.asarray(q, dtype=float) * np.array([1.0, -1.0, -1.0, -1.0])',
    '',
    'def quatrotate(q, r):',
    '    """MATLAB quatrotate: a passive (frame) rotation, n = q^-1 [0 r] q."""',
    '    q = quatnormalize(q)',
    '    return quatmultiply(quatmultiply(quatconj(q), np.r_[0.0, r]), q)[1:]',
    '',
    'def quatinterp_slerp(p, q, f):',
    '    """MATLAB quatinterp(p, q, f, \'slerp\'): p (p^-1 q)^f, with no shortest-path flip."""',
    '    d = quatmultiply(quatconj(p), q)  # p^-1 q for a unit p',
    '    s = np.linalg.norm(d[1:])',
    '    theta = np.arctan2(s, d[0])  # principal angle in [0, pi]',
    '    axis = d[1:] / s if s > 0 else np.array([1.0, 0, 0])',
    '    return quatmultiply(p, np.r_[np.cos(f * theta), np.sin(f * theta) * axis])',
    '',
    'def quat2eul(q):',
    '    """MATLAB quat2eul(q), default \'ZYX\': [z y x] angles in radians."""',
    '    w, x, y, z = quatnormalize(q)',
    "    return Rotation.from_quat([x, y, z, w]).as_euler('ZYX')",
    '',
    'v = np.array([1, .5, 1])  # vector',
    `iterations = ${n}`,
    'p = np.array([1.0, 0, 0, 0])  # initial quaternion, does not rotate',
    'q = np.array([1.0, 0, 1, 0])  # the paper\'s "random" quaternion',
    "print('quat2eul(q) =', quat2eul(q))  # [0, pi/2, 0]: exactly the ZYX gimbal lock",
    'pn = quatnormalize(p)',
    'qn = quatnormalize(q)',
    'qi = quatinterp_slerp(pn, qn, 1 / iterations)',
    'r = quatrotate(p, v)  # does not rotate, but initialises r',
    'vectors = [r]',
    'for i in range(iterations):',
    options.active
      ? '    r = quatrotate(quatconj(qi), r)  # active: qi r qi*, not the paper'
      : '    r = quatrotate(qi, r)',
    '    vectors.append(r)',
    "print('final r =', np.round(r, 12))",
    '',
    "# The lesson's keyframes, interpolated and turned actively (q v q*) at t = 0, 1/iterations, ..., 1.",
    `q0 = quatnormalize(${pythonQuat(options.q0)})`,
    `q1 = quatnormalize(${pythonQuat(options.q1)})`,
    ...(options.shortest
      ? ['if np.dot(q0, q1) < 0:', '    q1 = -q1  # shortest path: -q1 is the same rotation']
      : ['# shortest path is off: q1 is used as given, so q0.q1 < 0 takes the long arc']),
    'trail = [quatrotate(quatconj(quatinterp_slerp(q0, q1, k / iterations)), v) for k in range(iterations + 1)]',
    "print('lesson trail ends at', np.round(trail[-1], 12))",
    '',
    'try:',
    '    import matplotlib.pyplot as plt',
    "    ax = plt.figure().add_subplot(projection='3d')",
    '    for r in vectors:',
    '        ax.plot([0, r[0]], [0, r[1]], [0, r[2]])',
    '    ax.set_xlabel("x"); ax.set_ylabel("y"); ax.set_zlabel("z")',
    '    plt.show()',
    'except ImportError:',
    '    pass',
    '',
  ].join('\n');
}
