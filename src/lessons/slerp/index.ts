/**
 * `#/slerp`: §4.2 and §4.2.1 of the paper. Two key orientations, the orientation between them by
 * four methods (slerp, nlerp, raw lerp, Euler angles) with the trails of a body-fixed vector, the
 * angle-against-t chart, Eq 5 and Eq 6 live, the long arc and its fix, and the paper's MATLAB
 * listing replayed number for number. One state; every view is redrawn from it by `render()`.
 */
import { determinant, fromAxisAngle, negate, norm, normalize, toMatrix, toPolar } from '../../math';
import type { Quat, Vec3 } from '../../math';
import { createButton, createSelect, createSlider, createToggle, minus } from '../../ui/controls';
import { createAxisField } from '../../ui/axis-field';
import { mountEquationPanels } from '../../ui/equation-panel';
import { bindPunctuation, InlineTex } from '../../ui/math-text';
import { inlineMath } from '../../ui/prose';
import { createQuatField, type QuatField } from '../../ui/quat-field';
import { createLiveViews } from '../../ui/rest';
import { setText } from '../../ui/text';
import type { LessonContext, MountedLesson } from '../types';
import { createChart } from './chart';
import { eq5Panel, eq6Panel } from './equations';
import { createMatlabView } from './matlab-view';
import {
  buildChart,
  buildPath,
  effectiveKeys,
  interpolator,
  literalForms,
  type Interpolator,
  type MethodPath,
} from './paths';
import { createSceneView } from './scene';
import {
  fromUrl,
  METHOD_COLORS,
  METHOD_LABELS,
  METHODS,
  PRESETS,
  schema,
  toUrl,
  type Method,
  type SlerpState,
} from './state';
import './slerp.css';

const DEG = Math.PI / 180;
/** The t slider's step. */
const T_STEP = 0.001;
/** Seconds for t to run from 0 to 1 while playing: slow enough to watch the speeds differ. */
const PLAY_SECONDS = 4;

/** An element with `children`; each `m()` among them is rendered with the punctuation next to it. */
function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className?: string,
  ...children: (Node | string | InlineTex)[]
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  for (const child of bindPunctuation(children))
    node.append(typeof child === 'string' || child instanceof Node ? child : inlineMath(child));
  return node;
}

/** Inline KaTeX, drawn by the `el` it is a child of. */
function m(tex: string): InlineTex {
  return new InlineTex(tex);
}

/** A live number in the prose: a span whose text `render()` rewrites. */
function live(name: string): HTMLElement {
  const span = document.createElement('span');
  span.className = 'slerp-live';
  span.dataset.live = name;
  return span;
}

const fmt = (x: number, digits = 3): string =>
  minus(Math.abs(x) < 0.5 * 10 ** -digits ? (0).toFixed(digits) : x.toFixed(digits));
const fmtDeg = (x: number, digits = 0): string => `${fmt(x, digits)}°`;

/** The rotation angle (0°–360°, sign of w kept) and axis of a unit key, from its polar form. */
function keyAxisAngle(q: Quat): { axis: Vec3; angleDeg: number } {
  const polar = toPolar(q);
  return { axis: polar.axis, angleDeg: (2 * polar.angle) / DEG };
}

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, reducedMotion, embed } = context;
  let state: SlerpState = fromUrl(url.read(schema));
  const cleanups: (() => void)[] = [];

  stage.setView([4.1, 3.0, 2.6], [0, 0, 0.1]);
  const scene = createSceneView(stage);
  const chart = createChart();

  // Derived data: rebuilt when the keys or the switch change, not when t changes.
  let paths: MethodPath[] = [];
  let interps: Interpolator[] = [];
  let keysSignature = '';
  const rebuild = (): void => {
    const sig = `${state.q0.w},${state.q0.x},${state.q0.y},${state.q0.z}|${state.q1.w},${state.q1.x},${state.q1.y},${state.q1.z}|${state.shortest}`;
    if (sig === keysSignature) return;
    keysSignature = sig;
    paths = METHODS.map((method) => buildPath(method, state.q0, state.q1, state.shortest));
    interps = METHODS.map((method) => interpolator(method, state.q0, state.q1, state.shortest));
    const keys = effectiveKeys(state.q0, state.q1, true);
    const longArc = !state.shortest && keys.dot < 0;
    const shortWay = longArc ? buildPath('slerp', state.q0, state.q1, true) : null;
    const slerpPath = paths[0]!;
    scene.setKeys(state.q0, state.q1);
    scene.setPaths(paths, shortWay, longArc ? `${fmtDeg(slerpPath.sweptDeg)} the long way` : null);
    chart.setData(buildChart(paths), paths);
  };

  // ---------------------------------------------------------------------------------------------
  // Controls (under the scene)
  // ---------------------------------------------------------------------------------------------
  let stopPlay: (() => void) | null = null;
  const playButton = createButton(
    '▶ Play',
    () => (stopPlay ? pause() : play()),
    'control-toggle slerp-play',
  );
  playButton.setAttribute('aria-pressed', 'false');
  playButton.dataset.testid = 'slerp-play';
  const tSlider = createSlider({
    label: 't',
    min: 0,
    max: 1,
    step: T_STEP,
    value: state.t,
    format: (v) => v.toFixed(3),
    name: 't',
    onInput: (t) => {
      pause();
      update({ t });
    },
  });
  tSlider.input.dataset.testid = 'slerp-t';
  tSlider.element.classList.add('slerp-t');

  const methodToggles = new Map<Method, ReturnType<typeof createToggle>>();
  const methodRow = el('div', 'control-row slerp-methods');
  methodRow.setAttribute('role', 'group');
  methodRow.setAttribute('aria-label', 'Trails shown');
  for (const method of METHODS) {
    const toggle = createToggle({
      label: METHOD_LABELS[method],
      pressed: state.show.includes(method),
      onChange: (on) => {
        const show = METHODS.filter((x) => (x === method ? on : state.show.includes(x)));
        update({ show });
      },
    });
    toggle.element.classList.add('slerp-method-toggle');
    toggle.element.dataset.method = method;
    toggle.element.style.setProperty('--method', METHOD_COLORS[method]);
    toggle.element.prepend(el('span', 'slerp-swatch'));
    methodToggles.set(method, toggle);
    methodRow.append(toggle.element);
  }

  const shortestToggle = createToggle({
    label: 'Shortest path',
    pressed: state.shortest,
    onChange: (shortest) => update({ shortest }),
  });
  shortestToggle.element.dataset.testid = 'slerp-shortest';
  const flipButton = createButton('Flip q₁ → −q₁', () => update({ q1: negate(state.q1) }));
  flipButton.dataset.testid = 'slerp-flip';
  const follow = createSelect<Method>({
    label: 'The model follows',
    options: METHODS.map((value) => ({ value, label: METHOD_LABELS[value] })),
    value: state.follow,
    onChange: (value) => update({ follow: value }),
  });

  const presetRow = el('div', 'control-row slerp-presets');
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetButtons = PRESETS.map((preset) => {
    const b = createButton(
      preset.label,
      () => {
        pause();
        update({
          q0: preset.q0,
          q1: preset.q1,
          shortest: preset.id === 'long-arc' ? false : state.shortest,
        });
        presetNote.textContent = preset.note;
      },
      'control-toggle',
    );
    b.dataset.preset = preset.id;
    b.title = preset.note;
    presetRow.append(b);
    return { preset, b };
  });
  const presetNote = el('p', 'slerp-preset-note');
  function syncPresets(): void {
    for (const { preset, b } of presetButtons) {
      b.setAttribute(
        'aria-pressed',
        String(sameQuat(preset.q0, state.q0) && sameQuat(preset.q1, state.q1)),
      );
    }
  }
  presetNote.setAttribute('role', 'status');

  const readout = el('p', 'slerp-readout');
  readout.setAttribute('aria-live', 'off');

  // Key editors: axis–angle and a typed quaternion, per key.
  const keyEditors = (['q0', 'q1'] as const).map((key) => {
    const name = key === 'q0' ? 'q₀' : 'q₁';
    const aa = keyAxisAngle(state[key]);
    let axis = aa.axis;
    const angle = createSlider({
      label: `${name} angle`,
      min: 0,
      max: 360,
      step: 1,
      value: Math.round(aa.angleDeg),
      unit: '°',
      format: (v) => `${v.toFixed(0)}`,
      onInput: (deg) => update({ [key]: fromAxisAngle(axis, deg * DEG) } as Partial<SlerpState>),
    });
    const axisField = createAxisField({
      label: `${name} axis`,
      value: axis,
      onChange: (a) => {
        axis = a;
        update({ [key]: fromAxisAngle(axis, angle.value * DEG) } as Partial<SlerpState>);
      },
    });
    const field: QuatField = createQuatField({
      label: `${name} as a quaternion`,
      value: state[key],
      hint: 'a + bi + cj + dk or four numbers; normalised to unit length',
      validate: (q) =>
        // Any non-zero size will do: only the direction is kept, and normalize() scales tiny
        // and huge parts safely (1e-300 is as good a key as 1).
        norm(q) > 0
          ? null
          : 'A rotation needs a non-zero quaternion: 0 has no direction. Make one part non-zero.',
      onChange: (q) => update({ [key]: normalize(q) } as Partial<SlerpState>),
    });
    field.input.dataset.testid = `slerp-${key}`;
    const box = el('fieldset', 'slerp-key');
    box.append(
      el('legend', undefined, `Key ${name}`),
      angle.element,
      axisField.element,
      field.element,
    );
    return {
      key,
      box,
      sync(q: Quat) {
        const cur = keyAxisAngle(q);
        // Keep the typed axis while the student drags the angle (the polar axis flips at 0°).
        if (cur.angleDeg > 1e-9 && cur.angleDeg < 360 - 1e-9) axis = cur.axis;
        angle.set(Math.round(cur.angleDeg));
        // The field being typed in keeps its text (and its message, if the text is not an axis).
        if (document.activeElement !== axisField.input) axisField.set(axis);
        if (document.activeElement !== field.input) field.set(q);
      },
      dispose: () => field.dispose(),
    };
  });
  const keysDetails = el('details', 'slerp-keys');
  keysDetails.append(
    el('summary', undefined, 'Edit the keys q₀ and q₁'),
    ...keyEditors.map((k) => k.box),
  );
  if (!embed && window.matchMedia?.('(min-width: 1024px)').matches) keysDetails.open = false;

  slots.controls.append(
    el('div', 'control-row slerp-time', playButton, tSlider.element),
    methodRow,
    el('div', 'control-row slerp-switches', shortestToggle.element, flipButton, follow.element),
    presetRow,
    presetNote,
    readout,
    keysDetails,
  );

  // ---------------------------------------------------------------------------------------------
  // Key panels: the chart and the long-arc status
  // ---------------------------------------------------------------------------------------------
  const arcStatus = el('p', 'slerp-arc-status');
  arcStatus.dataset.testid = 'slerp-arc-status';
  slots.keyPanels.append(chart.element, arcStatus);

  // ---------------------------------------------------------------------------------------------
  // Text, in the paper's order
  // ---------------------------------------------------------------------------------------------
  const text = el('div', 'slerp-text');
  const h2 = (t: string, id: string) => {
    const h = el('h2', undefined, t);
    h.id = id;
    return h;
  };
  const p = (...children: (Node | string | InlineTex)[]) => el('p', undefined, ...children);
  const aside = (...children: (Node | string | InlineTex)[]) =>
    el('p', 'slerp-erratum', ...children);

  text.append(
    h2('4.2 Computer graphics and quaternions', 'slerp-graphics'),
    p(
      'Computer graphics, and computer animation in particular, rely on quaternions to express rotation between orientations. Game engines such as Unity use quaternions on the back end. Quaternions save computation and memory and have no gimbal lock; there is one more advantage over rotation matrices, and to see it we look at the basics of animation.',
    ),
    h2('4.2.1 Animation', 'slerp-animation'),
    p(
      'Animation moves objects between orientations and positions. To animate a health bar we might pick a few points and fill in the ones between by ',
      el('em', undefined, 'linear interpolation'),
      ', lerp: evenly spaced points give smooth movement. Lerp works well for distance or velocity. It does not work as well for orientations: for those we want ',
      el('em', undefined, 'spherical'),
      ' linear interpolation, slerp.',
    ),
    p(
      'Imagine we animate an object from the orientation ',
      m('q_0'),
      ' to ',
      m('q_1'),
      '. The figure shows both keys as faint ghosts of a paper plane and the plane in between at ',
      m('t'),
      '. The orange arrow is the body-fixed vector ',
      m('v = (1, 0.5, 1)'),
      ', the paper’s ',
      el('code', undefined, 'v'),
      '; its tip leaves a trail for each method, with dots at ',
      m('t = 0, 0.1, \\dots, 1'),
      '. Evenly spaced dots mean an even speed.',
    ),
    el(
      'ul',
      'slerp-method-list',
      el(
        'li',
        undefined,
        el('strong', 'm-euler', 'Euler angles.'),
        ' Interpolate the three XYZ angles of the keys and rebuild the orientation. The paper says this is valid but would look odd. It does: the path is not the shortest arc and its speed is not constant. For these keys its turns add up to ',
        live('euler-swept'),
        ' along the way, where the shortest arc turns ',
        live('slerp-swept'),
        ' (the chart shows the angle from ',
        m('q_0'),
        ' at each moment, not the sum of turns).',
      ),
      el(
        'li',
        undefined,
        el('strong', 'm-lerp', 'Lerp of the quaternion.'),
        ' ',
        m('(1-t)\\,q_0 + t\\,q_1'),
        ' is not a unit quaternion: its norm dips to ',
        live('lerp-min'),
        ' at ',
        m('t = \\tfrac12'),
        '. Applied as ',
        m('q v q^*'),
        ' it rotates and also scales by ',
        m('|q|^2'),
        ', so the grey trail cuts inside the sphere and the plane shrinks when it follows lerp. Now: ',
        live('lerp-now'),
        '.',
      ),
      el(
        'li',
        undefined,
        el('strong', 'm-nlerp', 'Nlerp.'),
        ' Normalising the lerp puts the trail back on slerp’s great circle (blue on vermillion), but its dots bunch at the ends and spread in the middle: its speed ranges from ',
        live('nlerp-speed'),
        '.',
      ),
      el(
        'li',
        undefined,
        el('strong', 'm-slerp', 'Slerp.'),
        ' The great-circle arc at a constant angular speed of ',
        live('slerp-speed'),
        ': a straight line in the chart.',
      ),
    ),
    aside(
      el('strong', undefined, 'Correction (E14). '),
      'The paper says a linearly interpolated rotation matrix could “run into the problem of gimbal lock”. It cannot: gimbal lock belongs to three-angle descriptions. The real problem is that an average of rotation matrices is not a rotation. For these keys, ',
      m('(1-t)R_0 + tR_1'),
      ' at the current ',
      m('t'),
      ' has determinant ',
      live('mat-det'),
      ' (a rotation has determinant 1).',
    ),
    aside(
      el('strong', undefined, 'Correction (§3.3.1). '),
      'Interpolating Euler angles is often said to need “triple the computation”. Three angles are cheap to interpolate; the problem is the path, as the sky-blue trail shows.',
    ),
    p(
      'The paper leaves the mechanics of slerp out of scope; it works by keeping a constant speed. The geometric formula, as given by Ken Shoemake (the paper prints “Shoemaker”), is Equation 5, where ',
      m('\\Omega'),
      ', with ',
      m('\\cos\\Omega = p_0 \\cdot p_1'),
      ', is the angle between the keys on the sphere of unit quaternions:',
    ),
  );
  const eq5Host = el('div', 'slerp-eq');
  text.append(eq5Host);
  text.append(
    p(
      'Eq 5 divides by ',
      m('\\sin\\Omega'),
      ', so it needs ',
      m('\\sin\\Omega \\neq 0'),
      '. When slerp interpolates quaternions it gives a uniform angular velocity about a fixed rotation axis. The same interpolation written with quaternion operations is Equation 6:',
    ),
  );
  const eq6Host = el('div', 'slerp-eq');
  text.append(eq6Host);
  text.append(
    p(
      'Both panels use the keys exactly as given and check each other: they agree to ',
      live('eq-residual'),
      ' here.',
    ),
    h2('The long arc and the double cover', 'slerp-long-arc'),
    p(
      'Every rotation has two quaternions, ',
      m('q'),
      ' and ',
      m('-q'),
      '. When ',
      m('q_0 \\cdot q_1 < 0'),
      ', Eq 5 and Eq 6 as written go the long way round the sphere: the model turns by ',
      m('2\\Omega > 180^\\circ'),
      '. The fix is to flip ',
      m('q_1 \\to -q_1'),
      ' first, which is the same rotation (the double cover), and take the short way, ',
      m('360^\\circ - 2\\Omega'),
      '. The “Shortest path” switch does this flip; the “Long arc” preset turns it off to show the literal forms.',
    ),
    p(live('long-arc-text')),
    h2('When Ω → 0 or Ω = π', 'slerp-degenerate'),
    p(live('degenerate-text')),
  );

  const matlabTitle = h2('The paper’s MATLAB example (Figures 6 and 7)', 'slerp-matlab-title');
  const matlab = createMatlabView({
    initial: { n: state.n, active: state.active },
    reducedMotion,
    onChange: (next) => update({ n: next.n, active: next.active }),
    exportOptions: () => ({ q0: state.q0, q1: state.q1, shortest: state.shortest }),
  });
  text.append(
    matlabTitle,
    p(
      'To investigate slerp, the paper interpolates a vector rotation in MATLAB. Its listing runs here, through MATLAB-compatible functions (Aerospace Toolbox semantics for ',
      el('code', undefined, 'quatnormalize'),
      ', ',
      el('code', undefined, 'quatinterp'),
      ' and ',
      el('code', undefined, 'quatrotate'),
      '; Robotics/Navigation Toolbox for ',
      el('code', undefined, 'quat2eul'),
      '). “Run the listing” steps through it with the executing line highlighted; every vector of the loop is drawn.',
    ),
    matlab.element,
    el(
      'ul',
      'slerp-matlab-notes',
      el(
        'li',
        undefined,
        el('strong', undefined, 'quatrotate is passive. '),
        'The normalised ',
        m('q = (1 + j)/\\sqrt2'),
        ' is +90° about +y, and ',
        el('code', undefined, 'qi'),
        ' is a 0.9° step for 100 iterations. But ',
        el('code', undefined, 'quatrotate(q, r)'),
        ' computes ',
        m('q^{-1}\\,r\\,q'),
        ', a frame rotation, so each call turns the vector by −0.9° in the active sense. The loop ends at ',
        m('(-1, 0.5, 1)'),
        ', the opposite way to ',
        m('q v q^*'),
        ' used everywhere else in this app, which ends at ',
        m('(1, 0.5, -1)'),
        ' (switch on “Active rotation”). Every tip lies on the circle ',
        m('y = 0.5'),
        '.',
      ),
      el(
        'li',
        undefined,
        el('strong', undefined, 'quat2eul([1 0 1 0]) is gimbal lock. '),
        'It prints ',
        m('[0\\ \\ \\pi/2\\ \\ 0]'),
        ': the middle ZYX angle is exactly 90°, the ZYX gimbal-lock point of §4.1, where yaw and roll turn about the same axis. The quaternion has no trouble there; only its conversion to angles does.',
      ),
      el(
        'li',
        undefined,
        el('strong', undefined, '“2 iterations”, “3 vectors”. '),
        'The text says it uses an iteration value of 2; the caption of Figure 6 says 3 iterations. Both are right in a sense: 2 iterations draw 3 vectors, at 0°, 45° and 90°, because the initial vector is plotted before the loop. Try the “2 (Figure 6)” button.',
      ),
    ),
    p(
      'The paper concludes that the MATLAB code is easy to use and performs the interpolation quickly. “Copy as MATLAB” and “Copy as NumPy/SciPy” export the listing as shown, and the current keys ',
      m('q_0, q_1'),
      ' interpolated the same way, as code you can run elsewhere.',
    ),
  );
  slots.text.append(text);

  const eq5Panels = mountEquationPanels(eq5Host, eq5Panel, state, { url });
  const eq6Panels = mountEquationPanels(eq6Host, eq6Panel, state, { url });

  const liveEls = new Map<string, HTMLElement>();
  for (const node of text.querySelectorAll<HTMLElement>('[data-live]'))
    liveEls.set(node.dataset.live!, node);
  // What is off screen (numbers in the prose, the panels, the chart) waits for the controls to
  // rest, or to scroll into view (see createLiveViews).
  const views = createLiveViews();
  const setLive = (name: string, value: string): void => {
    const node = liveEls.get(name);
    if (node) views.set(node, value);
  };
  /** Numbers in the prose that follow t: each text is worked out only when it is written. */
  const proseFollowingT: [HTMLElement, () => void][] = [];
  const followT = (name: string, text: () => string): void => {
    const node = liveEls.get(name);
    if (!node) return;
    proseFollowingT.push([
      node,
      () => {
        setText(node, text());
      },
    ]);
  };

  // ---------------------------------------------------------------------------------------------
  // Rendering
  // ---------------------------------------------------------------------------------------------
  const renderKeyDependent = (): void => {
    const byMethod = new Map(paths.map((x) => [x.method, x]));
    const slerpPath = byMethod.get('slerp')!;
    const euler = byMethod.get('euler')!;
    const lerp = byMethod.get('lerp')!;
    const nlerp = byMethod.get('nlerp')!;
    setLive('euler-swept', fmtDeg(euler.sweptDeg));
    setLive('slerp-swept', fmtDeg(slerpPath.sweptDeg));
    setLive('lerp-min', fmt(lerp.minNorm));
    setLive('nlerp-speed', `${fmtDeg(nlerp.minSpeed)} to ${fmtDeg(nlerp.maxSpeed)} per unit of t`);
    setLive('slerp-speed', `${fmtDeg(slerpPath.maxSpeed)} per unit of t`);

    const keys = effectiveKeys(state.q0, state.q1, true);
    const lf = literalForms(state.q0, state.q1, state.t);
    const d = fmt(keys.dot);
    let arc: string;
    if (lf.regime === 'opposite') {
      arc = state.shortest
        ? `q₁ = −q₀: the same orientation. The shortest path flips q₁ to −q₁ = q₀, so nothing moves.`
        : `q₁ = −q₀ and the shortest path is off: the literal slerp makes a full 360° turn back to the start.`;
    } else if (keys.dot < 0) {
      arc = state.shortest
        ? `q₀·q₁ = ${d} < 0: the shortest path uses −q₁ (the same rotation) and turns ${fmtDeg(lf.otherTurnDeg)}; Eq 5 and Eq 6 as written would turn ${fmtDeg(lf.literalTurnDeg)}.`
        : `q₀·q₁ = ${d} < 0 and the shortest path is off: slerp takes the long arc, ${fmtDeg(lf.literalTurnDeg)}; the faint trail is the short way, ${fmtDeg(lf.otherTurnDeg)}, with −q₁.`;
    } else {
      arc = `q₀·q₁ = ${d} ≥ 0: Eq 5 and Eq 6 already take the short way, ${fmtDeg(lf.literalTurnDeg)}.`;
    }
    arcStatus.textContent = arc;
    arcStatus.dataset.long = String(!state.shortest && keys.dot < 0 && lf.regime !== 'opposite');
    setLive(
      'long-arc-text',
      `For the keys on screen: q₀·q₁ = ${d}, Ω = ${fmtDeg(lf.omega / DEG, 1)}, so the literal forms turn 2Ω = ${fmtDeg(lf.literalTurnDeg, 1)} and the other way round is ${fmtDeg(lf.otherTurnDeg, 1)}. ${arc}`,
    );

    let degenerate: string;
    if (lf.regime === 'near-equal') {
      degenerate = `Here Ω = ${lf.omega.toExponential(2).replace('-', '−')} rad, so sin Ω is almost 0 and Eq 5 is close to 0/0. The app computes Ω as the polar angle of q₁q₀*, with atan2 (accurate to the last digit), not acos(q₀·q₁), which loses half its digits near 1. Then sin((1−t)Ω)/sin Ω and sin(tΩ)/sin Ω are accurate, and they tend to 1 − t and t: at Ω = 0 exactly the app uses those limits, so slerp becomes lerp of two equal keys, and every number on screen stays finite.`;
    } else if (lf.regime === 'opposite') {
      degenerate =
        'Here q₁ = −q₀: Ω = π and sin Ω = 0, so Eq 5 is 0/0 and every great circle through q₀ and −q₀ would do; q₁q₀⁻¹ = −1 has no unique axis for Eq 6 either. The app’s literal forms follow the circle through i q₀ (a full 360° turn), and the shortest path flips q₁ to q₀: no motion, and every number stays finite. The equation panels say the formulas do not apply.';
    } else {
      degenerate = `Eq 5 needs sin Ω ≠ 0. At Ω → 0 (near-equal keys) it becomes 0/0; the app computes Ω with atan2 and uses the limits 1 − t and t at Ω = 0. At Ω = π (q₁ = −q₀) the keys are the same orientation but no great circle is preferred. Try the “Near-equal keys” and “Opposite keys” presets: here Ω = ${fmtDeg(lf.omega / DEG, 1)}.`;
    }
    setLive('degenerate-text', degenerate);
  };

  /** The lerp quaternion's norm at t: the rotated vector is its square times as long. */
  const lerpNorm = (): number => norm(interps[2]!.at(state.t));
  // Each made once: these run on every step of t, and only when their view is on screen.
  const moveChart = (): void => chart.setT(state.t);
  const writeReadout = (): void => {
    const n = lerpNorm();
    setText(
      readout,
      `t = ${state.t.toFixed(3)} · lerp |q| = ${fmt(n)}, so q v q* is ${fmt(n * n)} × as long · the model follows ${METHOD_LABELS[state.follow]}`,
    );
  };
  // Run through createLiveViews, which waits for rest or sight: the panels need not wait again.
  const updateEq5 = (): void => eq5Panels.update(state, true);
  const updateEq6 = (): void => eq6Panels.update(state, true);
  followT('lerp-now', () => {
    const n = lerpNorm();
    return `|q| = ${fmt(n)} and |q v q*|/|v| = ${fmt(n * n)} at t = ${state.t.toFixed(3)}`;
  });
  followT('mat-det', () => {
    const r0 = toMatrix(state.q0);
    const r1 = toMatrix(state.q1);
    const mixed = r0.map((a, i) => (1 - state.t) * a + state.t * r1[i]!) as unknown as typeof r0;
    return fmt(determinant(mixed));
  });
  followT('eq-residual', () => {
    const lf = literalForms(state.q0, state.q1, state.t);
    return lf.regime === 'opposite'
      ? '— (both formulas are undefined at q₁ = −q₀)'
      : lf.residual.toExponential(1).replace('-', '−');
  });

  /** The scene and the chart cursor: every frame while playing. */
  const renderMotion = (): void => {
    scene.setT(state.t, interps, state.follow);
    views.run(chart.element, moveChart);
  };
  /** The numbers in the text and panels: each causes layout, so playback refreshes them at 5 Hz. */
  const renderNumbers = (): void => {
    for (const [node, update] of proseFollowingT) views.run(node, update);
    views.run(readout, writeReadout);
    views.run(eq5Host, updateEq5);
    views.run(eq6Host, updateEq6);
    stage.describe(
      `Two ghost planes at q₀ and q₁ and a plane at t = ${state.t.toFixed(2)} following ${METHOD_LABELS[state.follow]}. Trails shown: ${state.show.map((x) => METHOD_LABELS[x]).join(', ') || 'none'}.`,
    );
  };
  const renderT = (): void => {
    renderMotion();
    renderNumbers();
  };

  const render = (): void => {
    rebuild();
    scene.setShown(state.show);
    chart.setShown(state.show);
    renderKeyDependent();
    renderT();
    stage.requestRender();
  };

  function update(patch: Partial<SlerpState>): void {
    const prev = state;
    state = { ...state, ...patch };
    url.write(schema, toUrl(state));
    if (patch.q0 || patch.q1) {
      for (const k of keyEditors) k.sync(state[k.key]);
      syncPresets();
    }
    if (patch.t !== undefined && patch.t !== prev.t) tSlider.set(state.t);
    if (patch.shortest !== undefined) shortestToggle.set(state.shortest);
    if (patch.show)
      for (const [method, toggle] of methodToggles) toggle.set(state.show.includes(method));
    if (patch.follow) follow.set(state.follow);
    if (patch.n !== undefined || patch.active !== undefined)
      matlab.update({ n: state.n, active: state.active });
    const onlyT = Object.keys(patch).every((k) => k === 't');
    if (onlyT) {
      renderT();
      stage.requestRender();
    } else {
      render();
    }
  }

  // ---------------------------------------------------------------------------------------------
  // Play / pause
  // ---------------------------------------------------------------------------------------------
  function play(): void {
    if (stopPlay) return;
    playButton.textContent = '❚❚ Pause';
    playButton.setAttribute('aria-pressed', 'true');
    let t = state.t >= 1 ? 0 : state.t;
    let held = 0;
    let sinceNumbers = 0;
    stopPlay = stage.animate((dt) => {
      if (reducedMotion) {
        // Reduced motion: jump between the markers (steps of 0.1) twice a second, no sweeping.
        held += dt;
        if (held < 0.5) return true;
        held = 0;
        t = Math.round(t * 10) / 10 + 0.1;
      } else {
        t += dt / PLAY_SECONDS;
      }
      if (t > 1 + 1e-9) t = 0;
      state = { ...state, t: Math.min(t, 1) };
      tSlider.set(state.t);
      renderMotion();
      sinceNumbers += dt;
      if (sinceNumbers >= 0.2 || reducedMotion) {
        sinceNumbers = 0;
        renderNumbers();
      }
      return true;
    });
  }
  function pause(): void {
    if (!stopPlay) return;
    stopPlay();
    stopPlay = null;
    playButton.textContent = '▶ Play';
    playButton.setAttribute('aria-pressed', 'false');
    // Stop on a step of the t slider, so that the slider, the numbers and the link agree.
    state = { ...state, t: Math.round(state.t / T_STEP) * T_STEP };
    tSlider.set(state.t);
    renderT();
    stage.requestRender();
    url.write(schema, toUrl(state));
  }

  for (const k of keyEditors) k.sync(state[k.key]);
  syncPresets();
  render();

  cleanups.push(() => pause());
  return {
    dispose() {
      for (const c of cleanups) c();
      views.dispose();
      eq5Panels.dispose();
      eq6Panels.dispose();
      matlab.dispose();
      chart.dispose();
      scene.dispose();
      for (const k of keyEditors) k.dispose();
      text.remove();
      slots.controls.replaceChildren();
      arcStatus.remove();
    },
  };
}

function sameQuat(a: Quat, b: Quat): boolean {
  return (
    Math.abs(a.w - b.w) + Math.abs(a.x - b.x) + Math.abs(a.y - b.y) + Math.abs(a.z - b.z) < 1e-9
  );
}
