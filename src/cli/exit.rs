//! Exit codes, in documented blocks (the book's CLI reference lists them): 0 success,
//! 1 `fmt --check` found a file to reformat, 30–39 bad input, 40+ internal errors.

/// Success.
pub const SUCCESS: i32 = 0;
/// `atamp fmt --check` found at least one file that would change.
pub const WOULD_REFORMAT: i32 = 1;
/// At least one error-level diagnostic (a file that cannot be read counts as one).
pub const BAD_INPUT: i32 = 30;
/// atamp caught itself about to do something wrong, such as a formatter output that would not
/// mean the same as its input. Nothing was written.
pub const INTERNAL: i32 = 40;
