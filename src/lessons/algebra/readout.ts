/**
 * The algebra lesson's key readout beside the figure (also shown in embed mode), a calculator for
 * q and r: S q and V q, q + r, q*, |q| and q⁻¹, then qr and rq, whether they commute,
 * |qr| = |q||r|, and how the arrows are scaled.
 */
import { formatPlain, quatPlain } from '../../equations';
import { add, conjugate, inverse, multiply, norm } from '../../math';
import { renderTex } from '../../ui/katex';
import { markPart } from '../../ui/embed-parts';
import { setText } from '../../ui/text';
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
    sq: document.createElement('dd'),
    vq: document.createElement('dd'),
    sum: document.createElement('dd'),
    conj: document.createElement('dd'),
    inv: document.createElement('dd'),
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
  addRow(tex('S\\mathbf{q}'), rows.sq);
  addRow(tex('V\\mathbf{q}'), rows.vq);
  addRow(tex('\\mathbf{q} + \\mathbf{r}'), rows.sum);
  addRow(tex('\\mathbf{q}^*'), rows.conj);
  addRow(tex('\\mathbf{q}^{-1}'), rows.inv);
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
  // A part of its own (`show=`): an embed's panels go beside it, in the same box.
  element.append(markPart(readout, 'values', 'The live values'));

  return {
    element,
    // Every input updates these: setText changes only the characters, and only when they differ.
    update({ q, r }) {
      setText(rows.sq, formatPlain(q.w));
      // V q = q − S q: the same three coefficients, shown as a pure quaternion.
      setText(
        rows.vq,
        quatPlain({ w: 0, x: q.x, y: q.y, z: q.z }, 3).replace(/^0 (\+ |(−) )/, '$2'),
      );
      setText(rows.sum, quatPlain(add(q, r), 3));
      setText(rows.conj, quatPlain(conjugate(q), 3));
      setText(rows.inv, norm(q) > 0 ? quatPlain(inverse(q), 3) : 'none: q = 0 has no inverse');
      const qr = multiply(q, r);
      setText(rows.qr, quatPlain(qr, 3));
      setText(rows.rq, quatPlain(multiply(r, q), 3));
      setText(rows.verdict, commutator(q, r).commute ? 'yes: qr = rq' : 'no: qr ≠ rq');
      setText(
        rows.norm,
        `${formatPlain(norm(qr))} = |q||r| = ${formatPlain(norm(q))} · ${formatPlain(norm(r))}`,
      );
    },
  };
}
