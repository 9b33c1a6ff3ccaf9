//! How a bad `--search` string is reported: code, the string with the span underlined,
//! message and help, in the layout of atamp's other diagnostics.

use atamp_search::SpecError;

/// Prints `error` about `text` to stderr.
pub fn report_spec_error(text: &str, error: &SpecError) {
    let start = error.span.start.min(text.len());
    let end = error.span.end.clamp(start, text.len());
    // Spans from the parser fall on character boundaries; count by bytes if one ever does not.
    let column = text.get(..start).map_or(start, |before| before.chars().count()) + 1;
    let width = text.get(start..end).map_or(end - start, |span| span.chars().count()).max(1);
    eprintln!("error[{}]: {}", error.code, error.message);
    eprintln!("  --> --search:1:{column}");
    eprintln!("   |");
    eprintln!(" 1 | {text}");
    eprintln!("   | {}{}", " ".repeat(column - 1), "^".repeat(width));
    eprintln!("  help: {}", error.help);
}
