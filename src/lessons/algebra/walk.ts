/**
 * The walk through ij = k and ji = −k (§2.1), for `::controls{id=derive}`: Previous / Next step
 * reveal one line at a time, each with why it follows and its own check (both sides multiplied out
 * by the math module). The step is the lesson state's `step`, so it is in the URL.
 */
import { createStepper } from '../../ui/controls';
import { renderTex } from '../../ui/katex';
import { checkLine } from '../../ui/panel-model';
import { DERIVATION, STEP_TOTAL, evaluateWord, lineCheck, stepPosition, wordTex } from './derive';
import type { AlgebraState } from './state';
import { unitName } from './table';

export interface DerivationWalk {
  readonly element: HTMLElement;
  update(state: AlgebraState): void;
}

export function createDerivationWalk(
  get: () => AlgebraState,
  set: (next: AlgebraState) => void,
): DerivationWalk {
  const element = document.createElement('section');
  element.className = 'al-walk';
  element.setAttribute('aria-label', 'Derivation, step by step');
  const title = document.createElement('h3');
  title.className = 'al-walk-title';
  const list = document.createElement('ol');
  list.className = 'al-derivation';
  const stepper = createStepper((delta) => {
    const state = get();
    const step = Math.min(STEP_TOTAL, Math.max(1, state.step + delta));
    if (step !== state.step) set({ ...state, step });
  });
  element.append(title, list, stepper.element);

  let shownDerivation = -1;
  let shownLines = -1;
  let items: HTMLLIElement[] = [];

  /** Builds the derivation's lines once; stepping only shows and hides them. */
  const build = (index: number): void => {
    const d = DERIVATION[index]!;
    shownDerivation = index;
    shownLines = -1;
    title.textContent = `Derivation ${index + 1} of ${DERIVATION.length}: ${d.title}`;
    items = d.lines.map((line, i) => {
      const li = document.createElement('li');
      li.className = 'al-line';
      const lhs = document.createElement('span');
      lhs.className = 'al-line-lhs';
      if (i === 0) lhs.innerHTML = renderTex(wordTex(d.lhs), { inline: true });
      const math = document.createElement('span');
      math.className = 'al-line-math';
      math.innerHTML = renderTex(`= ${wordTex(line.rhs)}`, { inline: true });
      const says = document.createElement('span');
      says.className = 'al-line-says';
      const why = document.createElement('span');
      why.className = 'al-line-why';
      why.textContent = line.why;
      const check = lineCheck(d.lhs, line.rhs);
      const verdict = checkLine(check);
      const mark = document.createElement('span');
      mark.className = `al-line-check is-${verdict.status}`;
      mark.textContent = `${verdict.text}: both sides multiply out to ${unitName(evaluateWord(line.rhs))}`;
      says.append(why, mark);
      li.append(lhs, math, says);
      return li;
    });
    list.replaceChildren(...items);
  };

  return {
    element,
    update(state) {
      const { derivation, shown } = stepPosition(state.step);
      if (derivation !== shownDerivation) build(derivation);
      // The lesson updates on every input, a slider's too: touch the lines only when they change.
      if (shown !== shownLines) {
        shownLines = shown;
        items.forEach((li, i) => {
          const on = i < shown;
          // Lines not reached yet keep their room, so stepping never moves the text below.
          li.classList.toggle('is-hidden', !on);
          li.toggleAttribute('aria-hidden', !on);
          li.classList.toggle('is-current', i === shown - 1);
        });
      }
      stepper.set(state.step, STEP_TOTAL);
    },
  };
}
