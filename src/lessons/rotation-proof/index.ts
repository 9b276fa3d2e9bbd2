/**
 * Lesson `#/rotation-proof` (§2.2): Thm 2.2.1 (the polar form) and Thm 2.2.2, that R q = r q r*
 * turns q about u by 2θ when r = cos θ + u sin θ, followed through the paper's proof case by case.
 * The case selector decides what the figure shows; every panel proves its step live.
 */
import { formatPlain, quatPlain } from '../../equations';
import { vec3 } from '../../math';
import type { Vec3 } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { mountEquationPanels, type EquationPanels } from '../../ui/equation-panel';
import type { LessonContext, MountedLesson } from '../types';
import { case1View, case2View, case3View, measuredTurn, polarView, theoremView } from './equations';
import { para, section, tex } from '../../ui/prose-html';
import { COLORS, createProofScene } from './scene';
import {
  AXIS_PRESETS,
  CASES,
  Q_MAX,
  Q_MIN,
  applyR,
  axisAngles,
  axisFromAngles,
  caseNote,
  caseVector,
  measuredTurnDegrees,
  rotor,
  schema,
  turnOf,
  wrapDegrees,
  type ProofCase,
  type ProofState,
} from './state';
import './rotation-proof.css';

const CASE_LABELS: Record<ProofCase, string> = {
  '1': 'Case 1: q = u',
  '2': 'Case 2: q ⟂ u',
  '3': 'Case 3: any q',
};

const close = (a: Vec3, b: Vec3): boolean =>
  Math.abs(a.x - b.x) < 1e-9 && Math.abs(a.y - b.y) < 1e-9 && Math.abs(a.z - b.z) < 1e-9;

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: ProofState = url.read(schema);
  const owned: HTMLElement[] = [];
  const groups: EquationPanels<ProofState>[] = [];
  const addPanels = (host: HTMLElement, build: (s: ProofState) => ReturnType<typeof polarView>[]) =>
    groups.push(mountEquationPanels(host, build, state, { url }));

  stage.setView([4.1, 2.5, 3.0], [0, -0.2, 0.3]);
  const scene = createProofScene(stage);

  // ---------------------------------------------------------------- reading column (paper order)
  if (!embed) {
    const polar = section(slots.text, 'The polar form: Thm 2.2.1');
    polar.append(
      para(
        'There is one more prerequisite before we can do rotations with quaternions. Just like complex numbers can be written in a polar form $z = |z|(\\cos\\theta + i\\sin\\theta)$, we can write quaternions as $\\mathbf{q} = |\\mathbf{q}|(\\cos\\theta + \\mathbf{u}\\sin\\theta)$. Instead of the imaginary number $i$ we use a <em>pure unit quaternion</em> $\\mathbf{u}$, which squares to $-1$ just as $i$ does.',
      ),
    );
    addPanels(polar, (s) => [polarView(s)]);
    polar.append(
      para(
        'The panel takes the figure’s $\\mathbf{r} = \\cos\\theta + \\mathbf{u}\\sin\\theta$ (set θ and u with the controls) and recovers $|\\mathbf{r}| = 1$, θ and u from its four numbers alone.',
      ),
    );

    const theorem = section(slots.text, 'Rotation by conjugation: Thm 2.2.2');
    theorem.append(
      para(
        'Let $\\mathbf{r}$ be a unit quaternion and let $R$ be the transformation on the pure quaternion $\\mathbf{q}$ defined by $R\\mathbf{q} = \\mathbf{r}\\mathbf{q}\\mathbf{r}^*$. Then $R$ is a rotation of the space of pure quaternions about an axis through the origin. If $\\mathbf{r} = \\cos\\theta + \\mathbf{u}\\sin\\theta$, where $\\mathbf{u}$ is a <strong>pure</strong> unit quaternion (the paper only says “unit”; the proof needs $\\mathbf{u}^2 = -1$), then $R\\mathbf{q}$ is $\\mathbf{q}$ rotated about $\\mathbf{u}$ by the angle $2\\theta$.',
      ),
      para(
        '<strong>The angle is 2θ, not θ.</strong> A quarter turn needs $\\theta = 45^\\circ$; $\\theta = 90^\\circ$ already turns by half a circle, and $\\theta = 180^\\circ$ (so $\\mathbf{r} = -1$) turns all the way round. Drag θ and watch the arc.',
        'rp-emphasis',
      ),
    );
    addPanels(theorem, (s) => [theoremView(s)]);

    const proof = section(slots.text, 'The proof, case by case');
    proof.append(
      para(
        'The proof looks at $R\\mathbf{q}$ for three cases: $\\mathbf{q} = \\mathbf{u}$, $\\mathbf{q}$ perpendicular to $\\mathbf{u}$, and any pure quaternion $\\mathbf{q}$. Pick a case under the figure to see it drawn.',
      ),
    );
    const h1 = document.createElement('h3');
    h1.textContent = 'Case 1: q = u';
    proof.append(
      h1,
      para(
        'Expanding $\\mathbf{r}\\mathbf{u}\\mathbf{r}^*$ leaves $\\cos^2\\theta\\,\\mathbf{u} - \\sin^2\\theta\\,\\mathbf{u}^3$, and $\\mathbf{u}^3 = -\\mathbf{u}$. So $\\mathbf{u}$ is a fixed point of $R$, as it must be: rotating $\\mathbf{u}$ about the axis $\\mathbf{u}$ leaves it where it is.',
      ),
    );
    addPanels(proof, (s) => [case1View(s)]);
    const h2 = document.createElement('h3');
    h2.textContent = 'Case 2: q ⟂ u';
    proof.append(
      h2,
      para(
        'Now $\\mathbf{u}\\cdot\\mathbf{q} = 0$, so by Eq 4 $\\mathbf{u}\\mathbf{q} = \\mathbf{u}\\times\\mathbf{q}$ and $\\mathbf{q}\\mathbf{u} = -(\\mathbf{u}\\times\\mathbf{q})$: the two middle terms add instead of cancelling, and $\\mathbf{u}\\mathbf{q}\\mathbf{u} = \\mathbf{q}$. With the double-angle formulas, $R\\mathbf{q} = \\cos(2\\theta)\\,\\mathbf{q} + \\sin(2\\theta)\\,(\\mathbf{u}\\times\\mathbf{q})$: $\\mathbf{q}$ turned through $2\\theta$ in the plane across $\\mathbf{u}$. (The paper starts this case with “$R\\mathbf{u} = \\mathbf{r}\\mathbf{q}\\mathbf{r}^*$”, a typo for $R\\mathbf{q}$.)',
      ),
    );
    addPanels(proof, (s) => [case2View(s)]);
    const h3 = document.createElement('h3');
    h3.textContent = 'Case 3: any q';
    proof.append(
      h3,
      para(
        '$R$ is linear: $R(\\mathbf{q} + \\mathbf{s}) = R\\mathbf{q} + R\\mathbf{s}$ and $R(\\alpha\\mathbf{q}) = \\alpha R\\mathbf{q}$, and so is a rotation of 3D space. Two linear maps that agree on a basis agree everywhere, and $\\mathbf{u}$ plus two vectors perpendicular to it is a basis. Cases 1 and 2 showed that $R$ and the rotation by $2\\theta$ about $\\mathbf{u}$ agree when $\\mathbf{q} = \\mathbf{u}$ and when $\\mathbf{q} \\perp \\mathbf{u}$ (the paper prints “when $\\mathbf{u} = \\mathbf{q}$ and $\\mathbf{u}$ is perpendicular to $\\mathbf{u}$”), so they agree for every $\\mathbf{q}$. In the figure, $\\mathbf{q}_\\parallel$ stays and $\\mathbf{q}_\\perp$ turns.',
      ),
    );
    addPanels(proof, (s) => [case3View(s)]);
  }

  // --------------------------------------------------------------------------------- controls
  const controls = document.createElement('div');
  controls.className = 'rp-controls';
  owned.push(controls);

  const caseRow = document.createElement('div');
  caseRow.className = 'rp-cases';
  caseRow.setAttribute('role', 'group');
  caseRow.setAttribute('aria-label', 'Proof case shown in the figure');
  const caseButtons = CASES.map((c) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.dataset.case = c;
    b.textContent = CASE_LABELS[c];
    b.addEventListener('click', () => set({ ...state, case: c }));
    caseRow.append(b);
    return b;
  });
  const note = document.createElement('p');
  note.className = 'rp-note';
  note.setAttribute('role', 'status');

  const thetaSlider = createSlider({
    label: 'θ in r = cos θ + u sin θ',
    min: 0,
    max: 360,
    step: 1,
    value: Math.round(state.theta),
    name: 'theta',
    format: (v) => `${formatPlain(v, 3)}° (rotation 2θ = ${formatPlain(turnOf(v), 3)}°)`,
    onInput: (theta) => set({ ...state, theta }, { keepSlider: 'theta' }),
  });
  let stopPlay: (() => void) | null = null;
  const play = document.createElement('button');
  play.type = 'button';
  play.className = 'control-toggle rp-play';
  play.textContent = 'Play';
  play.setAttribute('aria-pressed', 'false');
  const stop = (): void => {
    stopPlay?.();
    stopPlay = null;
    play.setAttribute('aria-pressed', 'false');
    play.textContent = 'Play';
  };
  play.addEventListener('click', () => {
    if (stopPlay) return stop();
    play.setAttribute('aria-pressed', 'true');
    play.textContent = 'Pause';
    // 20° of θ (40° of rotation) per second: one full turn of R in 9 s.
    stopPlay = stage.animate((dt) => {
      set({ ...state, theta: wrapDegrees(state.theta + 20 * dt) });
      return true;
    });
  });
  const thetaRow = document.createElement('div');
  thetaRow.className = 'rp-theta';
  thetaRow.append(thetaSlider.element, play);

  const axisBox = document.createElement('fieldset');
  axisBox.className = 'rp-group';
  const axisLegend = document.createElement('legend');
  axisLegend.innerHTML = `<span class="rp-dot" style="background:${COLORS.axis}"></span>Axis u (unit)`;
  const axisPresetRow = document.createElement('div');
  axisPresetRow.className = 'rp-presets';
  const axisButtons = AXIS_PRESETS.map((preset) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = preset.label;
    b.addEventListener('click', () => set({ ...state, u: preset.u }));
    axisPresetRow.append(b);
    return { preset, button: b };
  });
  const angles = axisAngles(state.u);
  let azimuth = angles.azimuth;
  let elevation = angles.elevation;
  const azimuthSlider = createSlider({
    label: 'Azimuth (from i towards j)',
    min: -180,
    max: 180,
    step: 1,
    value: Math.round(azimuth),
    unit: '°',
    name: 'axis-azimuth',
    onInput: (value) => {
      azimuth = value;
      set({ ...state, u: axisFromAngles(azimuth, elevation) }, { keepSlider: 'axis' });
    },
  });
  const elevationSlider = createSlider({
    label: 'Elevation (towards k)',
    min: -90,
    max: 90,
    step: 1,
    value: Math.round(elevation),
    unit: '°',
    name: 'axis-elevation',
    onInput: (value) => {
      elevation = value;
      set({ ...state, u: axisFromAngles(azimuth, elevation) }, { keepSlider: 'axis' });
    },
  });
  axisBox.append(axisLegend, axisPresetRow, azimuthSlider.element, elevationSlider.element);

  const qBox = document.createElement('fieldset');
  qBox.className = 'rp-group';
  const qLegend = document.createElement('legend');
  qLegend.innerHTML = `<span class="rp-dot" style="background:${COLORS.q}"></span>q = xi + yj + zk`;
  qBox.append(qLegend);
  const qSliders: { axis: 'x' | 'y' | 'z'; slider: Slider }[] = (['x', 'y', 'z'] as const).map(
    (axis) => {
      const slider = createSlider({
        label: axis,
        min: Q_MIN,
        max: Q_MAX,
        step: 0.05,
        value: state.q[axis],
        name: `q-${axis}`,
        onInput: (value) => {
          const v = state.q;
          set(
            {
              ...state,
              q: vec3(
                axis === 'x' ? value : v.x,
                axis === 'y' ? value : v.y,
                axis === 'z' ? value : v.z,
              ),
            },
            { keepSlider: 'q' },
          );
        },
      });
      qBox.append(slider.element);
      return { axis, slider };
    },
  );
  const qHint = document.createElement('p');
  qHint.className = 'rp-help';
  qBox.append(qHint);

  controls.append(caseRow, note, thetaRow, axisBox, qBox);
  slots.controls.append(controls);

  // ------------------------------------------------------------------------- key readout
  const readout = document.createElement('dl');
  readout.className = 'rp-readout';
  readout.setAttribute('aria-label', 'Live values');
  const rows = {
    r: document.createElement('dd'),
    q: document.createElement('dd'),
    rq: document.createElement('dd'),
    turn: document.createElement('dd'),
  };
  const addRow = (html: string, dd: HTMLElement): void => {
    const dt = document.createElement('dt');
    dt.innerHTML = html;
    readout.append(dt, dd);
  };
  addRow(tex('\\mathbf{r}'), rows.r);
  addRow(
    `<span class="rp-dot" style="background:${COLORS.q}"></span>${tex('\\mathbf{q}')}`,
    rows.q,
  );
  addRow(
    `<span class="rp-dot" style="background:${COLORS.image}"></span>${tex('R\\mathbf{q} = \\mathbf{r}\\mathbf{q}\\mathbf{r}^*')}`,
    rows.rq,
  );
  addRow('Turn of q⊥, measured', rows.turn);
  const keyHost = document.createElement('div');
  keyHost.className = 'rp-key';
  keyHost.append(readout);
  owned.push(keyHost);
  slots.keyPanels.append(keyHost);
  if (embed) addPanels(keyHost, (s) => [theoremView(s)]);

  // ------------------------------------------------------------------------------ updates
  const vecText = (v: Vec3): string =>
    quatPlain({ w: 0, x: v.x, y: v.y, z: v.z }, 3).replace(/^0 [+−] /, (m) =>
      m.includes('−') ? '−' : '',
    );

  const render = (): void => {
    scene.update(state);
    for (const g of groups) g.update(state);
    note.textContent = caseNote(state);
    caseButtons.forEach((b, i) => b.setAttribute('aria-pressed', String(CASES[i] === state.case)));
    for (const { preset, button } of axisButtons)
      button.setAttribute('aria-pressed', String(close(preset.u, state.u)));
    const inCase1 = state.case === '1';
    for (const { slider } of qSliders) slider.input.disabled = inCase1;
    qHint.textContent = inCase1
      ? 'Case 1 uses q = u, so these sliders wait until you pick case 2 or 3.'
      : state.case === '2'
        ? 'Case 2 uses the part of this q perpendicular to u.'
        : '';
    qHint.hidden = qHint.textContent === '';
    const r = rotor(state);
    const v = caseVector(state).vector;
    rows.r.textContent = quatPlain(r, 3);
    rows.q.textContent = vecText(v);
    rows.rq.textContent = vecText(applyR(r, v));
    const turn = measuredTurn(state);
    rows.turn.textContent =
      turn === null
        ? 'none: this q lies along u'
        : `${formatPlain(measuredTurnDegrees(turn, state.theta))}° (2θ = ${formatPlain(turnOf(state.theta))}°)`;
  };

  function set(next: ProofState, options: { keepSlider?: 'theta' | 'axis' | 'q' } = {}): void {
    state = next;
    url.write(schema, state);
    if (options.keepSlider !== 'theta') thetaSlider.set(Math.round(state.theta));
    if (options.keepSlider !== 'axis') {
      const a = axisAngles(state.u);
      azimuth = a.azimuth;
      elevation = a.elevation;
      azimuthSlider.set(Math.round(azimuth));
      elevationSlider.set(Math.round(elevation));
    }
    if (options.keepSlider !== 'q')
      for (const { axis, slider } of qSliders) slider.set(state.q[axis]);
    render();
  }

  render();

  return {
    dispose() {
      stop();
      for (const g of groups) g.dispose();
      scene.dispose();
      for (const el of owned) el.remove();
      slots.text.replaceChildren();
    },
  };
}
