/**
 * Lesson `#/algebra` (§2 and §2.1): what a quaternion is (Def 2.0.1, E1 corrected), how quaternions
 * add and multiply (Eq 1, Table 1 with E2 corrected), that the product does not commute (and which
 * pairs still do, E4), the properties of Thm 2.1.1 (cancellation needs q ≠ 0, E3), the conjugate,
 * absolute value and inverse, and the group Q8 with its cycle diagram (Figure 1) and Thm 2.1.2 (E5).
 * One {@link AlgebraState} drives the arrows, the controls, the readout and every panel; the reading
 * column is lesson.md.
 */
import { mountEquationPanels } from '../../ui/equation-panel';
import { mountLessonText } from '../../ui/lesson-text';
import type { LessonContext, MountedLesson } from '../types';
import { createAlgebraControls, type ChangeSource } from './controls';
import { commuteView, propertiesView } from './equations';
import { parts } from './parts';
import { createReadout } from './readout';
import { createAlgebraScene } from './scene';
import { UNIT, cellParts, schema, type AlgebraState, type Cell } from './state';
import { cycleDiagram } from './table';
import { mountTableSection } from './table-section';
import { createDerivationWalk } from './walk';
import './algebra.css';

export function mount(_host: HTMLElement, context: LessonContext): MountedLesson {
  const { stage, slots, url, embed } = context;
  let state: AlgebraState = url.read(schema);

  stage.setView([4.2, 3.0, 2.6], [0, 0, 0.2]);
  const scene = createAlgebraScene(stage);
  const text = mountLessonText(slots.text, parts, state, { url });

  // The Table 1 entry just picked, drawn in the figure until q, r or s change again.
  let cellShown: Cell | null = null;
  const table = mountTableSection(text, {
    pick: (cell) => set({ ...state, cell }, undefined, cell),
    multiply: () => {
      const { row, col } = cellParts(state.cell);
      set({ ...state, q: UNIT[row], r: UNIT[col] });
    },
  });
  const walk = createDerivationWalk(() => state, set);
  text.controls('derive').append(walk.element);
  const q8 = text.figure('q8');
  q8.classList.add('al-figure');
  q8.prepend(cycleDiagram());

  const controls = createAlgebraControls(state, () => state, set);
  slots.controls.append(controls.element);

  const readout = createReadout();
  slots.keyPanels.append(readout.element);
  // Without the text, the key panels carry the lesson's two central results.
  const key = embed
    ? mountEquationPanels(
        readout.element,
        (s: AlgebraState) => [commuteView(s), propertiesView(s)],
        state,
        { url },
      )
    : null;

  function render(): void {
    scene.update(state, cellShown);
    text.update(state);
    key?.update(state);
    table.update(state);
    walk.update(state);
    readout.update(state);
  }

  /**
   * `from` names the control that made the change, which keeps the student's text as typed;
   * `cell` is a Table 1 entry just picked, for the figure to draw.
   */
  function set(next: AlgebraState, from?: ChangeSource, cell: Cell | null = null): void {
    state = next;
    cellShown = cell;
    url.write(schema, state);
    controls.sync(state, from);
    render();
  }

  render();

  return {
    dispose() {
      table.dispose();
      walk.element.remove();
      text.dispose();
      key?.dispose();
      controls.dispose();
      scene.dispose();
      readout.element.remove();
    },
  };
}
