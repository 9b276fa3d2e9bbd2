/**
 * The algebra lesson's scene: the vector parts of q (orange) and r (blue) and of their products qr
 * (bluish green) and rq (vermillion), drawn to one scale that fits the longest on screen. When the
 * pair commutes, qr and rq coincide and share one label.
 */
import * as THREE from 'three';
import { multiply, vectorPart } from '../../math';
import type { Quat } from '../../math';
import { createArrow } from '../../render/arrow';
import { createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { commutator, vectorLength, type AlgebraState } from './state';

export const COLORS = { q: '#E69F00', r: '#0072B2', qr: '#009E73', rq: '#D55E00' } as const;

const FIT = 1.4;

/** Numbers → world units: the longest vector part shown is drawn FIT long (1 for all-real input). */
export function sceneScale(s: AlgebraState): number {
  const longest = Math.max(
    vectorLength(s.q),
    vectorLength(s.r),
    vectorLength(multiply(s.q, s.r)),
    vectorLength(multiply(s.r, s.q)),
  );
  return longest > 1e-12 ? FIT / longest : 1;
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

  const show = (key: keyof typeof arrows, q: Quat, k: number): void => {
    const p = vectorPart(q);
    v.set(p.x, p.y, p.z).multiplyScalar(k);
    arrows[key].set(v);
    const l = v.length();
    labels[key].visible = l > 1e-9;
    if (l > 1e-9) labels[key].position.copy(v).multiplyScalar((l + 0.2) / l);
  };

  return {
    update(state) {
      const k = sceneScale(state);
      const qr = multiply(state.q, state.r);
      const rq = multiply(state.r, state.q);
      show('q', state.q, k);
      show('r', state.r, k);
      show('qr', qr, k);
      show('rq', rq, k);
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
