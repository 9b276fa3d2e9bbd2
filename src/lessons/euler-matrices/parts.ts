/**
 * What `lesson.md` may name (see src/equations/lesson-text.ts): §3.1's two groups of panels with
 * their inline controls and the paper's 180° example, §3.2's conventions (intrinsic = extrinsic
 * reversed, the swapped order) and proper Euler panels, and §3.3's comparison.
 */
import type { LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import {
  axisAnglePanels,
  axisPanels,
  comparisonPanels,
  conventionPanels,
  properEulerPanels,
} from './equations';
import { schema, type EulerState } from './state';

export const parts: LessonParts<EulerState> = {
  defaults: defaultsOf(schema),
  panels: {
    matrices: axisPanels,
    'axis-angle': axisAnglePanels,
    convention: conventionPanels,
    'proper-euler': properEulerPanels,
    comparison: comparisonPanels,
  },
  live: {},
  /** §3.1: θ for R_x, R_y, R_z; α and β for the axis–angle quaternion. */
  controls: ['matrices', 'axis-angle'],
  /** §3.1: the paper's 180° example, a static display with its check. */
  figures: ['example180'],
};
