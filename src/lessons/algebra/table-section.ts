/**
 * The live parts of the text's Table 1 section: the grid in its figure (`::figure{id=table1}`),
 * the button that multiplies the picked entry in the scene (`::controls{id=try}`), and the grid
 * following the Table 1 panel's "Show as printed" switch, so that both tables show the paper's
 * entries (E2) together.
 */
import type { LessonText } from '../../ui/lesson-text';
import { cellParts, type AlgebraState, type Cell } from './state';
import { createTable } from './table';

export interface TableSection {
  update(state: AlgebraState): void;
  dispose(): void;
}

export function mountTableSection(
  text: LessonText<AlgebraState>,
  on: { readonly pick: (cell: Cell) => void; readonly multiply: () => void },
): TableSection {
  const table = createTable(on.pick);
  const figure = text.figure('table1');
  figure.classList.add('al-table-figure');
  figure.append(table.element);

  const tryButton = document.createElement('button');
  tryButton.type = 'button';
  tryButton.className = 'control-button al-try';
  tryButton.addEventListener('click', on.multiply);
  text.controls('try').append(tryButton);

  // The panel's own switch changes no lesson state, so the grid listens to the panel: its
  // buttons' handlers have run by the time a click bubbles up to it.
  const panel = text.panels('table1')?.panel('table1');
  let printed = panel?.printed ?? false;
  let cell: Cell | null = null;
  const onPanelClick = (): void => {
    if (!panel || panel.printed === printed) return;
    printed = panel.printed;
    if (cell) table.set(cell, printed);
  };
  panel?.element.addEventListener('click', onPanelClick);

  return {
    update(state) {
      cell = state.cell;
      table.set(cell, printed);
      const { row, col } = cellParts(cell);
      const label = `Multiply ${row}·${col} in the figure (q = ${row}, r = ${col})`;
      if (tryButton.textContent !== label) tryButton.textContent = label;
    },
    dispose() {
      panel?.element.removeEventListener('click', onPanelClick);
      tryButton.remove();
      table.dispose();
    },
  };
}
