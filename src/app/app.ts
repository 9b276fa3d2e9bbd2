/**
 * The shell: site chrome (hidden in embed mode), the router, and the page lifecycle. Navigating
 * away from a lesson disposes the lesson and then its stage, so only one WebGL context is alive.
 */
import { el, SITE } from './dom';
import { mountHome } from './home';
import { mountLessonPage } from './lesson-page';
import { mountNotFound } from './not-found';
import { isEmbed, resolveRoute, routeKey } from './router';

interface Page {
  dispose(): void;
}

export function startApp(root: HTMLElement): void {
  const embed = isEmbed(location.search);
  const reducedMotion =
    typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
  document.documentElement.classList.toggle('embed', embed);

  const main = el('main', { className: 'page', attrs: { id: 'content', tabindex: '-1' } });
  if (embed) {
    root.append(main);
  } else {
    const header = el(
      'header',
      { className: 'site-header' },
      el('a', { className: 'skip-link', attrs: { href: '#content' }, text: 'Skip to content' }),
      el(
        'nav',
        { className: 'site-nav', attrs: { 'aria-label': 'Site' } },
        el(
          'a',
          { className: 'site-name', attrs: { href: '#/' } },
          el('span', { className: 'site-logo', attrs: { 'aria-hidden': 'true' }, text: 'q' }),
          SITE,
        ),
        el('a', { attrs: { href: '#/' }, text: 'Lessons' }),
        el('a', { attrs: { href: '#/errata' }, text: 'Errata' }),
      ),
    );
    const footer = el(
      'footer',
      { className: 'site-footer' },
      el('p', {
        text: 'Quaternion Lab is an interactive companion to S. Turner, “Rotations in 3 Dimensions with Quaternions” (2017). Rotations are active, q v q*; quaternions are written scalar first, a + bi + cj + dk.',
      }),
    );
    root.append(header, main, footer);
    // The skip link targets the main element, not a route.
    header.querySelector('.skip-link')?.addEventListener('click', (event) => {
      event.preventDefault();
      main.focus();
    });
  }

  let page: Page | null = null;
  let generation = 0;

  const show = (initial: boolean): void => {
    const route = resolveRoute(location.hash);
    const nextKey = routeKey(route);
    // Lessons write their state with replaceState (no hashchange), so a hashchange on the open
    // lesson is a link or an edited URL: it remounts with that state.
    page?.dispose();
    page = null;
    generation += 1;
    const current = generation;
    main.dataset.route = nextKey;
    switch (route.kind) {
      case 'home':
        page = mountHome(main);
        break;
      case 'not-found':
        page = mountNotFound(main, route.path);
        break;
      case 'lesson': {
        const lesson = mountLessonPage(main, route.lesson, { embed, reducedMotion });
        page = lesson;
        break;
      }
      case 'errata': {
        let inner: Page | null = null;
        let gone = false;
        const loading = el('p', {
          className: 'page-loading',
          attrs: { role: 'status' },
          text: 'Loading the errata…',
        });
        main.append(loading);
        page = {
          dispose() {
            gone = true;
            loading.remove();
            inner?.dispose();
          },
        };
        import('./errata-page')
          .then((m) => {
            if (gone || current !== generation) return;
            loading.remove();
            inner = m.mountErrata(main);
            document.title = `Errata · ${SITE}`;
          })
          .catch((error: unknown) => {
            loading.textContent = 'The errata page could not load. Reload the page to try again.';
            console.error(error);
          });
        break;
      }
    }
    if (!initial) {
      window.scrollTo(0, 0);
      main.querySelector<HTMLElement>('h1')?.focus({ preventScroll: true });
    }
  };

  window.addEventListener('hashchange', () => show(false));
  show(true);
}
