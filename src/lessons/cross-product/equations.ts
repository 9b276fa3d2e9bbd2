/**
 * The cross-product lesson's panels, in the paper's order (§2.2): the product of two pure
 * quaternions expanded with Eq 1, Eq 2 (dot product), Eq 3 (cross product, E6 corrected), the
 * geometric forms |q||r| cos φ and |q||r| sin φ, and Eq 4.
 */
import {
  checkResidual,
  eq2,
  eq3,
  eq4,
  factor,
  notApplicable,
  num,
  pureTex,
  quatDistance,
  quatTex,
  angleTex,
  type EquationView,
} from '../../equations';
import { add, angleBetween, cross, dot3, length, multiply, pure, quat, scale } from '../../math';
import type { Quat, Vec3 } from '../../math';
import { geometry, quatQ, quatR, type CrossState } from './state';

const UNIT_NAMES = ['i', 'j', 'k'] as const;
const UNITS: readonly Quat[] = [quat(0, 1, 0, 0), quat(0, 0, 1, 0), quat(0, 0, 0, 1)];

/** The largest coefficient, the scale a residual is measured against. */
function quatScale(...qs: readonly Quat[]): number {
  return Math.max(
    0,
    ...qs.flatMap((q) => [Math.abs(q.w), Math.abs(q.x), Math.abs(q.y), Math.abs(q.z)]),
  );
}

function components(v: Vec3): readonly number[] {
  return [v.x, v.y, v.z];
}

/**
 * The product of the two pure quaternions (the vector parts of q and r) expanded term by term:
 * nine products `x₁x₂ (i·i) + x₁y₂ (i·j) + …`, each unit product taken from Eq 1's rules. The
 * check compares that sum with the math module's Hamilton product of the whole quaternions.
 */
export function expandedProduct(s: CrossState): EquationView {
  const a = components(s.q);
  const b = components(s.r);
  let sum = quat(0, 0, 0, 0);
  const terms: string[] = [];
  for (let m = 0; m < 3; m++) {
    for (let n = 0; n < 3; n++) {
      const unit = multiply(UNITS[m] as Quat, UNITS[n] as Quat);
      sum = add(sum, scale(unit, (a[m] as number) * (b[n] as number)));
      terms.push(
        `${factor(a[m] as number)}\\cdot${factor(b[n] as number)}\\,\\mathbf{${UNIT_NAMES[m]}}\\mathbf{${UNIT_NAMES[n]}}`,
      );
    }
  }
  const product = multiply(pure(s.q), pure(s.r));
  const lines = [terms.slice(0, 3), terms.slice(3, 6), terms.slice(6, 9)].map((t) => t.join(' + '));
  return {
    id: 'eq1-product',
    label: 'Eq 1',
    title: 'The product of two pure quaternions, term by term',
    symbolic: String.raw`\begin{aligned} \mathbf{q}\mathbf{r} &= (x_1\mathbf{i} + y_1\mathbf{j} + z_1\mathbf{k})(x_2\mathbf{i} + y_2\mathbf{j} + z_2\mathbf{k}) \\ &= x_1x_2\,\mathbf{i}^2 + x_1y_2\,\mathbf{i}\mathbf{j} + x_1z_2\,\mathbf{i}\mathbf{k} + \ldots + z_1z_2\,\mathbf{k}^2 \\ &= -(x_1x_2 + y_1y_2 + z_1z_2) + (y_1z_2 - y_2z_1)\mathbf{i} - (x_1z_2 - x_2z_1)\mathbf{j} + (x_1y_2 - x_2y_1)\mathbf{k} \end{aligned}`,
    substituted: String.raw`\begin{aligned} \mathbf{q}\mathbf{r} &= ${lines[0]} \\ &\quad + ${lines[1]} \\ &\quad + ${lines[2]} \\ &= ${quatTex(sum)} \\ \text{Hamilton product} &= ${quatTex(product)} \end{aligned}`,
    check: checkResidual(quatDistance(sum, product), quatScale(sum, product)),
    notes: [
      'Each unit product comes from Eq 1: i² = j² = k² = −1, ij = k = −ji, jk = i = −kj, ki = j = −ik.',
      ...(s.a1 !== 0 || s.a2 !== 0
        ? ['This panel multiplies the vector parts only; the scalar parts set below are left out.']
        : []),
    ],
  };
}

/**
 * The geometric reading of Eq 2 and Eq 3: `q·r = |q||r| cos φ` and `|q × r| = |q||r| sin φ`, with
 * φ measured independently of both products (from the vectors' directions).
 */
export function geometricForms(s: CrossState): EquationView {
  const g = geometry(s);
  const lq = length(s.q);
  const lr = length(s.r);
  const d = dot3(s.q, s.r);
  const c = cross(s.q, s.r);
  const lc = length(c);
  const symbolic = String.raw`\mathbf{q}\cdot\mathbf{r} = |\mathbf{q}||\mathbf{r}|\cos(\phi), \qquad \mathbf{q}\times\mathbf{r} = |\mathbf{q}||\mathbf{r}|\sin(\phi)\,\mathbf{u}`;
  const base = {
    id: 'geometric',
    label: '§2.2',
    title: 'Dot and cross product, geometrically',
    symbolic,
  };
  if (g.kind === 'zero') {
    return {
      ...base,
      substituted: String.raw`|\mathbf{q}| = ${num(lq)}, \quad |\mathbf{r}| = ${num(lr)}: \quad \phi \text{ is undefined}`,
      check: notApplicable(
        `${g.which === 'both' ? 'q and r are' : `${g.which} is`} zero, so φ is undefined`,
      ),
      notes: ['The zero vector has no direction, so there is no angle φ and no unit normal u.'],
    };
  }
  // φ from the directions alone (the angle between the unit vectors), not from either product.
  const uq = scale(pure(s.q), 1 / lq);
  const ur = scale(pure(s.r), 1 / lr);
  const phi = 2 * Math.atan2(quatDistance(uq, ur), quatDistance(uq, scale(ur, -1)));
  const cosForm = lq * lr * Math.cos(phi);
  const sinForm = lq * lr * Math.sin(phi);
  const residual = Math.max(Math.abs(d - cosForm), Math.abs(lc - sinForm));
  const uLine =
    g.kind === 'parallel'
      ? String.raw`\sin(\phi) &= 0: \ \mathbf{q}\times\mathbf{r} = 0,\ \mathbf{u} \text{ is undefined}`
      : String.raw`\mathbf{u} &= ${pureTex(scale3(c, 1 / lc))}`;
  return {
    ...base,
    substituted: String.raw`\begin{aligned} \phi &= ${angleTex(phi)} = ${num(phi)}\ \text{rad} \\ \mathbf{q}\cdot\mathbf{r} &= ${num(d)} \\ |\mathbf{q}||\mathbf{r}|\cos(\phi) &= ${factor(lq)}\cdot${factor(lr)}\cdot${factor(Math.cos(phi))} = ${num(cosForm)} \\ |\mathbf{q}\times\mathbf{r}| &= ${num(lc)} \\ |\mathbf{q}||\mathbf{r}|\sin(\phi) &= ${factor(lq)}\cdot${factor(lr)}\cdot${factor(Math.sin(phi))} = ${num(sinForm)} \\ ${uLine} \end{aligned}`,
    check: checkResidual(residual, Math.max(lq * lr, 1)),
    notes: [
      'φ is measured from the directions of q and r alone; u is the unit vector perpendicular to both (right-handed: q, r, u like i, j, k).',
    ],
  };
}

function scale3(v: Vec3, k: number): Vec3 {
  return { x: v.x * k, y: v.y * k, z: v.z * k };
}

/** The angle φ between q and r in radians (0 when either is zero), for the scene's arc. */
export function angleOf(s: CrossState): number {
  return angleBetween(s.q, s.r);
}

/** Eq 2, Eq 3 and Eq 4 on the lesson's q and r (scalar parts included, so the preconditions show). */
export function eq2View(s: CrossState): EquationView {
  return eq2(quatQ(s), quatR(s));
}
export function eq3View(s: CrossState): EquationView {
  return eq3(quatQ(s), quatR(s));
}
export function eq4View(s: CrossState): EquationView {
  return eq4(quatQ(s), quatR(s));
}

/**
 * The product of two quaternions with scalar parts (the text after Eq 4):
 * `qr = (a₁a₂ − v₁·v₂) + (a₁v₂ + a₂v₁ + v₁ × v₂)`, each term computed on its own (dot, cross,
 * scaling), checked against the math module's Hamilton product of the whole quaternions (`mul`
 * lets a test supply a wrong one).
 */
export function generalProduct(
  s: CrossState,
  mul: (p: Quat, q: Quat) => Quat = multiply,
): EquationView {
  const { q: v1, r: v2, a1, a2 } = s;
  const scalar = a1 * a2 - dot3(v1, v2);
  const a1v2 = scale(pure(v2), a1);
  const a2v1 = scale(pure(v1), a2);
  const vxv = pure(cross(v1, v2));
  const formula = add(quat(scalar, 0, 0, 0), add(add(a1v2, a2v1), vxv));
  const product = mul(quatQ(s), quatR(s));
  const vec = (x: Quat): Vec3 => ({ x: x.x, y: x.y, z: x.z });
  return {
    id: 'general',
    label: '§2.2',
    title: 'The product with scalar parts',
    symbolic: String.raw`\mathbf{q}\mathbf{r} = (a_1a_2 - \mathbf{v}_1\cdot\mathbf{v}_2) + (a_1\mathbf{v}_2 + a_2\mathbf{v}_1 + \mathbf{v}_1\times\mathbf{v}_2)`,
    substituted: String.raw`\begin{aligned} a_1a_2 - \mathbf{v}_1\cdot\mathbf{v}_2 &= ${factor(a1)} \cdot ${factor(a2)} - ${factor(dot3(v1, v2))} = ${num(scalar)} \\ a_1\mathbf{v}_2 &= ${pureTex(vec(a1v2))} \\ a_2\mathbf{v}_1 &= ${pureTex(vec(a2v1))} \\ \mathbf{v}_1\times\mathbf{v}_2 &= ${pureTex(vec(vxv))} \\ \text{sum} &= ${quatTex(formula)} \\ \text{Hamilton product} &= ${quatTex(product)} \end{aligned}`,
    check: checkResidual(quatDistance(formula, product), quatScale(formula, product)),
    notes: [
      s.a1 === 0 && s.a2 === 0
        ? 'With no scalar parts this is Eq 4: a₁a₂, a₁v₂ and a₂v₁ are all 0. Open “add scalar parts” below the figure to see them.'
        : 'With scalar parts, the product gains a₁a₂ in its scalar part and a₁v₂ + a₂v₁ in its vector part: Eq 2, 3 and 4 miss them.',
    ],
  };
}

/** Every panel in the paper's order (the embed view shows Eq 3 and Eq 4 only). */
export const panels = (s: CrossState): EquationView[] => [
  expandedProduct(s),
  eq2View(s),
  eq3View(s),
  geometricForms(s),
  eq4View(s),
  generalProduct(s),
];
