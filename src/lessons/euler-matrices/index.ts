/**
 * `#/euler-matrices`, §3 of the paper: §3.1 R_x, R_y, R_z and the axis–angle quaternion, §3.2
 * Euler angles to a rotation matrix, §3.3 the comparison. One {@link EulerState} drives the
 * airplane, the controls and every panel; `update()` is the only way it changes.
 */
import { deepLink } from '../../equations';
import {
  createButton,
  createSelect,
  createSlider,
  createToggle,
  controlRow,
  type Slider,
} from '../../ui/controls';
import { mountEquationPanels, type EquationPanels } from '../../ui/equation-panel';
import { renderTex } from '../../ui/katex';
import { checkLine } from '../../ui/panel-model';
import type { LessonContext, MountedLesson } from '../types';
import { createAxisField } from '../../ui/axis-field';
import {
  axisAnglePanels,
  axisPanels,
  comparisonPanels,
  example180,
  exampleProducts,
  keyPanels,
  properEulerPanels,
  signedAxisAngle,
} from './equations';
import { heading, inlineControls, para, section } from '../../ui/prose';
import { createEulerScene } from './scene';
import {
  ANGLE_AXES,
  ANGLE_NAMES,
  DEG,
  SEQUENCES,
  SEQUENCE_LABELS,
  appliedOf,
  degreesText,
  radiansText,
  rotationOf,
  schema,
  type EulerState,
  type Sequence,
} from './state';
import './style.css';

const angleFormat = (v: number): string => `${degreesText(v)} (${radiansText(v)})`;

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: EulerState = url.read(schema);
  const cleanups: (() => void)[] = [];
  const groups: EquationPanels<EulerState>[] = [];

  stage.setView([4.4, 2.9, 2.4]);
  const scene = createEulerScene(stage);

  // ---------------------------------------------------------------- the reading column
  let thetaSlider: Slider | null = null;
  let alphaSlider: Slider | null = null;
  let axisField: ReturnType<typeof createAxisField> | null = null;
  let rzGroup: EquationPanels<EulerState> | null = null;

  if (!embed) {
    const intro = section(
      'lesson-part',
      para(
        'The paper compares quaternions with the two other common ways of writing a rotation in 3D: Euler angles and rotation matrices. Turn the airplane with the three angles under the figure; every matrix and quaternion below is computed from the same angles, and each one is checked live against an independent computation.',
      ),
    );

    // §3.1
    const s31 = section(
      'lesson-part',
      heading(2, '3.1 Other non-Euclidean transformation methods', 's31'),
      para(
        'Euler angles $(\\theta_x, \\theta_y, \\theta_z)$ are the rotation angles about the x, y and z axes. The order matters: in general the angles do not commute. The paper uses two conventions: “proper” Euler angles $(\\phi, \\theta, \\psi)$, a turn about z, then x, then z again with $\\theta \\in [0, \\pi]$, and Tait–Bryan angles $(\\alpha, \\beta, \\gamma)$ about x, y and z.',
      ),
      para(
        "Each turn about one axis is a 3×3 rotation matrix, and multiplying them gives a single rotation matrix. These are active: $\\mathbf{v}' = R\\,\\mathbf{v}$ turns the vector by $+\\theta$, right-handed.",
      ),
    );
    thetaSlider = createSlider({
      label: 'θ, the angle of each one-axis matrix',
      min: -180,
      max: 180,
      step: 1,
      value: state.theta,
      format: angleFormat,
      onInput: (theta) => update({ theta }),
    });
    const e7Link = document.createElement('a');
    e7Link.className = 'inline-link';
    e7Link.href = deepLink({
      lesson: 'euler-matrices',
      params: { theta: '30' },
      equation: 's31-rz',
      printed: true,
    });
    e7Link.textContent = 'See E7 at θ = 30°';
    e7Link.addEventListener('click', (event) => {
      // Stay on this page with the rest of the state: set θ and open R_z as printed.
      event.preventDefault();
      update({ theta: 30 });
      const panel = rzGroup?.panel('s31-rz');
      panel?.setPrinted(true);
      panel?.element.scrollIntoView({
        block: 'center',
        behavior: context.reducedMotion ? 'auto' : 'smooth',
      });
    });
    const paperExample = createButton('θ = 180° (the paper’s example)', () =>
      update({ theta: 180 }),
    );
    s31.append(inlineControls('§3.1 matrices', thetaSlider.element, controlRow(paperExample)));
    const rzHost = document.createElement('div');
    s31.append(rzHost);
    rzGroup = mountEquationPanels(rzHost, axisPanels, state, { url });
    groups.push(rzGroup);
    // The paper's 180° example has no live numbers: a static display with its check, computed here.
    const example = example180();
    const exampleBox = document.createElement('figure');
    exampleBox.className = 'static-eq';
    exampleBox.setAttribute('aria-label', 'The paper’s 180° example');
    const exampleMath = document.createElement('div');
    exampleMath.className = 'static-eq-row';
    // Each product as its own display, side by side on wide screens and stacked on phones.
    for (const tex of exampleProducts()) {
      const one = document.createElement('div');
      one.innerHTML = renderTex(tex);
      exampleMath.append(one);
    }
    const exampleCheck = document.createElement('figcaption');
    const line = checkLine(example.check);
    exampleCheck.className = 'static-eq-check';
    exampleCheck.dataset.status = line.status;
    exampleCheck.textContent = `${line.text}: the same matrix.`;
    exampleBox.append(exampleMath, exampleCheck);
    s31.append(
      para(
        'So a rotation about the z-axis by 180° is the product of the three matrices, and it is the same matrix as turning 180° about x and then 180° about y:',
      ),
      exampleBox,
      para(
        'The paper prints $R_z$ as the passive matrix (it turns the frame, not the vector), while its $R_x$ and $R_y$ are active. Its own example is a turn of 180° about z, where $\\sin 180^\\circ = 0$, so both forms agree and the example cannot show the difference. ',
        e7Link,
        '.',
      ),
      para(
        'Compare this to a quaternion of the same rotation. For a rotation by $\\alpha$ about the axis $\\beta = \\langle \\beta_x, \\beta_y, \\beta_z \\rangle$, a unit vector:',
      ),
    );
    alphaSlider = createSlider({
      label: 'Angle α',
      min: -360,
      max: 360,
      step: 1,
      value: state.alpha,
      format: angleFormat,
      onInput: (alpha) => update({ alpha }),
    });
    axisField = createAxisField({
      label: 'Axis β',
      value: state.axis,
      onChange: (axis) => update({ axis }, 'field'),
    });
    const fromModel = createButton('Use the airplane’s rotation', () => {
      const { axis, angle } = signedAxisAngle(rotationOf(state));
      const round = (c: number) => Number(c.toFixed(4));
      update({
        alpha: Number((angle / DEG).toFixed(2)),
        axis: { x: round(axis.x), y: round(axis.y), z: round(axis.z) },
      });
    });
    const about180 = createButton('180° about z (the paper’s example)', () =>
      update({ alpha: 180, axis: { x: 0, y: 0, z: 1 } }),
    );
    s31.append(
      inlineControls(
        '§3.1 axis–angle',
        alphaSlider.element,
        axisField.element,
        controlRow(fromModel, about180),
      ),
    );
    const aaHost = document.createElement('div');
    s31.append(aaHost);
    groups.push(mountEquationPanels(aaHost, axisAnglePanels, state, { url }));
    s31.append(
      para(
        'So a rotation of 180° about the z-axis is simply $\\mathbf{q} = \\mathbf{k}$: $\\cos 90^\\circ = 0$ and $\\sin 90^\\circ = 1$. The paper prints $\\beta_x$ on $\\mathbf{k}$ where $\\beta_z$ belongs (E8); with its own example that gives $\\mathbf{q} = 0$, which is no rotation at all.',
      ),
    );

    // §3.2
    const s32 = section(
      'lesson-part',
      heading(2, '3.2 Euler angles to rotation matrix', 's32'),
      para(
        'With proper Euler angles $(\\phi, \\theta, \\psi)$ each angle becomes a matrix $x_1, x_2, x_3$. The paper’s $x_1, x_2, x_3$ are passive: they turn the coordinate frame, so their product turns the frame too. Choose ZXZ under the figure to set these angles directly; with another sequence, the airplane’s rotation is converted to ZXZ here.',
      ),
    );
    const s32Host = document.createElement('div');
    s32.append(s32Host);
    groups.push(mountEquationPanels(s32Host, properEulerPanels, state, { url }));
    s32.append(
      para(
        'The paper ends: “once we have a rotation matrix, it is not possible to unambiguously find which angles produced it.” The panel above recovers them: for $\\theta \\in (0, \\pi)$ they are unique, and only at $\\theta = 0$ or $\\pi$, where the two z-turns share an axis, is just their sum (or difference) known. That is gimbal lock for this convention; set the middle angle to 0° to see it.',
      ),
    );

    // §3.3
    const s33 = section(
      'lesson-part',
      heading(2, '3.3 Comparison between methods', 's33'),
      para(
        'Each description has its costs. A matrix holds nine numbers for three degrees of freedom; a quaternion holds four; an axis and an angle hold four with one constraint. All three below describe the airplane’s current rotation, and each is converted from the others with a check.',
      ),
    );
    const s33Host = document.createElement('div');
    s33.append(s33Host);
    groups.push(mountEquationPanels(s33Host, comparisonPanels, state, { url }));
    const gimbalLink = document.createElement('a');
    gimbalLink.href = '#/gimbal?beta=90';
    gimbalLink.textContent = 'the gimbal lesson';
    s33.append(
      para(
        'Quaternions are unambiguous up to sign: $\\mathbf{q}$ and $-\\mathbf{q}$ are the only unit quaternions of a rotation, and they are the same rotation, not opposite ones (E12). Switch on “Apply −q” under the figure: the airplane does not move. The paper also says gimbal lock is inherent to rotation matrices; in fact it belongs to three-angle parametrisations and to physical gimbals. A matrix or a unit quaternion has no singularity, and converting either back to Euler angles brings it back: see ',
        gimbalLink,
        '.',
      ),
    );

    slots.text.append(intro, s31, s32, s33);
    cleanups.push(() => {
      intro.remove();
      s31.remove();
      s32.remove();
      s33.remove();
    });
  }

  // ---------------------------------------------------------------- controls under the scene
  const seqSelect = createSelect<Sequence>({
    label: 'Euler sequence (intrinsic)',
    options: SEQUENCES.map((value) => ({ value, label: SEQUENCE_LABELS[value] })),
    value: state.seq,
    onChange: (seq) => update({ seq }),
  });
  const keys = ['phi', 'theta2', 'psi'] as const;
  const angleSliders = keys.map((key) =>
    createSlider({
      label: '',
      min: -180,
      max: 180,
      step: 1,
      value: state[key],
      format: angleFormat,
      onInput: (value) => update({ [key]: value } as Partial<EulerState>),
    }),
  );
  const labelAngles = (): void => {
    angleSliders.forEach((slider, i) => {
      const label = slider.element.querySelector('label');
      if (label)
        label.textContent = `${ANGLE_NAMES[state.seq][i]} about ${ANGLE_AXES[state.seq][i]}`;
    });
  };
  const negToggle = createToggle({
    label: 'Apply −q',
    pressed: state.neg,
    onChange: (neg) => update({ neg }),
  });
  const reset = createButton('Reset angles', () => update({ phi: 30, theta2: 50, psi: 70 }));
  const status = document.createElement('p');
  status.className = 'lesson-status';
  status.setAttribute('aria-live', 'polite');
  slots.controls.append(
    seqSelect.element,
    ...angleSliders.map((s) => s.element),
    controlRow(negToggle.element, reset),
    status,
  );
  cleanups.push(() => {
    seqSelect.element.remove();
    angleSliders.forEach((s) => s.element.remove());
    negToggle.element.parentElement?.remove();
    status.remove();
  });

  groups.push(mountEquationPanels(slots.keyPanels, keyPanels, state, { url, mode: 'substituted' }));

  // ---------------------------------------------------------------- one state, every view
  const render = (): void => {
    const applied = appliedOf(state);
    const { axis, angle } = signedAxisAngle(applied);
    scene.update({ applied, axis, angle });
    for (const group of groups) group.update(state);
    labelAngles();
    const names = ANGLE_NAMES[state.seq];
    const deg = (angle / DEG).toFixed(1);
    const ax = [axis.x, axis.y, axis.z].map((c) => c.toFixed(2).replace(/^-/, '\u2212')).join(', ');
    status.textContent = state.neg
      ? `Applying −q: a ${deg}° turn about −u. The airplane has not moved.`
      : `q turns the airplane by ${deg}° about u = (${ax}).`;
    stage.describe(
      `An airplane turned by the ${state.seq} angles ${names[0]} = ${degreesText(state.phi)}, ${names[1]} = ${degreesText(state.theta2)}, ${names[2]} = ${degreesText(state.psi)}: a turn of ${deg}° about the purple axis (${ax}), with its body axes x′, y′, z′.`,
    );
    stage.element.dataset.modelMatrix = scene
      .modelMatrix()
      .map((v) => (Math.abs(v) < 5e-8 ? 0 : v).toFixed(7))
      .join(',');
    stage.requestRender();
  };

  const update = (patch: Partial<EulerState>, source: 'field' | 'other' = 'other'): void => {
    state = { ...state, ...patch };
    url.write(schema, state);
    // Keep every control showing the state (presets and "use the airplane's rotation" set several).
    thetaSlider?.set(state.theta);
    alphaSlider?.set(state.alpha);
    // Never rewrite the field the student is typing in.
    if (patch.axis && source !== 'field') axisField?.set(state.axis);
    angleSliders.forEach((s, i) => s.set(state[keys[i]!]));
    seqSelect.set(state.seq);
    negToggle.set(state.neg);
    render();
  };

  labelAngles();
  render();

  return {
    dispose() {
      for (const group of groups) group.dispose();
      scene.dispose();
      for (const cleanup of cleanups) cleanup();
    },
  };
}
