/**
 * The lessons in the paper's order. This list drives the home page, the previous/next links, the
 * routes and the browser tests; each lesson is imported lazily so the home page stays small.
 */
import type { LessonEntry } from './types';

const svg = (body: string): string =>
  `<svg viewBox="0 0 160 100" width="160" height="100" aria-hidden="true" focusable="false" xmlns="http://www.w3.org/2000/svg" fill="none" stroke-linecap="round" stroke-linejoin="round">${body}</svg>`;

const arrowHead = (id: string, color: string): string =>
  `<marker id="${id}" viewBox="0 0 10 10" refX="8" refY="5" markerWidth="5" markerHeight="5" orient="auto-start-reverse"><path d="M0 0L10 5L0 10z" fill="${color}" stroke="none"/></marker>`;

export const lessons: readonly LessonEntry[] = [
  {
    id: 'algebra',
    title: 'Quaternion algebra',
    section: '§2.1',
    summary:
      'Multiply two quaternions term by term and watch i² = j² = k² = ijk = −1 turn into a product that does not commute.',
    preview: svg(
      `<defs>${arrowHead('pa', '#555')}</defs>` +
        `<circle cx="80" cy="50" r="30" stroke="#bbb" stroke-width="1.5"/>` +
        `<path d="M62 26 A30 30 0 0 1 104 36" stroke="#555" stroke-width="2" marker-end="url(#pa)"/>` +
        `<path d="M108 62 A30 30 0 0 1 70 79" stroke="#555" stroke-width="2" marker-end="url(#pa)"/>` +
        `<path d="M55 70 A30 30 0 0 1 54 36" stroke="#555" stroke-width="2" marker-end="url(#pa)"/>` +
        `<text x="50" y="28" font-size="16" font-style="italic" fill="#d62728" stroke="none">i</text>` +
        `<text x="110" y="42" font-size="16" font-style="italic" fill="#2ca02c" stroke="none">j</text>` +
        `<text x="66" y="96" font-size="16" font-style="italic" fill="#1f77b4" stroke="none">k</text>`,
    ),
    load: () => import('./algebra/index'),
    text: () => import('./algebra/lesson.md'),
  },
  {
    id: 'cross-product',
    title: 'The cross product inside the product',
    section: '§2.2',
    summary:
      'Split the product of two pure quaternions into −(dot product) and the cross product, and see the cross product stand perpendicular to both vectors.',
    preview: svg(
      `<defs>${arrowHead('pb1', '#E69F00')}${arrowHead('pb2', '#0072B2')}${arrowHead('pb3', '#009E73')}</defs>` +
        `<path d="M40 80 L60 95 L140 95 L120 80 Z" fill="#e9ecf1" stroke="#c5cad3"/>` +
        `<path d="M70 86 L120 86" stroke="#E69F00" stroke-width="3" marker-end="url(#pb1)"/>` +
        `<path d="M70 86 L96 74" stroke="#0072B2" stroke-width="3" marker-end="url(#pb2)"/>` +
        `<path d="M70 86 L70 22" stroke="#009E73" stroke-width="3" marker-end="url(#pb3)"/>` +
        `<text x="76" y="30" font-size="13" fill="#333" stroke="none">u × v</text>`,
    ),
    load: () => import('./cross-product/index'),
    text: () => import('./cross-product/lesson.md'),
  },
  {
    id: 'rotation-proof',
    title: 'Why q v q* rotates: the proof by cases',
    section: '§2.2',
    summary:
      'Follow the proof case by case: a vector along the axis stays put, a perpendicular one turns by 2θ, and every vector is a sum of the two.',
    preview: svg(
      `<defs>${arrowHead('pc1', '#CC79A7')}${arrowHead('pc2', '#E69F00')}${arrowHead('pc3', '#009E73')}</defs>` +
        `<ellipse cx="80" cy="70" rx="48" ry="14" stroke="#bbb" stroke-width="1.5"/>` +
        `<path d="M80 70 L80 12" stroke="#CC79A7" stroke-width="3" marker-end="url(#pc1)"/>` +
        `<path d="M80 70 L122 64" stroke="#E69F00" stroke-width="3" marker-end="url(#pc2)"/>` +
        `<path d="M80 70 L52 82" stroke="#009E73" stroke-width="3" marker-end="url(#pc3)"/>` +
        `<text x="86" y="22" font-size="14" font-style="italic" fill="#333" stroke="none">u</text>` +
        `<text x="118" y="90" font-size="13" fill="#333" stroke="none">2θ</text>`,
    ),
    load: () => import('./rotation-proof/index'),
    text: () => import('./rotation-proof/lesson.md'),
  },
  {
    id: 'euler-matrices',
    title: 'Euler angles and rotation matrices',
    section: '§3',
    summary:
      'Turn an airplane by three Euler angles, one turn at a time, about moving or fixed axes, and watch the rotation matrix build up; then compare it with the same rotation as a quaternion.',
    preview: svg(
      `<path d="M42 14 L34 14 L34 86 L42 86 M118 14 L126 14 L126 86 L118 86" stroke="#555" stroke-width="2.5"/>` +
        [0, 1, 2]
          .map((r) =>
            [0, 1, 2]
              .map(
                (c) =>
                  `<rect x="${46 + c * 24}" y="${20 + r * 22}" width="18" height="16" rx="3" fill="${r === c ? '#56B4E9' : '#e3e7ee'}" stroke="none"/>`,
              )
              .join(''),
          )
          .join(''),
    ),
    load: () => import('./euler-matrices/index'),
    text: () => import('./euler-matrices/lesson.md'),
  },
  {
    id: 'gimbal',
    title: 'The gimbal and gimbal lock',
    section: '§4.1',
    summary:
      'Turn the three rings of a gimbal and find the pitch of ±90° where two rings line up and a degree of freedom disappears.',
    preview: svg(
      `<ellipse cx="80" cy="50" rx="44" ry="44" stroke="#d62728" stroke-width="4"/>` +
        `<ellipse cx="80" cy="50" rx="34" ry="14" stroke="#2ca02c" stroke-width="4"/>` +
        `<ellipse cx="80" cy="50" rx="10" ry="26" stroke="#1f77b4" stroke-width="4"/>`,
    ),
    load: () => import('./gimbal/index'),
    text: () => import('./gimbal/lesson.md'),
  },
  {
    id: 'slerp',
    title: 'Slerp vs lerp',
    section: '§4.2.1',
    summary:
      'Interpolate between two orientations and compare the trails: slerp turns at a constant speed along the shortest arc, nlerp takes the same arc at an uneven speed, plain lerp shrinks the vector, and Euler angles leave the arc.',
    preview: svg(
      `<path d="M28 80 A60 60 0 0 1 132 80" stroke="#D55E00" stroke-width="3"/>` +
        `<path d="M28 80 L132 80" stroke="#777777" stroke-width="3" stroke-dasharray="6 5"/>` +
        `<circle cx="28" cy="80" r="5" fill="#E69F00" stroke="none"/>` +
        `<circle cx="132" cy="80" r="5" fill="#009E73" stroke="none"/>` +
        [0.25, 0.5, 0.75]
          .map((t) => {
            // Points at equal angles on the arc (radius 60, centre (80, 109.9)): constant speed.
            const a = ((150 - 120 * t) * Math.PI) / 180;
            const x = 80 + 60 * Math.cos(a);
            const y = 109.9 - 60 * Math.sin(a);
            return `<circle cx="${x.toFixed(1)}" cy="${y.toFixed(1)}" r="3" fill="#D55E00" stroke="none"/>`;
          })
          .join(''),
    ),
    load: () => import('./slerp/index'),
    text: () => import('./slerp/lesson.md'),
  },
];

/** The lesson with this route id, if any. */
export function findLesson(id: string): LessonEntry | undefined {
  return lessons.find((lesson) => lesson.id === id);
}
