/**
 * The live parts of a lesson's reading column. The build turns `lesson.md` into HTML (see
 * build/lesson-markdown.ts) and the shell shows it as soon as it arrives; this fills its
 * placeholders once the lesson's code has loaded:
 * - `::panels{build=id}`: the symbolic previews give way to live panels from `parts.panels[id]`;
 * - `:live[id]`: the text of `parts.live[id](state)`, kept up to date;
 * - `::controls{id}` and `::figure{id}`: boxes that the lesson's code fills, by id.
 *
 * Panels and values off screen are not rebuilt on every step of a drag, only once the controls
 * rest or they come into view (./rest).
 *
 * ```ts
 * const text = mountLessonText(slots.text, parts, state, { url });
 * text.controls('theta').append(slider.element);
 * // after every state change:
 * text.update(state);
 * // in dispose():
 * text.dispose();
 * ```
 *
 * In embed mode the shell shows no reading column: every box is then a detached element, so the
 * lesson's code needs no second path.
 */
import {
  PLACEHOLDER_ATTRIBUTE,
  TEXT_READY_ATTRIBUTE,
  type LessonParts,
  type LessonTextIds,
} from '../equations/lesson-text';
import { mountEquationPanels, type EquationPanels } from './equation-panel';
import { createLiveViews } from './rest';
import { setText } from './text';
import type { UrlState } from './url-state';

export interface LessonText<S> {
  /** Recomputes every panel group and live value from `state`. */
  update(state: S): void;
  /** The box that `::controls{id=…}` placed. */
  controls(id: string): HTMLElement;
  /** The figure that `::figure{id=…}` placed. */
  figure(id: string): HTMLElement;
  /** The panels that `::panels{build=…}` placed. */
  panels(id: string): EquationPanels<S> | undefined;
  dispose(): void;
}

const selector = (kind: keyof LessonTextIds, id?: string): string =>
  id === undefined
    ? `[${PLACEHOLDER_ATTRIBUTE[kind]}]`
    : `[${PLACEHOLDER_ATTRIBUTE[kind]}="${CSS.escape(id)}"]`;

export function mountLessonText<S>(
  host: HTMLElement,
  parts: LessonParts<S>,
  state: S,
  options: { url?: UrlState } = {},
): LessonText<S> {
  const present = host.hasAttribute(TEXT_READY_ATTRIBUTE);
  const groups = new Map<string, { box: HTMLElement; panels: EquationPanels<S> }>();
  for (const box of host.querySelectorAll<HTMLElement>(selector('panels'))) {
    const id = box.getAttribute(PLACEHOLDER_ATTRIBUTE.panels)!;
    const build = parts.panels[id];
    if (!build) throw new Error(`lesson.md places ::panels{build=${id}}, which parts.ts lacks`);
    box.replaceChildren();
    groups.set(id, { box, panels: mountEquationPanels(box, build, state, options) });
  }
  const lives = [...host.querySelectorAll<HTMLElement>(selector('live'))].map((node) => {
    const id = node.getAttribute(PLACEHOLDER_ATTRIBUTE.live)!;
    const value = parts.live[id];
    if (!value) throw new Error(`lesson.md places :live[${id}], which parts.ts lacks`);
    return { node, value };
  });
  const views = createLiveViews();
  const detached: HTMLElement[] = [];

  const box = (kind: 'controls' | 'figures', id: string): HTMLElement => {
    const found = host.querySelector<HTMLElement>(selector(kind, id));
    if (found) return found;
    if (present)
      throw new Error(
        `lesson.md has no ${kind === 'controls' ? `::controls{id=${id}}` : `::figure{id=${id}}`}: add it where the text should show it`,
      );
    const element = document.createElement('div');
    detached.push(element);
    return element;
  };

  // A group or a value off screen is not even built while the controls move: it catches up
  // once they rest or it scrolls into view (see createLiveViews).
  const update = (next: S): void => {
    for (const { box, panels } of groups.values()) views.run(box, () => panels.update(next, true));
    for (const { node, value } of lives) views.run(node, () => setText(node, value(next)));
  };
  update(state);

  return {
    update,
    controls: (id) => box('controls', id),
    figure: (id) => box('figures', id),
    panels: (id) => groups.get(id)?.panels,
    dispose() {
      views.dispose();
      for (const { panels } of groups.values()) panels.dispose();
      groups.clear();
      detached.length = 0;
      host.replaceChildren();
      host.removeAttribute(TEXT_READY_ATTRIBUTE);
    },
  };
}
