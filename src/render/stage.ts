/**
 * CONTRACT (implementation owned by the foundation work): one WebGL renderer, camera and
 * OrbitControls per mounted lesson, rendered on demand.
 */
import type * as THREE from 'three';

export interface StageOptions {
  /** Camera start position, world units (the lesson's point must be visible from here). */
  readonly cameraPosition?: readonly [number, number, number];
  readonly target?: readonly [number, number, number];
  /** Draw right-handed axes labelled i, j, k (default true). */
  readonly axes?: boolean;
}

export interface Stage {
  /** False when WebGL is unavailable: the scene graph still exists, nothing is drawn. */
  readonly webgl: boolean;
  readonly scene: THREE.Scene;
  readonly camera: THREE.PerspectiveCamera;
  /** Ask for one frame (coalesced to the next animation frame). Call after changing the scene. */
  requestRender(): void;
  /** Calls `frame(dtSeconds)` each animation frame until it returns false or the returned stop() is called. */
  animate(frame: (dtSeconds: number) => boolean): () => void;
  /** Registers a geometry, material, texture or any disposable to free with the stage. */
  track<T extends { dispose(): void }>(resource: T): T;
  /** Changes the camera's home view (used by "reset view") and moves the camera there. */
  setView(position: readonly [number, number, number], target?: readonly [number, number, number]): void;
  resetView(): void;
  /** Frees the renderer, controls, every tracked resource and every geometry/material in the scene. */
  dispose(): void;
}

export function createStage(_host: HTMLElement, _options: StageOptions = {}): Stage {
  throw new Error('createStage is not implemented yet (foundation issue).');
}
