//! Exit codes, in documented blocks (the book's CLI reference lists them): 0 success,
//! 1 `fmt --check` (or `eval --report-only --check`) found a file to rewrite, 10–19 proven
//! unsolvable, 20–29 resource limits, 30–39 bad input, 40+ internal errors.

/// Success.
pub const SUCCESS: i32 = 0;
/// `atamp fmt --check` found at least one file that would change (and `atamp eval --report-only
/// --check` a results file or report that the trials would change).
pub const WOULD_REFORMAT: i32 = 1;
/// The command line is malformed (clap's own usage errors exit with it too).
pub const USAGE: i32 = 2;
/// The goal cannot be reached even ignoring deletes: unsolvable before search.
pub const UNSOLVABLE: i32 = 10;
/// The search expanded every reachable state without reaching the goal.
pub const SEARCH_EXHAUSTED: i32 = 11;
/// Refinement could not carry out a step and nothing it can observe says why (`atamp run`).
pub const REFINEMENT_FAILED: i32 = 12;
/// The time limit ran out.
pub const TIME_LIMIT: i32 = 20;
/// The memory limit ran out.
pub const MEMORY_LIMIT: i32 = 21;
/// Refinement used up its skeletons (`atamp run --skeletons`).
pub const SKELETON_LIMIT: i32 = 22;
/// At least one error-level diagnostic (a file that cannot be read counts as one).
pub const BAD_INPUT: i32 = 30;
/// A plan given to `atamp validate` is not valid (or not a plan file).
pub const INVALID_PLAN: i32 = 31;
/// atamp caught itself about to do something wrong, such as a formatter output that would not
/// mean the same as its input. Nothing was written.
pub const INTERNAL: i32 = 40;
/// A plan the search found failed validation; it was not printed.
pub const INTERNAL_INVALID_PLAN: i32 = 41;
