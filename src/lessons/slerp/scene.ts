/**
 * The slerp lesson's 3D view: ghosts of the two keys, the moving model, one trail of the body
 * vector's tip per method with markers at equal steps of t, a bead per method at the current t, and
 * for the long arc a faint "short way" trail with the swept angle. Geometry is allocated once;
 * `setPaths` rewrites the trail buffers (keys changed) and `setT` only moves objects (t changed).
 */
import * as THREE from 'three';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import { norm, normalize, rotateVector } from '../../math';
import type { Quat } from '../../math';
import { toThreeQuaternion, toThreeVector } from '../../render/adapter';
import { createArrow, type Arrow } from '../../render/arrow';
import { createLabel } from '../../render/axes';
import { mergeColored } from '../../render/merge';
import type { Stage } from '../../render/stage';
import { createMarkers, createTrail, type Markers, type Trail } from '../../render/trail';
import {
  BODY_VECTOR,
  MARKER_COUNT,
  TRAIL_SAMPLES,
  type Interpolator,
  type MethodPath,
} from './paths';
import { METHOD_COLORS, METHODS, type Method } from './state';

const PRIMARY = '#E69F00';
const GHOST_OPACITY = 0.3;

/** Trail widths in px: slerp under nlerp, because on a great circle their paths coincide. */
const WIDTH: Readonly<Record<Method, number>> = { slerp: 7, nlerp: 3, lerp: 3.5, euler: 3.5 };

interface Model {
  readonly group: THREE.Group;
  readonly arrow: Arrow;
  dispose(): void;
}

/**
 * A small paper plane (fuselage along body x, wings along y, fin up z) carrying the body vector
 * v = (1, .5, 1) as an arrow: asymmetric, so every orientation reads at a glance.
 */
function createModel(opacity: number, tint: string): Model {
  const group = new THREE.Group();
  const transparent = opacity < 1;
  const dark = '#3b4452';
  const geometry = mergeColored([
    {
      geometry: new THREE.CylinderGeometry(0.05, 0.08, 0.9, 16).rotateZ(-Math.PI / 2),
      color: tint,
    },
    {
      geometry: new THREE.ConeGeometry(0.05, 0.18, 16).rotateZ(-Math.PI / 2).translate(0.54, 0, 0),
      color: dark,
    },
    { geometry: new THREE.BoxGeometry(0.26, 1.0, 0.02).translate(0.04, 0, 0), color: tint },
    { geometry: new THREE.BoxGeometry(0.12, 0.36, 0.02).translate(-0.38, 0, 0), color: tint },
    { geometry: new THREE.BoxGeometry(0.14, 0.02, 0.2).translate(-0.38, 0, 0.1), color: dark },
  ]);
  const material = new THREE.MeshStandardMaterial({
    vertexColors: true,
    roughness: 0.55,
    metalness: 0.05,
    transparent,
    opacity,
    depthWrite: !transparent,
  });
  group.add(new THREE.Mesh(geometry, material));
  const arrow = createArrow({ color: PRIMARY, radius: 0.022, opacity });
  arrow.set(BODY_VECTOR);
  group.add(arrow.object);
  return {
    group,
    arrow,
    dispose() {
      geometry.dispose();
      material.dispose();
      arrow.dispose();
    },
  };
}

export interface SceneView {
  /** New keys or switches: ghosts, trails and markers. */
  setKeys(q0: Quat, q1: Quat): void;
  setPaths(
    paths: readonly MethodPath[],
    shortWay: MethodPath | null,
    sweptLabel: string | null,
  ): void;
  /** Which trails are shown. */
  setShown(shown: readonly Method[]): void;
  /** Moves the model and the beads to t (cheap: no allocation of geometry). */
  setT(t: number, interpolators: readonly Interpolator[], follow: Method): void;
  dispose(): void;
}

export function createSceneView(stage: Stage): SceneView {
  const root = new THREE.Group();
  root.name = 'slerp-lesson';
  stage.scene.add(root);

  const ghost0 = createModel(GHOST_OPACITY, '#9aa3b2');
  const ghost1 = createModel(GHOST_OPACITY, '#9aa3b2');
  const model = createModel(1, '#c9ced8');
  root.add(ghost0.group, ghost1.group, model.group);

  const label0 = createLabel('q₀', [0, 0, 0], { className: 'slerp-key-label' });
  const label1 = createLabel('q₁', [0, 0, 0], { className: 'slerp-key-label' });
  root.add(label0, label1);

  const trails = new Map<Method, Trail>();
  const markers = new Map<Method, Markers>();
  // A bead per method at the current t: one marker at the object's origin, moved by its position.
  const beads = new Map<Method, Markers>();
  // Draw order: slerp first (widest), then the narrower lines on top of it.
  for (const method of METHODS) {
    const color = METHOD_COLORS[method];
    const trail = createTrail({ color, capacity: TRAIL_SAMPLES, width: WIDTH[method] });
    trail.object.renderOrder = method === 'slerp' ? 1 : 2;
    trail.object.name = `trail-${method}`;
    const mk = createMarkers({
      color,
      capacity: MARKER_COUNT,
      radius: method === 'slerp' ? 0.045 : 0.032,
    });
    const bead = createMarkers({ color, capacity: 1, radius: 0.065 });
    bead.set([0, 0, 0]);
    bead.object.name = `bead-${method}`;
    root.add(trail.object, mk.object, bead.object);
    trails.set(method, trail);
    markers.set(method, mk);
    beads.set(method, bead);
  }

  const shortTrail = createTrail({
    color: METHOD_COLORS.slerp,
    capacity: TRAIL_SAMPLES,
    width: 2,
    opacity: 0.45,
  });
  shortTrail.object.name = 'trail-short-way';
  shortTrail.setVisible(false);
  root.add(shortTrail.object);
  const sweptText: CSS2DObject = createLabel('', [0, 0, 0], {
    className: 'slerp-swept-label',
    color: METHOD_COLORS.slerp,
  });
  root.add(sweptText);
  sweptText.visible = false;

  let shown: readonly Method[] = METHODS;
  const tq = new THREE.Quaternion();

  const placeKeyLabel = (label: CSS2DObject, q: Quat): void => {
    const tip = rotateVector(q, BODY_VECTOR);
    // A little beyond the arrow's tip, so the label does not cover the trail's end marker.
    toThreeVector(tip, label.position).multiplyScalar(1.14);
  };

  const view: SceneView = {
    setKeys(q0, q1) {
      toThreeQuaternion(q0, ghost0.group.quaternion);
      toThreeQuaternion(q1, ghost1.group.quaternion);
      placeKeyLabel(label0, q0);
      placeKeyLabel(label1, q1);
    },
    setPaths(paths, shortWay, sweptLabel) {
      for (const p of paths) {
        trails.get(p.method)!.set(p.trail, TRAIL_SAMPLES);
        markers.get(p.method)!.set(p.markers, MARKER_COUNT);
      }
      if (shortWay) {
        shortTrail.set(shortWay.trail, TRAIL_SAMPLES);
        shortTrail.setVisible(true);
      } else {
        shortTrail.setVisible(false);
      }
      const slerpPath = paths.find((p) => p.method === 'slerp');
      if (sweptLabel && slerpPath) {
        // A third of the way along: clear of the keys' labels and of the view's edge.
        const mid = Math.round((TRAIL_SAMPLES - 1) / 3);
        sweptText.element.textContent = sweptLabel;
        sweptText.position.set(
          slerpPath.trail[3 * mid]!,
          slerpPath.trail[3 * mid + 1]!,
          slerpPath.trail[3 * mid + 2]!,
        );
        sweptText.position.multiplyScalar(1.12);
        sweptText.visible = shown.includes('slerp');
      } else {
        sweptText.visible = false;
      }
      view.setShown(shown);
    },
    setShown(next) {
      shown = next;
      for (const method of METHODS) {
        const on = shown.includes(method);
        trails.get(method)!.object.visible =
          on && trails.get(method)!.object.geometry.drawRange.count > 0;
        markers.get(method)!.object.visible = on;
        beads.get(method)!.object.visible = on;
      }
      if (!shown.includes('slerp')) sweptText.visible = false;
      else if (sweptText.element.textContent) sweptText.visible = shortTrail.object.visible;
    },
    setT(t, interpolators, follow) {
      for (const f of interpolators) {
        const q = f.at(t);
        const tip = rotateVector(q, BODY_VECTOR);
        beads.get(f.method)!.object.position.set(tip.x, tip.y, tip.z);
        if (f.method === follow) {
          const n = norm(q);
          // q v q* with a non-unit q is a rotation scaled by |q|²: show that shrink on the model.
          const unit = n > 1e-12 ? normalize(q) : q;
          toThreeQuaternion(unit, tq);
          model.group.quaternion.copy(tq);
          model.group.scale.setScalar(Math.max(n * n, 1e-6));
        }
      }
    },
    dispose() {
      root.removeFromParent();
      ghost0.dispose();
      ghost1.dispose();
      model.dispose();
      for (const trail of trails.values()) trail.dispose();
      for (const mk of markers.values()) mk.dispose();
      shortTrail.dispose();
      for (const bead of beads.values()) bead.dispose();
      label0.element.remove();
      label1.element.remove();
      sweptText.element.remove();
    },
  };
  return view;
}
