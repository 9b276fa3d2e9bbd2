/**
 * What `lesson.md` may name (see src/equations/lesson-text.ts): §2.2's five panels, Thm 2.2.1,
 * Thm 2.2.2 and one per case of its proof.
 */
import type { LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import { case1View, case2View, case3View, polarView, theoremView } from './equations';
import { schema, type ProofState } from './state';

export const parts: LessonParts<ProofState> = {
  defaults: defaultsOf(schema),
  panels: {
    polar: (s) => [polarView(s)],
    theorem: (s) => [theoremView(s)],
    case1: (s) => [case1View(s)],
    case2: (s) => [case2View(s)],
    case3: (s) => [case3View(s)],
  },
  live: {},
  controls: [],
  figures: [],
};
