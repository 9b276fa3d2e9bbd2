/**
 * The §3 scene: a small airplane (asymmetric, so every orientation looks different) turned by the
 * model's rotation, its body axes x′, y′, z′ (the columns of R), and the rotation's axis u with an
 * arc for its angle. With −q applied the axis flips to −u and the arc becomes 2π − angle, while the
 * airplane stays exactly where it was (E12). While the turns are shown one by one, the frames
 * after each turn stay as ghosts and the axis of the turn in progress is drawn; passive, the frame
 * turns and the airplane stays. Two ghost airplanes compare: §3.1's one-axis turn and the swapped
 * order. It draws an {@link EulerFigure} (figure.ts) and decides nothing itself.
 */
import * as THREE from 'three';
import { createArrow, type Arrow } from '../../render/arrow';
import { toThreeQuaternion } from '../../render/adapter';
import { AXIS_COLORS, createLabel } from '../../render/axes';
import type { CSS2DObject } from 'three/addons/renderers/CSS2DRenderer.js';
import type { Stage } from '../../render/stage';
import { createAirplane } from '../../render/airplane';
import type { Quat } from '../../math';
import type { EulerFigure } from './figure';
import { setText } from '../../ui/text';

export const MODEL_COLOR = '#E69F00';
export const AXIS_U_COLOR = '#CC79A7';
export const IMAGE_COLOR = '#009E73';

export interface EulerScene {
  readonly model: THREE.Group;
  update(view: EulerFigure): void;
  /** The airplane's world rotation as drawn, row-major 3×3 (for tests and the figure's data). */
  modelMatrix(): number[];
  dispose(): void;
}

export function createEulerScene(stage: Stage): EulerScene {
  const track = <T extends { dispose(): void }>(r: T): T => stage.track(r);
  const root = new THREE.Group();
  root.name = 'euler-matrices';
  stage.scene.add(root);

  const model = new THREE.Group();
  model.name = 'model';
  model.add(createAirplane(track, MODEL_COLOR));
  root.add(model);

  // The body axes: where R sends i, j, k (the columns of R), labelled so colour is not the only cue.
  // In their own group: passive, the frame turns and the airplane does not.
  const frameGroup = new THREE.Group();
  frameGroup.name = 'body-frame';
  root.add(frameGroup);
  const bodyArrows: Arrow[] = [];
  const bodyDirs = [
    new THREE.Vector3(1, 0, 0),
    new THREE.Vector3(0, 1, 0),
    new THREE.Vector3(0, 0, 1),
  ];
  const names = ['x′', 'y′', 'z′'] as const;
  const colors = [AXIS_COLORS.i, AXIS_COLORS.j, AXIS_COLORS.k];
  for (let i = 0; i < 3; i++) {
    const arrow = createArrow({ color: colors[i]!, radius: 0.02, opacity: 0.85 });
    arrow.set(bodyDirs[i]!.clone().multiplyScalar(1.05));
    frameGroup.add(arrow.object);
    bodyArrows.push(arrow);
    const tip = bodyDirs[i]!.clone().multiplyScalar(1.2);
    frameGroup.add(
      createLabel(names[i]!, [tip.x, tip.y, tip.z], { color: colors[i]!, className: 'body-label' }),
    );
  }

  // The frames after turn 1 and turn 2, faint, each naming the axis the next turn is about.
  const ghostFrames = [0, 1].map(() => {
    const group = new THREE.Group();
    const arrows = bodyDirs.map((d, i) => {
      const arrow = createArrow({ color: colors[i]!, radius: 0.012, opacity: 0.35 });
      arrow.set(d.clone().multiplyScalar(1.25));
      group.add(arrow.object);
      return arrow;
    });
    const label = createLabel('', [0, 0, 0], { className: 'ghost-axis-label' });
    group.add(label);
    group.visible = false;
    root.add(group);
    return { group, arrows, label };
  });

  // The axis of the turn in progress, through the origin both ways.
  const turnArrow = createArrow({ color: '#555b66', radius: 0.014, opacity: 0.9 });
  turnArrow.object.visible = false;
  root.add(turnArrow.object);
  const turnLabel = createLabel('', [0, 0, 0], { className: 'turn-axis-label' });
  turnLabel.visible = false;
  root.add(turnLabel);

  // Ghost airplanes, each a rotation other than the model's, so each in its own hue: the swapped
  // order a result (bluish green), §3.1's one-axis turn grey; and labelled, not by colour alone.
  const ghostPlane = (name: string, color: string, text: string) => {
    const group = new THREE.Group();
    group.name = name;
    group.add(createAirplane(track, color, { opacity: 0.4 }));
    const label = createLabel('', [0, 0, 0], { color: text, className: 'ghost-plane-label' });
    root.add(label);
    group.visible = false;
    label.visible = false;
    root.add(group);
    return { group, label };
  };
  const swapGhost = ghostPlane('swapped-order', IMAGE_COLOR, '#00795a');
  const focusGhost = ghostPlane('one-axis-turn', '#777777', '#555555');
  const nose = new THREE.Vector3();
  const placeGhost = (
    ghost: { group: THREE.Group; label: CSS2DObject },
    view: { q: Quat; label: string } | null,
    beside?: THREE.Vector3,
  ): void => {
    ghost.group.visible = view !== null;
    ghost.label.visible = view !== null;
    if (!view) return;
    ghost.group.quaternion.copy(toThreeQuaternion(view.q, tq));
    if (beside) ghost.group.position.copy(beside);
    // Above the ghost, clear of its wings whichever way it is turned.
    nose.set(0, 0, 0.95).add(ghost.group.position);
    ghost.label.position.copy(nose);
    setText(ghost.label.element, view.label);
  };
  // Side by side with the model, to the right as the figure opens: on top of it, two airplanes
  // a few degrees apart cannot be told apart.
  const SWAP_BESIDE = new THREE.Vector3(-0.55, 0.83, 0).multiplyScalar(1.3);

  // The rotation axis u through the origin, both ways, and the arc of its angle.
  const axisArrow = createArrow({ color: AXIS_U_COLOR, radius: 0.024 });
  root.add(axisArrow.object);
  const axisBackMaterial = track(
    new THREE.MeshStandardMaterial({
      color: AXIS_U_COLOR,
      transparent: true,
      opacity: 0.3,
      depthWrite: false,
    }),
  );
  const axisBack = new THREE.Mesh(
    track(new THREE.CylinderGeometry(0.016, 0.016, 1, 12).translate(0, -0.5, 0)),
    axisBackMaterial,
  );
  axisBack.scale.y = 1.4;
  root.add(axisBack);
  const axisLabel = createLabel('u', [0, 0, 0], { color: AXIS_U_COLOR, className: 'axis-u-label' });
  root.add(axisLabel);

  const arcMaterial = track(
    new THREE.MeshStandardMaterial({ color: AXIS_U_COLOR, roughness: 0.5 }),
  );
  const arc = new THREE.Mesh(new THREE.BufferGeometry(), arcMaterial);
  root.add(arc);
  const arcHead = new THREE.Mesh(track(new THREE.ConeGeometry(0.045, 0.13, 16)), arcMaterial);
  root.add(arcHead);
  const angleLabel = createLabel('', [0, 0, 0], { color: AXIS_U_COLOR, className: 'angle-label' });
  root.add(angleLabel);

  const UP = new THREE.Vector3(0, 1, 0);
  const u = new THREE.Vector3();
  const p = new THREE.Vector3();
  const w = new THREE.Vector3();
  const tq = new THREE.Quaternion();
  let arcKey = '';

  const ARC_RADIUS = 0.5;
  const ARC_CENTRE = 1.15;
  const point = (t: number, out: THREE.Vector3): THREE.Vector3 =>
    out
      .copy(u)
      .multiplyScalar(ARC_CENTRE)
      .addScaledVector(p, ARC_RADIUS * Math.cos(t))
      .addScaledVector(w, ARC_RADIUS * Math.sin(t));

  const update = (view: EulerFigure): void => {
    model.quaternion.copy(toThreeQuaternion(view.airplane, tq));
    frameGroup.quaternion.copy(toThreeQuaternion(view.frame, tq));

    ghostFrames.forEach((ghost, k) => {
      const g = view.ghosts[k];
      ghost.group.visible = g !== undefined;
      if (!g) return;
      ghost.group.quaternion.copy(toThreeQuaternion(g.q, tq));
      ghost.label.visible = g.next !== null;
      if (g.next) {
        const at = bodyDirs[g.next.axis]!.clone().multiplyScalar(1.42);
        ghost.label.position.copy(at);
        setText(ghost.label.element, g.next.label);
        // style.color reads back as rgb(…): compare with what was set, not with the style.
        const color = colors[g.next.axis]!;
        if (ghost.label.element.dataset.color !== color) {
          ghost.label.element.dataset.color = color;
          ghost.label.element.style.color = color;
        }
      }
    });
    turnArrow.object.visible = view.turnAxis !== null;
    turnLabel.visible = view.turnAxis !== null;
    if (view.turnAxis) {
      const d = view.turnAxis.dir;
      turnArrow.set(
        { x: d.x * 3.4, y: d.y * 3.4, z: d.z * 3.4 },
        { x: -d.x * 1.7, y: -d.y * 1.7, z: -d.z * 1.7 },
      );
      turnLabel.position.set(d.x * 1.95, d.y * 1.95, d.z * 1.95);
      setText(turnLabel.element, view.turnAxis.label);
    }
    placeGhost(
      swapGhost,
      view.swapped && { q: view.swapped, label: 'first two turns swapped' },
      SWAP_BESIDE,
    );
    placeGhost(focusGhost, view.focus);

    const small = !view.showArc || view.angle < 1e-6 || view.angle > 2 * Math.PI - 1e-6;
    u.set(view.axis.x, view.axis.y, view.axis.z).normalize();
    axisArrow.object.visible = !small;
    axisBack.visible = !small;
    arc.visible = !small;
    arcHead.visible = !small;
    axisLabel.visible = !small;
    angleLabel.visible = !small;
    if (small) return;

    axisArrow.set(u.clone().multiplyScalar(1.75));
    axisBack.quaternion.setFromUnitVectors(UP, u);
    const tip = u.clone().multiplyScalar(1.95);
    axisLabel.position.copy(tip);
    setText(axisLabel.element as HTMLElement, view.angle > Math.PI ? '−u' : 'u');

    // A frame (p, w) of the plane perpendicular to u, with p chosen away from the axis.
    const ref = Math.abs(u.z) < 0.9 ? new THREE.Vector3(0, 0, 1) : new THREE.Vector3(1, 0, 0);
    p.crossVectors(ref, u).normalize();
    w.crossVectors(u, p).normalize();
    const sweep = view.angle;
    const key = `${u.x.toFixed(4)},${u.y.toFixed(4)},${u.z.toFixed(4)},${sweep.toFixed(4)}`;
    if (key !== arcKey) {
      arcKey = key;
      const headAngle = Math.min(0.26, sweep * 0.4);
      const pts: THREE.Vector3[] = [];
      const n = Math.max(8, Math.ceil((sweep * 48) / Math.PI));
      for (let i = 0; i <= n; i++)
        pts.push(point(((sweep - headAngle) * i) / n, new THREE.Vector3()));
      const old = arc.geometry;
      arc.geometry = new THREE.TubeGeometry(
        new THREE.CatmullRomCurve3(pts),
        n * 2,
        0.018,
        8,
        false,
      );
      old.dispose();
      const end = point(sweep, new THREE.Vector3());
      const before = point(sweep - headAngle, new THREE.Vector3());
      arcHead.position.copy(before).lerp(end, 0.5);
      arcHead.quaternion.setFromUnitVectors(UP, end.clone().sub(before).normalize());
      const mid = point(sweep / 2, new THREE.Vector3());
      const outward = mid
        .clone()
        .sub(u.clone().multiplyScalar(ARC_CENTRE))
        .normalize()
        .multiplyScalar(0.2);
      angleLabel.position.copy(mid).add(outward);
      const deg = (sweep * 180) / Math.PI;
      setText(angleLabel.element as HTMLElement, `${Number(deg.toFixed(1))}°`);
    }
  };

  return {
    model,
    update,
    modelMatrix() {
      model.updateWorldMatrix(true, false);
      const e = model.matrixWorld.elements;
      // three.js stores 4×4 column-major: row r, column c is e[4c + r].
      return [e[0]!, e[4]!, e[8]!, e[1]!, e[5]!, e[9]!, e[2]!, e[6]!, e[10]!];
    },
    dispose() {
      for (const a of bodyArrows) a.dispose();
      for (const g of ghostFrames) for (const a of g.arrows) a.dispose();
      turnArrow.dispose();
      axisArrow.dispose();
      arc.geometry.dispose();
      root.removeFromParent();
      // CSS2D labels leave their elements in the label layer until removed from the scene.
      root.traverse((o) => {
        const el = (o as { element?: unknown }).element;
        if (el instanceof HTMLElement) el.remove();
      });
    },
  };
}
