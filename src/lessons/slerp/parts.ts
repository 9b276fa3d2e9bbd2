/**
 * What `lesson.md` may name (see src/equations/lesson-text.ts): §4.2.1's two panels, the live
 * numbers and sentences of the text, and the box for the MATLAB listing.
 */
import type { LessonParts } from '../../equations';
import { eq5Panel, eq6Panel, liveText } from './equations';
import { DEFAULT_STATE, type SlerpState } from './state';

export const parts: LessonParts<SlerpState> = {
  defaults: DEFAULT_STATE,
  panels: { eq5: eq5Panel, eq6: eq6Panel },
  live: liveText,
  controls: ['matlab'],
  figures: [],
};
