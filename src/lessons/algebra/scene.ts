/**
 * The algebra lesson's scene: the vector parts of q (orange) and r (blue) and of their products qr
 * (bluish green) and rq (vermillion), each divided by its absolute value so that all four read at
 * the same size (a pure unit quaternion is drawn 1.3 long). When the pair commutes, qr and rq
 * coincide and share one label. Their scalar parts are bars in a box at the figure's corner, on
 * the same scale. A Table 1 entry just picked is drawn instead: its two factors and their product
 * as i, j, k arrows, with the right-hand curl from the first factor to the second.
 */
import * as THREE from 'three';
import { multiply, norm, vectorPart } from '../../math';
import type { Quat } from '../../math';
import { createArrow } from '../../render/arrow';
import { AXIS_COLORS, createLabel } from '../../render/axes';
import type { Stage } from '../../render/stage';
import { createSignedBar } from '../../ui/signed-bar';
import { setHidden, setText } from '../../ui/text';
import { UNIT, cellParts, commutator, type AlgebraState, type Cell } from './state';
import { unitName } from './table';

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
  /** `cell` is the Table 1 entry to draw instead of q and r, or null for q and r. */
  update(state: AlgebraState, cell?: Cell | null): void;
  dispose(): void;
}

/** Radius of the right-hand curl, world units: inside the unit arrows, clear of their heads. */
const CURL_RADIUS = 0.62;

/**
 * A Table 1 entry in the figure: the factors a and b along their axes, their product, and a
 * quarter turn from a towards b about the product (the right-hand rule). For a·a there is no turn
 * and no vector part: the product is the scalar −1, and its label says so.
 */
function createCellView(group: THREE.Group) {
  const cellGroup = new THREE.Group();
  cellGroup.name = 'algebra-cell';
  cellGroup.visible = false;
  group.add(cellGroup);
  const a = createArrow({ color: AXIS_COLORS.i, radius: 0.045 });
  const b = createArrow({ color: AXIS_COLORS.j, radius: 0.045 });
  const product = createArrow({ color: AXIS_COLORS.k, radius: 0.06 });
  const aLabel = createLabel('', [0, 0, 0], { className: 'al-label al-cell-label' });
  const bLabel = createLabel('', [0, 0, 0], { className: 'al-label al-cell-label' });
  const pLabel = createLabel('', [0, 0, 0], { className: 'al-label al-cell-label is-product' });
  const curlMaterial = new THREE.MeshStandardMaterial({ color: '#555b66', roughness: 0.5 });
  // A quarter circle from +x towards +y about +z, and its head at the end, pointing along −x.
  const curlGeometry = new THREE.TorusGeometry(CURL_RADIUS, 0.018, 8, 40, Math.PI / 2);
  const headGeometry = new THREE.ConeGeometry(0.06, 0.16, 16)
    .rotateZ(Math.PI / 2)
    .translate(-0.02, CURL_RADIUS, 0);
  const curl = new THREE.Group();
  curl.add(new THREE.Mesh(curlGeometry, curlMaterial), new THREE.Mesh(headGeometry, curlMaterial));
  cellGroup.add(a.object, b.object, product.object, aLabel, bLabel, pLabel, curl);
  const basis = new THREE.Matrix4();
  const va = new THREE.Vector3();
  const vb = new THREE.Vector3();
  const vc = new THREE.Vector3();
  const colour = (q: Quat): string =>
    Math.abs(q.x) > 0.5 ? AXIS_COLORS.i : Math.abs(q.y) > 0.5 ? AXIS_COLORS.j : AXIS_COLORS.k;
  return {
    group: cellGroup,
    show(cell: Cell): string {
      const { row, col } = cellParts(cell);
      const qa = UNIT[row];
      const qb = UNIT[col];
      const qp = multiply(qa, qb);
      va.set(qa.x, qa.y, qa.z).multiplyScalar(FIT);
      vb.set(qb.x, qb.y, qb.z).multiplyScalar(FIT);
      vc.set(qp.x, qp.y, qp.z).multiplyScalar(FIT);
      a.set(va);
      a.setColor(colour(qa));
      setText(aLabel.element, `${row}, first`);
      // Along the shaft: past the tip, a label would sit on the axis's own i, j or k.
      aLabel.position.copy(va).multiplyScalar(0.62);
      const same = row === col;
      b.object.visible = !same;
      bLabel.visible = !same;
      curl.visible = !same;
      product.object.visible = !same;
      const name = `${row}${col} = ${unitName(qp)}`;
      setText(pLabel.element, same ? `${row}${row} = −1: no vector part` : name);
      if (same) {
        pLabel.position
          .copy(va)
          .multiplyScalar(0.5)
          .add(new THREE.Vector3(0, 0, 0.35));
        return `The figure shows ${row} and its square, ${row}${row} = −1: a real number, with no vector part (minus the dot product of ${row} with itself).`;
      }
      b.set(vb);
      b.setColor(colour(qb));
      setText(bLabel.element, `${col}, second`);
      bLabel.position.copy(vb).multiplyScalar(0.62);
      product.set(vc);
      product.setColor(colour(qp));
      pLabel.position.copy(vc).multiplyScalar(0.78);
      // The curl turns from a towards b about a × b, which is the product.
      basis.makeBasis(va.clone().normalize(), vb.clone().normalize(), vc.clone().normalize());
      curl.quaternion.setFromRotationMatrix(basis);
      return `The figure shows ${row} and ${col} and their product ${name}: turning from ${row} towards ${col}, the right hand's thumb points along ${unitName(qp)}, their cross product.`;
    },
    dispose() {
      a.dispose();
      b.dispose();
      product.dispose();
      curlGeometry.dispose();
      headGeometry.dispose();
      curlMaterial.dispose();
    },
  };
}

/** The scalar parts of q, r, qr and rq as bars, each divided by its absolute value like the arrows. */
function createScalarBox(stage: Stage) {
  const box = document.createElement('div');
  box.className = 'al-sbox';
  box.setAttribute('aria-hidden', 'true');
  const title = document.createElement('span');
  title.className = 'al-sbox-title';
  title.textContent = 'Scalar parts ÷ |x|';
  box.append(title);
  const rows = (['q', 'r', 'qr', 'rq'] as const).map((key) => {
    const name = document.createElement('span');
    name.className = 'al-sbox-name';
    name.textContent = `S(${key})`;
    name.style.color = COLORS[key];
    const bar = createSignedBar(COLORS[key]);
    const value = document.createElement('span');
    value.className = 'al-sbox-value';
    box.append(name, bar.element, value);
    return { key, bar, value, shown: '' };
  });
  stage.element.append(box);
  return {
    element: box,
    update(values: Record<'q' | 'r' | 'qr' | 'rq', Quat>) {
      for (const row of rows) {
        const x = values[row.key];
        const n = norm(x);
        const w = n > 0 ? x.w / n : 0;
        row.bar.set(w);
        const text = x.w
          .toFixed(2)
          .replace('-', '−')
          .replace(/^−0\.00$/, '0.00');
        if (text !== row.shown) {
          row.shown = text;
          setText(row.value, text);
        }
      }
    },
    dispose() {
      box.remove();
    },
  };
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

  const cellView = createCellView(group);
  const scalars = createScalarBox(stage);
  const quatArrows = [...Object.values(arrows).map((a) => a.object), ...Object.values(labels)];

  return {
    update(state, cell = null) {
      const qr = multiply(state.q, state.r);
      const rq = multiply(state.r, state.q);
      scalars.update({ q: state.q, r: state.r, qr, rq });
      for (const o of quatArrows) o.visible = cell === null;
      cellView.group.visible = cell !== null;
      setHidden(scalars.element, cell !== null);
      if (cell !== null) {
        stage.describe(cellView.show(cell));
        stage.requestRender();
        return;
      }
      show('q', state.q);
      show('r', state.r);
      show('qr', qr);
      show('rq', rq);
      const { commute } = commutator(state.q, state.r);
      setText(labels.qr.element, commute ? 'V(qr) = V(rq)' : 'V(qr)');
      if (commute) labels.rq.visible = false;
      stage.describe(
        `The vector parts of q (orange), r (blue), qr (green) and rq (vermillion) as arrows. ${commute ? 'qr and rq are equal: this pair commutes.' : 'qr and rq point different ways: this pair does not commute.'}`,
      );
      stage.requestRender();
    },
    dispose() {
      for (const a of Object.values(arrows)) a.dispose();
      cellView.dispose();
      scalars.dispose();
      group.clear();
      group.removeFromParent();
    },
  };
}
