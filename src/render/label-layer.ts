/**
 * The stage's CSS labels: three.js's CSS2DRenderer, drawn again only when a label could have
 * moved. Most steps of a slider turn a model and leave every label where it was, and a full
 * `CSS2DRenderer.render` rewrites each label's transform and z-index, a string per label and
 * garbage on every frame. A label that would cross the figure's edge is moved back inside it.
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

/** A label's size in CSS px, measured once per text and class (a measure can force a layout). */
interface Measured {
  readonly text: string;
  readonly className: string;
  readonly width: number;
  readonly height: number;
}

/** The label's size, or null while it has none (not laid out yet): it is measured again then. */
function measure(element: HTMLElement, sizes: WeakMap<HTMLElement, Measured>): Measured | null {
  const text = element.textContent ?? '';
  const known = sizes.get(element);
  if (known && known.text === text && known.className === element.className) return known;
  const size = {
    text,
    className: element.className,
    width: element.offsetWidth,
    height: element.offsetHeight,
  };
  if (!(size.width > 0 && size.height > 0)) return null;
  sizes.set(element, size);
  return size;
}

/**
 * Moves each shown label whose box would cross the figure's edge back inside it. three.js places
 * a label at its anchor's projection, wherever that is: the label of a long vector, or of one
 * turned toward the edge, was cut off by the figure's frame, or hidden by it altogether.
 */
function keepInside(
  object: THREE.Object3D,
  viewProjection: THREE.Matrix4,
  width: number,
  height: number,
  sizes: WeakMap<HTMLElement, Measured>,
  at: THREE.Vector3,
): void {
  if (!object.visible) return;
  const label = object as Partial<CSS2DObject> & { isCSS2DObject?: boolean; rotation2D?: number };
  const element = label.element;
  if (label.isCSS2DObject && element && element.style.display !== 'none') {
    const size = measure(element, sizes);
    if (size) {
      at.setFromMatrixPosition(object.matrixWorld).applyMatrix4(viewProjection);
      const x = ((at.x + 1) * width) / 2;
      const y = ((1 - at.y) * height) / 2;
      const cx = label.center?.x ?? 0.5;
      const cy = label.center?.y ?? 0.5;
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
        element.style.transform = `translate(${-100 * cx}%, ${-100 * cy}%) translate(${inX}px, ${inY}px) rotate(${-(label.rotation2D ?? 0)}rad)`;
      }
    }
  }
  const children = object.children;
  for (let i = 0; i < children.length; i++)
    keepInside(children[i]!, viewProjection, width, height, sizes, at);
}

export function createLabelLayer(): LabelLayer {
  const renderer = new CSS2DRenderer();
  let width = 0;
  let height = 0;
  // What the labels were last placed for, and the list a check fills, both reused.
  const placed: number[] = [];
  let placedLength = -1;
  const checked: number[] = [];
  const sizes = new WeakMap<HTMLElement, Measured>();
  const viewProjection = new THREE.Matrix4();
  const at = new THREE.Vector3();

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
      viewProjection.multiplyMatrices(camera.projectionMatrix, camera.matrixWorldInverse);
      keepInside(scene, viewProjection, width, height, sizes, at);
      // Taken again after the render, which brought the world matrices up to date.
      placedLength = capture(scene, camera, placed);
    },
  };
}
