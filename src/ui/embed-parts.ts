/**
 * The parts of a lesson that a course author can keep in or leave out of an embed
 * (`?embed=1&show=eq5,eq6,t`): every equation panel among the controls and key panels, by its
 * `data-eq`, and every element a lesson marks with {@link markPart} (a slider, a group of
 * buttons, a chart). Unmarked elements, such as status lines, always show.
 */

/** A part's id: what `show=` lists. Lowercase, so that it goes into a link and a selector as is. */
export const PART_ID = /^[a-z0-9-]{1,40}$/;

export interface EmbedPart {
  readonly id: string;
  /** What the Embed panel's check box says. */
  readonly label: string;
}

/** Marks `element` as a part an embed can show or leave out; returns it. */
export function markPart<E extends HTMLElement>(element: E, id: string, label: string): E {
  if (!PART_ID.test(id)) throw new Error(`markPart: "${id}" is not a part id (a-z, 0-9, -)`);
  element.dataset.part = id;
  element.dataset.partLabel = label;
  return element;
}

const PART_SELECTOR = '[data-part], .eqp[data-eq]';

/**
 * The parts inside `roots`, in document order, each once. A part inside another part goes with
 * it (the proof line inside the walk's steps), so it is not offered on its own.
 */
export function partsOf(roots: readonly ParentNode[]): EmbedPart[] {
  const parts: EmbedPart[] = [];
  const seen = new Set<string>();
  for (const root of roots)
    for (const element of root.querySelectorAll<HTMLElement>(PART_SELECTOR)) {
      const id = element.dataset.part ?? element.dataset.eq ?? '';
      if (!id || seen.has(id) || element.parentElement?.closest(PART_SELECTOR)) continue;
      seen.add(id);
      const label =
        element.dataset.partLabel ?? element.querySelector('.eqp-label')?.textContent?.trim() ?? id;
      parts.push({ id, label });
    }
  return parts;
}

/**
 * `show=` from the page's query (before the hash): the ids listed, or null when there is none
 * (everything shows). `none` lists nothing: only the figure and the unmarked lines show.
 */
export function readShow(search: string): { ids: string[]; malformed: string[] } | null {
  const raw = new URLSearchParams(search).get('show');
  if (raw === null) return null;
  const ids: string[] = [];
  const malformed: string[] = [];
  for (const token of raw.split(',').map((t) => t.trim().toLowerCase())) {
    if (token === '' || token === 'none') continue;
    if (PART_ID.test(token)) ids.push(token);
    else malformed.push(token);
  }
  return { ids, malformed };
}

/**
 * The style rule that leaves out every part of an embed's controls and key panels that `ids` does
 * not list: unless it holds a listed part, or sits inside one (a kept part keeps all of itself).
 */
export function leaveOutRule(ids: readonly string[]): string {
  const listed = ids.flatMap((id) => [`[data-part="${id}"]`, `[data-eq="${id}"]`]).join(', ');
  const keep = listed ? `:not(${listed}):not(:has(${listed})):not(:is(${listed}) *)` : '';
  return `.lesson-embed :is(.lesson-controls, .lesson-keypanels) :is(${PART_SELECTOR})${keep} { display: none !important; }`;
}

/**
 * Applies {@link leaveOutRule} inside `scope`. A style rule, not a pass over the elements: a panel
 * that a lesson adds later (a new case, say) follows it too.
 */
export function leaveOut(scope: HTMLElement, ids: readonly string[]): HTMLStyleElement {
  const style = document.createElement('style');
  style.textContent = leaveOutRule(ids);
  scope.append(style);
  return style;
}
