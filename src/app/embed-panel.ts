/**
 * The Embed panel of a lesson's tools, loaded on the first press of "Embed" (it is not needed to
 * read or use a lesson): the iframe snippet for the current view, state included, with a width,
 * the figure on or off, the resize script on or off and the panels and controls to keep, and a
 * live preview at that width whose measured height goes into the snippet.
 */
import type { LessonEntry } from '../lessons/types';
import { partsOf, type EmbedPart } from '../ui/embed-parts';
import { el } from './dom';
import { embedHref, embedSnippet, HEIGHT_MESSAGE } from './router';

/** The widths the Embed panel offers, CSS px (null: the course page's column). */
const EMBED_WIDTHS: readonly (number | null)[] = [320, 600, 800, null];

export interface EmbedPanel {
  readonly panel: HTMLElement;
  /** Shows the panel and loads its preview. */
  open(): void;
  /** Hides it and unloads the preview. */
  close(): void;
}

/**
 * The panel for `entry`, its id `panelId` (the Embed button's aria-controls). `copy` puts text on
 * the clipboard and says so in the tools' status line.
 */
export function createEmbedPanel(
  entry: LessonEntry,
  panelId: string,
  href: () => string,
  copy: (text: string, done: string, fallback: string) => Promise<void>,
): EmbedPanel {
  const id = (name: string): string => `embed-${name}-${entry.id}`;
  const textarea = el('textarea', {
    className: 'embed-code',
    attrs: { id: id('code'), readonly: '', rows: '5', spellcheck: 'false' },
  });
  const widthSelect = el('select', { attrs: { id: id('width') } });
  for (const w of EMBED_WIDTHS)
    widthSelect.append(
      el('option', {
        attrs: { value: String(w ?? 'full') },
        text: w ? `${w} px` : 'Full width of the page',
      }),
    );
  widthSelect.value = '600';
  const checkbox = (name: string, label: string, checked: boolean): HTMLInputElement => {
    const input = el('input', { attrs: { id: id(name), type: 'checkbox' } });
    input.checked = checked;
    input.dataset.label = label;
    return input;
  };
  const figureBox = checkbox('figure', 'Show the 3D figure', true);
  const scriptBox = checkbox(
    'script',
    'Add the resize script (the iframe then fits its content)',
    true,
  );
  const option = (input: HTMLInputElement) =>
    el('label', { className: 'embed-option' }, input, ` ${input.dataset.label}`);
  // The parts the embed can keep, as the preview has them (an embed mounts panels of its own).
  const partBoxes = new Map<string, HTMLInputElement>();
  const partList = el('div', { className: 'embed-part-list' });
  const partsBox = el(
    'fieldset',
    { className: 'embed-parts', attrs: { hidden: '' } },
    el('legend', { text: 'Panels and controls to show' }),
    partList,
  );
  /** null: every part (no `show=`), else the ids checked. */
  const shown = (): string[] | null => {
    const boxes = [...partBoxes.values()];
    return boxes.every((b) => b.checked)
      ? null
      : boxes.filter((b) => b.checked).map((b) => b.value);
  };
  const listParts = (parts: readonly EmbedPart[]): void => {
    if (parts.map((p) => p.id).join() === [...partBoxes.keys()].join()) return;
    const was = new Map([...partBoxes].map(([key, box]) => [key, box.checked]));
    partBoxes.clear();
    partList.replaceChildren(
      ...parts.map((part) => {
        const box = checkbox(`part-${part.id}`, part.label, was.get(part.id) ?? true);
        box.value = part.id;
        box.addEventListener('change', () => load());
        partBoxes.set(part.id, box);
        return option(box);
      }),
    );
    partsBox.hidden = parts.length === 0;
  };
  const heightNote = el('p', { className: 'embed-height', attrs: { 'aria-live': 'polite' } });
  const preview = el('iframe', {
    className: 'embed-preview',
    attrs: { title: `Preview: ${entry.title}, embedded`, loading: 'lazy' },
  });
  // It scrolls when the preview is wider or taller than the column: the keyboard can scroll it too.
  const previewBox = el(
    'div',
    {
      className: 'embed-preview-box',
      attrs: { tabindex: '0', role: 'region', 'aria-label': 'Preview of the embed' },
    },
    preview,
  );
  const copyButton = el('button', {
    className: 'control-button',
    text: 'Copy the snippet',
    attrs: { type: 'button' },
  });
  const panel = el(
    'div',
    { className: 'embed-panel', attrs: { id: panelId, hidden: '' } },
    el(
      'div',
      { className: 'embed-options' },
      el('label', { attrs: { for: id('width') }, text: 'Width' }),
      widthSelect,
      option(figureBox),
      option(scriptBox),
    ),
    partsBox,
    el('label', {
      attrs: { for: id('code') },
      text: 'Paste this into your course page to embed this view:',
    }),
    textarea,
    el('div', { className: 'tools-row' }, copyButton),
    heightNote,
    previewBox,
  );

  // The preview's own height, reported by the embedded view at the chosen width.
  let measured: number | undefined;
  const widthOf = (): number | null =>
    widthSelect.value === 'full' ? null : Number(widthSelect.value);
  const snippet = (): string =>
    embedSnippet(href(), `${entry.title} (Quaternion Lab)`, {
      width: widthOf(),
      height: measured,
      figure: figureBox.checked,
      script: scriptBox.checked,
      show: shown(),
    });
  const refresh = (): void => {
    textarea.value = snippet();
    heightNote.textContent =
      measured === undefined
        ? 'Measuring the embed’s height in the preview below…'
        : `Height ${measured} px: the embed’s own height at this width${widthOf() ? '' : ' (measured at the width of the preview)'}.`;
  };
  const load = (): void => {
    measured = undefined;
    const w = widthOf();
    preview.style.width = w ? `${w}px` : '100%';
    preview.src = embedHref(href(), { figure: figureBox.checked, show: shown() });
    refresh();
  };
  const onMessage = (event: MessageEvent): void => {
    // The lesson page went away with the panel open.
    if (!panel.isConnected) return window.removeEventListener('message', onMessage);
    const data = event.data as {
      type?: unknown;
      version?: unknown;
      height?: unknown;
      ready?: unknown;
    } | null;
    if (event.source !== preview.contentWindow || event.origin !== location.origin) return;
    if (!data || data.type !== HEIGHT_MESSAGE || data.version !== 1 || data.ready !== true) return;
    if (typeof data.height !== 'number' || !(data.height > 0)) return;
    measured = Math.ceil(data.height);
    preview.style.height = `${measured}px`;
    try {
      const doc = preview.contentDocument;
      if (doc) listParts(partsOf([...doc.querySelectorAll('.lesson-controls, .lesson-keypanels')]));
    } catch {
      // Not this origin after all: the panel offers the width and the figure only.
    }
    refresh();
  };
  for (const input of [widthSelect, figureBox, scriptBox])
    input.addEventListener('change', () => (input === scriptBox ? refresh() : load()));
  copyButton.addEventListener('click', () => {
    textarea.select();
    void copy(
      textarea.value,
      'Copied the embed snippet.',
      'Select the snippet and copy it (Ctrl+C or ⌘C).',
    );
  });
  return {
    panel,
    open() {
      panel.hidden = false;
      window.addEventListener('message', onMessage);
      load();
    },
    close() {
      panel.hidden = true;
      window.removeEventListener('message', onMessage);
      // The preview is a whole lesson with its own 3D view: it goes when the panel closes (and a
      // reopened panel then loads it afresh, rather than only moving its fragment).
      preview.src = 'about:blank';
    },
  };
}
