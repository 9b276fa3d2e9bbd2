/**
 * The cross-product lesson's key readout beside the figure (`.cp-readout`): q·r, q × r, its length
 * (the parallelogram's area), the angle φ and the length of the scene's axis arrows, as plain
 * numbers from the state.
 */
import { formatPlain } from '../../equations';
import { angleBetween, cross, dot3, length } from '../../math';
import type { Vec3 } from '../../math';
import { renderTex } from '../../ui/katex';
import { setText } from '../../ui/text';
import { COLORS, sceneScale } from './scene';
import type { CrossState } from './state';

const tex = (source: string): string => renderTex(source, { inline: true });
const sign = (x: number): string => (formatPlain(x).startsWith('−') ? '−' : '+');
const vecText = (v: Vec3): string =>
  `${formatPlain(v.x)} i ${sign(v.y)} ${formatPlain(Math.abs(v.y))} j ${sign(v.z)} ${formatPlain(Math.abs(v.z))} k`;

export interface CrossReadout {
  /** The `<dl class="cp-readout">`. */
  readonly element: HTMLElement;
  update(state: CrossState): void;
}

export function createReadout(): CrossReadout {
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

  return {
    element: readout,
    update(state) {
      setText(rows.dot, formatPlain(dot3(state.q, state.r)));
      setText(rows.cross, vecText(cross(state.q, state.r)));
      setText(rows.area, formatPlain(length(cross(state.q, state.r))));
      const zero = length(state.q) === 0 || length(state.r) === 0;
      setText(
        rows.phi,
        zero
          ? 'undefined (a vector is zero)'
          : `${formatPlain((angleBetween(state.q, state.r) * 180) / Math.PI)}° = ${formatPlain(angleBetween(state.q, state.r))} rad`,
      );
      setText(rows.scale, `each axis arrow is ${formatPlain(1.5 / sceneScale(state))} units long`);
    },
  };
}
