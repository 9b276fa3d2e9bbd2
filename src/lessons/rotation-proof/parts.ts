/**
 * What `lesson.md` may name (see src/equations/lesson-text.ts): §2.2's panels (Thm 2.2.1 on r and
 * on any typed p, Thm 2.2.2, one per case of its proof, and λr with r⁻¹ and r* for erratum P7),
 * the live values of the non-pure switch, the boxes for the typed quaternion and for λ, and the
 * double-cover plot.
 */
import { formatPlain, type LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import {
  angleResidual,
  case1View,
  case2View,
  case3View,
  lengthResidual,
  polarAnyView,
  polarView,
  rNorm2,
  scaledView,
  theoremView,
} from './equations';
import { fromParams, schema, type ProofState } from './state';

export const parts: LessonParts<ProofState> = {
  defaults: fromParams(defaultsOf(schema)),
  panels: {
    polar: (s) => [polarView(s)],
    polarAny: (s) => [polarAnyView(s)],
    theorem: (s) => [theoremView(s)],
    case1: (s) => [case1View(s)],
    case2: (s) => [case2View(s)],
    case3: (s) => [case3View(s)],
    scale: (s) => [scaledView(s)],
  },
  live: {
    rNorm2: (s) => formatPlain(rNorm2(s), 4),
    lengthResidual: (s) => formatPlain(lengthResidual(s), 3),
    angleResidual: (s) => {
      const d = angleResidual(s);
      return d === null ? 'not measurable (q lies along u)' : `${formatPlain(d, 3)}°`;
    },
  },
  controls: ['polar', 'walk', 'scale'],
  figures: ['cover'],
};
