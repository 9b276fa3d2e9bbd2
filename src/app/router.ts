/**
 * Hash routes: `#/` home, `#/errata`, `#/<lesson id>`, anything else "not found". The query after
 * the route (`#/slerp?t=0.35`) is the lesson's state and is not part of the route.
 */
import { parseHash } from '../ui/url-state';
import { findLesson } from '../lessons/registry';
import type { LessonEntry } from '../lessons/types';

export type Route =
  | { readonly kind: 'home' }
  | { readonly kind: 'errata' }
  | { readonly kind: 'lesson'; readonly lesson: LessonEntry }
  | { readonly kind: 'not-found'; readonly path: string };

export function resolveRoute(hash: string): Route {
  const { route } = parseHash(hash);
  if (route === '') return { kind: 'home' };
  if (route === 'errata') return { kind: 'errata' };
  const lesson = findLesson(route);
  return lesson ? { kind: 'lesson', lesson } : { kind: 'not-found', path: route };
}

/** Same page? (a change of lesson state alone, from a link, remounts the lesson with it). */
export function routeKey(route: Route): string {
  return route.kind === 'lesson' ? `lesson:${route.lesson.id}` : route.kind;
}

/** True when the page was opened as `?embed=1` (the flag lives before the hash). */
export function isEmbed(search: string): boolean {
  const value = new URLSearchParams(search).get('embed');
  return value === '1' || value === 'true';
}

/** The full-lesson URL for an embedded view: the same page without `embed=1`. */
export function fullLessonHref(href: string): string {
  const url = new URL(href);
  url.searchParams.delete('embed');
  return url.toString();
}

/** The `<iframe>` snippet for a view, state included. */
export function embedSnippet(href: string, title: string): string {
  const url = new URL(href);
  url.searchParams.set('embed', '1');
  const src = url.toString().replace(/%2C/gi, ',');
  const escape = (s: string): string =>
    s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
  return `<iframe src="${escape(src)}" title="${escape(title)}" width="100%" height="640" style="border:0;max-width:100%" loading="lazy"></iframe>`;
}
