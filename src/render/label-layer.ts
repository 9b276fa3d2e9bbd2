/**
 * The stage's CSS labels: three.js's CSS2DRenderer, drawn again only when a label could have
 * moved. Most steps of a slider turn a model and leave every label where it was, and a full
 * `CSS2DRenderer.render` rewrites each label's transform and z-index, a string per label and
 * garbage on every frame.
 */
import type * as THREE from 'three';
import { CSS2DRenderer, type CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';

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

export function createLabelLayer(): LabelLayer {
  const renderer = new CSS2DRenderer();
  let width = 0;
  let height = 0;
  // What the labels were last placed for, and the list a check fills, both reused.
  const placed: number[] = [];
  let placedLength = -1;
  const checked: number[] = [];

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
      // Taken again after the render, which brought the world matrices up to date.
      placedLength = capture(scene, camera, placed);
    },
  };
}
