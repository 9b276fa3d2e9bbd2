/**
 * The §4.1 scene: a 3-axis gimbal built as nested groups, so each ring carries the next (Figure 4).
 * The outer ring (red) pivots on the fixed stand about the sequence's first axis; the middle ring
 * (green) pivots in the outer ring about its turned second axis; the inner ring (blue) pivots in
 * the middle ring about its twice-turned third axis and carries the airplane. The model's world
 * orientation is therefore the intrinsic sequence's product: R_x(α) R_y(β) R_z(γ) for the paper's
 * XYZ, R_z(ψ) R_y(θ) R_x(φ) for the aircraft's ZYX. One gimbal of each order is built, and the one
 * in use is shown. At lock the inner axle lies along the outer one, and a purple arrow marks the
 * lost axis.
 */
import * as THREE from 'three';
import { fromAxisAngle, type Quat, type Vec3 } from '../../math';
import { createArrow } from '../../render/arrow';
import { toThreeQuaternion } from '../../render/adapter';
import { AXIS_COLORS, createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { createAirplane } from '../../render/airplane';
import { CONVENTIONS, ORDERS, type Convention, type GimbalOrder } from './state';

export const RING_COLORS = {
  outer: AXIS_COLORS.i,
  middle: AXIS_COLORS.j,
  inner: AXIS_COLORS.k,
} as const;
export const LOST_AXIS_COLOR = '#CC79A7';
const MODEL_COLOR = '#E69F00';

export const RADII = { outer: 1.55, middle: 1.3, inner: 1.05 } as const;
/** Ring tube radius: thick enough to read at phone size (UI.md). */
const TUBE = 0.045;

export interface GimbalSceneView {
  readonly order: GimbalOrder;
  /** Ring angles (outer, middle, inner), radians. */
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
  /** The lost axis (world, unit) when the gimbal is near lock, or null. */
  readonly lostAxis: Vec3 | null;
  /** How near lock: near and locked light up the outer and middle rings, the two that become coplanar. */
  readonly lock?: 'free' | 'near' | 'locked';
}

export interface GimbalScene {
  /** The rings and the model of the gimbal on show. */
  readonly outer: THREE.Group;
  readonly middle: THREE.Group;
  readonly inner: THREE.Group;
  readonly model: THREE.Group;
  update(view: GimbalSceneView): void;
  /** The airplane's world rotation as drawn, row-major 3×3 (for tests and the figure's data). */
  modelMatrix(): number[];
  dispose(): void;
}

type Track = <T extends { dispose(): void }>(r: T) => T;
type Axis = 'x' | 'y' | 'z';

const UNIT: Readonly<Record<Axis, Vec3>> = {
  x: { x: 1, y: 0, z: 0 },
  y: { x: 0, y: 1, z: 0 },
  z: { x: 0, y: 0, z: 1 },
};
const vec = (axis: Axis, length: number): [number, number, number] => [
  axis === 'x' ? length : 0,
  axis === 'y' ? length : 0,
  axis === 'z' ? length : 0,
];

interface Rig {
  readonly root: THREE.Group;
  readonly outer: THREE.Group;
  readonly middle: THREE.Group;
  readonly inner: THREE.Group;
  readonly model: THREE.Group;
  readonly convention: Convention;
}

export function createGimbalScene(stage: Stage): GimbalScene {
  const track: Track = (r) => stage.track(r);
  const material = (color: string) =>
    track(new THREE.MeshStandardMaterial({ color, roughness: 0.4, metalness: 0.15 }));
  // Shared by both gimbals: the glow near lock is set once, on the rings that are shown.
  const ringMaterials = {
    outer: material(RING_COLORS.outer),
    middle: material(RING_COLORS.middle),
    inner: material(RING_COLORS.inner),
  };
  const steel = material('#8a919c');
  const torus = {
    outer: track(new THREE.TorusGeometry(RADII.outer, TUBE, 16, 160)),
    middle: track(new THREE.TorusGeometry(RADII.middle, TUBE, 16, 160)),
    inner: track(new THREE.TorusGeometry(RADII.inner, TUBE, 16, 160)),
  };
  const rods = new Map<string, THREE.CylinderGeometry>();

  /** An axle: a short rod from radius r0 to r1 along `axis`, on both sides. */
  const axle = (
    parent: THREE.Object3D,
    axis: Axis,
    r0: number,
    r1: number,
    mat: THREE.Material,
  ) => {
    const key = `${r0}:${r1}`;
    let geometry = rods.get(key);
    if (!geometry) {
      geometry = track(new THREE.CylinderGeometry(0.035, 0.035, r1 - r0, 16));
      rods.set(key, geometry);
    }
    for (const side of [1, -1]) {
      const rod = new THREE.Mesh(geometry, mat);
      rod.position.set(...vec(axis, (side * (r0 + r1)) / 2));
      if (axis === 'x') rod.rotation.z = Math.PI / 2;
      else if (axis === 'z') rod.rotation.x = Math.PI / 2;
      parent.add(rod);
    }
  };
  /** A ring in the plane that holds axes `a` and `b` (a torus is made in the xy plane). */
  const ring = (geometry: THREE.TorusGeometry, mat: THREE.Material, a: Axis, b: Axis) => {
    const mesh = new THREE.Mesh(geometry, mat);
    const normal = (['x', 'y', 'z'] as const).find((n) => n !== a && n !== b);
    if (normal === 'x') mesh.rotation.y = Math.PI / 2;
    else if (normal === 'y') mesh.rotation.x = Math.PI / 2;
    return mesh;
  };
  const box = (size: [number, number, number], at: [number, number, number]) => {
    const mesh = new THREE.Mesh(track(new THREE.BoxGeometry(...size)), steel);
    mesh.position.set(...at);
    return mesh;
  };

  const s = Math.SQRT1_2;
  /** A ring's name on the ring, halfway between the two axes its plane holds. */
  const ringLabel = (text: string, which: 'middle' | 'inner', a: Axis, b: Axis) => {
    const [p, q] = [vec(a, RADII[which] * s), vec(b, RADII[which] * s)];
    return createLabel(text, [p[0] + q[0], p[1] + q[1], p[2] + q[2]], {
      color: RING_COLORS[which],
      className: 'ring-label',
    });
  };
  const rig = (convention: Convention): Rig => {
    const [a1, a2, a3] = convention.axes;
    const [n1, n2, n3] = convention.names;
    const root = new THREE.Group();
    root.name = `gimbal ${convention.order}`;

    // The fixed stand holds the outer ring's axle: two posts either side for a level axle (x); a
    // turntable under an upright one (z), whose upper pivot is left free so that the stand stays
    // inside the default view.
    const stand = new THREE.Group();
    stand.name = 'stand';
    if (a1 === 'z') {
      stand.add(box([1.3, 1.3, 0.05], [0, 0, -1.9]));
    } else {
      for (const side of [1, -1]) stand.add(box([0.1, 0.1, 1.0], [side * 1.82, 0, -0.5]));
      stand.add(box([3.74, 0.3, 0.05], [0, 0, -1.0]));
    }
    axle(stand, a1, RADII.outer, 1.86, steel);
    root.add(stand);

    // Outer ring: turns about a1; its plane holds a1 (the stand's pivots) and a2 (the middle's).
    const outer = new THREE.Group();
    outer.name = `outer ring (${convention.params[0]}, ${a1})`;
    outer.add(ring(torus.outer, ringMaterials.outer, a1, a2));
    axle(outer, a2, RADII.middle, RADII.outer, ringMaterials.outer);
    outer.add(
      createLabel(n1, vec(a2, -RADII.outer), {
        color: RING_COLORS.outer,
        className: 'ring-label',
      }),
    );
    root.add(outer);

    // Middle ring: turns about the turned a2; its plane holds a2 and a3 (the inner's pivots).
    const middle = new THREE.Group();
    middle.name = `middle ring (${convention.params[1]}, ${a2})`;
    middle.add(ring(torus.middle, ringMaterials.middle, a2, a3));
    axle(middle, a3, RADII.inner, RADII.middle, ringMaterials.middle);
    middle.add(ringLabel(n2, 'middle', a2, a3));
    outer.add(middle);

    // Inner ring: turns about the twice-turned a3; its plane holds a3 and a1; it carries the
    // airplane.
    const inner = new THREE.Group();
    inner.name = `inner ring (${convention.params[2]}, ${a3})`;
    inner.add(ring(torus.inner, ringMaterials.inner, a3, a1));
    inner.add(ringLabel(n3, 'inner', a1, a3));
    middle.add(inner);

    const model = new THREE.Group();
    model.name = 'model';
    const plane = createAirplane(track, MODEL_COLOR);
    plane.scale.setScalar(0.78);
    model.add(plane);
    // Figure 3's body axes on the airplane itself: roll about its nose (x), pitch about its wings
    // (y), yaw about its fin (z).
    for (const [text, at] of [
      ['roll', [0.78, 0, 0.1]],
      ['pitch', [0, 0.66, 0.08]],
      ['yaw', [-0.3, 0, 0.42]],
    ] as const)
      model.add(createLabel(text, [...at], { color: '#8a5a00', className: 'body-axis-label' }));
    inner.add(model);
    stage.scene.add(root);
    return { root, outer, middle, inner, model, convention };
  };
  const rigs = Object.fromEntries(
    ORDERS.map((order) => [order, rig(CONVENTIONS[order])]),
  ) as Record<GimbalOrder, Rig>;
  let shown: Rig = rigs.XYZ;
  for (const r of Object.values(rigs)) r.root.visible = r === shown;

  // The lost axis at (or near) lock: the direction no ring can turn about.
  const lost = createArrow({ color: LOST_AXIS_COLOR, radius: 0.03 });
  const lostBack = createArrow({ color: LOST_AXIS_COLOR, radius: 0.03, opacity: 0.35 });
  const lostLabel = createLabel('lost axis', [0, 0, 0], {
    color: LOST_AXIS_COLOR,
    className: 'lost-label',
  });
  const marks = new THREE.Group();
  marks.name = 'lost axis';
  marks.add(lost.object, lostBack.object, lostLabel);
  stage.scene.add(marks);

  const q = new THREE.Quaternion();
  const setAbout = (group: THREE.Object3D, axis: Axis, angle: number): void => {
    const turn: Quat = fromAxisAngle(UNIT[axis], angle);
    group.quaternion.copy(toThreeQuaternion(turn, q));
  };

  return {
    get outer() {
      return shown.outer;
    },
    get middle() {
      return shown.middle;
    },
    get inner() {
      return shown.inner;
    },
    get model() {
      return shown.model;
    },
    modelMatrix() {
      shown.model.updateWorldMatrix(true, false);
      const e = shown.model.matrixWorld.elements;
      // three.js stores 4×4 column-major: row r, column c is e[4c + r].
      return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
    },
    update(view) {
      const next = rigs[view.order];
      if (next !== shown) {
        shown.root.visible = false;
        next.root.visible = true;
        shown = next;
      }
      // Near lock the middle ring folds into the outer ring's plane: those two glow. (It is then
      // the inner axle that lies along the outer one, so the outer and inner angles turn about
      // one axis.)
      const glow = view.lock === 'locked' ? 0.55 : view.lock === 'near' ? 0.25 : 0;
      for (const m of [ringMaterials.outer, ringMaterials.middle]) {
        if (m.emissiveIntensity !== glow) {
          m.emissive.set(glow > 0 ? '#ffb000' : '#000000');
          m.emissiveIntensity = glow;
        }
      }
      const [a1, a2, a3] = shown.convention.axes;
      setAbout(shown.outer, a1, view.alpha);
      setAbout(shown.middle, a2, view.beta);
      setAbout(shown.inner, a3, view.gamma);
      const n = view.lostAxis;
      const show = n !== null;
      lost.object.visible = show;
      lostBack.object.visible = show;
      lostLabel.visible = show;
      if (n) {
        lost.set({ x: n.x * 2.1, y: n.y * 2.1, z: n.z * 2.1 });
        lostBack.set({ x: -n.x * 2.1, y: -n.y * 2.1, z: -n.z * 2.1 });
        // Past the arrow's tip, outside the rings: inside them it covered a ring's own label.
        lostLabel.position.set(n.x * 2.3, n.y * 2.3, n.z * 2.3);
      }
    },
    dispose() {
      lost.dispose();
      lostBack.dispose();
      for (const root of [...Object.values(rigs).map((r) => r.root), marks]) {
        root.removeFromParent();
        // CSS2D labels leave their elements in the label layer until removed by hand.
        root.traverse((o) => {
          const el = (o as { element?: unknown }).element;
          if (el instanceof HTMLElement) el.remove();
        });
      }
    },
  };
}
