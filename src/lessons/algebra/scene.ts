/**
 * The algebra lesson's scene: the vector parts of q (orange) and r (blue) and of their products qr
 * (bluish green) and rq (vermillion), each divided by its absolute value so that all four read at
 * the same size (a pure unit quaternion is drawn 1.3 long). When the pair commutes, qr and rq coincide and share one label.
 */
import * as THREE from 'three';
import { multiply, norm, vectorPart } from '../../math';
import type { Quat } from '../../math';
import { createArrow } from '../../render/arrow';
import { createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { commutator, type AlgebraState } from './state';

export const COLORS = { q: '#E69F00', r: '#0072B2', qr: '#009E73', rq: '#D55E00' } as const;

/** World length of a unit quaternion's vector part that is all vector (a pure unit quaternion). */
export const FIT = 1.3;

/**
 * Numbers → world units for one quaternion: each is divided by its absolute value, so every arrow
 * is at most FIT long and q, r and their products (|qr| = |q||r|) stay readable side by side.
 * Zero has no direction: factor 0, and its arrow is hidden.
 */
export function arrowScale(q: Quat): number {
  const n = norm(q);
  return n > 0 ? FIT / n : 0;
}

export interface AlgebraScene {
  update(state: AlgebraState): void;
  dispose(): void;
}

export function createAlgebraScene(stage: Stage): AlgebraScene {
  const group = new THREE.Group();
  group.name = 'algebra';
  stage.scene.add(group);
  const arrows = {
    q: createArrow({ color: COLORS.q, radius: 0.03 }),
    r: createArrow({ color: COLORS.r, radius: 0.03 }),
    qr: createArrow({ color: COLORS.qr, radius: 0.034 }),
    rq: createArrow({ color: COLORS.rq, radius: 0.026 }),
  };
  const labels = {
    q: createLabel('Vq', [0, 0, 0], { color: COLORS.q, className: 'al-label' }),
    r: createLabel('Vr', [0, 0, 0], { color: COLORS.r, className: 'al-label' }),
    qr: createLabel('V(qr)', [0, 0, 0], { color: COLORS.qr, className: 'al-label' }),
    rq: createLabel('V(rq)', [0, 0, 0], { color: COLORS.rq, className: 'al-label' }),
  };
  for (const a of Object.values(arrows)) group.add(a.object);
  for (const l of Object.values(labels)) group.add(l);
  const v = new THREE.Vector3();

  const show = (key: keyof typeof arrows, q: Quat): void => {
    const k = arrowScale(q);
    const p = vectorPart(q);
    v.set(p.x, p.y, p.z).multiplyScalar(k);
    arrows[key].set(v);
    const l = v.length();
    labels[key].visible = l > 1e-9;
    if (l > 1e-9) labels[key].position.copy(v).multiplyScalar((l + 0.2) / l);
  };

  return {
    update(state) {
      const qr = multiply(state.q, state.r);
      const rq = multiply(state.r, state.q);
      show('q', state.q);
      show('r', state.r);
      show('qr', qr);
      show('rq', rq);
      const { commute } = commutator(state.q, state.r);
      labels.qr.element.textContent = commute ? 'V(qr) = V(rq)' : 'V(qr)';
      if (commute) labels.rq.visible = false;
      stage.describe(
        `The vector parts of q (orange), r (blue), qr (green) and rq (vermillion) as arrows. ${commute ? 'qr and rq are equal: this pair commutes.' : 'qr and rq point different ways: this pair does not commute.'}`,
      );
      stage.requestRender();
    },
    dispose() {
      for (const a of Object.values(arrows)) a.dispose();
      group.clear();
      group.removeFromParent();
    },
  };
}
