/**
 * Several coloured parts as one geometry, so that a model is one draw call. Every draw costs
 * three.js a program and uniform update on the main thread and a SwiftShader set-up on software
 * WebGL; a model of five boxes and cones in two colours needs only one.
 */
import * as THREE from 'three';
import { mergeGeometries } from 'three/addons/utils/BufferGeometryUtils.js';

export interface ColoredPart {
  readonly geometry: THREE.BufferGeometry;
  readonly color: THREE.ColorRepresentation;
}

/**
 * One indexed geometry holding every part, with a per-vertex `color` attribute (draw it with a
 * material that has `vertexColors: true` and a white `color`). The parts' geometries are disposed.
 */
export function mergeColored(parts: readonly ColoredPart[]): THREE.BufferGeometry {
  const color = new THREE.Color();
  const prepared = parts.map(({ geometry, color: c }) => {
    // mergeGeometries needs the same attributes everywhere: keep position and normal only.
    const g = (geometry.index ? geometry : geometry.toNonIndexed()).clone();
    for (const name of Object.keys(g.attributes))
      if (name !== 'position' && name !== 'normal') g.deleteAttribute(name);
    if (!g.index) {
      const count = g.getAttribute('position').count;
      g.setIndex(Array.from({ length: count }, (_, i) => i));
    }
    color.set(c);
    const count = g.getAttribute('position').count;
    const colors = new Float32Array(3 * count);
    for (let i = 0; i < count; i++) color.toArray(colors, 3 * i);
    g.setAttribute('color', new THREE.BufferAttribute(colors, 3));
    geometry.dispose();
    return g;
  });
  const merged = mergeGeometries(prepared, false);
  for (const g of prepared) g.dispose();
  if (!merged) throw new Error('mergeColored: the parts have incompatible attributes.');
  return merged;
}
