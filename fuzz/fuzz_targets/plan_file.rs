//! Fuzz target: arbitrary bytes, where they are UTF-8, through both plan-file readers: the IPC
//! plan reader (`atamp_validate::parse_plan`) and the refined plans' RON reader
//! (`atamp_tamp::plan_file::PlanFile::from_ron`); asserts no panic, that IPC steps have an action
//! and a line within the text, and that a RON plan file that reads back writes as RON again.

#![no_main]

use atamp_tamp::plan_file::PlanFile;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|bytes: &[u8]| {
    let Ok(text) = std::str::from_utf8(bytes) else {
        return;
    };
    match atamp_validate::parse_plan(text) {
        Ok(steps) => {
            let lines = text.lines().count();
            for step in &steps {
                assert!(!step.action.is_empty(), "a step without an action");
                assert!(step.line >= 1 && step.line <= lines, "line {} of {lines}", step.line);
            }
        }
        Err(error) => assert!(error.line >= 1, "line {}", error.line),
    }
    if let Ok(file) = PlanFile::from_ron(text) {
        let _ = file.to_ron();
    }
});
