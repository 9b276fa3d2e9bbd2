/**
 * A thick polyline with a fixed capacity (three.js Line2), for trails that are redrawn often: the
 * buffer is allocated once, `set()` writes into it and changes the instance count, so updating a
 * trail never allocates geometry or re-creates GPU buffers. Also a set of marker spheres
 * (one InstancedMesh) with the same preallocation.
 */
import * as THREE from 'three';
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

export interface TrailOptions {
  readonly color: THREE.ColorRepresentation;
  /** Most points the trail will ever hold. */
  readonly capacity: number;
  /** Width in CSS pixels (default 3). */
  readonly width?: number;
  readonly dashed?: boolean;
  readonly opacity?: number;
}

export interface Trail {
  readonly object: Line2;
  /**
   * Shows the first `count` points of `xyz` (interleaved x, y, z), at most `capacity`. Fewer than
   * two points hides the line.
   */
  set(xyz: ArrayLike<number>, count?: number): void;
  setVisible(visible: boolean): void;
  dispose(): void;
}

export function createTrail(options: TrailOptions): Trail {
  const capacity = Math.max(2, options.capacity);
  const geometry = new LineGeometry();
  // LineGeometry turns a polyline into (start, end) segment pairs, 6 floats per segment, in a
  // buffer of its own: write into that buffer from now on.
  geometry.setPositions(new Float32Array(3 * capacity));
  const buffer = (geometry.getAttribute('instanceStart') as THREE.InterleavedBufferAttribute).data;
  const segments = buffer.array as Float32Array;
  buffer.setUsage(THREE.DynamicDrawUsage);
  const material = new LineMaterial({
    color: new THREE.Color(options.color).getHex(),
    linewidth: options.width ?? 3,
    dashed: options.dashed ?? false,
    dashSize: 0.08,
    gapSize: 0.06,
    transparent: (options.opacity ?? 1) < 1,
    opacity: options.opacity ?? 1,
    worldUnits: false,
  });
  // Trails do not hide one another (coincident paths, such as slerp and nlerp on one great circle,
  // show in draw order), but solid objects still hide them.
  material.depthWrite = false;
  const object = new Line2(geometry, material);
  object.frustumCulled = false;
  // (Line2's own onBeforeRender keeps material.resolution at the viewport size.)

  const set = (xyz: ArrayLike<number>, count = Math.floor(xyz.length / 3)): void => {
    const n = Math.min(count, capacity);
    if (n < 2) {
      object.visible = false;
      geometry.instanceCount = 0;
      return;
    }
    for (let i = 0; i < n - 1; i++) {
      const a = 3 * i;
      const o = 6 * i;
      segments[o] = xyz[a]!;
      segments[o + 1] = xyz[a + 1]!;
      segments[o + 2] = xyz[a + 2]!;
      segments[o + 3] = xyz[a + 3]!;
      segments[o + 4] = xyz[a + 4]!;
      segments[o + 5] = xyz[a + 5]!;
    }
    buffer.clearUpdateRanges();
    buffer.addUpdateRange(0, (n - 1) * 6);
    buffer.needsUpdate = true;
    geometry.instanceCount = n - 1;
    if (options.dashed) object.computeLineDistances();
  };

  return {
    object,
    set,
    setVisible(visible) {
      object.visible = visible;
    },
    dispose() {
      geometry.dispose();
      material.dispose();
    },
  };
}

export interface MarkersOptions {
  readonly color: THREE.ColorRepresentation;
  readonly capacity: number;
  /** Sphere radius, world units (default 0.035). */
  readonly radius?: number;
  readonly opacity?: number;
}

export interface Markers {
  readonly object: THREE.InstancedMesh;
  /** Places the first `count` markers at `xyz` (interleaved). */
  set(xyz: ArrayLike<number>, count?: number): void;
  dispose(): void;
}

export function createMarkers(options: MarkersOptions): Markers {
  const geometry = new THREE.SphereGeometry(options.radius ?? 0.035, 16, 12);
  const opacity = options.opacity ?? 1;
  const material = new THREE.MeshStandardMaterial({
    color: options.color,
    roughness: 0.5,
    transparent: opacity < 1,
    opacity,
    depthWrite: opacity >= 1,
  });
  const object = new THREE.InstancedMesh(geometry, material, options.capacity);
  object.instanceMatrix.setUsage(THREE.DynamicDrawUsage);
  object.frustumCulled = false;
  object.count = 0;
  const m = new THREE.Matrix4();
  return {
    object,
    set(xyz, count = Math.floor(xyz.length / 3)) {
      const n = Math.min(count, options.capacity);
      for (let i = 0; i < n; i++) {
        m.makeTranslation(xyz[3 * i]!, xyz[3 * i + 1]!, xyz[3 * i + 2]!);
        object.setMatrixAt(i, m);
      }
      object.count = n;
      object.instanceMatrix.needsUpdate = true;
    },
    dispose() {
      geometry.dispose();
      material.dispose();
      object.dispose();
    },
  };
}
