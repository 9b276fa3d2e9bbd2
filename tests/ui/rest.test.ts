/**
 * Views that follow the controls (createLiveViews): on screen they update at once; off screen the
 * latest update waits for the controls to rest or for the view to scroll into sight.
 */
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { atDeadline, createLiveViews, SETTLE_MS, whenRested } from '../../src/ui/rest';

/** A stand-in for IntersectionObserver that the test drives by hand. */
class FakeObserver {
  static last: FakeObserver | null = null;
  readonly observed = new Set<object>();
  constructor(readonly callback: (entries: { target: object; isIntersecting: boolean }[]) => void) {
    FakeObserver.last = this;
  }
  observe(node: object): void {
    this.observed.add(node);
  }
  disconnect(): void {
    this.observed.clear();
  }
  /** What the browser reports after a frame or a scroll. */
  report(node: object, isIntersecting: boolean): void {
    this.callback([{ target: node, isIntersecting }]);
  }
}

const node = () => ({ textContent: '' }) as unknown as HTMLElement;

/** Live views with one text node that showed `first` and has since scrolled off screen. */
function offScreen(first: string) {
  const views = createLiveViews();
  const text = node();
  views.set(text, first);
  FakeObserver.last!.report(text, false);
  return { views, text };
}

describe('atDeadline', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('waits out a deadline that moves on while it waits, and never runs at once', () => {
    let deadline = performance.now() - 10;
    let runs = 0;
    const cancel = atDeadline(
      () => deadline,
      () => (runs += 1),
    );
    expect(runs).toBe(0);
    deadline = performance.now() + 300;
    vi.advanceTimersByTime(200);
    deadline = performance.now() + 300;
    vi.advanceTimersByTime(299);
    expect(runs).toBe(0);
    vi.advanceTimersByTime(2);
    expect(runs).toBe(1);
    vi.advanceTimersByTime(1000);
    expect(runs).toBe(1);
    cancel();
  });

  it('runs nothing once cancelled', () => {
    let runs = 0;
    const at = performance.now() + 100;
    const cancel = atDeadline(
      () => at,
      () => (runs += 1),
    );
    vi.advanceTimersByTime(50);
    cancel();
    vi.advanceTimersByTime(1000);
    expect(runs).toBe(0);
  });
});

describe('whenRested', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('waits out a drag however long it lasts, and runs once, after the controls rest', () => {
    let last = performance.now();
    let runs = 0;
    whenRested(
      () => last,
      () => (runs += 1),
    );
    // A drag: one change every 120 ms for 6 s, three times the old 2 s deadline.
    for (let t = 0; t < 6000; t += 120) {
      vi.advanceTimersByTime(120);
      last = performance.now();
      expect(runs, `at ${t} ms into the drag`).toBe(0);
    }
    vi.advanceTimersByTime(SETTLE_MS - 10);
    expect(runs).toBe(0);
    // The rest, then the idle callback (a timer where requestIdleCallback is missing).
    vi.advanceTimersByTime(400);
    expect(runs).toBe(1);
    vi.advanceTimersByTime(5000);
    expect(runs).toBe(1);
  });
});

describe('createLiveViews', () => {
  beforeEach(() => {
    vi.useFakeTimers();
    vi.stubGlobal('IntersectionObserver', FakeObserver);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  it('writes a view at once before the observer has answered, and while it is on screen', () => {
    const views = createLiveViews();
    const a = node();
    views.set(a, 'one');
    expect(a.textContent).toBe('one');
    FakeObserver.last!.report(a, true);
    views.set(a, 'two');
    expect(a.textContent).toBe('two');
    views.dispose();
  });

  it('runs an update of an off-screen view only when the controls rest, and only the latest', () => {
    const views = createLiveViews();
    const chart = node();
    const runs: number[] = [];
    views.run(chart, () => runs.push(0));
    FakeObserver.last!.report(chart, false);
    for (let i = 1; i <= 5; i++) {
      views.run(chart, () => runs.push(i));
      vi.advanceTimersByTime(100);
    }
    // Moving every 100 ms: still waiting.
    expect(runs).toEqual([0]);
    vi.advanceTimersByTime(SETTLE_MS + 100);
    expect(runs).toEqual([0, 5]);
    views.dispose();
  });

  it('catches an off-screen view up as soon as it scrolls into view', () => {
    const { views, text } = offScreen('first');
    views.set(text, 'second');
    expect(text.textContent).toBe('first');
    FakeObserver.last!.report(text, true);
    expect(text.textContent).toBe('second');
    // Nothing is left to run at rest.
    views.set(text, 'third');
    expect(text.textContent).toBe('third');
    vi.advanceTimersByTime(SETTLE_MS * 3);
    expect(text.textContent).toBe('third');
    views.dispose();
  });

  it('drops what is waiting when disposed', () => {
    const { views, text } = offScreen('shown');
    views.set(text, 'never');
    views.dispose();
    vi.advanceTimersByTime(SETTLE_MS * 3);
    expect(text.textContent).toBe('shown');
  });

  it('writes at once where there is no IntersectionObserver', () => {
    vi.stubGlobal('IntersectionObserver', undefined);
    const views = createLiveViews();
    const text = node();
    const ran: string[] = [];
    views.set(text, 'now');
    views.run(text, () => ran.push('now'));
    expect(text.textContent).toBe('now');
    expect(ran).toEqual(['now']);
    views.dispose();
  });
});
