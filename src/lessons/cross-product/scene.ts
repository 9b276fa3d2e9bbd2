/**
 * The cross-product lesson's scene: q (orange) and r (blue) from the origin, the parallelogram they
 * span, the angle φ between them, and q × r (bluish green) standing perpendicular to both, with a
 * length equal to the parallelogram's area. Everything is drawn to one scale that fits the longest
 * arrow on screen; the readout says what the scale is.
 */
import * as THREE from 'three';
import { cross, length } from '../../math';
import type { Vec3 } from '../../math';
import { createArrow } from '../../render/arrow';
import { AXIS_LABEL_POSITIONS, createLabel } from '../../render/axes';
import { createDragHandle, type DragPhase } from '../../render/drag';
import type { Stage } from '../../render/stage';
import { geometry, type CrossState } from './state';

const UP = new THREE.Vector3(0, 1, 0);

export const COLORS = { q: '#E69F00', r: '#0072B2', cross: '#009E73', plane: '#56B4E9' } as const;

/** World length that the longest of q, r and q × r is drawn at. */
const FIT = 1.45;

/** The factor that takes the lesson's numbers to world units (never 0, never NaN). */
export function sceneScale(s: CrossState): number {
  const longest = Math.max(length(s.q), length(s.r), length(cross(s.q, s.r)));
  return longest > 1e-9 ? FIT / Math.max(longest, 0.5) : 1;
}

export interface CrossScene {
  update(state: CrossState): void;
  dispose(): void;
}

/** A tip dragged in the figure: the vector's new numbers (the lesson rounds them to its sliders). */
export type TipDrag = (which: 'q' | 'r', value: Vec3, phase: DragPhase) => void;

interface Arc {
  readonly mesh: THREE.Mesh;
  set(from: Vec3, to: Vec3, radius: number): boolean;
  dispose(): void;
}

/**
 * A thin arc from direction `from` towards `to` (in their plane), radius in world units, with a
 * head at `to`: the right hand's fingers curling from q to r, its thumb along q × r.
 */
function createArc(color: THREE.ColorRepresentation): Arc {
  const material = new THREE.MeshStandardMaterial({ color, roughness: 0.5 });
  const mesh = new THREE.Mesh(new THREE.BufferGeometry(), material);
  const headGeometry = new THREE.ConeGeometry(0.06, 0.17, 16);
  const head = new THREE.Mesh(headGeometry, material);
  mesh.add(head);
  const tangent = new THREE.Vector3();
  const e1 = new THREE.Vector3();
  const e2 = new THREE.Vector3();
  const n = new THREE.Vector3();
  const basis = new THREE.Matrix4();
  let key = '';
  return {
    mesh,
    set(from, to, radius) {
      e1.set(from.x, from.y, from.z);
      e2.set(to.x, to.y, to.z);
      if (e1.lengthSq() === 0 || e2.lengthSq() === 0) return false;
      e1.normalize();
      const angle = e1.angleTo(e2);
      n.crossVectors(e1, e2);
      if (n.lengthSq() < 1e-18 || angle < 1e-6) return false;
      n.normalize();
      e2.crossVectors(n, e1);
      basis.makeBasis(e1, e2, n);
      mesh.quaternion.setFromRotationMatrix(basis);
      const nextKey = `${radius.toFixed(4)}|${angle.toFixed(4)}`;
      if (nextKey !== key) {
        mesh.geometry.dispose();
        mesh.geometry = new THREE.TorusGeometry(radius, 0.012, 8, 48, angle);
        key = nextKey;
        // The head sits at the arc's end, along its tangent, its base where the arc stops.
        tangent.set(-Math.sin(angle), Math.cos(angle), 0);
        head.quaternion.setFromUnitVectors(UP, tangent);
        head.position
          .set(radius * Math.cos(angle), radius * Math.sin(angle), 0)
          .addScaledVector(tangent, -0.04);
      }
      return true;
    },
    dispose() {
      mesh.removeFromParent();
      headGeometry.dispose();
      mesh.geometry.dispose();
      material.dispose();
    },
  };
}

export function createCrossScene(stage: Stage, onDrag?: TipDrag): CrossScene {
  const group = new THREE.Group();
  group.name = 'cross-product';
  stage.scene.add(group);

  const qArrow = createArrow({ color: COLORS.q, radius: 0.03 });
  const rArrow = createArrow({ color: COLORS.r, radius: 0.03 });
  const cArrow = createArrow({ color: COLORS.cross, radius: 0.034 });
  group.add(qArrow.object, rArrow.object, cArrow.object);

  // The parallelogram 0, q, q + r, r: its area is |q × r|.
  const planeGeometry = new THREE.BufferGeometry();
  const planePositions = new Float32Array(12);
  planeGeometry.setAttribute('position', new THREE.BufferAttribute(planePositions, 3));
  planeGeometry.setIndex([0, 1, 2, 0, 2, 3]);
  const planeMaterial = new THREE.MeshBasicMaterial({
    color: COLORS.plane,
    transparent: true,
    opacity: 0.22,
    side: THREE.DoubleSide,
    depthWrite: false,
  });
  const plane = new THREE.Mesh(planeGeometry, planeMaterial);
  const edgeGeometry = new THREE.BufferGeometry();
  const edgePositions = new Float32Array(15);
  edgeGeometry.setAttribute('position', new THREE.BufferAttribute(edgePositions, 3));
  const edgeMaterial = new THREE.LineDashedMaterial({
    color: COLORS.plane,
    dashSize: 0.06,
    gapSize: 0.04,
  });
  const edges = new THREE.Line(edgeGeometry, edgeMaterial);
  group.add(plane, edges);

  const arc = createArc('#555b66');
  group.add(arc.mesh);

  const qLabel = createLabel('q', [0, 0, 0], { color: COLORS.q, className: 'cp-label' });
  const rLabel = createLabel('r', [0, 0, 0], { color: COLORS.r, className: 'cp-label' });
  const cLabel = createLabel('q × r', [0, 0, 0], { color: COLORS.cross, className: 'cp-label' });
  const phiLabel = createLabel('φ', [0, 0, 0], { className: 'cp-label cp-angle' });
  group.add(qLabel, rLabel, cLabel, phiLabel);

  const tip = (label: THREE.Object3D, v: THREE.Vector3, push = 0.16): void => {
    const l = v.length();
    label.visible = l > 1e-9;
    if (l <= 1e-9) return;
    label.position.copy(v).multiplyScalar((l + push) / l);
    // A vector near an axis, as long as it is drawn (q = i, r = j), would put its label on the
    // axis's. Past it would leave the view: label the arrow's shaft instead.
    if (AXIS_LABEL_POSITIONS.some((a) => a.distanceTo(label.position) < 0.5))
      label.position.copy(v).multiplyScalar(0.62);
  };

  const q = new THREE.Vector3();
  const r = new THREE.Vector3();
  const c = new THREE.Vector3();
  const mid = new THREE.Vector3();

  // While a tip is dragged the scale holds still: rescaling under the pointer would move the
  // tip away from it as the vector grows.
  let k = 1;
  let held: number | null = null;
  const handle = (which: 'q' | 'r') =>
    createDragHandle(stage, group, {
      name: which,
      color: COLORS[which],
      onDrag(point, phase) {
        if (phase === 'start') held = k;
        const scale = held ?? k;
        if (phase === 'end') held = null;
        onDrag?.(which, { x: point.x / scale, y: point.y / scale, z: point.z / scale }, phase);
      },
    });
  const handles = onDrag ? { q: handle('q'), r: handle('r') } : null;

  return {
    update(state) {
      k = held ?? sceneScale(state);
      q.set(state.q.x, state.q.y, state.q.z).multiplyScalar(k);
      r.set(state.r.x, state.r.y, state.r.z).multiplyScalar(k);
      // r × q = −(q × r): the same plane, the other perpendicular, the curl the other way.
      const [first, second] = state.flip ? [r, q] : [q, r];
      const cv = state.flip ? cross(state.r, state.q) : cross(state.q, state.r);
      c.set(cv.x, cv.y, cv.z).multiplyScalar(k);
      const g = geometry(state);

      qArrow.set(q);
      rArrow.set(r);
      cArrow.set(c);
      // A parallel pair has q × r = 0 exactly: no arrow, no plane.
      cArrow.object.visible = g.kind === 'general';
      tip(qLabel, q);
      tip(rLabel, r);
      // A zero vector keeps its handle, at the origin: it can be dragged out again.
      handles?.q.place(q);
      handles?.r.place(r);
      tip(cLabel, c, 0.3);
      const cName = state.flip ? 'r × q' : 'q × r';
      if (cLabel.element.textContent !== cName) cLabel.element.textContent = cName;
      cLabel.visible = g.kind === 'general';

      const corners = [new THREE.Vector3(), q, q.clone().add(r), r];
      corners.forEach((p, i) => p.toArray(planePositions, i * 3));
      planeGeometry.attributes.position!.needsUpdate = true;
      planeGeometry.computeBoundingSphere();
      [...corners, corners[0]!].forEach((p, i) => p.toArray(edgePositions, i * 3));
      edgeGeometry.attributes.position!.needsUpdate = true;
      edges.computeLineDistances();
      edgeGeometry.computeBoundingSphere();
      plane.visible = g.kind === 'general';
      edges.visible = g.kind === 'general';

      const radius = Math.max(0.18, Math.min(q.length(), r.length()) * 0.35);
      const shown = g.kind === 'general' && arc.set(first, second, radius);
      arc.mesh.visible = shown;
      phiLabel.visible = shown;
      if (shown) {
        mid
          .copy(q)
          .normalize()
          .add(r.clone().normalize())
          .normalize()
          .multiplyScalar(radius + 0.14);
        phiLabel.position.copy(mid);
      }

      stage.describe(
        g.kind === 'general'
          ? `The vectors q (orange) and r (blue) from the origin, the parallelogram they span, the angle φ between them with the right-hand curl from ${state.flip ? 'r to q' : 'q to r'}, and their cross product ${cName} (green), perpendicular to both.`
          : 'The vectors q (orange) and r (blue) from the origin. They are parallel or zero, so their cross product is zero and not drawn.',
      );
      stage.requestRender();
    },
    dispose() {
      handles?.q.dispose();
      handles?.r.dispose();
      qArrow.dispose();
      rArrow.dispose();
      cArrow.dispose();
      arc.dispose();
      planeGeometry.dispose();
      planeMaterial.dispose();
      edgeGeometry.dispose();
      edgeMaterial.dispose();
      group.clear();
      group.removeFromParent();
    },
  };
}
