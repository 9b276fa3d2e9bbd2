/**
 * The stage's CSS labels: three.js's CSS2DRenderer, drawn again only when a label could have
 * moved. Most steps of a slider turn a model and leave every label where it was, and a full
 * `CSS2DRenderer.render` rewrites each label's transform, a string per label and garbage on every
 * frame. A label that would cross the figure's edge is moved back inside it. The draw order is
 * this layer's own: a new z-index only where two labels overlap the wrong way round.
 */
import * as THREE from 'three';
import { CSS2DRenderer, type CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

/** How far a label keeps from the figure's edges, in CSS px. */
const EDGE = 4;

export interface LabelLayer {
  readonly domElement: HTMLElement;
  setSize(width: number, height: number): void;
  /** Places the labels for `camera`, unless nothing they depend on changed since the last time. */
  render(scene: THREE.Scene, camera: THREE.Camera): void;
  dispose(): void;
}

/** A label's border box in CSS px. */
export interface LabelSize {
  width: number;
  height: number;
}

/** Where labels' sizes come from: known once laid out, and reported when they change. */
export interface LabelSizes {
  /** The size of `element`, or undefined until it has been laid out. */
  get(element: HTMLElement): LabelSize | undefined;
  /** Starts following `element`'s size (calling again is free). */
  watch(element: HTMLElement): void;
  dispose(): void;
}

/**
 * Label sizes from a ResizeObserver: it reports after the browser's own layout, so nothing is
 * measured on the page's thread, not even for a label whose text changes with every slider step.
 */
function observedSizes(changed: (element: HTMLElement) => void): LabelSizes {
  const sizes = new WeakMap<Element, LabelSize>();
  const watched = new WeakSet<Element>();
  const observer =
    typeof ResizeObserver === 'function'
      ? new ResizeObserver((entries) => {
          for (const entry of entries) {
            const box = entry.borderBoxSize?.[0];
            const width = box ? box.inlineSize : (entry.target as HTMLElement).offsetWidth;
            const height = box ? box.blockSize : (entry.target as HTMLElement).offsetHeight;
            const known = sizes.get(entry.target);
            if (known && known.width === width && known.height === height) continue;
            if (known) {
              known.width = width;
              known.height = height;
            } else sizes.set(entry.target, { width, height });
            changed(entry.target as HTMLElement);
          }
        })
      : null;
  return {
    get: (element) => sizes.get(element),
    watch(element) {
      if (watched.has(element) || !observer) return;
      watched.add(element);
      observer.observe(element, { box: 'border-box' });
    },
    dispose: () => observer?.disconnect(),
  };
}

/**
 * Writes into `out` from `n` what a label's place on screen depends on: the id, world position,
 * anchor, 2D rotation, draw order and layers of each label in a visible subtree, and whether its
 * element is in the layer. A hidden subtree writes nothing, so hiding or showing a label changes
 * the list too. Returns the new length.
 */
function placement(object: THREE.Object3D, layer: HTMLElement, out: number[], n: number): number {
  if (!object.visible) return n;
  const label = object as Partial<CSS2DObject> & { isCSS2DObject?: boolean; rotation2D?: number };
  if (label.isCSS2DObject) {
    const e = object.matrixWorld.elements;
    out[n++] = object.id;
    out[n++] = e[12]!;
    out[n++] = e[13]!;
    out[n++] = e[14]!;
    out[n++] = label.center!.x;
    out[n++] = label.center!.y;
    out[n++] = label.rotation2D ?? 0;
    out[n++] = object.renderOrder;
    out[n++] = object.layers.mask;
    // three.js takes a label's element out of the page when the label leaves its parent, also
    // when it is moved to another one: only a render puts it back.
    out[n++] = label.element?.parentNode === layer ? 1 : 0;
  }
  const children = object.children;
  for (let i = 0; i < children.length; i++) n = placement(children[i]!, layer, out, n);
  return n;
}

/** Where a label's anchor fell on screen the last time it was placed, before any move inside. */
interface Anchor {
  x: number;
  y: number;
  cx: number;
  cy: number;
  moved: boolean;
  /** Where the label's anchor point is drawn: (x, y), or where it was moved inside. */
  px: number;
  py: number;
}

/** A label on screen when the labels were last placed, for the draw order (entries reused). */
interface Shown {
  object: THREE.Object3D;
  element: HTMLElement;
  anchor: Anchor;
  /** Squared distance from the camera. */
  depth: number;
}

/** The labels on screen, in a list whose entries are reused from frame to frame. */
interface ShownList {
  readonly items: Shown[];
  length: number;
}

/** Whether a label of `size` at `anchor` crosses the edge of a `width` × `height` figure. */
function crosses(anchor: Anchor, size: LabelSize, width: number, height: number): boolean {
  const left = anchor.x - anchor.cx * size.width;
  const top = anchor.y - anchor.cy * size.height;
  return (
    left < EDGE ||
    top < EDGE ||
    left + size.width > width - EDGE ||
    top + size.height > height - EDGE
  );
}

/**
 * Moves each shown label whose box would cross the figure's edge back inside it. three.js places
 * a label at its anchor's projection, wherever that is: the label of a long vector, or of one
 * turned toward the edge, was cut off by the figure's frame, or hidden by it altogether. (The box
 * is the unrotated one: no label here sets `rotation2D`.)
 */
function keepInside(
  object: THREE.Object3D,
  context: {
    readonly viewProjection: THREE.Matrix4;
    readonly width: number;
    readonly height: number;
    readonly sizes: LabelSizes;
    readonly anchors: WeakMap<HTMLElement, Anchor>;
    readonly at: THREE.Vector3;
    readonly shown: ShownList;
  },
): void {
  if (!object.visible) return;
  const label = object as Partial<CSS2DObject> & { isCSS2DObject?: boolean; rotation2D?: number };
  const element = label.element;
  if (label.isCSS2DObject && element && element.style.display !== 'none') {
    const { width, height, at } = context;
    context.sizes.watch(element);
    at.setFromMatrixPosition(object.matrixWorld).applyMatrix4(context.viewProjection);
    let anchor = context.anchors.get(element);
    if (!anchor) {
      anchor = { x: 0, y: 0, cx: 0.5, cy: 0.5, moved: false, px: 0, py: 0 };
      context.anchors.set(element, anchor);
    }
    anchor.x = ((at.x + 1) * width) / 2;
    anchor.y = ((1 - at.y) * height) / 2;
    anchor.cx = label.center?.x ?? 0.5;
    anchor.cy = label.center?.y ?? 0.5;
    anchor.moved = false;
    anchor.px = anchor.x;
    anchor.py = anchor.y;
    // Not laid out yet: its size, when it comes, places it again if it needs to move.
    const size = context.sizes.get(element);
    const shown = context.shown;
    const entry = shown.items[shown.length];
    if (entry) {
      entry.object = object;
      entry.element = element;
      entry.anchor = anchor;
    } else shown.items.push({ object, element, anchor, depth: 0 });
    shown.length += 1;
    if (size) {
      const { x, y, cx, cy } = anchor;
      // A label wider than the figure keeps its left edge in view.
      const inX = Math.max(
        EDGE + cx * size.width,
        Math.min(width - EDGE - (1 - cx) * size.width, x),
      );
      const inY = Math.max(
        EDGE + cy * size.height,
        Math.min(height - EDGE - (1 - cy) * size.height, y),
      );
      // A label inside keeps three.js's own transform: no write, and no style change to apply.
      if (inX !== x || inY !== y) {
        anchor.moved = true;
        anchor.px = inX;
        anchor.py = inY;
        element.style.transform = `translate(${-100 * cx}%, ${-100 * cy}%) translate(${inX}px, ${inY}px) rotate(${-(label.rotation2D ?? 0)}rad)`;
      }
    }
  }
  const children = object.children;
  for (let i = 0; i < children.length; i++) keepInside(children[i]!, context);
}

/** Whether two shown labels' boxes overlap (a label not laid out yet overlaps everything). */
function overlap(a: Shown, b: Shown, sizes: LabelSizes): boolean {
  const sa = sizes.get(a.element);
  const sb = sizes.get(b.element);
  if (!sa || !sb) return true;
  const ax = a.anchor.px - a.anchor.cx * sa.width;
  const ay = a.anchor.py - a.anchor.cy * sa.height;
  const bx = b.anchor.px - b.anchor.cx * sb.width;
  const by = b.anchor.py - b.anchor.cy * sb.height;
  return ax < bx + sb.width && bx < ax + sa.width && ay < by + sb.height && by < ay + sa.height;
}

/** three.js's draw order: the higher renderOrder on top, then the nearer label. */
const drawsOver = (a: Shown, b: Shown): boolean =>
  a.object.renderOrder !== b.object.renderOrder
    ? a.object.renderOrder > b.object.renderOrder
    : a.depth < b.depth;

/**
 * Gives the shown labels their z-index: the nearer label draws over the farther one where two
 * overlap, as three.js's own sort does. Unlike that sort, which rewrites the order whenever two
 * labels swap depth anywhere in the figure, the order changes only when two labels that overlap
 * are drawn the wrong way round: a new z-index repaints every label in the layer, and as a model
 * turns its labels pass each other in depth all the time, almost never where they overlap.
 */
function order(shown: ShownList, z: WeakMap<HTMLElement, number>, sizes: LabelSizes): void {
  const items = shown.items;
  let stale = false;
  for (let i = 0; !stale && i < shown.length; i++) {
    const a = items[i]!;
    const za = z.get(a.element);
    if (za === undefined) stale = true;
    for (let j = i + 1; !stale && j < shown.length; j++) {
      const b = items[j]!;
      const zb = z.get(b.element);
      if (zb === undefined) stale = true;
      // Two at one depth (slerp's q₀ and q₁ when equal) may stack either way. A tie in z-index
      // stacks by place in the page, which need not be depth: a label hidden during the last sort
      // keeps a number that another may now have.
      else if (
        overlap(a, b, sizes) &&
        ((drawsOver(a, b) && !(za! > zb)) || (drawsOver(b, a) && !(zb > za!)))
      )
        stale = true;
    }
  }
  if (!stale) return;
  const sorted = items
    .slice(0, shown.length)
    .sort((a, b) => (drawsOver(a, b) ? -1 : drawsOver(b, a) ? 1 : 0));
  for (let i = 0; i < sorted.length; i++) {
    const label = sorted[i]!;
    const value = sorted.length - i;
    z.set(label.element, value);
    label.element.style.zIndex = String(value);
  }
}

export function createLabelLayer(
  options: {
    /** Asks for the labels to be placed again: a label's size changed where it matters. */
    readonly onResize?: () => void;
    /** Where sizes come from, told what to call on a change (a ResizeObserver by default). */
    readonly sizes?: (changed: (element: HTMLElement) => void) => LabelSizes;
  } = {},
): LabelLayer {
  const renderer = new CSS2DRenderer();
  // The draw order is this layer's own (see order): three.js's sort repaints the layer on every
  // turn that changes which of two labels is nearer, wherever they are.
  renderer.sortObjects = false;
  const zIndex = new WeakMap<HTMLElement, number>();
  const cameraAt = new THREE.Vector3();
  const labelAt = new THREE.Vector3();
  let width = 0;
  let height = 0;
  // What the labels were last placed for, and the list a check fills, both reused.
  const placed: number[] = [];
  let placedLength = -1;
  const checked: number[] = [];
  const sizes = (options.sizes ?? observedSizes)((element) => resized(element));
  const anchors = new WeakMap<HTMLElement, Anchor>();
  // A label whose text grew (or shrank) moves only if it is at an edge, or now crosses one. It
  // may now overlap a neighbour too: the draw order is checked again for the new size.
  const resized = (element: HTMLElement): void => {
    const anchor = anchors.get(element);
    const size = sizes.get(element);
    if (!anchor || !size) return;
    order(context.shown, zIndex, sizes);
    if (!anchor.moved && !crosses(anchor, size, width, height)) return;
    placedLength = -1;
    options.onResize?.();
  };
  const context = {
    viewProjection: new THREE.Matrix4(),
    width: 0,
    height: 0,
    sizes,
    anchors,
    at: new THREE.Vector3(),
    shown: { items: [], length: 0 } as ShownList,
  };

  const capture = (scene: THREE.Scene, camera: THREE.Camera, out: number[]): number => {
    let n = 0;
    const view = camera.matrixWorld.elements;
    const projection = camera.projectionMatrix.elements;
    for (let i = 0; i < 16; i++) out[n++] = view[i]!;
    for (let i = 0; i < 16; i++) out[n++] = projection[i]!;
    out[n++] = width;
    out[n++] = height;
    out[n++] = camera.layers.mask;
    return placement(scene, renderer.domElement, out, n);
  };

  return {
    domElement: renderer.domElement,
    setSize(w, h) {
      width = w;
      height = h;
      renderer.setSize(w, h);
    },
    render(scene, camera) {
      // With the world matrices as the last frame left them: a label that moved since then is
      // placed when the frame that draws the move comes back (every change asks for one).
      const n = capture(scene, camera, checked);
      let same = n === placedLength;
      for (let i = 0; same && i < n; i++) same = checked[i] === placed[i];
      if (same) return;
      renderer.render(scene, camera);
      context.viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
      context.width = width;
      context.height = height;
      context.shown.length = 0;
      keepInside(scene, context);
      cameraAt.setFromMatrixPosition(camera.matrixWorld);
      const { items } = context.shown;
      for (let i = 0; i < context.shown.length; i++)
        items[i]!.depth = labelAt
          .setFromMatrixPosition(items[i]!.object.matrixWorld)
          .distanceToSquared(cameraAt);
      order(context.shown, zIndex, sizes);
      // Taken again after the render, which brought the world matrices up to date.
      placedLength = capture(scene, camera, placed);
    },
    dispose: () => sizes.dispose(),
  };
}
