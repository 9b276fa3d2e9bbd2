/**
 * Keeps an element just scrolled to (a linked panel or section) where it landed while the prose
 * above it is first laid out. That prose is skipped until near the view (content-visibility: auto,
 * app/styles.css), so the scroll was computed with its estimated heights; as it renders at its
 * real ones the element moves, and its head could end above the top of the screen. Stops at the
 * reader's first wheel, key, touch or press, once the element has stayed put for half a second,
 * or after four seconds.
 */
export function holdInView(element: HTMLElement): void {
  const landed = element.getBoundingClientRect().top;
  const start = performance.now();
  let still = 0;
  let stopped = false;
  const events = ['wheel', 'touchstart', 'keydown', 'pointerdown'] as const;
  const stop = (): void => {
    stopped = true;
    for (const type of events) window.removeEventListener(type, stop, true);
  };
  for (const type of events) window.addEventListener(type, stop, { capture: true, passive: true });
  const check = (): void => {
    if (stopped || !element.isConnected) return stop();
    // (The page's own scroll position is no sign of the reader: the browser's scroll anchoring
    // moves it too as the prose above settles. Their wheel, key, touch or press is.)
    const drift = element.getBoundingClientRect().top - landed;
    if (Math.abs(drift) > 0.5) {
      window.scrollBy(0, drift);
      still = 0;
    } else still += 1;
    // Prose can settle late on a busy machine: hold for 4 s, or for half a second without a move.
    if (still > 30 || performance.now() - start > 4000) return stop();
    requestAnimationFrame(check);
  };
  requestAnimationFrame(check);
}
