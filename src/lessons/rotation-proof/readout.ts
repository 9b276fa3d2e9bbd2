/**
 * The rotation-proof key readout beside the figure: r, the vector the figure shows for the case,
 * its image R q = r q r* and the turn of q⊥ measured from the vectors, next to 2θ.
 */
import { formatPlain, quatPlain } from '../../equations';
import type { Vec3 } from '../../math';
import { renderTex } from '../../ui/katex';
import { setText } from '../../ui/text';
import { measuredTurn } from './equations';
import { COLORS } from './scene';
import { applyR, caseVector, measuredTurnDegrees, rotor, turnOf, type ProofState } from './state';

export interface ProofReadout {
  /** The `.rp-key` box, which also takes the key panels in embed mode. */
  readonly element: HTMLElement;
  update(state: ProofState): void;
}

const tex = (source: string): string => renderTex(source, { inline: true });
const dot = (color: string): string => `<span class="rp-dot" style="background:${color}"></span>`;

/** A pure quaternion as a vector: `0.3i − 1.1j + 0.6k`, without the leading `0 + `. */
const vecText = (v: Vec3): string =>
  quatPlain({ w: 0, x: v.x, y: v.y, z: v.z }, 3).replace(/^0 [+−] /, (m) =>
    m.includes('−') ? '−' : '',
  );

export function createReadout(): ProofReadout {
  const readout = document.createElement('dl');
  readout.className = 'rp-readout';
  readout.setAttribute('aria-label', 'Live values');
  const row = (html: string): HTMLElement => {
    const dt = document.createElement('dt');
    dt.innerHTML = html;
    const dd = document.createElement('dd');
    readout.append(dt, dd);
    return dd;
  };
  const rows = {
    r: row(tex('\\mathbf{r}')),
    q: row(`${dot(COLORS.q)}${tex('\\mathbf{q}')}`),
    rq: row(`${dot(COLORS.image)}${tex('R\\mathbf{q} = \\mathbf{r}\\mathbf{q}\\mathbf{r}^*')}`),
    turn: row('Turn of q⊥, measured'),
  };
  const element = document.createElement('div');
  element.className = 'rp-key';
  element.append(readout);

  const update = (state: ProofState): void => {
    const r = rotor(state);
    const v = caseVector(state).vector;
    setText(rows.r, quatPlain(r, 3));
    setText(rows.q, vecText(v));
    setText(rows.rq, vecText(applyR(r, v)));
    const turn = measuredTurn(state);
    setText(
      rows.turn,
      turn === null
        ? 'none: this q lies along u'
        : `${formatPlain(measuredTurnDegrees(turn, state.theta))}° (2θ = ${formatPlain(turnOf(state.theta))}°)`,
    );
  };

  return { element, update };
}
