/**
 * Lesson `#/algebra` (§2 and §2.1): what a quaternion is (Def 2.0.1, E1 corrected), how quaternions
 * add and multiply (Eq 1, Table 1 with E2 corrected), that the product does not commute (and which
 * pairs still do, E4), the properties of Thm 2.1.1 (cancellation needs q ≠ 0, E3), the conjugate,
 * absolute value and inverse, and the group Q8 with its cycle diagram (Figure 1) and Thm 2.1.2 (E5).
 */
import { formatPlain, quatPlain, type EquationView } from '../../equations';
import { multiply, norm } from '../../math';
import type { Quat } from '../../math';
import { createSlider, type Slider } from '../../ui/controls';
import {
  createEquationPanel,
  mountEquationPanels,
  panelLinkSchema,
  type EquationPanels,
} from '../../ui/equation-panel';
import { createQuatField, type QuatField } from '../../ui/quat-field';
import type { LessonContext, MountedLesson } from '../types';
import {
  commuteView,
  conjugateView,
  defView,
  eq1View,
  additionView,
  propertiesView,
  tableView,
} from './equations';
import { para, section, tex } from '../../ui/prose-html';
import { QUAT_PART_LIMIT } from '../../ui/url-state';
import { COLORS, createAlgebraScene } from './scene';
import {
  PRESETS,
  Q8,
  UNIT,
  cellParts,
  commutator,
  commutingPairsInQ8,
  schema,
  type AlgebraState,
  type Cell,
} from './state';
import { createTable, cycleDiagram } from './table';
import './algebra.css';

const COEFFS = [
  { key: 'w', name: 'a', unit: '' },
  { key: 'x', name: 'b', unit: 'i' },
  { key: 'y', name: 'c', unit: 'j' },
  { key: 'z', name: 'd', unit: 'k' },
] as const;

const same = (a: Quat, b: Quat): boolean =>
  a.w === b.w && a.x === b.x && a.y === b.y && a.z === b.z;

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: AlgebraState = url.read(schema);
  const link = url.read(panelLinkSchema);
  const owned: HTMLElement[] = [];
  const groups: EquationPanels<AlgebraState>[] = [];
  const cleanups: (() => void)[] = [];
  const updaters: (() => void)[] = [];
  const addPanels = (host: HTMLElement, build: (s: AlgebraState) => EquationView[]) =>
    groups.push(mountEquationPanels(host, build, state, { url }));

  stage.setView([4.2, 3.0, 2.6], [0, 0, 0.2]);
  const scene = createAlgebraScene(stage);

  // Table 1 is its own panel so that its "show as printed" switch also redraws the grid.
  let tablePrinted = link.eq === 'table1' && link.printed;
  const table = createTable((cell: Cell) => set({ ...state, cell }));
  let tablePanel: ReturnType<typeof createEquationPanel> | null = null;
  const liveQ8 = document.createElement('span');
  const liveIj = document.createElement('span');

  // ---------------------------------------------------------------- reading column (paper order)
  if (!embed) {
    const def = section(slots.text, 'What a quaternion is: Def 2.0.1');
    def.append(
      para(
        'A quaternion is a number of the form $a + b\\mathbf{i} + c\\mathbf{j} + d\\mathbf{k}$, where $a, b, c, d$ are real numbers, $\\mathbf{i}, \\mathbf{j}, \\mathbf{k}$ are square roots of $-1$, and $\\mathbf{i}\\mathbf{j}\\mathbf{k} = -1$. The paper prints the last coefficient as $c$ again (erratum E1); a quaternion has four independent coefficients, so it must be $d$.',
      ),
      para(
        'Type your own $\\mathbf{q}$, $\\mathbf{r}$ and $\\mathbf{s}$ under the figure, as <code>1 + 2i - 3j + 4k</code> or as four numbers <code>[1, 2, -3, 4]</code>, or drag the sliders for the coefficients of $\\mathbf{q}$. The figure draws their vector parts, $b\\mathbf{i} + c\\mathbf{j} + d\\mathbf{k}$, as arrows, each divided by the quaternion’s absolute value so that small and large ones read side by side.',
      ),
    );
    addPanels(def, (s) => [defView(s)]);

    const sum = section(slots.text, 'Adding quaternions');
    sum.append(
      para(
        'The addition and subtraction of quaternions is the same as 4D vector addition: adding quaternions is simply separately adding the coefficients of $1$, $\\mathbf{i}$, $\\mathbf{j}$ and $\\mathbf{k}$. The default $\\mathbf{q}$ and $\\mathbf{r}$ are the paper’s example.',
      ),
    );
    addPanels(sum, (s) => [additionView(s)]);

    const mult = section(slots.text, 'Multiplying: Hamilton’s rules');
    const { ij, ijk, kk } = (() => {
      const i = UNIT.i;
      const j = UNIT.j;
      const k = UNIT.k;
      const ijq = multiply(i, j);
      return { ij: ijq, ijk: multiply(ijq, k), kk: multiply(k, k) };
    })();
    liveIj.textContent = `${quatPlain(ij, 0)} (ijk = ${quatPlain(ijk, 0)}, k² = ${quatPlain(kk, 0)})`;
    mult.append(
      para(
        'Since $\\mathbf{i}, \\mathbf{j}, \\mathbf{k}$ are square roots of $-1$, $\\mathbf{i}^2 = \\mathbf{j}^2 = \\mathbf{k}^2 = -1$. It is not so clear what $\\mathbf{i}\\mathbf{j}$ is. It cannot be $-1$, because $\\mathbf{i}\\mathbf{j}\\mathbf{k} = -1$ and $\\mathbf{k} \\neq 1$. Using Eq 1: $\\mathbf{i}\\mathbf{j} = -\\mathbf{i}\\mathbf{j}(-1) = -\\mathbf{i}\\mathbf{j}\\mathbf{k}^2 = -(\\mathbf{i}\\mathbf{j}\\mathbf{k})\\mathbf{k} = -(-1)\\mathbf{k} = \\mathbf{k}$.',
      ),
    );
    addPanels(mult, () => [eq1View()]);
    const ijLine = para(
      'Multiplying them out in the app gives the same: $\\mathbf{i}\\mathbf{j}$ = ',
      'al-live',
    );
    ijLine.append(liveIj, '.');
    mult.append(ijLine);

    const tab = section(slots.text, 'Table 1: every product of i, j and k');
    tab.append(
      para(
        'A full table of the products of $1, \\mathbf{i}, \\mathbf{j}, \\mathbf{k}$, read as (row)·(column). Every entry here is computed, not typed in. The paper’s Table 1 gets row $\\mathbf{k}$ wrong (erratum E2): it prints $\\mathbf{k}\\mathbf{i} = -\\mathbf{j}$ and $\\mathbf{k}\\mathbf{j} = \\mathbf{i}$, but $\\mathbf{k}\\mathbf{i} = \\mathbf{j}$ and $\\mathbf{k}\\mathbf{j} = -\\mathbf{i}$. “Show as printed” on the panel puts the paper’s entries back into both tables, marked.',
      ),
      table.element,
    );
    const tryButton = document.createElement('button');
    tryButton.type = 'button';
    tryButton.className = 'control-button al-try';
    tryButton.addEventListener('click', () => {
      const { row, col } = cellParts(state.cell);
      set({ ...state, q: UNIT[row], r: UNIT[col] });
    });
    tab.append(tryButton);
    cleanups.push(() => tryButton.remove());
    const updateTry = (): void => {
      const { row, col } = cellParts(state.cell);
      tryButton.textContent = `Multiply ${row}·${col} in the figure (q = ${row}, r = ${col})`;
    };
    tablePanel = createEquationPanel(tab, tableView(state), {
      printed: tablePrinted,
      onChange: ({ printed }) => {
        tablePrinted = printed;
        table.set(state.cell, tablePrinted);
      },
    });
    if (link.eq === 'table1') {
      tablePanel.element.classList.add('is-linked');
      requestAnimationFrame(() => tablePanel?.element.scrollIntoView({ block: 'center' }));
    }
    const tableUpdate = (): void => {
      updateTry();
      tablePanel?.update(tableView(state));
    };
    updaters.push(tableUpdate);

    const comm = section(slots.text, 'Not commutative');
    comm.append(
      para(
        'Quaternion multiplication is not commutative: $\\mathbf{i}\\mathbf{j} = \\mathbf{k}$ but $\\mathbf{j}\\mathbf{i} = -\\mathbf{k}$. In the figure, $V(\\mathbf{q}\\mathbf{r})$ in <span class="al-swatch al-qr">green</span> and $V(\\mathbf{r}\\mathbf{q})$ in <span class="al-swatch al-rq">vermillion</span> point different ways. They differ by twice the cross product of the vector parts, so some pairs <em>do</em> commute: any two whose vector parts are parallel, such as $1$ and $\\mathbf{i}$, or $\\mathbf{q}$ and $\\mathbf{q}^*$. Try the preset “A pair that commutes”.',
      ),
    );
    addPanels(comm, (s) => [commuteView(s)]);

    const props = section(slots.text, 'Properties of multiplication: Thm 2.1.1');
    props.append(
      para(
        'Quaternion multiplication is not commutative, but other algebraic properties hold: (1) associativity $\\mathbf{q}(\\mathbf{r}\\mathbf{s}) = (\\mathbf{q}\\mathbf{r})\\mathbf{s}$, (2) distributivity $\\mathbf{q}(\\mathbf{r} + \\mathbf{s}) = \\mathbf{q}\\mathbf{r} + \\mathbf{q}\\mathbf{s}$, (3) every $\\mathbf{q} \\neq 0$ has an inverse, and (4) cancellation. The paper states cancellation as “if $\\mathbf{q}\\mathbf{r} = \\mathbf{q}\\mathbf{s}$ then $\\mathbf{r} = \\mathbf{s}$”, which needs $\\mathbf{q} \\neq 0$ (erratum E3): with $\\mathbf{q} = 0$ both products are 0 for any $\\mathbf{r} \\neq \\mathbf{s}$. Try the preset “q = 0”.',
      ),
    );
    addPanels(props, (s) => [propertiesView(s)]);

    const conj = section(slots.text, 'Scalar part, vector part, conjugate and absolute value');
    conj.append(
      para(
        'Written as $\\mathbf{q} = a + b\\mathbf{i} + c\\mathbf{j} + d\\mathbf{k}$, a quaternion is in <em>Cartesian form</em>. Just as a complex number has a real and an imaginary part, $\\mathbf{q}$ has a <em>scalar</em> part $S\\mathbf{q} = a$ and a <em>vector</em> part $V\\mathbf{q} = b\\mathbf{i} + c\\mathbf{j} + d\\mathbf{k}$. The conjugate is $\\mathbf{q}^* = S\\mathbf{q} - V\\mathbf{q}$ and the absolute value $|\\mathbf{q}| = \\sqrt{a^2 + b^2 + c^2 + d^2}$. Dividing the conjugate by $|\\mathbf{q}|^2$ gives the inverse of part 3, which is why $\\mathbf{q} = 0$ has none.',
      ),
    );
    addPanels(conj, (s) => [conjugateView(s)]);

    const group = section(slots.text, 'The quaternion group');
    const pairs = commutingPairsInQ8();
    liveQ8.textContent = `${pairs} of the ${Q8.length * Q8.length}`;
    const groupPara = para(
      'Quaternions also appear in abstract algebra: $Q_8 = \\{\\pm 1, \\pm\\mathbf{i}, \\pm\\mathbf{j}, \\pm\\mathbf{k}\\}$ is a non-abelian group. The paper says this means $a * b \\neq b * a$ for all $a, b$ (erratum E4), but non-abelian only means that <em>some</em> pair does not commute. Multiplying all of them out, ',
    );
    groupPara.append(
      liveQ8,
      ' ordered pairs of Q8 commute (every pair that involves ±1, and every element with itself or its negative).',
    );
    group.append(groupPara);
    const fig = document.createElement('figure');
    fig.className = 'al-figure';
    const figCaption = document.createElement('figcaption');
    figCaption.innerHTML =
      'Figure 1: the cycle diagram of Q8. Each of i, j, k generates a cycle 1 → x → −1 → −x → 1. (The paper’s text calls it Figure 3, a typo.)';
    fig.append(cycleDiagram(), figCaption);
    group.append(
      fig,
      para(
        'Every subgroup of $Q_8$ is normal, which makes it <em>Hamiltonian</em>. That is true of the group $Q_8$, not of all nonzero or unit quaternions: the rotations about one axis form a subgroup of the unit quaternions that is not normal.',
      ),
    );

    const closed = section(slots.text, 'Thm 2.1.2, corrected');
    closed.append(
      para(
        'The paper’s Thm 2.1.2 says “the quaternions are not closed under multiplication”. That is false (erratum E5): the product of two quaternions is always a quaternion, as every panel on this page shows. What its proof really shows is that $1, \\mathbf{i}, \\mathbf{j}$ alone are not closed: if $\\mathbf{i}\\mathbf{j} = a + b\\mathbf{i} + c\\mathbf{j}$ with real $a, b, c$, multiplying by $\\mathbf{i}$ gives $-\\mathbf{j} = -b + a\\mathbf{i} + c(\\mathbf{i}\\mathbf{j})$, then $-\\mathbf{j} = -b + a\\mathbf{i} + c(a + b\\mathbf{i} + c\\mathbf{j})$, so $0 = (ac - b) + (a + bc)\\mathbf{i} + (c^2 + 1)\\mathbf{j}$ and $c^2 = -1$, impossible for real $c$. That is why a fourth unit $\\mathbf{k} = \\mathbf{i}\\mathbf{j}$ is needed. (The paper’s lines have three slips, corrected here.)',
      ),
    );
  }

  // --------------------------------------------------------------------------------- controls
  const controls = document.createElement('div');
  controls.className = 'al-controls';
  owned.push(controls);
  const presetRow = document.createElement('div');
  presetRow.className = 'al-presets';
  presetRow.setAttribute('role', 'group');
  presetRow.setAttribute('aria-label', 'Presets');
  const presetButtons = PRESETS.map((preset) => {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'control-toggle';
    b.textContent = preset.label;
    b.addEventListener('click', () => set(preset.apply(state)));
    presetRow.append(b);
    return { preset, button: b };
  });

  const fields: Record<'q' | 'r' | 's', QuatField> = {
    q: createQuatField({
      label: 'q',
      value: state.q,
      maxPart: QUAT_PART_LIMIT,
      onChange: (q) => set({ ...state, q }, 'q'),
    }),
    r: createQuatField({
      label: 'r',
      value: state.r,
      maxPart: QUAT_PART_LIMIT,
      onChange: (r) => set({ ...state, r }, 'r'),
    }),
    s: createQuatField({
      label: 's (for Thm 2.1.1)',
      value: state.s,
      maxPart: QUAT_PART_LIMIT,
      onChange: (s) => set({ ...state, s }, 's'),
    }),
  };
  const dot = (colour: string): HTMLSpanElement => {
    const d = document.createElement('span');
    d.className = 'al-dot';
    d.style.background = colour;
    return d;
  };
  fields.q.element.querySelector('label')?.prepend(dot(COLORS.q));
  fields.r.element.querySelector('label')?.prepend(dot(COLORS.r));

  const coeffBox = document.createElement('fieldset');
  coeffBox.className = 'al-coeffs';
  const legend = document.createElement('legend');
  legend.textContent = 'q = a + bi + cj + dk';
  coeffBox.append(legend);
  const coeffSliders: { key: 'w' | 'x' | 'y' | 'z'; slider: Slider }[] = COEFFS.map(
    ({ key, name, unit }) => {
      const slider = createSlider({
        label: unit ? `${name} (coefficient of ${unit})` : `${name} (scalar part)`,
        min: -5,
        max: 5,
        step: 0.1,
        value: state.q[key],
        name: `q-${name}`,
        onInput: (value) => set({ ...state, q: { ...state.q, [key]: value } }, 'slider'),
      });
      coeffBox.append(slider.element);
      return { key, slider };
    },
  );

  controls.append(presetRow, fields.q.element, coeffBox, fields.r.element, fields.s.element);
  slots.controls.append(controls);

  // ------------------------------------------------------------------------- key readout
  const readout = document.createElement('dl');
  readout.className = 'al-readout';
  readout.setAttribute('aria-label', 'Live values');
  const rows = {
    qr: document.createElement('dd'),
    rq: document.createElement('dd'),
    verdict: document.createElement('dd'),
    norm: document.createElement('dd'),
    scale: document.createElement('dd'),
  };
  const addRow = (html: string, dd: HTMLElement): void => {
    const dt = document.createElement('dt');
    dt.innerHTML = html;
    readout.append(dt, dd);
  };
  addRow(
    `<span class="al-dot" style="background:${COLORS.qr}"></span>${tex('\\mathbf{q}\\mathbf{r}')}`,
    rows.qr,
  );
  addRow(
    `<span class="al-dot" style="background:${COLORS.rq}"></span>${tex('\\mathbf{r}\\mathbf{q}')}`,
    rows.rq,
  );
  addRow('Commute?', rows.verdict);
  addRow(tex('|\\mathbf{q}\\mathbf{r}|'), rows.norm);
  addRow('Scale', rows.scale);
  const keyHost = document.createElement('div');
  keyHost.className = 'al-key';
  keyHost.append(readout);
  owned.push(keyHost);
  slots.keyPanels.append(keyHost);
  if (embed) addPanels(keyHost, (s) => [commuteView(s), propertiesView(s)]);

  // ------------------------------------------------------------------------------ updates
  function render(): void {
    scene.update(state);
    for (const g of groups) g.update(state);
    for (const u of updaters) u();
    table.set(state.cell, tablePrinted);
    const qr = multiply(state.q, state.r);
    const rq = multiply(state.r, state.q);
    rows.qr.textContent = quatPlain(qr, 3);
    rows.rq.textContent = quatPlain(rq, 3);
    rows.verdict.textContent = commutator(state.q, state.r).commute
      ? 'yes: qr = rq'
      : 'no: qr ≠ rq';
    rows.norm.textContent = `${formatPlain(norm(qr))} = |q||r| = ${formatPlain(norm(state.q))} · ${formatPlain(norm(state.r))}`;
    rows.scale.textContent = 'each arrow is V(x)/|x|: the quaternion divided by its absolute value';
    for (const { preset, button } of presetButtons) {
      const applied = preset.apply(state);
      button.setAttribute(
        'aria-pressed',
        String(same(applied.q, state.q) && same(applied.r, state.r) && same(applied.s, state.s)),
      );
    }
  }

  /** `from` names the control that made the change, which keeps the student's text as typed. */
  function set(next: AlgebraState, from?: 'q' | 'r' | 's' | 'slider'): void {
    state = next;
    url.write(schema, state);
    for (const key of ['q', 'r', 's'] as const) if (from !== key) fields[key].set(state[key]);
    if (from !== 'slider') for (const { key, slider } of coeffSliders) slider.set(state.q[key]);
    render();
  }

  render();

  return {
    dispose() {
      for (const c of cleanups) c();
      for (const g of groups) g.dispose();
      tablePanel?.dispose();
      table.dispose();
      for (const f of Object.values(fields)) f.dispose();
      scene.dispose();
      for (const el of owned) el.remove();
      slots.text.replaceChildren();
    },
  };
}
