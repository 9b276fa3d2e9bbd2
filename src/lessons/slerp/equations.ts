/**
 * The slerp lesson's equation panels: Eq 5 (Shoemake's form) and Eq 6 (`(q1 q0⁻¹)^t q0`), both with
 * the keys exactly as given (the literal forms, no flip) at the current t, each with its live check
 * against the other.
 */
import { eq5, eq6, type EquationView } from '../../equations';
import type { SlerpState } from './state';

export const eq5Panel = (s: SlerpState): EquationView[] => [eq5(s.q0, s.q1, s.t)];
export const eq6Panel = (s: SlerpState): EquationView[] => [eq6(s.q0, s.q1, s.t)];
