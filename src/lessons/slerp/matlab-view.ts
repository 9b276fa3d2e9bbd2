/**
 * The §4.2.1 MATLAB section (DOM and SVG, no WebGL: the lesson has one renderer): the paper's
 * listing with the statement being executed highlighted, its printed numbers, every vector of the
 * loop drawn in a small 3D projection (drag or arrow keys to turn it, like `rotate3d`), the
 * iterations control, the active-rotation switch, and the copy buttons.
 */
import { replayPaperListing } from '../../math/matlab';
import type { PaperListingReplay } from '../../math/matlab';
import { createButton, createSlider, createToggle, minus } from '../../ui/controls';
import { setAttr, setText } from '../../ui/text';
import {
  buildTrace,
  listingLines,
  matlabExport,
  pythonExport,
  type ExportOptions,
  type TraceStep,
} from './listing';
import { ITERATIONS_MAX, ITERATIONS_MIN } from './state';

const NS = 'http://www.w3.org/2000/svg';
const PRIMARY = '#E69F00';
const RESULT = '#009E73';

function el<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className?: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  if (className) node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  return node;
}

/** MATLAB's `format short` for a row vector: 4 decimals, exact zeros as 0, right-aligned. */
export function matlabRow(values: readonly number[]): string {
  return values
    .map((v) => {
      const text =
        v === 0 || Object.is(v, -0) ? '0' : Math.abs(v) < 5e-5 ? v.toExponential(1) : v.toFixed(4);
      return minus(text).padStart(10);
    })
    .join('');
}

/** Mixes two #rrggbb colours. */
function mix(a: string, b: string, f: number): string {
  const pa = [1, 3, 5].map((i) => parseInt(a.slice(i, i + 2), 16));
  const pb = [1, 3, 5].map((i) => parseInt(b.slice(i, i + 2), 16));
  return `#${pa
    .map((c, i) =>
      Math.round(c + (pb[i]! - c) * f)
        .toString(16)
        .padStart(2, '0'),
    )
    .join('')}`;
}

export interface MatlabViewState {
  readonly n: number;
  readonly active: boolean;
}

export interface MatlabViewOptions {
  readonly initial: MatlabViewState;
  readonly reducedMotion: boolean;
  /** The student changed the iteration count or the active switch. */
  readonly onChange: (next: MatlabViewState) => void;
  /** The lesson's current keyframes, for the exports. */
  readonly exportOptions: () => Omit<ExportOptions, 'iterations' | 'active'>;
}

export interface MatlabView {
  readonly element: HTMLElement;
  update(state: MatlabViewState): void;
  dispose(): void;
}

export function createMatlabView(options: MatlabViewOptions): MatlabView {
  let state = options.initial;
  let replay: PaperListingReplay = replayPaperListing(state.n, { active: state.active });
  let trace: TraceStep[] = buildTrace(state.n);
  let step = trace.length - 1;
  let stopRun: (() => void) | null = null;

  const section = el('section', 'slerp-matlab');
  section.setAttribute('aria-labelledby', 'slerp-matlab-title');

  // Controls -----------------------------------------------------------------------------------
  const controls = el('div', 'slerp-matlab-controls');
  const iterations = createSlider({
    label: 'iterations',
    min: ITERATIONS_MIN,
    max: ITERATIONS_MAX,
    step: 1,
    value: state.n,
    name: 'iterations',
    onInput: (n) => options.onChange({ ...state, n }),
  });
  iterations.input.dataset.testid = 'matlab-iterations';
  const fig6 = createButton('2 (Figure 6)', () => options.onChange({ ...state, n: 2 }));
  const fig7 = createButton('100 (Figure 7)', () => options.onChange({ ...state, n: 100 }));
  const active = createToggle({
    label: 'Active rotation q r q*',
    pressed: state.active,
    onChange: (pressed) => options.onChange({ ...state, active: pressed }),
  });
  active.element.dataset.testid = 'matlab-active';
  const presetRow = el('div', 'control-row');
  presetRow.append(fig6, fig7, active.element);
  controls.append(iterations.element, presetRow);

  // Listing ------------------------------------------------------------------------------------
  const layout = el('div', 'slerp-matlab-layout');
  const listingBox = el('div', 'slerp-listing');
  const pre = el('pre', 'slerp-listing-code');
  pre.setAttribute('aria-label', 'The paper’s MATLAB listing');
  const code = el('code');
  pre.append(code);
  let lineEls: HTMLElement[] = [];
  const runRow = el('div', 'control-row slerp-run-row');
  const runButton = createButton(
    '▶ Run the listing',
    () => (stopRun ? stop() : run()),
    'control-button slerp-matlab-run',
  );
  runButton.setAttribute('aria-pressed', 'false');
  runButton.dataset.testid = 'matlab-run';
  const stepSlider = createSlider({
    label: 'statement',
    min: 0,
    max: trace.length - 1,
    step: 1,
    value: step,
    format: (v) => `${v + 1} of ${trace.length}`,
    field: false,
    onInput: (v) => {
      stop();
      step = v;
      renderStep();
    },
  });
  stepSlider.input.dataset.testid = 'matlab-step';
  runRow.append(runButton, stepSlider.element);
  const output = el('pre', 'slerp-matlab-output');
  output.setAttribute('aria-label', 'What MATLAB printed');
  output.setAttribute('aria-live', 'off');
  listingBox.append(pre, runRow);

  // Figure -------------------------------------------------------------------------------------
  const figure = el('figure', 'slerp-matlab-figure');
  const plot = svg('svg', {
    viewBox: '-175 -175 350 320',
    role: 'img',
    tabindex: 0,
    class: 'slerp-matlab-svg',
  });
  const plotTitle = svg('title');
  const axesG = svg('g', { class: 'mp-axes' });
  const circleG = svg('path', { class: 'mp-circle', fill: 'none' });
  const vectorsG = svg('g', { class: 'mp-vectors' });
  plot.append(plotTitle, axesG, circleG, vectorsG);
  const figCaption = el('figcaption', 'slerp-matlab-caption');
  figure.append(plot, figCaption);
  const results = el('div', 'slerp-matlab-results');
  results.append(output, figure);
  layout.append(listingBox, results);

  // Explanations and exports -------------------------------------------------------------------
  const exportsRow = el('div', 'control-row slerp-exports');
  const copyStatus = el('p', 'tools-status slerp-copy-status');
  copyStatus.setAttribute('role', 'status');
  const exportDetails = el('details', 'slerp-export-details');
  const exportSummary = el('summary', undefined, 'Show the exported code');
  const exportPre = el('pre', 'slerp-export-code');
  exportDetails.append(exportSummary, exportPre);
  const exportOptions = (): ExportOptions => ({
    ...options.exportOptions(),
    iterations: state.n,
    active: state.active,
  });
  type Language = 'MATLAB' | 'NumPy/SciPy';
  /** The last language copied: what the box shows when opened (MATLAB before any copy). */
  let exportLanguage: Language = 'MATLAB';
  /** Writes the export for the iterations and switches on screen into the box, and returns it. */
  const showExport = (language: Language): string => {
    exportLanguage = language;
    const text =
      language === 'MATLAB' ? matlabExport(exportOptions()) : pythonExport(exportOptions());
    exportPre.textContent = text;
    exportPre.dataset.language = language;
    return text;
  };
  const copy = async (language: Language): Promise<void> => {
    const text = showExport(language);
    const lines = text.split('\n').length;
    try {
      await navigator.clipboard.writeText(text);
      copyStatus.textContent = `Copied ${lines} lines of ${language} (iterations = ${state.n}${state.active ? ', active rotation' : ''}).`;
    } catch {
      exportDetails.open = true;
      copyStatus.textContent = `Your browser did not allow copying: select the ${language} code below and copy it (Ctrl+C or ⌘C).`;
    }
  };
  const copyMatlab = createButton('Copy as MATLAB', () => void copy('MATLAB'));
  copyMatlab.dataset.testid = 'copy-matlab';
  const copyPython = createButton('Copy as NumPy/SciPy', () => void copy('NumPy/SciPy'));
  copyPython.dataset.testid = 'copy-python';
  exportsRow.append(copyMatlab, copyPython);
  exportDetails.addEventListener('toggle', () => {
    if (exportDetails.open) showExport(exportLanguage);
  });

  section.append(controls, layout, exportsRow, copyStatus, exportDetails);

  // Projection (MATLAB's viewmtx for view(az, el); drag to turn) --------------------------------
  let az = (-37.5 * Math.PI) / 180;
  let elv = (30 * Math.PI) / 180;
  const S = 88;
  const project = (x: number, y: number, z: number): [number, number] => {
    const sx = Math.cos(az) * x + Math.sin(az) * y;
    const sy =
      -Math.sin(elv) * Math.sin(az) * x + Math.sin(elv) * Math.cos(az) * y + Math.cos(elv) * z;
    return [sx * S, -sy * S];
  };
  const line = (
    a: readonly number[],
    b: readonly number[],
    attrs: Record<string, string | number>,
  ) => {
    const [x1, y1] = project(a[0]!, a[1]!, a[2]!);
    const [x2, y2] = project(b[0]!, b[1]!, b[2]!);
    return svg('line', {
      x1: x1.toFixed(2),
      y1: y1.toFixed(2),
      x2: x2.toFixed(2),
      y2: y2.toFixed(2),
      ...attrs,
    });
  };

  // The axes and the circle depend on the view only, not on the loop: drawn again when it turns.
  let axesDrawn = false;
  const drawAxes = (): void => {
    axesDrawn = true;
    axesG.replaceChildren();
    const L = 1.85;
    const axes = [
      { name: 'x', d: [1, 0, 0], color: '#d62728' },
      { name: 'y', d: [0, 1, 0], color: '#2ca02c' },
      { name: 'z', d: [0, 0, 1], color: '#1f77b4' },
    ];
    for (const a of axes) {
      const neg = a.d.map((c) => -c * L);
      const pos = a.d.map((c) => c * L);
      axesG.append(line(neg, pos, { stroke: a.color, 'stroke-width': 1.2, opacity: 0.55 }));
      const [lx, ly] = project(pos[0]! * 1.1, pos[1]! * 1.1, pos[2]! * 1.1);
      const label = svg('text', {
        x: lx.toFixed(1),
        y: (ly + 4).toFixed(1),
        fill: a.color,
        class: 'mp-axis-label',
        'text-anchor': 'middle',
      });
      label.textContent = a.name;
      axesG.append(label);
    }
    // The circle every tip lies on: y = 0.5, radius √2 (a turn about y).
    const pts: string[] = [];
    for (let k = 0; k <= 96; k++) {
      const a = (k / 96) * 2 * Math.PI;
      const [px, py] = project(Math.SQRT2 * Math.cos(a), 0.5, Math.SQRT2 * Math.sin(a));
      pts.push(`${k === 0 ? 'M' : 'L'}${px.toFixed(1)} ${py.toFixed(1)}`);
    }
    circleG.setAttribute('d', pts.join(' '));
  };

  /** The shapes of one drawing, as tag and attributes, from `line`'s projection. */
  type Shape = { tag: 'line' | 'circle'; attrs: Record<string, string> };
  const lineShape = (v: readonly number[], attrs: Record<string, string>): Shape => {
    const [x2, y2] = project(v[0]!, v[1]!, v[2]!);
    return {
      tag: 'line',
      attrs: { x1: '0.00', y1: '0.00', x2: x2.toFixed(2), y2: y2.toFixed(2), ...attrs },
    };
  };

  const drawVectors = (count: number): void => {
    const vs = replay.vectors;
    const shownCount = Math.min(count, vs.length);
    const heavy = vs.length <= 12;
    const shapes: Shape[] = [];
    for (let k = 0; k < shownCount; k++) {
      const v = vs[k]!;
      const f = vs.length > 1 ? k / (vs.length - 1) : 0;
      const endpoint = k === 0 || k === vs.length - 1;
      const color = mix(PRIMARY, RESULT, f);
      shapes.push(
        lineShape(v, {
          stroke: color,
          'stroke-width': endpoint || heavy ? '2.6' : '1.1',
          'stroke-linecap': 'round',
          class: k === 0 ? 'mp-v mp-first' : k === vs.length - 1 ? 'mp-v mp-last' : 'mp-v',
        }),
      );
      if (endpoint || heavy || k === shownCount - 1) {
        const [tx, ty] = project(v[0]!, v[1]!, v[2]!);
        shapes.push({
          tag: 'circle',
          attrs: { cx: tx.toFixed(1), cy: ty.toFixed(1), r: '3', fill: color },
        });
      }
    }
    // A step of the loop or a new `iterations` moves a few vectors: keep the nodes and change
    // only what differs, instead of rebuilding the whole plot on every slider step.
    const nodes = [...vectorsG.children];
    shapes.forEach((shape, i) => {
      const node = nodes[i];
      if (!node || node.tagName !== shape.tag) {
        const made = svg(shape.tag, shape.attrs);
        if (node) node.replaceWith(made);
        else vectorsG.append(made);
        return;
      }
      for (const [k, v] of Object.entries(shape.attrs)) setAttr(node, k, v);
    });
    for (const extra of nodes.slice(shapes.length)) extra.remove();
    setAttr(vectorsG, 'data-count', String(shownCount));
    setAttr(plot, 'data-vectors', String(shownCount));
  };

  const renderListing = (): void => {
    const lines = listingLines({ iterations: state.n, active: state.active });
    // A new `iterations` changes one line of the listing: keep the others' nodes as they are.
    if (lines.length !== lineEls.length) {
      code.replaceChildren();
      lineEls = lines.map((_, i) => {
        const span = el('span', 'slerp-line');
        span.dataset.line = String(i);
        code.append(span);
        return span;
      });
    }
    lines.forEach((text, i) => setText(lineEls[i]!, text === '' ? ' ' : text));
  };

  const fmtVec = (v: readonly number[]) => matlabRow(v);

  const renderStep = (): void => {
    const s = trace[step]!;
    for (const [i, span] of lineEls.entries()) {
      const on = i === s.line;
      span.classList.toggle('is-current', on);
      if (on) span.setAttribute('aria-current', 'step');
      else span.removeAttribute('aria-current');
    }
    const out: string[] = [];
    if (s.printedEul) out.push('>> quat2eul(q)', 'ans =', fmtVec(replay.eul), '');
    if (s.r >= 0) out.push(`r${s.i > 0 ? ` (i = ${s.i})` : ''} =`, fmtVec(replay.vectors[s.r]!));
    setText(output, out.join('\n'));
    drawVectors(s.vectors);
    stepSlider.set(step);
    const f = replay.final;
    const title = `${s.vectors} vectors of the loop drawn from the origin. The last is (${f.map((c) => c.toFixed(3)).join(', ')}).`;
    setText(plotTitle, title);
  };

  const renderAll = (): void => {
    replay = replayPaperListing(state.n, { active: state.active });
    trace = buildTrace(state.n);
    setAttr(stepSlider.input, 'max', String(trace.length - 1));
    step = trace.length - 1;
    renderListing();
    if (!axesDrawn) drawAxes();
    renderStep();
    const n = state.n;
    const caption = `${n} iteration${n === 1 ? '' : 's'} draw ${n + 1} vectors, from v = (1, 0.5, 1) (orange) to (${replay.final
      .map((c) => minus(c.toFixed(2)))
      .join(
        ', ',
      )}) (green), ${state.active ? 'turned +90° about y by the active q r q*' : 'turned −90° about y by the passive quatrotate'}. Drag or use the arrow keys to turn the plot.`;
    setText(figCaption, caption);
  };

  const run = (): void => {
    stop();
    if (options.reducedMotion) {
      step = trace.length - 1;
      renderStep();
      return;
    }
    step = 0;
    renderStep();
    runButton.textContent = '❚❚ Pause';
    runButton.setAttribute('aria-pressed', 'true');
    // About 4 s for the whole run whatever the iteration count (at least 2 frames per statement).
    const perStep = Math.min(120, 4000 / trace.length);
    let last = performance.now();
    let acc = 0;
    let raf = 0;
    const tick = (now: number): void => {
      acc += now - last;
      last = now;
      while (acc >= perStep && step < trace.length - 1) {
        acc -= perStep;
        step += 1;
      }
      renderStep();
      if (step >= trace.length - 1) {
        stop();
        return;
      }
      raf = requestAnimationFrame(tick);
    };
    raf = requestAnimationFrame(tick);
    stopRun = () => cancelAnimationFrame(raf);
  };
  function stop(): void {
    if (stopRun) {
      stopRun();
      stopRun = null;
    }
    runButton.textContent = '▶ Run the listing';
    runButton.setAttribute('aria-pressed', 'false');
  }

  // rotate3d: drag or arrow keys.
  let drag: { x: number; y: number; az: number; el: number } | null = null;
  const redraw = (): void => {
    drawAxes();
    drawVectors(trace[step]!.vectors);
  };
  plot.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY, az, el: elv };
    plot.setPointerCapture(e.pointerId);
  });
  plot.addEventListener('pointermove', (e) => {
    if (!drag) return;
    az = drag.az - (e.clientX - drag.x) * 0.01;
    elv = Math.max(-1.5, Math.min(1.5, drag.el + (e.clientY - drag.y) * 0.01));
    redraw();
  });
  const endDrag = (): void => {
    drag = null;
  };
  plot.addEventListener('pointerup', endDrag);
  plot.addEventListener('pointercancel', endDrag);
  plot.addEventListener('keydown', (e) => {
    const d = 0.08;
    if (e.key === 'ArrowLeft') az += d;
    else if (e.key === 'ArrowRight') az -= d;
    else if (e.key === 'ArrowUp') elv = Math.min(1.5, elv + d);
    else if (e.key === 'ArrowDown') elv = Math.max(-1.5, elv - d);
    else return;
    e.preventDefault();
    redraw();
  });
  plot.setAttribute('aria-label', 'The vectors of the MATLAB loop in 3D; arrow keys turn the view');

  renderAll();

  const view: MatlabView = {
    element: section,
    update(next) {
      const changed = next.n !== state.n || next.active !== state.active;
      state = next;
      iterations.set(state.n);
      active.set(state.active);
      if (changed) {
        stop();
        renderAll();
      }
    },
    dispose() {
      stop();
      section.remove();
    },
  };
  return view;
}
