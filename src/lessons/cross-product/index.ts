/**
 * Lesson `#/cross-product` (§2.2): the product of two pure quaternions splits into minus their dot
 * product (Eq 2) and their cross product (Eq 3), so qr = −q·r + q×r (Eq 4). The scene shows q, r,
 * their parallelogram and q × r perpendicular to both; the panels prove each equation live, with
 * E6 (the sign of k in Eq 3) corrected and the pure-quaternion preconditions of Eq 2 and Eq 4.
 */
import { eq3, eq4, formatPlain } from '../../equations';
import { angleBetween, cross, dot3, length, vec3 } from '../../math';
import type { Vec3 } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import { mountEquationPanels } from '../../ui/equation-panel';
import type { LessonContext, MountedLesson } from '../types';
import { expandedProduct, eq2View, eq3View, eq4View, geometricForms } from './equations';
import { para, section, tex } from '../../ui/prose-html';
import { COLORS, createCrossScene, sceneScale } from './scene';
import {
  COMPONENT_MAX,
  COMPONENT_MIN,
  PRESETS,
  degenerateNote,
  isPure,
  quatQ,
  quatR,
  schema,
  type CrossState,
} from './state';
import './cross-product.css';

const SUB = ['₁', '₂'] as const;

function sameVec(a: Vec3, b: Vec3): boolean {
  return a.x === b.x && a.y === b.y && a.z === b.z;
}

function sameState(a: CrossState, b: CrossState): boolean {
  return sameVec(a.q, b.q) && sameVec(a.r, b.r) && a.a1 === b.a1 && a.a2 === b.a2;
}

/** Slider values snap to 0.1; a URL may carry finer numbers, which the sliders then show rounded. */
const snap = (v: number): number => Math.round(v * 1000) / 1000;

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: CrossState = url.read(schema);
  const cleanups: (() => void)[] = [];
  const owned: HTMLElement[] = [];

  stage.setView([3.6, 2.7, 2.3], [0.2, 0.2, 0.35]);
  const scene = createCrossScene(stage);

  // ---------------------------------------------------------------- reading column (paper order)
  const panelGroups: { update(s: CrossState): void; dispose(): void }[] = [];
  const addPanels = (host: HTMLElement, build: (s: CrossState) => ReturnType<typeof eq3>[]) => {
    const group = mountEquationPanels(host, build, state, { url });
    panelGroups.push(group);
  };

  if (!embed) {
    const intro = section(slots.text, 'Pure quaternions');
    intro.append(
      para(
        'When using quaternions for geometry, usually the <em>pure quaternion</em> is used. A pure quaternion is simply a quaternion of the form $\\mathbf{q} = x\\mathbf{i} + y\\mathbf{j} + z\\mathbf{k}$, because it can be used to represent a point in 3D. Its scalar part is 0.',
      ),
      para(
        'Take two of them, $\\mathbf{q} = x_1\\mathbf{i} + y_1\\mathbf{j} + z_1\\mathbf{k}$ in <span class="cp-swatch cp-q">orange</span> and $\\mathbf{r} = x_2\\mathbf{i} + y_2\\mathbf{j} + z_2\\mathbf{k}$ in <span class="cp-swatch cp-r">blue</span>, and multiply them out with the rules of Eq 1, one term at a time. Drag the sliders under the figure and watch every number follow.',
      ),
    );
    addPanels(intro, (s) => [expandedProduct(s)]);
    intro.append(
      para(
        'The nine terms fall into two groups. The squares $\\mathbf{i}^2, \\mathbf{j}^2, \\mathbf{k}^2$ give a real number; the mixed products $\\mathbf{i}\\mathbf{j}, \\mathbf{j}\\mathbf{k}, \\ldots$ give a vector. The two groups are the dot product and the cross product.',
      ),
    );

    const dot = section(slots.text, 'The dot product: Eq 2');
    dot.append(
      para(
        'We define a <em>dot product</em> of two quaternions $\\mathbf{q}$ and $\\mathbf{r}$ by minus the scalar part of their product:',
      ),
    );
    addPanels(dot, (s) => [eq2View(s)]);
    dot.append(
      para(
        'Eq 2 holds for <strong>pure</strong> quaternions only. With scalar parts $a_1, a_2$ the product’s scalar part is $a_1 a_2 - \\mathbf{v}_1\\cdot\\mathbf{v}_2$, so $-S(\\mathbf{q}\\mathbf{r})$ picks up $-a_1a_2$. Try it with the scalar-part sliders under “Leave the pure quaternions”.',
        'cp-precondition',
      ),
    );

    const crossPart = section(slots.text, 'The cross product: Eq 3');
    crossPart.append(
      para(
        'Similarly, the vector part of the product is the <em>cross product</em> of $\\mathbf{q}$ and $\\mathbf{r}$. The paper prints the sign of the $\\mathbf{k}$ term wrong (erratum E6): since $\\mathbf{i}\\mathbf{j} = \\mathbf{k}$, the $\\mathbf{k}$ component of $\\mathbf{q}\\times\\mathbf{r}$ is $+(x_1y_2 - x_2y_1)$. The panel shows the corrected form; “Show as printed” puts the paper’s minus back and the check fails whenever the $\\mathbf{k}$ component is not zero (try the preset $\\mathbf{q} = \\mathbf{i}$, $\\mathbf{r} = \\mathbf{j}$: the printed form gives $-\\mathbf{k}$).',
      ),
    );
    addPanels(crossPart, (s) => [eq3View(s)]);
    crossPart.append(
      para(
        'Again, this is the same as the geometric $\\mathbf{q}\\times\\mathbf{r} = |\\mathbf{q}||\\mathbf{r}|\\sin(\\phi)\\,\\mathbf{u}$, where $\\phi$ is the angle between the vectors and $\\mathbf{u}$ is a pure unit quaternion perpendicular to the plane formed by $\\mathbf{q}$ and $\\mathbf{r}$. In the figure, $\\mathbf{q}\\times\\mathbf{r}$ is the <span class="cp-swatch cp-c">green</span> arrow; its length is the area of the shaded parallelogram.',
      ),
    );
    addPanels(crossPart, (s) => [geometricForms(s)]);
    crossPart.append(
      para(
        'When $\\mathbf{q}$ and $\\mathbf{r}$ are parallel, $\\sin(\\phi) = 0$: the parallelogram is flat, $\\mathbf{q}\\times\\mathbf{r} = 0$, and there is no perpendicular $\\mathbf{u}$ at all. Try the “Parallel” preset.',
      ),
    );

    const both = section(slots.text, 'Putting them together: Eq 4');
    both.append(
      para(
        'By combining the scalar result of the dot product and the vector result of the cross product, we can construct quaternion multiplication:',
      ),
    );
    addPanels(both, (s) => [eq4View(s)]);
    both.append(
      para(
        'This gives us a geometric way of seeing quaternion multiplication: the product of two pure quaternions is <em>minus</em> how much they point the same way, plus the oriented area they span. Like Eq 2, Eq 4 needs pure quaternions. In general $\\mathbf{q}\\mathbf{r} = (a_1a_2 - \\mathbf{v}_1\\cdot\\mathbf{v}_2) + (a_1\\mathbf{v}_2 + a_2\\mathbf{v}_1 + \\mathbf{v}_1\\times\\mathbf{v}_2)$.',
      ),
      para(
        'Two consequences the next lesson uses: a pure unit quaternion squares to $-1$ (take $\\mathbf{r} = \\mathbf{q}$, so $\\mathbf{q}\\cdot\\mathbf{q} = 1$ and $\\mathbf{q}\\times\\mathbf{q} = 0$), and perpendicular pure quaternions anticommute, $\\mathbf{q}\\mathbf{r} = \\mathbf{q}\\times\\mathbf{r} = -\\mathbf{r}\\mathbf{q}$.',
      ),
    );
  }

  // --------------------------------------------------------------------------------- controls
  const controls = document.createElement('div');
  controls.className = 'cp-controls';
  owned.push(controls);

  const presetRow = document.createElement('div');
  presetRow.className = 'cp-presets';
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetButtons = PRESETS.map((preset) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = preset.label;
    b.dataset.preset = preset.id;
    b.addEventListener('click', () => set(preset.state));
    presetRow.append(b);
    return { preset, button: b };
  });

  const sliders: { key: 'q' | 'r'; axis: 'x' | 'y' | 'z'; slider: Slider }[] = [];
  const vectorFieldset = (key: 'q' | 'r', index: 0 | 1): HTMLFieldSetElement => {
    const fs = document.createElement('fieldset');
    fs.className = `cp-vector cp-vector-${key}`;
    const legend = document.createElement('legend');
    const sub = SUB[index];
    legend.innerHTML = `<span class="cp-dot" style="background:${key === 'q' ? COLORS.q : COLORS.r}"></span>${key} = x${sub}i + y${sub}j + z${sub}k`;
    fs.append(legend);
    for (const axis of ['x', 'y', 'z'] as const) {
      const slider = createSlider({
        label: `${axis}${sub}`,
        min: COMPONENT_MIN,
        max: COMPONENT_MAX,
        step: 0.1,
        value: state[key][axis],
        name: `${key}-${axis}`,
        onInput: (value) => {
          const v = state[key];
          set({
            ...state,
            [key]: vec3(
              axis === 'x' ? value : v.x,
              axis === 'y' ? value : v.y,
              axis === 'z' ? value : v.z,
            ),
          });
        },
      });
      sliders.push({ key, axis, slider });
      fs.append(slider.element);
    }
    return fs;
  };
  const vectors = document.createElement('div');
  vectors.className = 'cp-vectors';
  vectors.append(vectorFieldset('q', 0), vectorFieldset('r', 1));

  const note = document.createElement('p');
  note.className = 'cp-note';
  note.setAttribute('role', 'status');

  const scalarBox = document.createElement('details');
  scalarBox.className = 'cp-scalar';
  const summary = document.createElement('summary');
  summary.textContent = 'Leave the pure quaternions: add scalar parts';
  const scalarHelp = document.createElement('p');
  scalarHelp.className = 'cp-help';
  scalarHelp.textContent =
    'Eq 2, Eq 3 and Eq 4 assume a₁ = a₂ = 0. Give q or r a scalar part and watch Eq 3 and Eq 4 fail: the product gains a₁v₂ + a₂v₁ in its vector part. Eq 2 fails only once both have one, when the scalar part gains a₁a₂.';
  const scalarSliders = (['a1', 'a2'] as const).map((key, i) =>
    createSlider({
      label: `a${SUB[i]} (scalar part of ${i === 0 ? 'q' : 'r'})`,
      min: COMPONENT_MIN,
      max: COMPONENT_MAX,
      step: 0.1,
      value: state[key],
      name: key,
      onInput: (value) => set({ ...state, [key]: value }),
    }),
  );
  scalarBox.append(summary, scalarHelp, ...scalarSliders.map((s) => s.element));
  if (!isPure(state)) scalarBox.open = true;

  controls.append(presetRow, vectors, note, scalarBox);
  slots.controls.append(controls);

  // ------------------------------------------------------------------------- key readout
  const readout = document.createElement('dl');
  readout.className = 'cp-readout';
  readout.setAttribute('aria-label', 'Live values');
  const rows = {
    dot: document.createElement('dd'),
    cross: document.createElement('dd'),
    area: document.createElement('dd'),
    phi: document.createElement('dd'),
    scale: document.createElement('dd'),
  };
  const term = (html: string, dd: HTMLElement): void => {
    const dt = document.createElement('dt');
    dt.innerHTML = html;
    readout.append(dt, dd);
  };
  term(tex('\\mathbf{q}\\cdot\\mathbf{r}'), rows.dot);
  term(
    `<span class="cp-dot" style="background:${COLORS.cross}"></span>${tex('\\mathbf{q}\\times\\mathbf{r}')}`,
    rows.cross,
  );
  term(`${tex('|\\mathbf{q}\\times\\mathbf{r}|')} (area)`, rows.area);
  term(tex('\\phi'), rows.phi);
  term('Axes', rows.scale);
  const keyHost = document.createElement('div');
  keyHost.className = 'cp-key';
  keyHost.append(readout);
  owned.push(keyHost);
  slots.keyPanels.append(keyHost);
  if (embed) {
    const embedPanels = mountEquationPanels(
      keyHost,
      (s: CrossState) => [eq3(quatQ(s), quatR(s)), eq4(quatQ(s), quatR(s))],
      state,
      { url },
    );
    panelGroups.push(embedPanels);
  }

  // ------------------------------------------------------------------------------ updates
  const vecText = (v: Vec3): string =>
    `${formatPlain(v.x)} i ${sign(v.y)} ${formatPlain(Math.abs(v.y))} j ${sign(v.z)} ${formatPlain(Math.abs(v.z))} k`;
  const sign = (x: number): string => (formatPlain(x).startsWith('−') ? '−' : '+');

  const render = (): void => {
    scene.update(state);
    for (const group of panelGroups) group.update(state);
    const text = degenerateNote(state);
    note.textContent = text ?? '';
    note.hidden = text === null;
    rows.dot.textContent = formatPlain(dot3(state.q, state.r));
    rows.cross.textContent = vecText(cross(state.q, state.r));
    rows.area.textContent = formatPlain(length(cross(state.q, state.r)));
    const zero = length(state.q) === 0 || length(state.r) === 0;
    rows.phi.textContent = zero
      ? 'undefined (a vector is zero)'
      : `${formatPlain((angleBetween(state.q, state.r) * 180) / Math.PI)}° = ${formatPlain(angleBetween(state.q, state.r))} rad`;
    rows.scale.textContent = `each axis arrow is ${formatPlain(1.5 / sceneScale(state))} units long`;
    for (const { preset, button } of presetButtons)
      button.setAttribute('aria-pressed', String(sameState(preset.state, state)));
  };

  function set(next: CrossState): void {
    state = next;
    url.write(schema, state);
    for (const { key, axis, slider } of sliders) slider.set(snap(state[key][axis]));
    scalarSliders[0]!.set(snap(state.a1));
    scalarSliders[1]!.set(snap(state.a2));
    render();
  }

  render();

  return {
    dispose() {
      for (const c of cleanups) c();
      for (const group of panelGroups) group.dispose();
      scene.dispose();
      for (const el of owned) el.remove();
      slots.text.replaceChildren();
    },
  };
}
