/**
 * What an equation builder returns: everything a panel shows, as data. Builders are pure functions
 * from lesson state to an {@link EquationView}; the panel (src/ui/equation-panel.ts) renders it.
 */

/** `holds`: |lhs − rhs| ≤ tolerance. `fails`: it is larger. `undefined`: the equation does not apply. */
export type CheckStatus = 'holds' | 'fails' | 'undefined';

/** The live check of one equation for the numbers on screen. */
export interface Check {
  readonly status: CheckStatus;
  /** |lhs − rhs| (Euclidean for quaternions and vectors, Frobenius for matrices). NaN when undefined. */
  readonly residual: number;
  /** The residual up to which the check counts as holding. */
  readonly tolerance: number;
  /** For `undefined`: why it does not apply, as plain text (`sin Ω = 0`). */
  readonly reason?: string;
}

/** One rendering of an equation: its symbolic form, the same with the live numbers, and its check. */
export interface EquationForm {
  /** TeX of the symbolic form (as in the paper, or corrected). */
  readonly symbolic: string;
  /** TeX of the same equation with the scene's numbers substituted. */
  readonly substituted: string;
  readonly check: Check;
}

/** A misprint of the paper that the panel can show "as printed". */
export interface PanelErratum {
  /** The ERRATA.md entry, `E6`. */
  readonly id: string;
  /** Inline TeX of what the paper prints, for the note "the paper prints …". */
  readonly printedNote: string;
  /** The printed form with the same live numbers; its check shows the misprint failing. */
  readonly printed: EquationForm;
}

export interface EquationView extends EquationForm {
  /** Stable id for DOM hooks, URLs and tests: `eq3`, `table1`, `s32-r`. */
  readonly id: string;
  /** The paper's label: `Eq 3`, `Table 1`, `Thm 2.1.1`, `§3.2 R`. */
  readonly label: string;
  /** A short title: `Cross product`. */
  readonly title: string;
  /** Preconditions and caveats from ERRATA.md, plain text (one sentence each). */
  readonly notes?: readonly string[];
  readonly erratum?: PanelErratum;
}
