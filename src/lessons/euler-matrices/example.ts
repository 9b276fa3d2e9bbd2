/**
 * §3.1's display of the paper's 180° example, drawn into the text's `::figure{id=example180}`:
 * the two products side by side (stacked on phones) and the check that they are the same matrix.
 * It has no live numbers, so it is drawn once.
 */
import { renderTex } from '../../ui/katex';
import { checkLine } from '../../ui/panel-model';
import { example180, exampleProducts } from './equations';

export function drawExample180(figure: HTMLElement): void {
  figure.classList.add('static-eq');
  figure.setAttribute('aria-label', 'The paper’s 180° example');
  const row = document.createElement('div');
  row.className = 'static-eq-row';
  for (const tex of exampleProducts()) {
    const one = document.createElement('div');
    one.innerHTML = renderTex(tex);
    row.append(one);
  }
  const line = checkLine(example180().check);
  const check = document.createElement('figcaption');
  check.className = 'static-eq-check';
  check.dataset.status = line.status;
  check.textContent = `${line.text}: the same matrix.`;
  figure.replaceChildren(row, check);
}
