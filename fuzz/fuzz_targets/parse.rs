//! Fuzz target: arbitrary bytes through the parser; whatever parses cleanly also goes through
//! the formatter, whose output must format to itself.

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let parsed = atamp_lang::parse_bytes(bytes);
    for error in &parsed.errors {
        assert!(error.span.start <= error.span.end && error.span.end <= bytes.len());
    }
    if parsed.has_errors() {
        return;
    }
    if let Ok(text) = std::str::from_utf8(bytes) {
        match atamp_lang::fmt::format(text) {
            Ok(formatted) => {
                let again = atamp_lang::fmt::format(&formatted).ok();
                assert_eq!(again.as_deref(), Some(formatted.as_str()), "fmt is not idempotent");
            }
            Err(error) => panic!("clean input failed to format: {error:?}"),
        }
    }
});
