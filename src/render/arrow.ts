/**
 * Arrows with visible heads and rings thick enough to read at phone size, shared by the lessons.
 * Each owns its geometries and materials; `dispose()` frees them (the stage also frees everything
 * left in its scene).
 */
import * as THREE from 'three';
import type { Vec3Like } from './adapter';

const UP = new THREE.Vector3(0, 1, 0);
const Z = new THREE.Vector3(0, 0, 1);

export interface ArrowOptions {
  readonly color: THREE.ColorRepresentation;
  /** Shaft radius, world units (default 0.028). */
  readonly radius?: number;
  /** Head length, world units (default 7 × radius); shrinks for arrows shorter than twice this. */
  readonly headLength?: number;
  /** Head radius, world units (default 2.6 × radius). */
  readonly headRadius?: number;
  /** 1 = opaque; ghosts use 0.3 (UI.md). */
  readonly opacity?: number;
}

export interface Arrow {
  /** Add this to the scene (or to a group). */
  readonly object: THREE.Group;
  /** Points the arrow along `v` from `origin` (default the origin); its length is |v|. A zero vector hides it. */
  set(v: Vec3Like, origin?: Vec3Like): void;
  setColor(color: THREE.ColorRepresentation): void;
  setOpacity(opacity: number): void;
  dispose(): void;
}

function material(color: THREE.ColorRepresentation, opacity: number): THREE.MeshStandardMaterial {
  return new THREE.MeshStandardMaterial({
    color,
    roughness: 0.45,
    metalness: 0.05,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
}

export function createArrow(options: ArrowOptions): Arrow {
  const radius = options.radius ?? 0.028;
  const headLength = options.headLength ?? radius * 7;
  const headRadius = options.headRadius ?? radius * 2.6;
  const mat = material(options.color, options.opacity ?? 1);

  // Unit-length pieces standing on the origin along +y; scaled along y to the requested length.
  const shaftGeometry = new THREE.CylinderGeometry(radius, radius, 1, 16).translate(0, 0.5, 0);
  const headGeometry = new THREE.ConeGeometry(headRadius, 1, 24).translate(0, 0.5, 0);
  const shaft = new THREE.Mesh(shaftGeometry, mat);
  const head = new THREE.Mesh(headGeometry, mat);
  const object = new THREE.Group();
  object.add(shaft, head);

  const dir = new THREE.Vector3();
  const arrow: Arrow = {
    object,
    set(v, origin) {
      const length = Math.hypot(v.x, v.y, v.z);
      if (!(length > 1e-9)) {
        object.visible = false;
        return;
      }
      object.visible = true;
      if (origin) object.position.set(origin.x, origin.y, origin.z);
      dir.set(v.x / length, v.y / length, v.z / length);
      object.quaternion.setFromUnitVectors(UP, dir);
      // Short arrows keep a head in proportion rather than one longer than the arrow.
      const h = Math.min(headLength, length * 0.5);
      const s = h / headLength;
      const shaftLength = length - h;
      shaft.scale.set(
        s < 1 ? Math.max(s, 0.4) : 1,
        Math.max(shaftLength, 1e-6),
        s < 1 ? Math.max(s, 0.4) : 1,
      );
      head.position.y = shaftLength;
      head.scale.set(Math.max(s, 0.4), h, Math.max(s, 0.4));
    },
    setColor(color) {
      mat.color.set(color);
    },
    setOpacity(opacity) {
      mat.opacity = opacity;
      mat.transparent = opacity < 1;
      mat.depthWrite = opacity >= 1;
      mat.needsUpdate = true;
    },
    dispose() {
      object.removeFromParent();
      shaftGeometry.dispose();
      headGeometry.dispose();
      mat.dispose();
    },
  };
  arrow.set({ x: 0, y: 0, z: 1 });
  return arrow;
}

export interface RingOptions {
  readonly radius: number;
  readonly color: THREE.ColorRepresentation;
  /** Tube radius, world units (default 0.018: readable on a phone). */
  readonly tube?: number;
  readonly opacity?: number;
  /** The ring's axis (the normal of its plane); default k. */
  readonly normal?: Vec3Like;
}

export interface Ring {
  readonly object: THREE.Mesh;
  setNormal(n: Vec3Like): void;
  setColor(color: THREE.ColorRepresentation): void;
  dispose(): void;
}

/** A circle of the given radius around the origin, in the plane perpendicular to `normal`. */
export function createRing(options: RingOptions): Ring {
  const geometry = new THREE.TorusGeometry(options.radius, options.tube ?? 0.018, 12, 160);
  const mat = material(options.color, options.opacity ?? 1);
  const object = new THREE.Mesh(geometry, mat);
  const n = new THREE.Vector3();
  const ring: Ring = {
    object,
    setNormal(v) {
      const length = Math.hypot(v.x, v.y, v.z);
      if (!(length > 1e-9)) return;
      n.set(v.x / length, v.y / length, v.z / length);
      object.quaternion.setFromUnitVectors(Z, n);
    },
    setColor(color) {
      mat.color.set(color);
    },
    dispose() {
      object.removeFromParent();
      geometry.dispose();
      mat.dispose();
    },
  };
  if (options.normal) ring.setNormal(options.normal);
  return ring;
}
