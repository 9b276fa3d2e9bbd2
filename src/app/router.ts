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
  url.searchParams.delete('figure');
  url.searchParams.delete('show');
  return url.toString();
}

/** What the course author chose in the Embed panel. */
export interface EmbedOptions {
  /** The iframe's width in CSS px, or null for the host column's full width. */
  readonly width?: number | null;
  /** Its height in CSS px: the embed's own height at that width, as its preview measured it. */
  readonly height?: number;
  /** False: the embedded view leaves out the 3D figure (`figure=0`). */
  readonly figure?: boolean;
  /** Adds the host-page script that resizes the iframe to its content (public/embed-v1.js). */
  readonly script?: boolean;
  /**
   * The parts the embed keeps (`show=`, ui/embed-parts.ts), or null for all of them; an empty
   * list keeps none (`show=none`).
   */
  readonly show?: readonly string[] | null;
}

/** The embed version of a view's URL: `embed=1` (and `figure=0`, `show=…`) before the hash. */
export function embedHref(
  href: string,
  options: Pick<EmbedOptions, 'figure' | 'show'> = {},
): string {
  const url = new URL(href);
  url.searchParams.set('embed', '1');
  if (options.figure === false) url.searchParams.set('figure', '0');
  else url.searchParams.delete('figure');
  if (options.show) url.searchParams.set('show', options.show.join(',') || 'none');
  else url.searchParams.delete('show');
  return url.toString().replace(/%2C/gi, ',');
}

/** The host-page resize script's URL: beside the app's index.html, wherever that is served. */
export function resizeScriptHref(href: string): string {
  const url = new URL(href);
  return new URL('embed-v1.js', `${url.origin}${url.pathname}`).toString();
}

/** The `<iframe>` snippet for a view, state included, and the optional resize script. */
export function embedSnippet(href: string, title: string, options: EmbedOptions = {}): string {
  const src = embedHref(href, options);
  const escape = (s: string): string =>
    s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
  const width = options.width ?? null;
  const height = Math.round(options.height ?? 640);
  const style = width ? `border:0;width:${width}px;max-width:100%` : 'border:0;max-width:100%';
  const iframe = `<iframe src="${escape(src)}" title="${escape(title)}" width="${width ?? '100%'}" height="${height}" style="${style}" loading="lazy"></iframe>`;
  return options.script
    ? `${iframe}\n<script src="${escape(resizeScriptHref(href))}" async></script>`
    : iframe;
}

/** The message an embedded view posts to its host page whenever its height changes. */
export const HEIGHT_MESSAGE = 'quaternion-lab:height';
