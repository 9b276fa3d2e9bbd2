/**
 * The rotation-proof scene: the axis u (reddish purple), the vector q (orange) and its image R q =
 * r q r* (bluish green), the circle that q⊥'s tip travels on, and an arc labelled 2θ from q⊥ to
 * R q⊥: the angle the rotation turns by, twice the θ in r. The terms of the proof's line on show
 * are blue arrows drawn head to tail, so that the figure shows their sum; r itself is drawn as its
 * two parts, the arrow u sin θ beside the axis and the scalar cos θ as a bar in the corner.
 */
import * as THREE from 'three';
import { length } from '../../math';
import type { Vec3 } from '../../math';
import { createArrow } from '../../render/arrow';
import { createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { createSignedBar } from '../../ui/signed-bar';
import { setText } from '../../ui/text';
import {
  applyR,
  caseVector,
  decompose,
  measuredTurnDegrees,
  rad,
  rotor,
  turnOf,
  type ProofState,
} from './state';
import { currentStep, stepArrows } from './steps';

export const COLORS = {
  axis: '#CC79A7',
  q: '#E69F00',
  image: '#009E73',
  arc: '#555b66',
  /** The terms of a line, alternating so that two in a row can be told apart. */
  terms: ['#0072B2', '#56B4E9'],
} as const;

/** The most terms a line of the proof has. */
const MAX_TERMS = 4;

/** World length of the longest vector drawn (q, or u when q is short). */
const FIT = 1.35;

export function sceneScale(s: ProofState): number {
  return FIT / Math.max(length(caseVector(s).vector), 1);
}

export interface ProofScene {
  update(state: ProofState): void;
  dispose(): void;
}

function v3(v: Vec3, k = 1): THREE.Vector3 {
  return new THREE.Vector3(v.x * k, v.y * k, v.z * k);
}

export function createProofScene(stage: Stage): ProofScene {
  const group = new THREE.Group();
  group.name = 'rotation-proof';
  stage.scene.add(group);

  const axis = createArrow({ color: COLORS.axis, radius: 0.026 });
  const axisBackGeometry = new THREE.CylinderGeometry(0.012, 0.012, 1, 10).translate(0, -0.5, 0);
  const axisBackMaterial = new THREE.MeshBasicMaterial({
    color: COLORS.axis,
    transparent: true,
    opacity: 0.45,
  });
  const axisBack = new THREE.Mesh(axisBackGeometry, axisBackMaterial);
  const q = createArrow({ color: COLORS.q, radius: 0.032 });
  const image = createArrow({ color: COLORS.image, radius: 0.032 });
  const qPar = createArrow({ color: COLORS.q, radius: 0.018, opacity: 0.45 });
  const qPerp = createArrow({ color: COLORS.q, radius: 0.018, opacity: 0.45 });
  const imagePerp = createArrow({ color: COLORS.image, radius: 0.018, opacity: 0.45 });
  group.add(
    axis.object,
    axisBack,
    q.object,
    image.object,
    qPar.object,
    qPerp.object,
    imagePerp.object,
  );

  // The circle q⊥'s tip moves on, and the arc of 2θ on it.
  const circleMaterial = new THREE.MeshBasicMaterial({
    color: COLORS.arc,
    transparent: true,
    opacity: 0.35,
  });
  const circle = new THREE.Mesh(new THREE.BufferGeometry(), circleMaterial);
  const arcMaterial = new THREE.MeshStandardMaterial({ color: COLORS.arc, roughness: 0.5 });
  const arc = new THREE.Mesh(new THREE.BufferGeometry(), arcMaterial);
  const frame = new THREE.Group();
  frame.add(circle, arc);
  group.add(frame);

  const uLabel = createLabel('u', [0, 0, 0], { color: COLORS.axis, className: 'rp-label' });
  const qLabel = createLabel('q', [0, 0, 0], { color: COLORS.q, className: 'rp-label' });
  const imageLabel = createLabel('Rq', [0, 0, 0], { color: COLORS.image, className: 'rp-label' });
  const angleLabel = createLabel('2θ', [0, 0, 0], { className: 'rp-label rp-angle' });
  const parLabel = createLabel('q∥', [0, 0, 0], {
    color: COLORS.q,
    className: 'rp-label rp-small',
  });
  const perpLabel = createLabel('q⊥', [0, 0, 0], {
    color: COLORS.q,
    className: 'rp-label rp-small',
  });
  group.add(uLabel, qLabel, imageLabel, angleLabel, parLabel, perpLabel);

  // The line's terms, head to tail: a little thicker than q, so that one along q shows on top.
  const terms = Array.from({ length: MAX_TERMS }, (_, i) => {
    const arrow = createArrow({ color: COLORS.terms[i % 2]!, radius: 0.04 });
    const label = createLabel('', [0, 0, 0], {
      color: COLORS.terms[0],
      className: 'rp-label rp-term',
    });
    group.add(arrow.object, label);
    return { arrow, label };
  });
  // r's vector part u sin θ, beside the axis; its scalar part cos θ is a bar over the figure.
  const rVector = createArrow({ color: COLORS.axis, radius: 0.02, opacity: 0.8 });
  const rVectorLabel = createLabel('u sin θ', [0, 0, 0], {
    color: COLORS.axis,
    className: 'rp-label rp-small',
  });
  group.add(rVector.object, rVectorLabel);
  const rBox = document.createElement('div');
  rBox.className = 'rp-rbox';
  const rName = document.createElement('span');
  rName.className = 'rp-rbox-name';
  const rBar = createSignedBar('#cc79a7', 'rp-rbar');
  const rValue = document.createElement('span');
  rValue.className = 'rp-rbox-value';
  rBox.append(rName, rBar.element, rValue);
  stage.element.append(rBox);

  const basis = new THREE.Matrix4();
  const up = new THREE.Vector3(0, 1, 0);
  let circleKey = '';
  let arcKey = '';

  const place = (label: THREE.Object3D, at: THREE.Vector3, push: number): void => {
    const l = at.length();
    label.visible = l > 1e-9;
    if (l > 1e-9) label.position.copy(at).multiplyScalar((l + push) / l);
  };

  return {
    update(state) {
      const k = sceneScale(state);
      const u = v3(state.u);
      const { vector } = caseVector(state);
      const r = rotor(state);
      const rv = applyR(r, vector);
      const { parallel, perpendicular } = decompose(vector, state.u);
      const turned = decompose(rv, state.u).perpendicular;

      axis.set(u.clone().multiplyScalar(1.75));
      axisBack.quaternion.setFromUnitVectors(up, u);
      axisBack.scale.set(1, 1.4, 1);
      place(uLabel, u.clone().multiplyScalar(1.75), 0.18);

      const qv = v3(vector, k);
      const iv = v3(rv, k);
      const pv = v3(parallel, k);
      const perp = v3(perpendicular, k);
      const tperp = v3(turned, k);
      q.set(qv);
      image.set(iv);
      place(qLabel, qv, 0.16);
      place(imageLabel, iv, 0.2);

      const along = state.case === '1';
      // The proof's lines draw q∥ and q⊥ themselves, as terms.
      const showSplit = false;
      qPar.object.visible = showSplit;
      qPerp.object.visible = showSplit;
      imagePerp.object.visible = showSplit;
      parLabel.visible = showSplit;
      perpLabel.visible = showSplit;
      if (showSplit) {
        qPar.set(pv);
        qPerp.set(perp, pv);
        imagePerp.set(tperp, pv);
        parLabel.position.copy(pv).add(perp.clone().multiplyScalar(-0.18));
        perpLabel.position.copy(pv).add(perp.clone().multiplyScalar(0.55));
      }
      // In case 1, with no turn (θ = 0°) and after a whole one (θ = 180°), the image is the
      // vector itself: one label at the shared tip, not two drawn over each other.
      const same = along || iv.distanceTo(qv) < 1e-6 * Math.max(1, qv.length());
      setText(qLabel.element, along ? 'q = u' : same ? 'q = Rq' : 'q');
      setText(imageLabel.element, along ? 'Rq = q' : 'Rq');
      if (same) imageLabel.visible = false;

      const radius = perp.length();
      const hasCircle = radius > 1e-6 && !along;
      frame.visible = hasCircle;
      angleLabel.visible = false;
      if (hasCircle) {
        const e1 = perp.clone().normalize();
        const e2 = new THREE.Vector3().crossVectors(u, e1);
        basis.makeBasis(e1, e2, u);
        frame.quaternion.setFromRotationMatrix(basis);
        frame.position.copy(pv);
        const nextCircle = radius.toFixed(4);
        if (nextCircle !== circleKey) {
          circle.geometry.dispose();
          circle.geometry = new THREE.TorusGeometry(radius, 0.008, 6, 96);
          circleKey = nextCircle;
        }
        // The turn from q⊥ to R q⊥ about u, in [0, 2π): exactly 2θ modulo 2π.
        let turn = Math.atan2(
          new THREE.Vector3().crossVectors(perp, tperp).dot(u),
          perp.dot(tperp),
        );
        if (turn < 0) turn += 2 * Math.PI;
        const arcRadius = radius * 0.55;
        const nextArc = `${arcRadius.toFixed(4)}|${turn.toFixed(4)}`;
        if (nextArc !== arcKey) {
          arc.geometry.dispose();
          arc.geometry =
            turn > 1e-4
              ? new THREE.TorusGeometry(arcRadius, 0.016, 8, 64, turn)
              : new THREE.BufferGeometry();
          arcKey = nextArc;
        }
        arc.visible = turn > 1e-4;
        if (turn > 1e-4) {
          const mid = e1
            .clone()
            .multiplyScalar(Math.cos(turn / 2))
            .add(e2.clone().multiplyScalar(Math.sin(turn / 2)))
            .multiplyScalar(arcRadius + 0.16)
            .add(pv);
          angleLabel.position.copy(mid);
          angleLabel.visible = true;
          setText(
            angleLabel.element,
            `2θ = ${Math.round(measuredTurnDegrees(turn, state.theta))}°`,
          );
        }
      }

      // r = cos θ + u sin θ: its vector part beside the axis, its scalar part as a bar.
      const t = rad(state.theta);
      const sign = state.neg ? -1 : 1;
      // A direction across u, to set things beside the axis (k's part across u, else i).
      const kAcross = v3(decompose({ x: 0, y: 0, z: 1 }, state.u).perpendicular);
      const across = kAcross.length() > 0.1 ? kAcross.normalize() : new THREE.Vector3(1, 0, 0);
      const beside = across.clone().multiplyScalar(-0.12);
      // A non-pure u = s + √(1 − s²) û keeps only √(1 − s²) of its length in its vector part.
      const vectorShare = state.nonPure ? Math.sqrt(1 - state.s * state.s) : 1;
      const rPart = u.clone().multiplyScalar(1.75 * sign * vectorShare * Math.sin(t));
      rVector.set(rPart, beside);
      setText(rVectorLabel.element, state.neg ? '−u sin θ' : 'u sin θ');
      rVectorLabel.visible = rPart.length() > 0.2;
      rVectorLabel.position
        .copy(beside.clone().multiplyScalar(2.2))
        .add(rPart.clone().multiplyScalar(0.55));
      const w = rotor(state).w;
      setText(
        rName,
        `scalar part of ${state.neg ? '−r' : 'r'}, ${state.neg ? '−' : ''}${
          state.nonPure ? '(cos θ + s sin θ)' : 'cos θ'
        }`,
      );
      setText(rValue, w.toFixed(3).replace('-', '−'));
      rBar.set(w);

      // The terms of the line on show. Along u (case 1) they would hide in the axis: beside it.
      const line = currentStep(state);
      const arrows = stepArrows(line);
      const aside =
        along && perp.length() < 1e-6 ? across.clone().multiplyScalar(0.16) : new THREE.Vector3();
      const view = stage.camera.getWorldDirection(new THREE.Vector3());
      const centre = new THREE.Vector3();
      for (const a of arrows) centre.add(v3(a.to, k));
      centre.multiplyScalar(1 / (arrows.length + 1)).add(aside);
      const taken = [qLabel, imageLabel, angleLabel, uLabel, rVectorLabel]
        .filter((l) => l.visible)
        .map((l) => l.position.clone());
      terms.forEach(({ arrow, label }, i) => {
        const a = arrows[i];
        const on = a !== undefined;
        arrow.object.visible = on;
        label.visible = on;
        if (!a) return;
        const from = v3(a.from, k).add(aside);
        const d = v3(a.to, k).sub(v3(a.from, k));
        arrow.set(d, from);
        setText(label.element, a.label);
        // style.color reads back as rgb(…), never as the hex written: remember what was set.
        const color = COLORS.terms[i % 2]!;
        if (label.element.dataset.color !== color) {
          label.element.dataset.color = color;
          label.element.style.color = color;
        }
        // Beside the arrow, pushed across it on screen, first to the side away from the middle
        // of the whole chain (outside the shape the terms draw), and never over another label.
        const off = new THREE.Vector3().crossVectors(d, view);
        if (off.length() < 1e-6) off.crossVectors(d, u);
        if (off.length() < 1e-6) off.set(1, 0, 0);
        off.normalize().multiplyScalar(0.22);
        const mid = from.clone().add(d.clone().multiplyScalar(0.5));
        if (mid.clone().add(off).distanceTo(centre) < mid.clone().sub(off).distanceTo(centre))
          off.negate();
        const clear = (at: THREE.Vector3): boolean => taken.every((p) => p.distanceTo(at) > 0.3);
        let at: THREE.Vector3 | null = null;
        for (const f of [0.5, 0.3, 0.7])
          for (const side of [1, -1]) {
            const spot = from.clone().add(d.clone().multiplyScalar(f)).addScaledVector(off, side);
            if (!at && clear(spot)) at = spot;
          }
        // Crowded all round: the panel names every term, so this one goes without.
        label.visible = d.length() > 0.05 && at !== null;
        if (at && label.visible) {
          label.position.copy(at);
          taken.push(at);
        }
      });

      stage.describe(
        `Line ${line.index} of case ${line.case}: ${line.title}. The blue arrows are its terms, ${line.terms.map((x) => x.label).join(', ')}, head to tail. ` +
          (along
            ? 'Case 1: the axis u (purple) and q = u along it; R leaves u where it is.'
            : `The axis u (purple), the vector q (orange) and its image Rq (green), turned by 2θ = ${Math.round(turnOf(state.theta))}° about u.`),
      );
      stage.requestRender();
    },
    dispose() {
      for (const a of [axis, q, image, qPar, qPerp, imagePerp, rVector]) a.dispose();
      for (const { arrow } of terms) arrow.dispose();
      rBox.remove();
      axisBackGeometry.dispose();
      axisBackMaterial.dispose();
      circle.geometry.dispose();
      circleMaterial.dispose();
      arc.geometry.dispose();
      arcMaterial.dispose();
      group.clear();
      group.removeFromParent();
    },
  };
}
