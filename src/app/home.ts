/** The home page: the paper, then one card per lesson in the paper's order, then the errata link. */
import { ERRATA_COUNTS } from '../equations/errata-counts';
import { lessons } from '../lessons/registry';
import { el, PAPER, setMeta, SITE } from './dom';

export function mountHome(host: HTMLElement): { dispose(): void } {
  setMeta(
    `${SITE}: ${PAPER.title}`,
    `Interactive lessons on ${PAPER.title} (${PAPER.author.split(' ').pop()}, ${PAPER.year}): quaternion algebra, the rotation q v q*, Euler angles, gimbal lock and slerp, with live 3D scenes.`,
  );
  const page = el('div', { className: 'home' });
  const header = el(
    'header',
    { className: 'home-header' },
    el('p', { className: 'eyebrow', text: `${SITE} · an interactive companion to` }),
    el('h1', { text: PAPER.title, attrs: { tabindex: '-1' } }),
    el('p', { className: 'byline', text: `${PAPER.author} · ${PAPER.year}` }),
    el('p', {
      className: 'lede',
      text: 'Six short lessons follow the paper in order. Each one is a 3D scene you can turn, with the paper’s equations worked out live from what you see, and the paper’s mistakes corrected.',
    }),
  );
  const list = el('ol', { className: 'lesson-cards', attrs: { 'aria-label': 'Lessons' } });
  lessons.forEach((lesson, index) => {
    const preview = el('div', { className: 'card-preview' });
    preview.innerHTML = lesson.preview;
    const link = el(
      'a',
      { className: 'card-link', attrs: { href: `#/${lesson.id}` } },
      el('span', { className: 'card-number', text: `${index + 1}` }),
      el('span', { className: 'card-title', text: lesson.title }),
    );
    const card = el(
      'li',
      { className: 'lesson-card' },
      preview,
      el(
        'div',
        { className: 'card-body' },
        el('h2', {}, link),
        el('p', { className: 'card-section', text: `Paper ${lesson.section}` }),
        el('p', { className: 'card-summary', text: lesson.summary }),
      ),
    );
    list.append(card);
  });
  const errata = el(
    'section',
    { className: 'home-errata' },
    el('h2', { text: 'The paper’s errors' }),
    el(
      'p',
      {},
      `The paper has ${ERRATA_COUNTS.wrong} mistakes and ${ERRATA_COUNTS.typo} typos (signs, swapped indices, a wrong matrix), and ${ERRATA_COUNTS.precondition} statements that hold only under a condition it does not state. Each lesson shows the correct form and says what the paper printed. `,
      el('a', { attrs: { href: '#/errata' }, text: 'Read the full errata' }),
      '.',
    ),
  );
  page.append(header, el('section', { attrs: { 'aria-label': 'Lessons' } }, list), errata);
  host.append(page);
  return { dispose: () => page.remove() };
}
