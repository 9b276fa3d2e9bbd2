/**
 * A deck of equation panels of which one card shows at a time: the lines of a proof, stepped
 * through with Previous and Next. All cards stay laid out in one grid cell, the others hidden
 * (panel-deck.css), so a step changes which card is visible and repaints: no layout of the deck
 * or of the text below it, no KaTeX render, no new DOM. Cards are
 * built when first needed or in idle time after mount, and a card that is not on show is not
 * updated as the controls move; it catches up, with a patch of its numbers, when it is shown.
 */
import type { EquationView } from '../equations';
import {
  mountEquationPanels,
  type EquationPanels,
  type PanelMode,
  type PanelsOptions,
} from './equation-panel';
import './panel-deck.css';

export interface PanelDeck<S> {
  readonly element: HTMLElement;
  /** Shows the card of `state` and brings it up to date. */
  update(state: S): void;
  /** The panels of the card on show. */
  readonly current: EquationPanels<S> | null;
  dispose(): void;
}

interface Card<S> {
  readonly element: HTMLElement;
  panels: EquationPanels<S> | null;
  /** The state moved on since this card was last updated. */
  stale: boolean;
}

const idle = (run: () => void): (() => void) => {
  if (typeof requestIdleCallback === 'function') {
    const id = requestIdleCallback(run, { timeout: 2000 });
    return () => cancelIdleCallback(id);
  }
  const id = setTimeout(run, 50);
  return () => clearTimeout(id);
};

export function mountPanelDeck<S>(
  host: HTMLElement,
  options: {
    /** Every card's key, in order. */
    readonly keys: readonly string[];
    /** The key of the card that `state` shows. */
    readonly keyOf: (state: S) => string;
    /** The views of card `key` for `state`. */
    readonly build: (state: S, key: string) => readonly EquationView[];
    readonly initial: S;
    readonly panels?: PanelsOptions;
  },
): PanelDeck<S> {
  const element = document.createElement('div');
  element.className = 'eqp-deck';
  host.append(element);
  let latest = options.initial;
  const cards = new Map<string, Card<S>>();
  for (const key of options.keys) {
    const card = document.createElement('div');
    card.className = 'eqp-deck-card';
    card.dataset.card = key;
    element.append(card);
    cards.set(key, { element: card, panels: null, stale: false });
  }
  // One form for the whole deck: Symbolic on one line stays Symbolic on the next.
  let mode: PanelMode | undefined = options.panels?.mode;
  // The link's `eq` belongs to the first card only: each later one would scroll to itself.
  let linked = false;
  const mount = (card: Card<S>, key: string): void => {
    const panels: PanelsOptions = {
      ...options.panels,
      url: linked ? undefined : options.panels?.url,
      mode,
      onChange: (change) => {
        mode = change.mode;
        options.panels?.onChange?.(change);
      },
    };
    linked = true;
    card.panels = mountEquationPanels(
      card.element,
      (s: S) => options.build(s, key),
      latest,
      panels,
    );
    card.stale = false;
  };

  let current = options.keyOf(latest);
  const show = (key: string): void => {
    const card = cards.get(key);
    if (!card) return;
    card.element.classList.add('is-current');
    if (!card.panels) mount(card, key);
    else {
      if (mode) for (const panel of card.panels.panels) panel.setMode(mode);
      if (card.stale) {
        card.stale = false;
        // Now, not when it scrolls into view: it is already on screen as it appears.
        card.panels.update(latest, true);
      }
    }
  };
  show(current);

  // The other cards, one per idle moment: a later step then only repaints.
  let cancel: (() => void) | null = null;
  const warm = (): void => {
    cancel = null;
    for (const [key, card] of cards)
      if (!card.panels) {
        mount(card, key);
        cancel = idle(warm);
        return;
      }
  };
  cancel = idle(warm);

  return {
    element,
    update(state) {
      latest = state;
      const key = options.keyOf(state);
      for (const [k, card] of cards) if (k !== key && card.panels) card.stale = true;
      if (key !== current) {
        cards.get(current)?.element.classList.remove('is-current');
        current = key;
        show(key);
      } else {
        cards.get(key)?.panels?.update(state);
      }
    },
    get current() {
      return cards.get(current)?.panels ?? null;
    },
    dispose() {
      cancel?.();
      for (const card of cards.values()) card.panels?.dispose();
      element.remove();
    },
  };
}
