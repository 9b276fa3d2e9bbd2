/** What `lesson.md` may name (see src/equations/lesson-text.ts): §2.2's six panel groups. */
import type { LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import {
  eq2View,
  eq3View,
  eq4View,
  expandedProduct,
  generalProduct,
  geometricForms,
} from './equations';
import { schema, type CrossState } from './state';

export const parts: LessonParts<CrossState> = {
  defaults: defaultsOf(schema),
  panels: {
    product: (s) => [expandedProduct(s)],
    eq2: (s) => [eq2View(s)],
    eq3: (s) => [eq3View(s)],
    geometric: (s) => [geometricForms(s)],
    eq4: (s) => [eq4View(s)],
    general: (s) => [generalProduct(s)],
  },
  live: {},
  controls: [],
  figures: [],
};
