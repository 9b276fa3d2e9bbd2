/**
 * What `lesson.md` may name (see src/equations/lesson-text.ts): §2 and §2.1's panels in the
 * paper's order, the two live values the prose quotes (ij worked out, and how many pairs of Q8
 * commute), the boxes for the ij = k walk and the "multiply this entry" button, and the figures
 * for Table 1 and Q8.
 */
import { quatPlain, thm212, type LessonParts } from '../../equations';
import { defaultsOf } from '../../ui/url-state';
import {
  additionView,
  commuteView,
  conjugateView,
  defView,
  eq1View,
  ijSteps,
  propertiesView,
  tableView,
} from './equations';
import { Q8, commutingPairsInQ8, schema, type AlgebraState } from './state';

/** ij, ijk and k² multiplied out by the math module (the same for every state). */
const IJ_TEXT = ((): string => {
  const { ij, ijk, kk } = ijSteps();
  return `${quatPlain(ij, 0)} (ijk = ${quatPlain(ijk, 0)}, k² = ${quatPlain(kk, 0)})`;
})();

/** How many ordered pairs of Q8 commute, counted once: it does not depend on the state. */
const Q8_TEXT = `${commutingPairsInQ8()} of the ${Q8.length * Q8.length}`;

export const parts: LessonParts<AlgebraState> = {
  defaults: defaultsOf(schema),
  panels: {
    def: (s) => [defView(s)],
    addition: (s) => [additionView(s)],
    eq1: () => [eq1View()],
    table1: (s) => [tableView(s)],
    commute: (s) => [commuteView(s)],
    properties: (s) => [propertiesView(s)],
    conjugate: (s) => [conjugateView(s)],
    thm212: () => [thm212()],
  },
  live: {
    ij: () => IJ_TEXT,
    q8: () => Q8_TEXT,
  },
  controls: ['derive', 'try'],
  figures: ['table1', 'q8'],
};
