/**
 * The §4.1 scene: a 3-axis gimbal built as nested groups, so each ring carries the next (Figure 4).
 * The outer ring (α, red) pivots on the fixed stand about x; the middle ring (β, green) pivots in
 * the outer ring about its y′; the inner ring (γ, blue) pivots in the middle ring about its z″ and
 * carries the airplane. The model's world orientation is therefore R_x(α) R_y(β) R_z(γ), scipy "XYZ".
 * At β = ±90° the inner axle lies along the outer one, and a purple arrow marks the lost axis.
 */
import * as THREE from 'three';
import { fromAxisAngle, type Quat, type Vec3 } from '../../math';
import { createArrow } from '../../render/arrow';
import { toThreeQuaternion } from '../../render/adapter';
import { AXIS_COLORS, createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { createAirplane } from '../../render/airplane';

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
  /** Ring angles, radians. */
  readonly alpha: number;
  readonly beta: number;
  readonly gamma: number;
  /** The lost axis (world, unit) when the gimbal is near lock, or null. */
  readonly lostAxis: Vec3 | null;
  /** How near lock: near and locked light up the outer and middle rings, the two that become coplanar. */
  readonly lock?: 'free' | 'near' | 'locked';
}

export interface GimbalScene {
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

const X: Vec3 = { x: 1, y: 0, z: 0 };
const Y: Vec3 = { x: 0, y: 1, z: 0 };
const Z: Vec3 = { x: 0, y: 0, z: 1 };

export function createGimbalScene(stage: Stage): GimbalScene {
  const track: Track = (r) => stage.track(r);
  const root = new THREE.Group();
  root.name = 'gimbal';
  stage.scene.add(root);

  const material = (color: string) =>
    track(new THREE.MeshStandardMaterial({ color, roughness: 0.4, metalness: 0.15 }));
  const ringMaterials = {
    outer: material(RING_COLORS.outer),
    middle: material(RING_COLORS.middle),
    inner: material(RING_COLORS.inner),
  };
  const steel = material('#8a919c');

  /** An axle: a short rod from radius r0 to r1 along `axis`, on both sides. */
  const axle = (
    parent: THREE.Object3D,
    axis: 'x' | 'y' | 'z',
    r0: number,
    r1: number,
    mat: THREE.Material,
    radius = 0.035,
  ) => {
    const geometry = track(new THREE.CylinderGeometry(radius, radius, r1 - r0, 16));
    for (const side of [1, -1]) {
      const rod = new THREE.Mesh(geometry, mat);
      const mid = (side * (r0 + r1)) / 2;
      if (axis === 'x') {
        rod.rotation.z = Math.PI / 2;
        rod.position.x = mid;
      } else if (axis === 'z') {
        rod.rotation.x = Math.PI / 2;
        rod.position.z = mid;
      } else {
        rod.position.y = mid;
      }
      parent.add(rod);
    }
  };

  // The fixed stand: two posts holding the outer ring's x-axle.
  const stand = new THREE.Group();
  stand.name = 'stand';
  const postGeometry = track(new THREE.BoxGeometry(0.1, 0.1, 1.0));
  for (const side of [1, -1]) {
    const post = new THREE.Mesh(postGeometry, steel);
    post.position.set(side * 1.82, 0, -0.5);
    stand.add(post);
  }
  const baseGeometry = track(new THREE.BoxGeometry(3.74, 0.3, 0.05));
  const base = new THREE.Mesh(baseGeometry, steel);
  base.position.set(0, 0, -1.0);
  stand.add(base);
  axle(stand, 'x', RADII.outer, 1.86, steel);
  root.add(stand);

  // Outer ring: turns about x; its plane holds x (the stand's pivots) and y′ (the middle ring's).
  const outer = new THREE.Group();
  outer.name = 'outer ring (alpha, x)';
  const outerRing = new THREE.Mesh(
    track(new THREE.TorusGeometry(RADII.outer, TUBE, 16, 160)),
    ringMaterials.outer,
  );
  outer.add(outerRing);
  axle(outer, 'y', RADII.middle, RADII.outer, ringMaterials.outer);
  outer.add(
    createLabel('α', [0, -RADII.outer, 0], { color: RING_COLORS.outer, className: 'ring-label' }),
  );
  root.add(outer);

  // Middle ring: turns about y′; its plane holds y′ and z″ (the inner ring's pivots).
  const middle = new THREE.Group();
  middle.name = 'middle ring (beta, y)';
  const middleRing = new THREE.Mesh(
    track(new THREE.TorusGeometry(RADII.middle, TUBE, 16, 160)),
    ringMaterials.middle,
  );
  middleRing.rotation.y = Math.PI / 2;
  middle.add(middleRing);
  axle(middle, 'z', RADII.inner, RADII.middle, ringMaterials.middle);
  const s = Math.SQRT1_2;
  middle.add(
    createLabel('β', [0, RADII.middle * s, RADII.middle * s], {
      color: RING_COLORS.middle,
      className: 'ring-label',
    }),
  );
  outer.add(middle);

  // Inner ring: turns about z″; its plane holds z″ and x‴; it carries the airplane.
  const inner = new THREE.Group();
  inner.name = 'inner ring (gamma, z)';
  const innerRing = new THREE.Mesh(
    track(new THREE.TorusGeometry(RADII.inner, TUBE, 16, 160)),
    ringMaterials.inner,
  );
  innerRing.rotation.x = Math.PI / 2;
  inner.add(innerRing);
  inner.add(
    createLabel('γ', [RADII.inner * s, 0, RADII.inner * s], {
      color: RING_COLORS.inner,
      className: 'ring-label',
    }),
  );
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

  // The lost axis at (or near) lock: the direction no ring can turn about.
  const lost = createArrow({ color: LOST_AXIS_COLOR, radius: 0.03 });
  const lostBack = createArrow({ color: LOST_AXIS_COLOR, radius: 0.03, opacity: 0.35 });
  const lostLabel = createLabel('lost axis', [0, 0, 0], {
    color: LOST_AXIS_COLOR,
    className: 'lost-label',
  });
  root.add(lost.object, lostBack.object, lostLabel);

  const q = new THREE.Quaternion();
  const setAbout = (group: THREE.Object3D, axis: Vec3, angle: number): void => {
    const turn: Quat = fromAxisAngle(axis, angle);
    group.quaternion.copy(toThreeQuaternion(turn, q));
  };

  return {
    outer,
    middle,
    inner,
    model,
    modelMatrix() {
      model.updateWorldMatrix(true, false);
      const e = model.matrixWorld.elements;
      // three.js stores 4×4 column-major: row r, column c is e[4c + r].
      return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
    },
    update(view) {
      // Near lock the middle ring folds into the outer ring's plane: those two glow. (It is then
      // the inner axle that lies along the outer one, so α and γ turn about one axis.)
      const glow = view.lock === 'locked' ? 0.55 : view.lock === 'near' ? 0.25 : 0;
      for (const m of [ringMaterials.outer, ringMaterials.middle]) {
        if (m.emissiveIntensity !== glow) {
          m.emissive.set(glow > 0 ? '#ffb000' : '#000000');
          m.emissiveIntensity = glow;
        }
      }
      setAbout(outer, X, view.alpha);
      setAbout(middle, Y, view.beta);
      setAbout(inner, Z, view.gamma);
      const n = view.lostAxis;
      const show = n !== null;
      lost.object.visible = show;
      lostBack.object.visible = show;
      lostLabel.visible = show;
      if (n) {
        lost.set({ x: n.x * 2.1, y: n.y * 2.1, z: n.z * 2.1 });
        lostBack.set({ x: -n.x * 2.1, y: -n.y * 2.1, z: -n.z * 2.1 });
        lostLabel.position.set(n.x * 1.85, n.y * 1.85, n.z * 1.85);
      }
    },
    dispose() {
      lost.dispose();
      lostBack.dispose();
      root.removeFromParent();
      // CSS2D labels leave their elements in the label layer until removed by hand.
      root.traverse((o) => {
        const el = (o as { element?: unknown }).element;
        if (el instanceof HTMLElement) el.remove();
      });
    },
  };
}
