/**
 * Right-handed axes labelled i, j, k in the AxesHelper colours (UI.md), with the labels as text so
 * that readers who cannot tell red from green still know which axis is which.
 */
import * as THREE from 'three';
import { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { createArrow } from './arrow';

export const AXIS_COLORS = { i: '#d62728', j: '#2ca02c', k: '#1f77b4' } as const;

/** A text label anchored at a point of the scene (drawn by the stage's CSS2DRenderer). */
export function createLabel(
  text: string,
  position: readonly [number, number, number],
  options: { color?: string; className?: string } = {},
): CSS2DObject {
  const el = document.createElement('span');
  el.className = `scene-label ${options.className ?? ''}`.trim();
  el.textContent = text;
  if (options.color) el.style.color = options.color;
  const label = new CSS2DObject(el);
  label.position.set(...position);
  return label;
}

export interface AxesOptions {
  /** Length of each positive half-axis, world units (default 1.5). */
  readonly length?: number;
}

/** Length of each positive half-axis unless a stage says otherwise, world units. */
const DEFAULT_AXIS_LENGTH = 1.5;
/** How far past its arrow's tip an axis's label sits, world units. */
const AXIS_LABEL_PUSH = 0.16;

/** Where the stage's i, j and k labels sit (the default axes of `createAxes`). */
export const AXIS_LABEL_POSITIONS: readonly THREE.Vector3[] = [
  new THREE.Vector3(DEFAULT_AXIS_LENGTH + AXIS_LABEL_PUSH, 0, 0),
  new THREE.Vector3(0, DEFAULT_AXIS_LENGTH + AXIS_LABEL_PUSH, 0),
  new THREE.Vector3(0, 0, DEFAULT_AXIS_LENGTH + AXIS_LABEL_PUSH),
];

/** The i, j, k axes: arrows along the positive halves, faint lines along the negative halves, labels. */
export function createAxes(options: AxesOptions = {}): THREE.Group {
  const length = options.length ?? DEFAULT_AXIS_LENGTH;
  const group = new THREE.Group();
  group.name = 'axes';
  const dirs = {
    i: new THREE.Vector3(1, 0, 0),
    j: new THREE.Vector3(0, 1, 0),
    k: new THREE.Vector3(0, 0, 1),
  };
  for (const name of ['i', 'j', 'k'] as const) {
    const color = AXIS_COLORS[name];
    const d = dirs[name];
    const arrow = createArrow({ color, radius: 0.012, headLength: 0.11, headRadius: 0.04 });
    arrow.set(d.clone().multiplyScalar(length));
    group.add(arrow.object);
    const negative = new THREE.BufferGeometry().setFromPoints([
      new THREE.Vector3(0, 0, 0),
      d.clone().multiplyScalar(-length * 0.8),
    ]);
    const line = new THREE.Line(
      negative,
      new THREE.LineBasicMaterial({ color, transparent: true, opacity: 0.35 }),
    );
    group.add(line);
    const tip = d.clone().multiplyScalar(length + AXIS_LABEL_PUSH);
    group.add(
      createLabel(name, [tip.x, tip.y, tip.z], { color, className: `axis-label axis-${name}` }),
    );
  }
  return group;
}
