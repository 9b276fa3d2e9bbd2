/**
 * src/equations: pure functions from lesson state to TeX strings and live checks (no DOM, no
 * KaTeX). A lesson's `equations.ts` picks builders from here and hands their views to
 * `src/ui/equation-panel.ts`.
 */
export type { Check, CheckStatus, EquationForm, EquationView, PanelErratum } from './types';
export {
  DEFAULT_DIGITS,
  MINUS,
  ZERO_BELOW,
  angleTex,
  factor,
  formatPlain,
  magnitude,
  matCells,
  matTex,
  num,
  printsNegative,
  pureTex,
  quatParen,
  quatPlain,
  quatTex,
  residualText,
  term,
  vecTex,
} from './format';
export {
  TOLERANCE,
  checkResidual,
  matDistance,
  notApplicable,
  quatDistance,
  rotationDistance,
  vecDistance,
  worst,
} from './check';
export {
  STANDARD_UNITS,
  def201,
  eq1,
  table1,
  thm211,
  thm212,
  type Product,
  type TableExplanation,
  type Units,
} from './algebra';
export { asQuat, eq2, eq3, eq4, type QuatLike } from './cross-product';
export { thm221, thm222 } from './rotation';
export {
  axisAngleQuat,
  axisMatrix,
  lockedR,
  properEulerR,
  taitBryanR,
  type Axis,
} from './matrices';
export { eq5, eq6, shortestSlerp, takesLongArc } from './slerp';
export { LOCK_MARGIN_DEG, isLocked, lockedAnglesText } from './euler';
export {
  ERRATA,
  LESSON_PARAMS,
  deepLink,
  type ErratumEntry,
  type ErratumKind,
  type LessonId,
} from './errata';
export { ERRATA_COUNTS } from './errata-counts';
export type { Imaginary } from './forms';
export type { LessonMarkdown, LessonParts, LessonTextIds } from './lesson-text';
export { PLACEHOLDER_ATTRIBUTE } from './lesson-text';
