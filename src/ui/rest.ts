/**
 * Work that can wait for the controls to rest: what is off screen, what only screen readers read,
 * and layout that a drag would otherwise pay for on every step.
 */
import { setText } from './text';

/** How long the controls must rest before deferred work runs, in ms. */
export const SETTLE_MS = 400;

/**
 * Runs `work` once `deadline()` (a `performance.now()` time) has passed. A drag moves the deadline
 * on every step, and this does not restart a timer each time: the one timer looks at the deadline
 * when it fires, and waits out what is left. Never runs `work` synchronously.
 */
export function atDeadline(deadline: () => number, work: () => void): () => void {
  let timer: ReturnType<typeof setTimeout> | undefined;
  const check = (): void => {
    const left = deadline() - performance.now();
    if (left > 1) timer = setTimeout(check, left);
    else work();
  };
  timer = setTimeout(check, Math.max(0, deadline() - performance.now()));
  return () => clearTimeout(timer);
}

/**
 * Runs `work` once nothing has changed for {@link SETTLE_MS} (`last` gives the time of the latest
 * change) and the browser is idle. It has no deadline: work deferred this way (the MathML, what
 * is off screen) waits out a drag or a playback however long it lasts, because running it
 * midway costs the input it lands on a relayout (a 2 s deadline made every 17th step of a drag
 * on #/cross-product cost 30 ms). Pause and release are rests.
 */
export function whenRested(last: () => number, work: () => void): () => void {
  const deadline = () => last() + SETTLE_MS;
  let cancelTimer: (() => void) | null = null;
  let cancelIdle: (() => void) | null = null;
  const wait = (): void => {
    cancelTimer = atDeadline(deadline, () => {
      cancelTimer = null;
      cancelIdle = whenIdle(() => {
        cancelIdle = null;
        // The controls may have moved again while this waited for idle time.
        if (deadline() - performance.now() > 1) wait();
        else work();
      });
    });
  };
  wait();
  return () => {
    cancelTimer?.();
    cancelIdle?.();
  };
}

/** Runs `work` when the browser is idle (or soon, where requestIdleCallback is missing). */
export function whenIdle(work: () => void): () => void {
  if (typeof requestIdleCallback === 'function') {
    const handle = requestIdleCallback(work, { timeout: 300 });
    return () => cancelIdleCallback(handle);
  }
  const handle = setTimeout(work, 50);
  return () => clearTimeout(handle);
}

/**
 * Views that follow the controls: numbers in the prose, a chart's cursor. A view on screen (or
 * within 200 px of it) is updated at once. Off screen, its latest update waits until the controls
 * rest or it scrolls into view: a change anywhere in a long page costs that page a relayout and
 * repaint, and nobody reads a number they cannot see while they drag.
 */
export interface LiveViews {
  /** Sets the text of `node`. */
  set(node: HTMLElement, text: string): void;
  /**
   * Runs `update`, which changes only `node` and what is inside it, now if `node` is on screen,
   * and later if it is not. A later update of the same node replaces one still waiting.
   */
  run(node: HTMLElement, update: () => void): void;
  dispose(): void;
}

/** A text to write, or an update to run (a text needs no closure: `set` runs on every step). */
type Update = string | (() => void);

export function createLiveViews(): LiveViews {
  const pending = new Map<HTMLElement, Update>();
  const visible = new WeakMap<HTMLElement, boolean>();
  let lastChange = 0;
  let cancel: (() => void) | null = null;

  const apply = (node: HTMLElement, update: Update): void => {
    if (typeof update !== 'string') update();
    else setText(node, update);
  };
  const flush = (): void => {
    cancel?.();
    cancel = null;
    for (const [node, update] of pending) apply(node, update);
    pending.clear();
  };
  const observer =
    typeof IntersectionObserver === 'function'
      ? new IntersectionObserver(
          (entries) => {
            for (const entry of entries) {
              const node = entry.target as HTMLElement;
              visible.set(node, entry.isIntersecting);
              const update = pending.get(node);
              if (entry.isIntersecting && update !== undefined) {
                pending.delete(node);
                apply(node, update);
              }
            }
          },
          { rootMargin: '200px 0px' },
        )
      : null;

  const schedule = (node: HTMLElement, update: Update): void => {
    if (!observer) return apply(node, update);
    if (!visible.has(node)) {
      // Not seen by the observer yet: update now (its first answer comes after a frame).
      visible.set(node, true);
      observer.observe(node);
    }
    if (visible.get(node)) {
      pending.delete(node);
      return apply(node, update);
    }
    pending.set(node, update);
    lastChange = performance.now();
    cancel ??= whenRested(
      () => lastChange,
      () => {
        cancel = null;
        flush();
      },
    );
  };

  return {
    set: schedule,
    run: schedule,
    dispose() {
      cancel?.();
      cancel = null;
      pending.clear();
      observer?.disconnect();
    },
  };
}
