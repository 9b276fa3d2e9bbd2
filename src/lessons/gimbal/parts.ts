/** What `lesson.md` may name (see src/equations/lesson-text.ts): §4.1's three panels. */
import type { LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import { lockPanel, quaternionPanel, rPanel } from './equations';
import { schema, type GimbalState } from './state';

export const parts: LessonParts<GimbalState> = {
  defaults: defaultsOf(schema),
  panels: {
    r: (s) => [rPanel(s)],
    lock: (s) => [lockPanel(s)],
    quaternion: (s) => [quaternionPanel(s)],
  },
  live: {},
  controls: [],
  figures: [],
};
