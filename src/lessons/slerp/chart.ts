/**
 * The angular-speed chart: angle turned from q0 against t, one line per method in its colour, in
 * SVG with labelled axes. A straight line means constant angular speed (slerp). `setData` rebuilds
 * the lines (keys changed); `setT` only moves the cursor and the dots.
 */
import { setAttr, setText } from '../../ui/text';
import type { ChartData, MethodPath } from './paths';
import { METHOD_COLORS, METHOD_LABELS, METHODS, type Method } from './state';

const NS = 'http://www.w3.org/2000/svg';
const W = 360;
const H = 230;
const M = { left: 54, right: 14, top: 14, bottom: 40 };
const PW = W - M.left - M.right;
const PH = H - M.top - M.bottom;

function svg<K extends keyof SVGElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number> = {},
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(NS, tag);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  return node;
}

export interface Chart {
  readonly element: HTMLElement;
  setData(data: ChartData, paths: readonly MethodPath[]): void;
  setShown(shown: readonly Method[]): void;
  setT(t: number): void;
  dispose(): void;
}

export function createChart(): Chart {
  const figure = document.createElement('figure');
  figure.className = 'slerp-chart';
  const root = svg('svg', { viewBox: `0 0 ${W} ${H}`, role: 'img', class: 'slerp-chart-svg' });
  const title = svg('title');
  root.append(title);
  const grid = svg('g', { class: 'slerp-chart-grid' });
  const lines = svg('g', { class: 'slerp-chart-lines' });
  const cursor = svg('line', { class: 'slerp-chart-cursor', y1: M.top, y2: M.top + PH });
  const dots = svg('g', { class: 'slerp-chart-dots' });
  root.append(grid, lines, cursor, dots);

  // Axis titles.
  const xTitle = svg('text', {
    x: M.left + PW / 2,
    y: H - 6,
    'text-anchor': 'middle',
    class: 'slerp-chart-title',
  });
  xTitle.textContent = 't';
  const yTitle = svg('text', {
    x: 12,
    y: M.top + PH / 2,
    'text-anchor': 'middle',
    transform: `rotate(-90 12 ${M.top + PH / 2})`,
    class: 'slerp-chart-title',
  });
  yTitle.textContent = 'angle turned from q₀ (°)';
  root.append(xTitle, yTitle);

  const polylines = new Map<Method, SVGPolylineElement>();
  const dotEls = new Map<Method, SVGCircleElement>();
  for (const method of METHODS) {
    const line = svg('polyline', {
      fill: 'none',
      stroke: METHOD_COLORS[method],
      'stroke-width': method === 'slerp' ? 4.5 : 2.2,
      'stroke-linejoin': 'round',
      'stroke-linecap': 'round',
      class: `slerp-chart-line line-${method}`,
    });
    if (method === 'lerp') line.setAttribute('stroke-dasharray', '5 5');
    line.dataset.method = method;
    polylines.set(method, line);
    lines.append(line);
    const dot = svg('circle', {
      r: method === 'slerp' ? 5 : 4,
      fill: METHOD_COLORS[method],
      class: `dot-${method}`,
    });
    dotEls.set(method, dot);
    dots.append(dot);
  }

  const caption = document.createElement('figcaption');
  caption.className = 'slerp-chart-caption';
  const legend = document.createElement('ul');
  legend.className = 'slerp-legend';
  for (const method of METHODS) {
    const item = document.createElement('li');
    item.dataset.method = method;
    const swatch = document.createElement('span');
    swatch.className = `slerp-swatch swatch-${method}`;
    swatch.style.background = METHOD_COLORS[method];
    item.append(swatch, METHOD_LABELS[method]);
    legend.append(item);
  }
  const note = document.createElement('p');
  note.className = 'slerp-chart-note';
  caption.append(legend, note);
  figure.append(root, caption);

  let yMax = 180;
  let step = 45;
  let current: readonly MethodPath[] = [];
  let shown: readonly Method[] = METHODS;
  const x = (t: number) => M.left + t * PW;
  const y = (deg: number) => M.top + PH - (deg / yMax) * PH;

  const drawGrid = (): void => {
    grid.replaceChildren();
    const stepY = step;
    for (let d = 0; d <= yMax + 1e-9; d += stepY) {
      grid.append(
        svg('line', {
          x1: M.left,
          x2: M.left + PW,
          y1: y(d),
          y2: y(d),
          class: d === 0 ? 'axis' : 'tick',
        }),
      );
      const label = svg('text', { x: M.left - 6, y: y(d) + 4, 'text-anchor': 'end' });
      label.textContent = `${d}°`;
      grid.append(label);
    }
    for (const t of [0, 0.25, 0.5, 0.75, 1]) {
      grid.append(
        svg('line', {
          x1: x(t),
          x2: x(t),
          y1: M.top,
          y2: M.top + PH,
          class: t === 0 ? 'axis' : 'tick',
        }),
      );
      const label = svg('text', { x: x(t), y: M.top + PH + 16, 'text-anchor': 'middle' });
      label.textContent = t === 0 ? '0' : t === 1 ? '1' : String(t);
      grid.append(label);
    }
  };

  const valueAt = (p: MethodPath, t: number): number => {
    const n = p.ts.length - 1;
    const f = Math.min(Math.max(t, 0), 1) * n;
    const i = Math.min(Math.floor(f), n - 1);
    const a = p.angleDeg[i]!;
    const b = p.angleDeg[i + 1]!;
    return a + (b - a) * (f - i);
  };

  const chart: Chart = {
    element: figure,
    setData(data, paths) {
      current = paths;
      if (data.yMaxDeg !== yMax || data.stepDeg !== step) {
        yMax = data.yMaxDeg;
        step = data.stepDeg;
        drawGrid();
      }
      for (const s of data.series) {
        const pts = s.points.map(([t, d]) => `${x(t).toFixed(1)},${y(d).toFixed(1)}`).join(' ');
        setAttr(polylines.get(s.method)!, 'points', pts);
      }
      const ends = paths.map(
        (p) =>
          `${METHOD_LABELS[p.method]} ends at ${p.angleDeg[p.angleDeg.length - 1]!.toFixed(0)}°`,
      );
      setText(title, `Angle turned from q₀ against t, 0° to ${yMax}°. ${ends.join('; ')}.`);
      const euler = paths.find((p) => p.method === 'euler');
      const slerp = paths.find((p) => p.method === 'slerp');
      const parts = ['A straight line is a constant angular speed: only slerp has one.'];
      if (euler && slerp && Math.abs(euler.angleDeg.at(-1)! - slerp.angleDeg.at(-1)!) > 1) {
        parts.push(
          `The Euler line ends at ${euler.angleDeg.at(-1)!.toFixed(0)}°: the same orientation as slerp’s ${slerp.angleDeg.at(-1)!.toFixed(0)}°, reached by turning the other way round (a line past 180° went more than half way).`,
        );
      }
      parts.push(
        'The lerp line lies on the nlerp line: normalising changes the length of q, not the orientation.',
      );
      setText(note, parts.join(' '));
    },
    setShown(next) {
      shown = next;
      for (const method of METHODS) {
        const on = shown.includes(method);
        polylines.get(method)!.style.display = on ? '' : 'none';
        dotEls.get(method)!.style.display = on ? '' : 'none';
        legend
          .querySelector<HTMLElement>(`[data-method="${method}"]`)!
          .classList.toggle('is-off', !on);
      }
    },
    setT(t) {
      const cx = x(t);
      cursor.setAttribute('x1', cx.toFixed(1));
      cursor.setAttribute('x2', cx.toFixed(1));
      for (const p of current) {
        const dot = dotEls.get(p.method)!;
        dot.setAttribute('cx', cx.toFixed(1));
        dot.setAttribute('cy', y(valueAt(p, t)).toFixed(1));
      }
    },
    dispose() {
      figure.remove();
    },
  };
  drawGrid();
  return chart;
}
