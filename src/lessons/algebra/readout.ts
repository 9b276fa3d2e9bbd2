/**
 * The algebra lesson's key readout beside the figure (also shown in embed mode): qr and rq, whether
 * they commute, |qr| = |q||r|, and how the arrows are scaled.
 */
import { formatPlain, quatPlain } from '../../equations';
import { multiply, norm } from '../../math';
import { renderTex } from '../../ui/katex';
import { COLORS } from './scene';
import { commutator, type AlgebraState } from './state';

export interface AlgebraReadout {
  readonly element: HTMLElement;
  update(state: AlgebraState): void;
}

const tex = (source: string): string => renderTex(source, { inline: true });

export function createReadout(): AlgebraReadout {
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
  rows.scale.textContent = 'each arrow is V(x)/|x|: the quaternion divided by its absolute value';

  const element = document.createElement('div');
  element.className = 'al-key';
  element.append(readout);

  return {
    element,
    update({ q, r }) {
      const qr = multiply(q, r);
      rows.qr.textContent = quatPlain(qr, 3);
      rows.rq.textContent = quatPlain(multiply(r, q), 3);
      rows.verdict.textContent = commutator(q, r).commute ? 'yes: qr = rq' : 'no: qr ≠ rq';
      rows.norm.textContent = `${formatPlain(norm(qr))} = |q||r| = ${formatPlain(norm(q))} · ${formatPlain(norm(r))}`;
    },
  };
}
