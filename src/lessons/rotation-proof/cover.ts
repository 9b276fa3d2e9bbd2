/**
 * The double cover, as a plot: while the rotation angle 2θ runs from 0° to 720°, the scalar part
 * of r, cos θ, comes back to 1 only at 720°, while the rotated vector (the cosine of its angle on
 * its circle, cos 2θ) is back where it started at 360°. The figure's own r is a marker on the
 * curves: −r sits 360° further on, at the same point of the vector's curve.
 */
import { formatPlain } from '../../equations';
import { setAttr, setText } from '../../ui/text';
import { COLORS } from './scene';
import type { ProofState } from './state';

const SVG = 'http://www.w3.org/2000/svg';
const W = 340;
const H = 150;
const X0 = 34;
const X1 = W - 12;
const Y0 = 18;
const Y1 = H - 34;

/** Where the figure's r is on the plot: the rotation angle in degrees, in [0°, 720°). */
export function coverAngle(s: ProofState): number {
  return 2 * s.theta + (s.neg ? 360 : 0);
}

/** The two curves at rotation angle φ (degrees): r's scalar part, and the vector's cos φ. */
export function coverValues(phiDeg: number): { r: number; vector: number } {
  const phi = (phiDeg * Math.PI) / 180;
  return { r: Math.cos(phi / 2), vector: Math.cos(phi) };
}

const x = (phi: number): number => X0 + ((X1 - X0) * phi) / 720;
const y = (v: number): number => Y1 - ((Y1 - Y0) * (v + 1)) / 2;

function el<K extends keyof SVGElementTagNameMap>(
  name: K,
  attrs: Record<string, string | number>,
  text?: string,
): SVGElementTagNameMap[K] {
  const node = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) node.setAttribute(k, String(v));
  if (text !== undefined) node.textContent = text;
  return node;
}

export interface CoverPlot {
  update(state: ProofState): void;
}

export function createCoverPlot(host: HTMLElement): CoverPlot {
  const svg = el('svg', {
    viewBox: `0 0 ${W} ${H}`,
    class: 'rp-cover',
    role: 'img',
  });
  const title = el('title', {});
  svg.append(title);
  const path = (f: (phi: number) => number): string =>
    Array.from({ length: 145 }, (_, i) => i * 5)
      .map((phi, i) => `${i === 0 ? 'M' : 'L'}${x(phi).toFixed(1)} ${y(f(phi)).toFixed(1)}`)
      .join(' ');
  // Axes: zero line, and the marks at 0°, 360° and 720°.
  svg.append(el('line', { x1: X0, x2: X1, y1: y(0), y2: y(0), class: 'rp-cover-axis' }));
  for (const phi of [0, 360, 720]) {
    svg.append(el('line', { x1: x(phi), x2: x(phi), y1: Y0, y2: Y1, class: 'rp-cover-grid' }));
    svg.append(
      el(
        'text',
        { x: x(phi), y: Y1 + 14, 'text-anchor': 'middle', class: 'rp-cover-tick' },
        `${phi}°`,
      ),
    );
  }
  for (const v of [1, -1])
    svg.append(
      el(
        'text',
        { x: X0 - 6, y: y(v) + 4, 'text-anchor': 'end', class: 'rp-cover-tick' },
        String(v).replace('-', '−'),
      ),
    );
  svg.append(
    el(
      'text',
      { x: (X0 + X1) / 2, y: H - 4, 'text-anchor': 'middle', class: 'rp-cover-tick' },
      'rotation angle 2θ',
    ),
  );
  svg.append(
    el('path', {
      d: path((p) => coverValues(p).vector),
      class: 'rp-cover-vector',
      stroke: COLORS.image,
    }),
    el('path', { d: path((p) => coverValues(p).r), class: 'rp-cover-r', stroke: COLORS.axis }),
  );
  const marker = el('line', { y1: Y0, y2: Y1, class: 'rp-cover-marker' });
  const dotR = el('circle', { r: 4.5, fill: COLORS.axis });
  const dotV = el('circle', { r: 4.5, fill: COLORS.image });
  svg.append(marker, dotV, dotR);

  const legend = document.createElement('p');
  legend.className = 'rp-cover-legend';
  // The swatches carry the colour; the words stay in the text colour, for contrast.
  legend.innerHTML = `<span><i style="background:${COLORS.axis}"></i>the scalar part of r, cos θ</span><span><i style="background:${COLORS.image}"></i>the turned vector, cos 2θ along its circle</span>`;
  const readout = document.createElement('p');
  readout.className = 'rp-cover-readout';
  host.append(svg, legend, readout);

  return {
    update(state) {
      const phi = coverAngle(state);
      const { r, vector } = coverValues(phi);
      setAttr(marker, 'x1', x(phi).toFixed(1));
      setAttr(marker, 'x2', x(phi).toFixed(1));
      setAttr(dotR, 'cx', x(phi).toFixed(1));
      setAttr(dotR, 'cy', y(r).toFixed(1));
      setAttr(dotV, 'cx', x(phi).toFixed(1));
      setAttr(dotV, 'cy', y(vector).toFixed(1));
      const which = state.neg ? '−r' : 'r';
      setText(
        readout,
        `The figure’s ${which} sits at ${formatPlain(phi, 4)}°: the scalar part of r is ${formatPlain(r, 3)}, the vector’s is ${formatPlain(vector, 3)}. Switch to ${state.neg ? 'r' : '−r'} to jump 360° along: the vector’s curve has the same value there, r’s the opposite.`,
      );
      setText(
        title,
        `Plot over the rotation angle from 0° to 720°: the scalar part of r repeats only after 720°, the turned vector after 360°. The figure is at ${formatPlain(phi, 4)}°.`,
      );
    },
  };
}
