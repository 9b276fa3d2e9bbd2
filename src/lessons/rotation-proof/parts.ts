import type { LessonParts } from '../../equations';
export const parts: LessonParts<unknown> = {
  defaults: {},
  panels: {},
  live: {},
  controls: [],
  figures: [],
};
