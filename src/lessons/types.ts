/**
 * The contract between the app shell and a lesson. Every lesson folder's `index.ts` exports
 * `mount(host, context)`; the shell calls it after lazily importing the lesson, and calls
 * `dispose()` when the student navigates away. Nothing else crosses this boundary.
 */
import type { Stage } from '../render/stage';
import type { UrlState } from '../ui/url-state';
import type { LessonMarkdown } from '../equations/lesson-text';

/** The DOM slots the shell lays out for a lesson (reading column, sticky figure, controls). */
export interface LessonSlots {
  /** The reading column: the lesson's prose and inline equation panels, in the paper's order. */
  readonly text: HTMLElement;
  /** Directly under the scene: sliders, fields, buttons. Shown in embed mode too. */
  readonly controls: HTMLElement;
  /** The lesson's key panels for embed mode (also placed beside the figure on wide screens). */
  readonly keyPanels: HTMLElement;
}

export interface LessonContext {
  /** The lesson's state mirrored in the URL hash (`#/<id>?t=0.35&...`). */
  readonly url: UrlState;
  /** The lesson's one WebGL stage. `stage.webgl` is false when WebGL is unavailable. */
  readonly stage: Stage;
  readonly slots: LessonSlots;
  /** True in `?embed=1` mode: no reading column, no site navigation. */
  readonly embed: boolean;
  /** `prefers-reduced-motion: reduce`: never autoplay. */
  readonly reducedMotion: boolean;
}

export interface MountedLesson {
  /** Frees everything the lesson created: listeners, timers, geometries, materials. */
  dispose(): void;
}

export interface LessonModule {
  mount(host: HTMLElement, context: LessonContext): MountedLesson;
}

/** One entry of the ordered registry that drives navigation and the browser tests. */
export interface LessonEntry {
  /** Route id, fixed: `#/<id>`. */
  readonly id:
    'algebra' | 'cross-product' | 'rotation-proof' | 'euler-matrices' | 'gimbal' | 'slerp';
  readonly title: string;
  /** The paper's section, e.g. `§4.2.1`. */
  readonly section: string;
  /** One sentence on what the student will see. */
  readonly summary: string;
  /** Inline SVG markup for the home page card preview (no extra request, no three.js). */
  readonly preview: string;
  /** Lazily imports the lesson so the home page downloads neither three.js nor KaTeX. */
  readonly load: () => Promise<LessonModule>;
  /**
   * Lazily imports the lesson's reading column, `lesson.md` pre-rendered by the build: a small
   * chunk with KaTeX's CSS and no JS of KaTeX or three.js, shown as soon as it arrives.
   */
  readonly text: () => Promise<{ default: LessonMarkdown }>;
}
