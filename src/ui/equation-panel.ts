/**
 * Live equation panels: one of the paper's equations rendered with KaTeX, with the scene's numbers
 * substituted, a live check, and, where ERRATA.md lists the equation, the paper's printed form one
 * switch away.
 *
 * ## Declaring a lesson's panels (`src/lessons/<id>/equations.ts`)
 *
 * ```ts
 * import { eq2, eq3, eq4, type EquationView } from '../../equations';
 * import type { State } from './state';
 *
 * // One line per panel, in the paper's order.
 * export const panels = (s: State): EquationView[] => [eq2(s.q, s.r), eq3(s.q, s.r), eq4(s.q, s.r)];
 * ```
 *
 * and in the lesson's `index.ts`:
 *
 * ```ts
 * const equations = mountEquationPanels(slots.text, panels, state, { url });
 * // after every state change:
 * equations.update(state);
 * // in dispose():
 * equations.dispose();
 * ```
 *
 * Passing `url` makes deep links work: `#/<lesson>?…&eq=eq3&printed=1` scrolls to the Eq 3 panel
 * and opens it in "show as printed" (the errata page links this way). A panel can also be placed on
 * its own with {@link createEquationPanel}, e.g. a key panel in `slots.keyPanels`.
 *
 * ## What a panel does
 * - Renders with KaTeX (`output: 'htmlAndMathml'`, so screen readers get MathML) only when the TeX
 *   string changed in more than its numbers. When only numbers changed, including their signs, the
 *   parentheses of a negative factor, a term's `+`/`−` and exact zeros, it rewrites those in place:
 *   the drawn HTML at once, the MathML once the controls rest. A slider dragged through zero
 *   never re-renders; a number that needs scientific notation (|x| < 10⁻⁴) still does.
 * - Changed numbers and signs are drawn out of flow, over a hidden copy that keeps their room, so
 *   a slider step lays out a few boxes, not the equation's tables. A number that grows wider
 *   widens its room at once; one that narrows during a drag keeps a gap until the controls rest.
 * - Shows the paper's label (Eq 3, Table 1, §3.2 R, …), a Symbolic / Numbers toggle, and a
 *   "Copy TeX" button that copies the TeX on screen.
 * - Shows the check line: `✓ holds (|lhs − rhs| = 2.2e−16)` in green or `✗ fails by 0.73` in
 *   vermillion (#D55E00), always with its symbol.
 * - For an erratum: a note "The paper prints …" and a "Show as printed" switch (aria-pressed) that
 *   renders the printed form with the same live numbers and its failing residual.
 * - Panels scrolled out of view defer their KaTeX work until the controls rest or they scroll in.
 */
import type { EquationForm, EquationView } from '../equations';
import { renderMathml, renderTex, renderTexHtml } from './katex';
import { setAttr, setText } from './text';
import {
  SLOT_ATTRIBUTE,
  changedSlots,
  checkLine,
  prepareTex,
  NUMBER_ATOMS,
  slotDigits,
  slotForm,
  slotTexts,
  breakLines,
  type PreparedTex,
} from './panel-model';
import { boolParam, type ParamSpec, type UrlState } from './url-state';
import { SETTLE_MS, whenRested } from './rest';
import { holdInView } from './hold-in-view';
import './equation-panel.css';

export type PanelMode = 'symbolic' | 'substituted';

export interface PanelOptions {
  /** Start with the symbolic form or with the numbers substituted (default: numbers). */
  readonly mode?: PanelMode;
  /** Start in "show as printed" (only for equations with an erratum). */
  readonly printed?: boolean;
  /** Called when the student toggles the form or "show as printed". */
  readonly onChange?: (state: { mode: PanelMode; printed: boolean }) => void;
}

export interface EquationPanel {
  readonly element: HTMLElement;
  readonly id: string;
  /**
   * Shows a new view of the same equation (the lesson's state changed). Off screen, it waits for
   * the controls to rest, unless `now`: the caller has already waited (see createLiveViews).
   */
  update(view: EquationView, now?: boolean): void;
  setMode(mode: PanelMode): void;
  /** Shows the paper's printed form (no-op without an erratum). */
  setPrinted(printed: boolean): void;
  readonly mode: PanelMode;
  readonly printed: boolean;
  /** The TeX on screen now (what "Copy TeX" copies). */
  readonly tex: string;
  /** Full KaTeX renders so far (in-place number updates are not counted). */
  readonly renders: number;
  dispose(): void;
}

let panelSerial = 0;

/**
 * The smallest scale a panel draws its maths at to fit (KaTeX's 1.21em of an 18 px body, so
 * about 16 px): below that a formula is broken over lines instead, or scrolls.
 */
const FIT_FLOOR = 0.74;
/** The floor in a panel narrower than {@link NARROW_PX}, a phone's: about 14 px. */
const FIT_FLOOR_NARROW = 0.65;
const NARROW_PX = 420;

function make<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  className: string,
  text?: string,
): HTMLElementTagNameMap[K] {
  const node = document.createElement(tag);
  node.className = className;
  if (text !== undefined) node.textContent = text;
  return node;
}

function toggleButton(label: string, pressed: boolean): HTMLButtonElement {
  const b = make('button', 'eqp-toggle', label);
  b.type = 'button';
  b.setAttribute('aria-pressed', String(pressed));
  return b;
}

/**
 * A live slot in KaTeX's HTML, inside the wrapper that `\htmlData` made: the text of each atom KaTeX
 * drew for it. A number always has four, `(`, `−`, `0.300` and `)`, the absent ones empty, so that
 * a sign or a parenthesis coming or going is a change of text like any digit, and never a render.
 */
interface HtmlSlot {
  readonly texts: readonly Text[];
  /**
   * The atom that draws each text. Once its text has changed (a number's digits from the start),
   * an atom keeps its room from a hidden copy of a text (`data-ghost`), and draws the live text in
   * a `position: fixed` child: see {@link MathArea.write}.
   */
  readonly atoms: readonly HTMLElement[];
  /** Each atom's `data-ghost` (the text its room is made for), or null while it draws in flow. */
  readonly rooms: (string | null)[];
  value: string;
  /**
   * After an operator such as `\sin`, TeX spaces a number and a parenthesis differently: a slot
   * there keeps its form (`0.500` stays unparenthesised), and a change of form renders afresh.
   */
  readonly rigid: boolean;
}

/**
 * KaTeX atoms a slot's text may be drawn with (a unary minus is an `mord`; `mtight` marks script
 * size, set by an ancestor). None of these classes has styles of its own.
 */
const SLOT_CLASSES = new Set(['mord', 'mopen', 'mclose', 'mbin', 'mtight']);
const isSlotAtom = (a: Element): boolean =>
  a.classList.length > 0 &&
  Array.from(a.classList).every((c) => SLOT_CLASSES.has(c)) &&
  a.childNodes.length === 1 &&
  a.firstChild instanceof Text;

/** The atom before `node` in KaTeX's HTML, skipping spacing (and across a line-break point). */
function atomBefore(node: Element): Element | null {
  let prev = node.previousElementSibling;
  while (prev?.classList.contains('mspace')) prev = prev.previousElementSibling;
  if (!prev && node.parentElement?.classList.contains('katex-base')) {
    prev = node.parentElement.previousElementSibling?.lastElementChild ?? null;
    while (prev?.classList.contains('mspace')) prev = prev.previousElementSibling;
  }
  return prev;
}

/** The math area: renders TeX with KaTeX, or patches the numbers when only they changed. */
class MathArea {
  readonly element: HTMLElement;
  private prepared: PreparedTex | null = null;
  private tex = '';
  /** Each live slot in KaTeX's HTML (what is drawn), or null where KaTeX drew it otherwise. */
  private htmlSlots: (HtmlSlot | null)[] = [];
  /** The `<mn>` text of each number slot in KaTeX's MathML (what screen readers read), by slot. */
  private mathmlSlots: Map<number, Text> | null = null;
  private annotation: Element | null = null;
  /** MathML numbers still to write, by slot; flushed once the controls rest. */
  private pendingMath = new Map<number, string>();
  /** A sign or parenthesis changed: the MathML is rebuilt (at rest), not patched. */
  private mathStale = false;
  private cancelMath: (() => void) | null = null;
  /** When the last patch ran (performance.now()), for {@link whenRested}. */
  private lastPatch = -Infinity;
  /** When the last full render without MathML ran, for {@link whenRested}. */
  private lastRender = -Infinity;
  renders = 0;

  constructor(className: string) {
    this.element = make('div', className);
    // Wide equations scroll sideways: keyboard users must be able to focus and scroll them (axe scrollable-region-focusable).
    this.element.tabIndex = 0;
    // Live numbers are drawn out of flow, so a plain copy would break the equation into lines
    // around each one: copy the TeX instead, as KaTeX's copy-tex extension does.
    this.element.addEventListener('copy', (event) => {
      if (!this.tex || !event.clipboardData) return;
      event.clipboardData.setData('text/plain', this.tex);
      event.preventDefault();
    });
    // What overflows changes with the panel's width, when the window is resized.
    if (typeof ResizeObserver === 'function') {
      let width = -1;
      this.resizes = new ResizeObserver((entries) => {
        const now = Math.round(entries[0]?.contentRect.width ?? 0);
        if (width >= 0 && now !== width) this.resized();
        else this.checkScroll();
        width = now;
      });
      this.resizes.observe(this.element);
    }
    // Prose far from the view is not laid out (content-visibility: auto, app/styles.css), so its
    // widths are not known until it nears the view: check then.
    document.addEventListener('contentvisibilityautostatechange', this.onRendered, true);
    // KaTeX's fonts change the equation's width once they load, and they load when some text
    // first needs them, which can be after this panel's first check (`fonts.ready` may already
    // have resolved before they start).
    document.fonts?.addEventListener('loadingdone', this.onFonts);
  }

  private readonly onFonts = (): void => this.checkScroll();

  private resizes: ResizeObserver | null = null;
  /** A check found the focused region no longer overflows, and waits for it to lose focus. */
  private awaitingBlur = false;
  private readonly onRendered = (event: Event): void => {
    const skipped = (event as Event & { skipped?: boolean }).skipped;
    if (!skipped && event.target instanceof Node && event.target.contains(this.element))
      this.checkScroll();
  };

  get current(): string {
    return this.tex;
  }

  /** The TeX last asked for, before any line breaks this area added. */
  private asked = '';
  /** How far the maths is broken over lines (panel-model's breakLines), 0 for one line. */
  private wrapLevel: 0 | 1 | 2 | 3 = 0;
  /** The scale the maths is drawn at, from FIT_FLOOR to 1, so that it fits its panel. */
  private fit = 1;
  /** Something other than a number changed: a smaller formula may fit at a larger scale. */
  private mayGrow = false;
  private refitTimer: ReturnType<typeof setTimeout> | undefined;

  show(asked: string): void {
    this.asked = asked;
    const tex = this.wrapLevel === 0 ? asked : breakLines(asked, this.wrapLevel);
    if (tex === this.tex) return;
    const next = prepareTex(tex);
    const prev = this.prepared;
    if (prev && prev.shape === next.shape && this.patch(prev, next)) {
      this.prepared = next;
      this.tex = tex;
      this.checkScroll();
      return;
    }
    this.dropPendingMath();
    // After the first render a new shape comes from an input (a step, a switch): draw it now and
    // write its MathML when the controls rest, as a patch does, so the input lays out one tree.
    const later = this.renders > 0;
    this.element.innerHTML = later ? renderTexHtml(next.marked) : renderTex(next.marked);
    this.mayGrow = true;
    this.renders += 1;
    this.element.dataset.renders = String(this.renders);
    this.prepared = next;
    this.tex = tex;
    this.index(next);
    if (later) {
      this.mathStale = true;
      this.lastRender = performance.now();
      this.cancelMath ??= whenRested(
        () => Math.max(this.lastPatch, this.lastRender),
        () => {
          this.cancelMath = null;
          this.flush();
        },
      );
    }
    this.checkScroll();
  }

  private scrollCheck: (() => void) | null = null;
  /**
   * Runs {@link keyboardScroll} just after the next frame, after every change to the equation: the
   * frame has laid the page out by then, so reading the widths costs nothing, where reading them
   * now (or in requestAnimationFrame, before the frame's layout) would force an extra layout.
   */
  checkScroll(): void {
    if (this.scrollCheck || typeof requestAnimationFrame !== 'function') return;
    let timer: ReturnType<typeof setTimeout> | undefined;
    const frame = requestAnimationFrame(() => {
      timer = setTimeout(() => {
        this.scrollCheck = null;
        this.keyboardScroll();
      }, 0);
    });
    this.scrollCheck = () => {
      cancelAnimationFrame(frame);
      if (timer !== undefined) clearTimeout(timer);
    };
  }

  /**
   * An equation wider than its panel scrolls sideways; a scrollable region must be reachable with
   * the keyboard (WCAG 2.1.1, axe `scrollable-region-focusable`), so it joins the tab order only
   * while it overflows. Checked in the frame after each change, when fonts load, when the area is
   * resized, and when the prose around it is first laid out.
   */
  keyboardScroll(): void {
    // In a block skipped by content-visibility, reading widths would lay the block out, which is
    // the work skipping saves: keep the region as it is (focusable until shown not to overflow)
    // and check when the block is laid out.
    if (this.element.checkVisibility?.({ contentVisibilityAuto: true }) === false) return;
    if (this.refit()) return;
    // As axe counts it: a region one pixel too wide scrolls, and needs the keyboard.
    const overflows = this.element.scrollWidth > this.element.clientWidth;
    // Taking a focused element out of the tab order would drop the focus to the page.
    if (!overflows && this.overflows !== false && document.activeElement === this.element) {
      // Once per focus, however many updates check while it lasts.
      if (!this.awaitingBlur) {
        this.awaitingBlur = true;
        this.element.addEventListener(
          'blur',
          () => {
            this.awaitingBlur = false;
            this.checkScroll();
          },
          { once: true },
        );
      }
      return;
    }
    // This runs after every update: touch the DOM (and the accessibility tree) only on a change.
    if (overflows === this.overflows) return;
    this.overflows = overflows;
    // Overlay scrollbars (phones, macOS) show nothing until touched: say that the equation goes on.
    if (this.hint) this.hint.hidden = !overflows;
    if (overflows) {
      this.element.tabIndex = 0;
      this.element.setAttribute('role', 'region');
      this.element.setAttribute('aria-label', `${this.label}, scrolls sideways`);
    } else {
      this.element.removeAttribute('tabindex');
      this.element.removeAttribute('role');
      this.element.removeAttribute('aria-label');
    }
  }

  /**
   * Fits the maths to the panel's width: a formula a little too wide is drawn smaller, down to
   * FIT_FLOOR (FIT_FLOOR_NARROW on a phone); one still too wide then is broken over lines at its relations, and only what is
   * wider even so scrolls. Runs where {@link keyboardScroll} does, after the frame, so the widths
   * it reads are already laid out; true if it changed something, which the next frame checks.
   */
  private refit(): boolean {
    const room = this.element.clientWidth;
    if (room === 0) return false;
    // Not during a drag: a new scale relays the panel out, and a new line break renders it
    // afresh, which is the dearest thing a panel does. The numbers may overflow for a moment;
    // the fit catches up once the controls rest.
    const sincePatch = performance.now() - this.lastPatch;
    if (sincePatch < SETTLE_MS) {
      clearTimeout(this.refitTimer);
      this.refitTimer = setTimeout(() => this.checkScroll(), SETTLE_MS - sincePatch + 20);
      return false;
    }
    // Even a pixel too wide makes a scroll region, which must then be reachable by keyboard.
    const overflows = this.element.scrollWidth > room;
    // Only a formula that overflows is measured on every change; one drawn smaller is measured
    // to grow again only after a full render or a resize, not on each step of a drag.
    if (!overflows && (this.fit === 1 || !this.mayGrow)) return false;
    this.mayGrow = false;
    const html = this.element.querySelector('.katex-html');
    if (!html) return false;
    const range = document.createRange();
    range.selectNodeContents(html);
    // Overflowing, the scroll width is the formula's extent, overhangs included; otherwise
    // only the drawn boxes tell how wide it is, a few pixels short of that.
    const natural =
      (overflows ? this.element.scrollWidth : range.getBoundingClientRect().width + 4) / this.fit;
    if (natural === 0) return false;
    const floor = room < NARROW_PX ? FIT_FLOOR_NARROW : FIT_FLOOR;
    const want = Math.max(floor, Math.min(1, (room - 1) / natural));
    if (want === floor && natural * floor > room - 1) {
      // Too wide even at the floor: break it over more lines, the gentlest way that changes it.
      const now = this.tex;
      for (let level = this.wrapLevel + 1; level <= 3; level++) {
        if (breakLines(this.asked, level as 1 | 2 | 3) === now) continue;
        this.wrapLevel = level as 1 | 2 | 3;
        this.setFit(1);
        this.show(this.asked);
        return true;
      }
    }
    // A few percent either way is not worth a relayout: numbers change width as they change.
    if (Math.abs(want - this.fit) < 0.02 && !(overflows && want < this.fit)) return false;
    this.setFit(want);
    this.checkScroll();
    return true;
  }

  private setFit(fit: number): void {
    this.fit = fit;
    if (fit === 1) this.element.style.removeProperty('--eqp-fit');
    else this.element.style.setProperty('--eqp-fit', fit.toFixed(3));
  }

  /** The panel got wider or narrower: fit its maths afresh, from one line at full size. */
  resized(): void {
    this.mayGrow = true;
    if (this.wrapLevel > 0) {
      this.wrapLevel = 0;
      this.setFit(1);
      this.show(this.asked);
    }
    this.checkScroll();
  }

  /** The panel's name for the scroll region, e.g. `Eq 3: Cross product`. */
  label = 'Equation';
  /** A line under the equation, shown while it is wider than the panel. */
  hint: HTMLElement | null = null;
  /** Whether the equation was wider than the panel at the last check (null: not checked yet). */
  private overflows: boolean | null = null;

  /**
   * Brings the MathML up to date now (tests and the a11y tree read it), and closes the gaps that
   * narrower numbers left: what the controls resting does.
   */
  flush(): void {
    this.cancelMath?.();
    this.cancelMath = null;
    this.closeUp();
    if (this.mathStale) {
      this.mathStale = false;
      this.pendingMath.clear();
      const math = this.element.querySelector('.katex-mathml');
      if (math && this.prepared) {
        // From the marked TeX, so the tree is the one a full render gives (each slot an <mrow>).
        math.innerHTML = renderMathml(this.prepared.marked)
          .replace(/^<span class="katex">/, '')
          .replace(/<\/span>$/, '');
        this.indexMathml(this.prepared);
      }
      return;
    }
    const slots = this.mathmlSlots;
    if (slots) for (const [i, value] of this.pendingMath) slots.get(i)!.data = value;
    this.pendingMath.clear();
    if (this.annotation) setText(this.annotation, this.tex);
  }

  dispose(): void {
    this.dropPendingMath();
    this.scrollCheck?.();
    this.scrollCheck = null;
    clearTimeout(this.refitTimer);
    this.resizes?.disconnect();
    document.removeEventListener('contentvisibilityautostatechange', this.onRendered, true);
    document.fonts?.removeEventListener('loadingdone', this.onFonts);
  }

  /** Some number is drawn narrower than the room it keeps (`data-settling` on the area). */
  private narrowed = false;

  /** Gives every atom the width of its text again: the layout a fresh render has. */
  private closeUp(): void {
    if (!this.narrowed) return;
    this.narrowed = false;
    delete this.element.dataset.settling;
    for (const slot of this.htmlSlots) {
      slot?.rooms.forEach((ghost, part) => {
        const text = slot.texts[part]!.data;
        if (ghost !== null && drawnWidth(ghost) !== drawnWidth(text)) setRoom(slot, part, text);
      });
    }
    this.checkScroll();
  }

  private dropPendingMath(): void {
    this.cancelMath?.();
    this.cancelMath = null;
    this.pendingMath.clear();
    this.mathStale = false;
    this.narrowed = false;
    delete this.element.dataset.settling;
  }

  /**
   * Sets one atom's text; true if it is now drawn narrower than its room. The ghost holds the
   * atom's room: while the text fits it, only the out-of-flow text needs layout, not the KaTeX
   * tables around it (about 30 µs a number). A wider text widens the room at once. A narrower one
   * (0.100 to 0.0968, −1.00 to 1.00) narrows it at once too after a single change, but while the
   * controls are `moving` it leaves a gap until they rest, so a drag through a power of ten or
   * through zero does not lay the equation out on every step.
   */
  private write(slot: HtmlSlot, part: number, text: string, moving: boolean): boolean {
    const node = slot.texts[part]!;
    if (node.data === text) return false;
    if (slot.rooms[part] === null) makeRoom(slot, part);
    node.data = text;
    const room = drawnWidth(slot.rooms[part]!);
    const width = drawnWidth(text);
    if (!(width <= room) || (!moving && width !== room)) setRoom(slot, part, text);
    return moving && width < room;
  }

  /** Finds each live slot's atoms after a full render, and its MathML. */
  private index(p: PreparedTex): void {
    const root = this.element;
    this.htmlSlots = p.values.map(() => null);
    for (const wrapper of Array.from(root.querySelectorAll(`[${SLOT_ATTRIBUTE}]`))) {
      const i = Number(wrapper.getAttribute(SLOT_ATTRIBUTE));
      const value = p.values[i];
      if (value === undefined) continue;
      // KaTeX puts the spacing to the next atom inside the same wrapper: it stays where it is.
      const atoms = (Array.from(wrapper.children) as HTMLElement[]).filter(
        (c) => !c.classList.contains('mspace'),
      );
      if (atoms.length === 0 || !atoms.every(isSlotAtom)) continue;
      const rigid = atomBefore(wrapper)?.classList.contains('mop') ?? false;
      const wanted = slotTexts(value);
      if (p.kinds[i] === 'sign') {
        if (atoms.length === 1 && atoms[0]!.textContent === wanted[0])
          this.htmlSlots[i] = {
            texts: [atoms[0]!.firstChild as Text],
            atoms: [atoms[0]!],
            rooms: [null],
            value,
            rigid,
          };
        continue;
      }
      // Match KaTeX's atoms to the four parts, in order; the parts it did not draw are added empty.
      const tight = atoms[0]!.classList.contains('mtight');
      const parts: HTMLElement[] = [];
      let k = 0;
      NUMBER_ATOMS.forEach((cls, part) => {
        const atom = atoms[k];
        // A minus that starts the base of a superscript (`-150^\circ`) is KaTeX's `mbin`.
        const kind = atom?.classList[0];
        if (
          atom &&
          wanted[part] !== '' &&
          (kind === cls || (part === 1 && kind === 'mbin')) &&
          atom.textContent === wanted[part]
        ) {
          parts.push(atom);
          k += 1;
        } else {
          parts.push(make('span', tight ? `${cls} mtight` : cls, ''));
        }
      });
      if (k !== atoms.length || parts.some((a, part) => a.textContent !== wanted[part])) continue;
      atoms[0]!.before(...parts);
      const texts = parts.map((a) => {
        if (!a.firstChild) a.append(document.createTextNode(''));
        return a.firstChild as Text;
      });
      const slot: HtmlSlot = { texts, atoms: parts, rooms: [null, null, null, null], value, rigid };
      // Digits change with almost every step: they draw out of flow from the start.
      makeRoom(slot, DIGITS);
      this.htmlSlots[i] = slot;
    }
    this.indexMathml(p);
  }

  /** In MathML every decimal `<mn>` is one of ours (symbolic digits have no point), in TeX order. */
  private indexMathml(p: PreparedTex): void {
    const root = this.element;
    const mns = Array.from(root.querySelectorAll('.katex-mathml mn')).filter((n) =>
      n.textContent?.includes('.'),
    );
    // Only decimals: an exact `0` cannot be told from a symbolic one (`p_0`) in MathML.
    const numbers = p.kinds.flatMap((kind, i) =>
      kind === 'number' && p.values[i]!.includes('.') ? [i] : [],
    );
    const slots = new Map<number, Text>();
    if (mns.length === numbers.length) {
      numbers.forEach((slot, k) => {
        const mn = mns[k]!;
        if (mn.childNodes.length === 1 && mn.firstChild instanceof Text)
          if (mn.firstChild.data === slotDigits(p.values[slot]!)) slots.set(slot, mn.firstChild);
      });
    }
    this.mathmlSlots = slots.size === numbers.length ? slots : null;
    this.annotation = root.querySelector('.katex-mathml annotation');
    // Copying from the MathML annotation should give the clean TeX, not the slot markers.
    if (this.annotation) this.annotation.textContent = this.tex;
  }

  /**
   * Rewrites the changed slots in place. The drawn HTML changes now; the MathML follows when the
   * controls rest, so a slider drag pays for one tree, and screen readers (which read after the
   * drag) still get the current numbers.
   */
  private patch(prev: PreparedTex, next: PreparedTex): boolean {
    const changed = changedSlots(prev, next);
    let narrowed = false;
    // A change within SETTLE_MS of the last one is a drag (or a held key) going on.
    const now = performance.now();
    const moving = now - this.lastPatch < SETTLE_MS;
    for (const i of changed) {
      const slot = this.htmlSlots[i];
      if (!slot) return false;
      if (slot.rigid && slotForm(slot.value) !== slotForm(next.values[i]!)) return false;
    }
    for (const i of changed) {
      const slot = this.htmlSlots[i]!;
      const value = next.values[i]!;
      slotTexts(value).forEach((text, part) => {
        if (this.write(slot, part, text, moving)) narrowed = true;
      });
      const mn = this.mathmlSlots?.get(i);
      if (next.kinds[i] === 'number' && mn && slotForm(value) === slotForm(slot.value))
        this.pendingMath.set(i, slotDigits(value));
      else this.mathStale = true;
      slot.value = value;
    }
    if (narrowed && !this.narrowed) {
      this.narrowed = true;
      this.element.dataset.settling = '';
    }
    // Patching the MathML lays it out again (it is hidden, not skipped), and so does closing the
    // gaps: during a drag that would land in the next change's layout, so both wait until the
    // controls rest, however long they move. Playback never rests, and the numbers keep the
    // room of the widest they have been, so the equation holds still while it plays.
    this.lastPatch = now;
    this.cancelMath ??= whenRested(
      () => Math.max(this.lastPatch, this.lastRender),
      () => {
        this.cancelMath = null;
        this.flush();
      },
    );
    return true;
  }
}

/** Which of a number's four atoms ({@link NUMBER_ATOMS}) holds its digits. */
const DIGITS = 2;

/** Widths in em of what a slot draws, in KaTeX_Main: every digit is 0.5em. */
const WIDTHS: Record<string, number> = {
  '.': 0.278,
  '\u2212': 0.778,
  '+': 0.778,
  '(': 0.389,
  ')': 0.389,
};

/** The drawn width of a slot's text in em; NaN for any other text, so it is never taken to fit. */
function drawnWidth(text: string): number {
  let width = 0;
  for (const c of text) width += c >= '0' && c <= '9' ? 0.5 : (WIDTHS[c] ?? NaN);
  return width;
}

/** Moves an atom's text into an out-of-flow child, over a hidden copy that keeps its room. */
function makeRoom(slot: HtmlSlot, part: number): void {
  const atom = slot.atoms[part]!;
  const node = slot.texts[part]!;
  const live = make('span', 'eqp-live');
  setRoom(slot, part, node.data);
  atom.replaceChild(live, node);
  live.append(node);
}

/** Makes an atom's room the width of `text`. */
function setRoom(slot: HtmlSlot, part: number, text: string): void {
  slot.rooms[part] = text;
  slot.atoms[part]!.setAttribute('data-ghost', text);
}

/**
 * Creates one equation panel in `host` (appended). See the module documentation for what it shows.
 */
export function createEquationPanel(
  host: HTMLElement,
  initial: EquationView,
  options: PanelOptions = {},
): EquationPanel {
  panelSerial += 1;
  const uid = `eqp-${panelSerial}`;
  let view = initial;
  let mode: PanelMode = options.mode ?? 'substituted';
  let printed = Boolean(options.printed && initial.erratum);

  const root = make('figure', 'eqp');
  root.dataset.eq = view.id;
  root.setAttribute('aria-labelledby', `${uid}-label`);

  const head = make('figcaption', 'eqp-head');
  const label = make('span', 'eqp-label', view.label);
  label.id = `${uid}-label`;
  const title = make('span', 'eqp-title', view.title);
  const printedBadge = make('span', 'eqp-badge', 'as printed: wrong');
  const tools = make('div', 'eqp-tools');
  const modeGroup = make('div', 'eqp-mode');
  modeGroup.setAttribute('role', 'group');
  modeGroup.setAttribute('aria-label', `${view.label}: form`);
  const symbolicButton = toggleButton('Symbolic', mode === 'symbolic');
  const numbersButton = toggleButton('Numbers', mode === 'substituted');
  modeGroup.append(symbolicButton, numbersButton);
  // The accessible name starts with the visible text (WCAG 2.5.3): "Copy TeX of Eq 5".
  const copyButton = make('button', 'eqp-copy');
  copyButton.type = 'button';
  const copyLabel = make('span', '', 'Copy TeX');
  copyButton.append(copyLabel, make('span', 'eqp-sr', ` of ${view.label}`));
  tools.append(modeGroup, copyButton);
  head.append(label, ' ', title, printedBadge, tools);

  const math = new MathArea('eqp-math');
  math.label = `${view.label}: ${view.title}`;
  math.hint = make('p', 'eqp-scroll-hint', 'The equation goes on: scroll it sideways →');
  math.hint.setAttribute('aria-hidden', 'true');
  math.hint.hidden = true;
  const check = make('p', 'eqp-check');
  const status = make('span', 'eqp-sr');
  status.setAttribute('role', 'status');
  const notes = make('ul', 'eqp-notes');
  const erratum = make('div', 'eqp-erratum');
  const erratumText = make('p', 'eqp-erratum-text');
  const printedButton = toggleButton('Show as printed', printed);
  printedButton.classList.add('eqp-printed-toggle');
  erratum.append(erratumText, printedButton);

  root.append(head, math.element, math.hint, check, notes, erratum, status);
  host.append(root);

  let lastCheck = '';
  let lastStatus = '';
  let lastNotes = '';
  // null, not '': a view without an erratum must still hide the erratum row on the first paint.
  let lastErratum: string | null = null;
  let copyTimer: ReturnType<typeof setTimeout> | null = null;
  let cancelIdle: (() => void) | null = null;
  let visible = true;
  let pending = false;
  /** When an off-screen change last came in (performance.now()). */
  let lastChange = 0;

  const form = (): EquationForm => (printed && view.erratum ? view.erratum.printed : view);
  const texNow = (): string => (mode === 'symbolic' ? form().symbolic : form().substituted);

  const renderMath = (): void => {
    pending = false;
    math.show(texNow());
    paintDetails();
  };

  const paint = (now = false): void => {
    // Attribute writes are not free even when the value is the same: write only changes.
    if (root.classList.contains('is-printed') !== printed)
      root.classList.toggle('is-printed', printed);
    if (root.dataset.mode !== mode) root.dataset.mode = mode;
    if (printedBadge.hidden === printed) printedBadge.hidden = !printed;
    if (visible || now) {
      cancelIdle?.();
      cancelIdle = null;
      renderMath();
      // Off screen, a caller that waited for rest is off the input path: write the MathML too.
      if (!visible) math.flush();
      return;
    }
    lastChange = performance.now();
    if (pending) return;
    pending = true;
    // Off screen, the equation and its check line catch up once the controls rest (also after
    // Pause) or when it scrolls into view, not during a drag or playback: any text change in a
    // long page costs it a relayout and repaint. Screen readers read it after the drag.
    cancelIdle = whenRested(
      () => lastChange,
      () => {
        cancelIdle = null;
        if (!pending) return;
        renderMath();
        // Already off the input path: write the MathML in the same pass, rather than leave it
        // for another callback (and another layout).
        math.flush();
      },
    );
  };

  /** The check line, its spoken verdict, the notes and the erratum row. */
  function paintDetails(): void {
    const f = form();
    const line = checkLine(f.check);
    if (line.text !== lastCheck) {
      setText(check, line.text);
      setAttr(check, 'data-status', line.status);
      lastCheck = line.text;
    }
    // Announce only a change of verdict, not every new residual while a slider moves.
    const verdict = `${view.label}${printed ? ' as printed' : ''}: ${line.status === 'holds' ? 'holds' : line.status === 'fails' ? 'fails' : 'does not apply'}`;
    if (verdict !== lastStatus) {
      if (lastStatus) status.textContent = verdict;
      lastStatus = verdict;
    }

    const noteKey = (view.notes ?? []).join('\n');
    if (noteKey !== lastNotes) {
      notes.replaceChildren(...(view.notes ?? []).map((n) => make('li', '', n)));
      notes.hidden = noteKey === '';
      lastNotes = noteKey;
    }

    const e = view.erratum;
    // As printed, the note says what the check shows: a wrong form can still hold at some values.
    const erratumKey = e ? `${e.id}|${e.printedNote}|${printed}|${printed ? line.status : ''}` : '';
    if (erratumKey !== lastErratum) {
      erratum.hidden = !e;
      if (e) {
        const entry = make('a', 'eqp-erratum-link', e.id);
        entry.href = `#/errata?entry=${e.id}`;
        entry.setAttribute('aria-label', `Erratum ${e.id} on the errata page`);
        if (printed) {
          const outcome =
            line.status === 'fails'
              ? 'the check shows it failing for these numbers.'
              : line.status === 'holds'
                ? 'it happens to hold for these numbers. Try others to see it fail.'
                : 'the check does not apply to these numbers.';
          erratumText.replaceChildren('Shown as the paper prints it (', entry, '); ', outcome);
        } else {
          const tex = make('span', 'eqp-erratum-tex');
          tex.innerHTML = renderTex(e.printedNote, { inline: true });
          erratumText.replaceChildren(
            'The paper prints ',
            tex,
            ' (',
            entry,
            '); the form above is corrected.',
          );
        }
      }
      printedButton.setAttribute('aria-pressed', String(printed));
      printedButton.textContent = printed ? 'Show corrected' : 'Show as printed';
      lastErratum = erratumKey;
    }
  }

  const changed = (): void => {
    symbolicButton.setAttribute('aria-pressed', String(mode === 'symbolic'));
    numbersButton.setAttribute('aria-pressed', String(mode === 'substituted'));
    paint();
    options.onChange?.({ mode, printed });
  };

  symbolicButton.addEventListener('click', () => {
    if (mode === 'symbolic') return;
    mode = 'symbolic';
    changed();
  });
  numbersButton.addEventListener('click', () => {
    if (mode === 'substituted') return;
    mode = 'substituted';
    changed();
  });
  printedButton.addEventListener('click', () => {
    if (!view.erratum) return;
    printed = !printed;
    changed();
  });
  copyButton.addEventListener('click', () => {
    const tex = texNow();
    const done = (ok: boolean) => {
      copyLabel.textContent = ok ? 'Copied ✓' : 'Copy failed';
      status.textContent = ok
        ? `TeX of ${view.label} copied`
        : 'Could not copy: your browser blocked the clipboard';
      if (copyTimer !== null) clearTimeout(copyTimer);
      copyTimer = setTimeout(() => {
        copyLabel.textContent = 'Copy TeX';
        copyTimer = null;
      }, 1500);
    };
    copyText(tex).then(done, () => done(false));
  });

  let observer: IntersectionObserver | null = null;
  if (typeof IntersectionObserver === 'function') {
    observer = new IntersectionObserver(
      (entries) => {
        for (const entry of entries) {
          visible = entry.isIntersecting;
          if (visible && pending) {
            cancelIdle?.();
            cancelIdle = null;
            renderMath();
          }
        }
      },
      { rootMargin: '200px 0px' },
    );
    observer.observe(root);
  }

  paint();

  return {
    element: root,
    get id() {
      return view.id;
    },
    update(next, now) {
      view = next;
      if (!view.erratum) printed = false;
      if (label.textContent !== view.label) label.textContent = view.label;
      if (title.textContent !== view.title) title.textContent = view.title;
      if (root.dataset.eq !== view.id) root.dataset.eq = view.id;
      paint(now);
    },
    setMode(next) {
      if (next === mode) return;
      mode = next;
      changed();
    },
    setPrinted(next) {
      const value = next && Boolean(view.erratum);
      if (value === printed) return;
      printed = value;
      changed();
    },
    get mode() {
      return mode;
    },
    get printed() {
      return printed;
    },
    get tex() {
      return texNow();
    },
    get renders() {
      return math.renders;
    },
    dispose() {
      observer?.disconnect();
      cancelIdle?.();
      math.dispose();
      if (copyTimer !== null) clearTimeout(copyTimer);
      root.remove();
    },
  };
}

async function copyText(text: string): Promise<boolean> {
  try {
    if (navigator.clipboard?.writeText) {
      await navigator.clipboard.writeText(text);
      return true;
    }
  } catch {
    // Fall through to the selection-based copy (insecure contexts, denied permission).
  }
  const area = document.createElement('textarea');
  area.value = text;
  area.setAttribute('readonly', '');
  area.style.position = 'fixed';
  area.style.opacity = '0';
  document.body.append(area);
  area.select();
  let ok = false;
  try {
    ok = document.execCommand('copy');
  } catch {
    ok = false;
  }
  area.remove();
  return ok;
}

/** The deep-link params every lesson with panels understands: `eq=<panel id>` and `printed=1`. */
export const panelLinkSchema = {
  eq: {
    default: '',
    parse: (raw: string) => (/^[a-z0-9-]{1,40}$/.test(raw) ? raw : undefined),
    format: (value: string) => value,
    expects: 'an equation id such as eq3',
  } satisfies ParamSpec<string>,
  printed: boolParam(false),
};

export interface EquationPanels<S> {
  /**
   * Rebuilds every view from the new state and updates the panels (cheap when nothing changed).
   * `now`: as for {@link EquationPanel.update}.
   */
  update(state: S, now?: boolean): void;
  /** The panel showing equation `id`, if any. */
  panel(id: string): EquationPanel | undefined;
  readonly panels: readonly EquationPanel[];
  dispose(): void;
}

export interface PanelsOptions extends Omit<PanelOptions, 'printed'> {
  /** The lesson's URL state: reads the deep-link params `eq` and `printed`. */
  readonly url?: UrlState;
}

/**
 * Mounts one panel per view that `build(state)` returns, in order, inside `host`; `update(state)`
 * rebuilds the views and updates the panels in place. See the module documentation for an example.
 */
export function mountEquationPanels<S>(
  host: HTMLElement,
  build: (state: S) => readonly EquationView[],
  state: S,
  options: PanelsOptions = {},
): EquationPanels<S> {
  const link = options.url ? options.url.read(panelLinkSchema) : { eq: '', printed: false };
  const container = make('div', 'eqp-group');
  host.append(container);
  const byId = new Map<string, EquationPanel>();
  let order: EquationPanel[] = [];

  const sync = (views: readonly EquationView[], first: boolean, now = false): void => {
    const next: EquationPanel[] = [];
    const seen = new Set<string>();
    for (const view of views) {
      seen.add(view.id);
      let panel = byId.get(view.id);
      if (panel) panel.update(view, now);
      else {
        panel = createEquationPanel(container, view, {
          ...options,
          printed: first && link.printed && link.eq === view.id,
        });
        byId.set(view.id, panel);
      }
      next.push(panel);
    }
    for (const [id, panel] of byId) {
      if (!seen.has(id)) {
        panel.dispose();
        byId.delete(id);
      }
    }
    // Keep DOM order equal to the views' order (the paper's order).
    next.forEach((panel, i) => {
      if (container.children[i] !== panel.element)
        container.insertBefore(panel.element, container.children[i] ?? null);
    });
    order = next;
  };

  sync(build(state), true);
  if (link.eq) {
    const target = byId.get(link.eq);
    if (target) {
      target.element.classList.add('is-linked');
      // After layout, so that the shell's own scroll-to-top on navigation has happened. Focus
      // follows, so that a keyboard user goes on from the linked panel, not from the top. At the
      // top, not centred: the lesson's scroll-margin then keeps it clear of a sticky figure.
      requestAnimationFrame(() => {
        target.element.tabIndex = -1;
        target.element.focus({ preventScroll: true });
        target.element.scrollIntoView({ block: 'start' });
        holdInView(target.element);
      });
    }
  }

  return {
    update(next, now) {
      sync(build(next), false, now);
    },
    panel: (id) => byId.get(id),
    get panels() {
      return order;
    },
    dispose() {
      for (const panel of byId.values()) panel.dispose();
      byId.clear();
      container.remove();
    },
  };
}
