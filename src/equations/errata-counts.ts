/**
 * How many entries of each kind the errata list holds, for pages that mention the count without
 * loading the list itself (the home page is 15 KB). tests/equations/errata.test.ts keeps these
 * equal to ERRATA's.
 */
export const ERRATA_COUNTS = { wrong: 14, typo: 5, precondition: 9, matlab: 2 } as const;
