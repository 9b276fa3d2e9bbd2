/**
 * One lesson page: the shell's layout (title, pager, reading column, sticky figure, controls, key
 * panels), the lazily loaded lesson and its stage, URL-state notices and the Embed snippet.
 */
import { lessons } from '../lessons/registry';
import type { LessonEntry, LessonModule, MountedLesson } from '../lessons/types';
import type { Stage } from '../render/stage';
import {
  createUrlState,
  describeInvalid,
  parseHash,
  type InvalidParam,
  type ParamSpec,
} from '../ui/url-state';
import { showNotice, type Notice } from '../ui/notice';
import { holdInView } from '../ui/hold-in-view';
import { leaveOut, partsOf, readShow } from '../ui/embed-parts';
import { TEXT_READY_ATTRIBUTE } from '../equations/lesson-text';
import { el, setMeta, SITE } from './dom';
import { fullLessonHref, HEIGHT_MESSAGE } from './router';
import type { EmbedPanel } from './embed-panel';

export interface LessonPageOptions {
  readonly embed: boolean;
  readonly reducedMotion: boolean;
}

export interface LessonPage {
  /** Resolves when the lesson has mounted (or failed with a visible message). */
  readonly ready: Promise<void>;
  dispose(): void;
}

function pager(entry: LessonEntry): HTMLElement {
  const index = lessons.findIndex((l) => l.id === entry.id);
  const prev = lessons[index - 1];
  const next = lessons[index + 1];
  const nav = el('nav', {
    className: 'pager',
    attrs: { 'aria-label': 'Previous and next lesson' },
  });
  nav.append(
    prev
      ? el(
          'a',
          { className: 'pager-prev', attrs: { href: `#/${prev.id}`, rel: 'prev' } },
          el('span', { className: 'pager-dir', text: '← Previous' }),
          el('span', { text: prev.title }),
        )
      : el(
          'a',
          { className: 'pager-prev', attrs: { href: '#/' } },
          el('span', { className: 'pager-dir', text: '← Home' }),
          el('span', { text: 'All lessons' }),
        ),
    next
      ? el(
          'a',
          { className: 'pager-next', attrs: { href: `#/${next.id}`, rel: 'next' } },
          el('span', { className: 'pager-dir', text: 'Next →' }),
          el('span', { text: next.title }),
        )
      : el(
          'a',
          { className: 'pager-next', attrs: { href: '#/errata' } },
          el('span', { className: 'pager-dir', text: 'Next →' }),
          el('span', { text: 'Errata' }),
        ),
  );
  return nav;
}

export function mountLessonPage(
  host: HTMLElement,
  entry: LessonEntry,
  options: LessonPageOptions,
): LessonPage {
  const { embed, reducedMotion } = options;
  const index = lessons.findIndex((l) => l.id === entry.id);
  setMeta(`${entry.title} (${entry.section}) · ${SITE}`, entry.summary);

  const article = el('article', {
    className: `lesson${embed ? ' lesson-embed' : ''}`,
    attrs: { 'data-lesson': entry.id, 'aria-labelledby': `lesson-title-${entry.id}` },
  });
  const notices = el('div', { className: 'notices' });
  const text = el('div', { className: 'lesson-text' });
  const figure = el('figure', {
    className: 'lesson-figure',
    attrs: { 'aria-label': `${entry.title}: 3D view` },
  });
  const loading = el('p', {
    className: 'stage-loading',
    attrs: { role: 'status' },
    text: 'Loading the 3D scene…',
  });
  figure.append(loading);
  if (!embed) figure.append(figureSizeToggle(figure));
  const controls = el('div', {
    className: 'lesson-controls',
    attrs: { role: 'group', 'aria-label': 'Controls' },
  });
  const keyPanels = el('div', { className: 'lesson-keypanels' });
  const tools = el('div', { className: 'lesson-tools' });

  // Embedded: the full lesson opens at the view as it is now, not as it was loaded.
  const openFull = el('a', {
    className: 'embed-open',
    attrs: { href: fullLessonHref(location.href), target: '_blank', rel: 'noopener' },
    text: 'Open full lesson ↗',
  });
  if (embed) {
    const bar = el(
      'header',
      { className: 'embed-bar' },
      el(
        'h1',
        { className: 'embed-title', attrs: { id: `lesson-title-${entry.id}`, tabindex: '-1' } },
        entry.title,
        el('span', { className: 'muted', text: ` ${entry.section}` }),
      ),
      openFull,
    );
    article.append(
      bar,
      notices,
      el(
        'div',
        { className: 'lesson-layout' },
        el('div', { className: 'lesson-aside' }, figure, controls, keyPanels),
      ),
    );
  } else {
    // The reading column comes first in the page, so keyboard users get a way past it.
    const skip = el('a', {
      className: 'skip-link',
      attrs: { href: '#content' },
      text: 'Skip to the controls',
    });
    skip.addEventListener('click', (event) => {
      event.preventDefault();
      const first = controls.querySelector<HTMLElement>(
        'input:not([disabled]), select:not([disabled]), button:not([disabled]), textarea, [tabindex="0"]',
      );
      if (first) first.focus();
      else {
        controls.tabIndex = -1;
        controls.focus();
      }
    });
    const header = el(
      'header',
      { className: 'lesson-header' },
      skip,
      el('p', {
        className: 'lesson-kicker',
        text: `Lesson ${index + 1} of ${lessons.length} · Paper ${entry.section}`,
      }),
      el(
        'h1',
        { attrs: { id: `lesson-title-${entry.id}`, tabindex: '-1' } },
        entry.title,
        ' ',
        el('span', { className: 'lesson-section', text: entry.section }),
      ),
      pager(entry),
    );
    article.append(
      header,
      notices,
      el(
        'div',
        { className: 'lesson-layout' },
        text,
        // The figure stays put while the controls under it scroll on their own (a wide screen):
        // the control in use and the scene it changes are on screen together.
        el(
          'div',
          { className: 'lesson-aside' },
          figure,
          el('div', { className: 'lesson-aside-scroll' }, controls, tools, keyPanels),
        ),
      ),
    );
  }
  host.append(article);
  // An embed whose author left the figure out (`figure=0`): the scene still runs, unseen.
  if (embed && new URLSearchParams(location.search).get('figure') === '0')
    article.classList.add('embed-no-figure');
  const height = embed ? reportHeight(article, entry.id) : null;

  const url = createUrlState(
    entry.id,
    (invalid) => reportInvalid(invalid),
    () => openFull.setAttribute('href', fullLessonHref(location.href)),
  );
  // A change still waiting for the controls to rest is written first (href() flushes it), so the
  // link opened is the view on screen.
  const follow = (): void => openFull.setAttribute('href', fullLessonHref(url.href()));
  for (const type of ['click', 'auxclick', 'contextmenu', 'focus', 'pointerenter'])
    openFull.addEventListener(type, follow);
  const pendingInvalid: InvalidParam[] = [];
  let invalidNotice: Notice | null = null;
  function reportInvalid(invalid: InvalidParam[]): void {
    for (const p of invalid)
      if (!pendingInvalid.some((q) => q.key === p.key && q.raw === p.raw)) pendingInvalid.push(p);
    invalidNotice?.dismiss();
    invalidNotice = showNotice(notices, {
      kind: 'warning',
      title: 'Some settings in this link were ignored; the rest loaded.',
      lines: pendingInvalid.map(describeInvalid),
    });
    invalidNotice.element.classList.add('notice-url');
  }

  let stage: Stage | null = null;
  let mounted: MountedLesson | null = null;
  let disposed = false;

  if (!embed) tools.append(...embedTools(entry, () => url.href()));

  const stageModule = import('../render/stage');
  // The render worker's script loads alongside the lesson's (a failure shows up just below).
  stageModule.then((m) => m.prewarmRenderWorker()).catch(() => undefined);
  // The reading column's chunk is small and needs neither three.js nor KaTeX's JS: it is drawn
  // as soon as it arrives, while the lesson's code and the 3D view are still on their way.
  const textReady = embed
    ? Promise.resolve()
    : entry.text().then(({ default: lessonText }) => {
        if (disposed || !lessonText.html) return;
        text.innerHTML = lessonText.html;
        text.setAttribute(TEXT_READY_ATTRIBUTE, entry.id);
      });
  const ready = Promise.all([entry.load(), stageModule, textReady])
    .then(([lesson, stageModule]: [LessonModule, typeof import('../render/stage'), void]) => {
      if (disposed) return;
      loading.remove();
      stage = stageModule.createStage(figure);
      mounted = lesson.mount(article, {
        url,
        stage,
        slots: { text, controls, keyPanels },
        embed,
        reducedMotion,
      });
      // An embed has no reading column to land in: it takes `at` from the link it was made
      // from, and ignores it without a notice.
      const { at } = url.read(sectionLinkSchema);
      if (!embed) landOnSection(text, at, reportInvalid);
      else showChosenParts(article, [controls, keyPanels], reportInvalid);
      const unknown = [...parseHash(location.hash).params.entries()]
        .filter(([key]) => !url.knownKeys.has(key))
        .map(([key, raw]) => ({ key, raw, expects: undefined }));
      if (unknown.length > 0) reportInvalid(unknown);
      stage.requestRender();
      article.dataset.ready = 'true';
      height?.now();
    })
    .catch((error: unknown) => {
      if (disposed) return;
      loading.remove();
      const message = error instanceof Error ? error.message : String(error);
      showNotice(notices, {
        kind: 'error',
        title: 'This lesson could not start.',
        lines: [
          `${message}. Reload the page to try again; if it keeps failing, check your connection.`,
        ],
        dismissible: false,
      });
      article.dataset.ready = 'error';
      console.error(error);
    });

  return {
    ready,
    dispose() {
      if (disposed) return;
      disposed = true;
      height?.stop();
      url.dispose();
      try {
        (mounted as MountedLesson | null)?.dispose();
      } finally {
        (stage as Stage | null)?.dispose();
        article.remove();
      }
    },
  };
}

/** `at=<id>`: the link opens the lesson at the section whose heading has this id (lesson.md's `{#id}`). */
const sectionLinkSchema = {
  at: {
    default: '',
    // As lesson.md writes them: `{#id}` (build/lesson-markdown.ts).
    parse: (raw: string) => (/^[A-Za-z][\w-]{0,60}$/.test(raw) ? raw : undefined),
    format: (value: string) => value,
    expects: 'the id of one of this lesson’s section headings (letters, digits, - and _)',
  } satisfies ParamSpec<string>,
};

/**
 * Scrolls the reading column to the heading `id` and focuses it, so that the keyboard goes on from
 * there; an id the lesson has no heading for is reported like any other ignored setting.
 */
function landOnSection(
  text: HTMLElement,
  id: string,
  reportInvalid: (invalid: InvalidParam[]) => void,
): void {
  if (!id) return;
  const heading = text.querySelector<HTMLElement>(`#${CSS.escape(id)}`);
  if (!heading || !/^H[1-6]$/.test(heading.tagName)) {
    const ids = [...text.querySelectorAll<HTMLElement>('h2[id], h3[id]')].map((h) => h.id);
    reportInvalid([
      { key: 'at', raw: id, expects: `one of this lesson's sections: ${ids.join(', ')}` },
    ]);
    return;
  }
  // After layout, as a linked panel is (equation-panel.ts), and at the top: scroll-margin keeps
  // the heading clear of a sticky figure.
  requestAnimationFrame(() => {
    heading.tabIndex = -1;
    heading.focus({ preventScroll: true });
    heading.scrollIntoView({ block: 'start' });
    holdInView(heading);
  });
}

/**
 * An embed with `show=` keeps only the parts it lists (ui/embed-parts.ts). An id the lesson has no
 * part for is reported, with the ones it has, like any other ignored setting.
 */
function showChosenParts(
  article: HTMLElement,
  slots: readonly HTMLElement[],
  reportInvalid: (invalid: InvalidParam[]) => void,
): void {
  const show = readShow(location.search);
  if (!show) return;
  leaveOut(article, show.ids);
  const parts = partsOf(slots);
  const known = new Set(parts.map((p) => p.id));
  const wrong = [...show.malformed, ...show.ids.filter((id) => !known.has(id))];
  if (wrong.length > 0)
    reportInvalid(
      wrong.map((raw) => ({
        key: 'show',
        raw,
        expects: `the ids of this embed's parts, or none: ${parts.map((p) => p.id).join(', ')}`,
      })),
    );
}

/** Where the phone's choice of figure size is kept for the visit (the tab's session). */
const FIGURE_SIZE_KEY = 'quaternion-lab:figure-collapsed';

/**
 * On a phone the figure is pinned above the text and controls. This button folds it to a bar and
 * back, so that a long panel has the screen; the choice holds for the visit. (Wide screens have
 * room for both and hide the button.)
 */
function figureSizeToggle(figure: HTMLElement): HTMLButtonElement {
  const read = (): boolean => {
    try {
      return sessionStorage.getItem(FIGURE_SIZE_KEY) === '1';
    } catch {
      return false;
    }
  };
  const button = el('button', {
    className: 'figure-size',
    attrs: { type: 'button', 'aria-label': 'Hide the 3D view' },
  });
  const apply = (collapsed: boolean): void => {
    figure.classList.toggle('is-collapsed', collapsed);
    button.setAttribute('aria-expanded', String(!collapsed));
    button.textContent = collapsed ? 'Show the 3D view ▾' : 'Hide ▴';
    button.setAttribute('aria-label', collapsed ? 'Show the 3D view' : 'Hide the 3D view');
  };
  apply(read());
  button.addEventListener('click', () => {
    const collapsed = !figure.classList.contains('is-collapsed');
    apply(collapsed);
    try {
      sessionStorage.setItem(FIGURE_SIZE_KEY, collapsed ? '1' : '0');
    } catch {
      // Storage can be off (private mode): the choice then lasts until the next page.
    }
  });
  return button;
}

/**
 * Embedded, the view tells its host page its height whenever it changes, for the optional resize
 * script (public/embed-v1.js) and for the Embed panel's preview, which puts it in the snippet.
 * The message holds nothing but the height and the lesson's id, so it may go to any origin.
 */
function reportHeight(article: HTMLElement, lesson: string): { now(): void; stop(): void } {
  if (window.parent === window || typeof ResizeObserver !== 'function')
    return { now: () => undefined, stop: () => undefined };
  let last = 0;
  const report = (force = false): void => {
    const page = article.parentElement ?? document.body;
    const padding = parseFloat(getComputedStyle(page).paddingBottom) || 0;
    const height = Math.ceil(article.getBoundingClientRect().bottom + window.scrollY + padding);
    if (height === last && !force) return;
    last = height;
    // `ready`: the lesson is up, so this is its height, not the loading message's.
    const ready = article.dataset.ready === 'true';
    window.parent.postMessage({ type: HEIGHT_MESSAGE, version: 1, lesson, height, ready }, '*');
  };
  const sizes = new ResizeObserver(() => report());
  sizes.observe(article);
  // A new width with the same height still answers: the Embed panel's preview waits for it.
  const resized = (): void => report(true);
  window.addEventListener('resize', resized);
  return {
    now: () => report(true),
    stop: () => {
      sizes.disconnect();
      window.removeEventListener('resize', resized);
    },
  };
}

/**
 * "Copy link", and "Embed", which opens the Embed panel (./embed-panel): the iframe snippet for
 * the current view, with its options and a live preview.
 */
function embedTools(entry: LessonEntry, href: () => string): HTMLElement[] {
  const status = el('p', {
    className: 'tools-status',
    attrs: { role: 'status', 'aria-live': 'polite' },
  });
  const copy = async (textToCopy: string, done: string, fallback: string): Promise<void> => {
    try {
      await navigator.clipboard.writeText(textToCopy);
      status.textContent = done;
    } catch {
      status.textContent = fallback;
    }
  };
  const linkButton = el('button', {
    className: 'control-button',
    text: 'Copy link',
    attrs: { type: 'button' },
  });
  linkButton.addEventListener('click', () => {
    void copy(href(), 'Copied a link to this view.', `Copy this link: ${href()}`);
  });

  const panelId = `embed-panel-${entry.id}`;
  const embedButton = el('button', {
    className: 'control-button',
    text: 'Embed',
    attrs: { type: 'button', 'aria-expanded': 'false', 'aria-controls': panelId },
  });
  // The panel's own code loads on the first press: reading and using a lesson never needs it.
  const slot = el('div', { className: 'embed-slot' });
  let loading: Promise<EmbedPanel> | null = null;
  embedButton.addEventListener('click', () => {
    const open = embedButton.getAttribute('aria-expanded') !== 'true';
    embedButton.setAttribute('aria-expanded', String(open));
    loading ??= import('./embed-panel').then(({ createEmbedPanel }) => {
      const embed = createEmbedPanel(entry, panelId, href, copy);
      slot.append(embed.panel);
      return embed;
    });
    loading.then(
      (embed) => {
        // The latest press wins, however long the panel took to load.
        if (embedButton.getAttribute('aria-expanded') === 'true') embed.open();
        else embed.close();
      },
      () => {
        loading = null;
        embedButton.setAttribute('aria-expanded', 'false');
        status.textContent =
          'The Embed panel did not load. Check your connection and press Embed again.';
      },
    );
  });
  return [el('div', { className: 'tools-row' }, linkButton, embedButton), slot, status];
}
