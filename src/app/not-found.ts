/** A friendly page for an unknown route, with a way home and the list of lessons. */
import { lessons } from '../lessons/registry';
import { el, setMeta, SITE } from './dom';

export function mountNotFound(host: HTMLElement, path: string): { dispose(): void } {
  setMeta(`Page not found · ${SITE}`, 'This page does not exist in Quaternion Lab.');
  const list = el('ul', { className: 'not-found-list' });
  for (const lesson of lessons) {
    list.append(el('li', {}, el('a', { attrs: { href: `#/${lesson.id}` }, text: lesson.title })));
  }
  const shown = path.length > 60 ? `${path.slice(0, 60)}…` : path;
  const page = el(
    'section',
    { className: 'not-found' },
    el('h1', { text: 'Page not found', attrs: { tabindex: '-1' } }),
    el(
      'p',
      {},
      'There is no page at ',
      el('code', { text: `#/${shown}` }),
      '. It may have been renamed, or the link was cut short.',
    ),
    el(
      'p',
      {},
      el('a', { className: 'button-link', attrs: { href: '#/' }, text: 'Go to the home page' }),
    ),
    el('p', { text: 'Or open a lesson:' }),
    list,
  );
  host.append(page);
  return { dispose: () => page.remove() };
}
