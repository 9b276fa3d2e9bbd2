/**
 * A bar for a number in [−1, 1] that grows right or left from a tick at its middle: the scalar
 * part of a quaternion beside the arrows of its vector part. Its fill moves by a transform, so a
 * value that changes on every step of a drag costs no layout.
 */
export interface SignedBar {
  readonly element: HTMLSpanElement;
  /** Shows `value`, clamped to [−1, 1]. */
  set(value: number): void;
}

export function createSignedBar(colour: string, className = ''): SignedBar {
  const element = document.createElement('span');
  element.className = `signed-bar ${className}`.trim();
  const fill = document.createElement('span');
  fill.className = 'signed-bar-fill';
  fill.style.background = colour;
  element.append(fill);
  let shown = '';
  return {
    element,
    set(value) {
      const scale = (Number.isFinite(value) ? Math.max(-1, Math.min(1, value)) : 0).toFixed(4);
      if (scale === shown) return;
      shown = scale;
      fill.style.transform = `scaleX(${scale})`;
    },
  };
}
