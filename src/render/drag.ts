/**
 * Handles for dragging the tip of an arrow with a pointer or a finger. Each handle is a small ring
 * drawn at the tip by the stage's label layer (a DOM element, so it is hit-tested by the browser
 * and never reaches OrbitControls: a drag on a handle moves the tip, a drag elsewhere turns the
 * view). The tip moves in the plane through its starting point that faces the camera; turning the
 * view changes that plane. Keyboard users have the lesson's sliders and fields instead, so the
 * handles are hidden from assistive technology.
 */
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Stage } from './stage';

export type DragPhase = 'start' | 'move' | 'end';

export interface DragHandle {
  /** Puts the handle at a world point (the arrow's tip), or hides it for null. */
  place(at: THREE.Vector3 | null): void;
  dispose(): void;
}

export interface DragHandleOptions {
  /** Its name, for the handle's title and its CSS class (`drag-handle-q`). */
  readonly name: string;
  readonly color: string;
  /** The tip's new world point as the pointer moves; 'end' when it is let go. */
  readonly onDrag: (point: THREE.Vector3, phase: DragPhase) => void;
}

export function createDragHandle(
  stage: Stage,
  parent: THREE.Object3D,
  options: DragHandleOptions,
): DragHandle {
  const element = document.createElement('span');
  element.className = `drag-handle drag-handle-${options.name}`;
  element.style.setProperty('--handle-color', options.color);
  element.title = `Drag the tip of ${options.name}`;
  element.setAttribute('aria-hidden', 'true');
  const object = new CSS2DObject(element);
  parent.add(object);

  const plane = new THREE.Plane();
  const normal = new THREE.Vector3();
  const ray = new THREE.Raycaster();
  const ndc = new THREE.Vector2();
  const hit = new THREE.Vector3();
  let pointer: number | null = null;

  /** Where the pointer's ray meets the drag plane, or null if it runs parallel to it. */
  const pointAt = (event: PointerEvent): THREE.Vector3 | null => {
    const rect = stage.element.getBoundingClientRect();
    if (rect.width === 0 || rect.height === 0) return null;
    ndc.set(
      ((event.clientX - rect.left) / rect.width) * 2 - 1,
      -((event.clientY - rect.top) / rect.height) * 2 + 1,
    );
    ray.setFromCamera(ndc, stage.camera);
    return ray.ray.intersectPlane(plane, hit);
  };

  const onDown = (event: PointerEvent): void => {
    if (event.button !== 0 || pointer !== null) return;
    event.preventDefault();
    event.stopPropagation();
    pointer = event.pointerId;
    element.setPointerCapture(event.pointerId);
    element.classList.add('is-dragging');
    stage.camera.getWorldDirection(normal);
    plane.setFromNormalAndCoplanarPoint(normal, object.getWorldPosition(hit));
    const at = pointAt(event);
    if (at) options.onDrag(at, 'start');
  };
  const onMove = (event: PointerEvent): void => {
    if (event.pointerId !== pointer) return;
    event.preventDefault();
    const at = pointAt(event);
    if (at) options.onDrag(at, 'move');
  };
  const onUp = (event: PointerEvent): void => {
    if (event.pointerId !== pointer) return;
    pointer = null;
    element.classList.remove('is-dragging');
    if (element.hasPointerCapture(event.pointerId)) element.releasePointerCapture(event.pointerId);
    options.onDrag(object.getWorldPosition(hit), 'end');
  };
  element.addEventListener('pointerdown', onDown);
  element.addEventListener('pointermove', onMove);
  element.addEventListener('pointerup', onUp);
  element.addEventListener('pointercancel', onUp);

  return {
    place(at) {
      object.visible = at !== null;
      if (at) object.position.copy(at);
    },
    dispose() {
      element.removeEventListener('pointerdown', onDown);
      element.removeEventListener('pointermove', onMove);
      element.removeEventListener('pointerup', onUp);
      element.removeEventListener('pointercancel', onUp);
      object.removeFromParent();
      element.remove();
    },
  };
}
