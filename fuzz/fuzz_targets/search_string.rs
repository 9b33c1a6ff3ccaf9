//! Fuzz target: arbitrary bytes, where they are UTF-8, as a `--search` string through
//! `atamp_search::parse_search`; asserts no panic, and that an error's span lies within the
//! string and on character boundaries (the CLI underlines it).

#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    if let Err(error) = atamp_search::parse_search(text) {
        let span = &error.span;
        assert!(span.start <= span.end && span.end <= text.len(), "span {span:?} of {} bytes", text.len());
        assert!(
            text.is_char_boundary(span.start) && text.is_char_boundary(span.end),
            "span {span:?} splits a character"
        );
        assert!(error.code.starts_with("atamp::search::"), "code {}", error.code);
    }
});
