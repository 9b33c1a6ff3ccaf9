//! Start-up without libtorch: the `atamp` binary's dynamic section names no libtorch library
//! (only `atamp-train`, which `atamp train` runs, links it), and `atamp train` reaches the trainer
//! with its arguments as given.

mod support;

use std::path::Path;

use support::cli::{atamp, text};

/// The `DT_NEEDED` entries of a little-endian ELF64 file: the shared libraries it loads.
fn needed_libraries(path: &Path) -> Vec<String> {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[..4], b"\x7fELF", "{} is not an ELF file", path.display());
    assert_eq!((bytes[4], bytes[5]), (2, 1), "expected a little-endian ELF64 file");
    let u16_at = |at: usize| u16::from_le_bytes([bytes[at], bytes[at + 1]]) as usize;
    let u64_at = |at: usize| {
        let mut word = [0u8; 8];
        word.copy_from_slice(&bytes[at..at + 8]);
        u64::from_le_bytes(word)
    };
    let (phoff, phentsize, phnum) = (u64_at(0x20) as usize, u16_at(0x36), u16_at(0x38));
    let headers: Vec<(u32, u64, u64, u64)> = (0..phnum)
        .map(|i| {
            let at = phoff + i * phentsize;
            let kind = u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
            // p_offset, p_vaddr, p_filesz
            (kind, u64_at(at + 8), u64_at(at + 16), u64_at(at + 32))
        })
        .collect();
    const PT_LOAD: u32 = 1;
    const PT_DYNAMIC: u32 = 2;
    let file_offset = |address: u64| -> usize {
        headers
            .iter()
            .find(|(kind, _, vaddr, size)| *kind == PT_LOAD && (*vaddr..vaddr + size).contains(&address))
            .map(|(_, offset, vaddr, _)| (address - vaddr + offset) as usize)
            .unwrap()
    };
    let Some(&(_, dynamic, _, size)) = headers.iter().find(|(kind, ..)| *kind == PT_DYNAMIC) else {
        return Vec::new(); // Linked statically: it needs nothing.
    };
    let entries: Vec<(u64, u64)> = (0..size as usize / 16)
        .map(|i| (u64_at(dynamic as usize + 16 * i), u64_at(dynamic as usize + 16 * i + 8)))
        .collect();
    const DT_NEEDED: u64 = 1;
    const DT_STRTAB: u64 = 5;
    let strings = file_offset(entries.iter().find(|(tag, _)| *tag == DT_STRTAB).unwrap().1);
    entries
        .iter()
        .filter(|(tag, _)| *tag == DT_NEEDED)
        .map(|&(_, name)| {
            let start = strings + name as usize;
            let end = start + bytes[start..].iter().position(|&b| b == 0).unwrap();
            String::from_utf8_lossy(&bytes[start..end]).into_owned()
        })
        .collect()
}

fn is_libtorch(library: &str) -> bool {
    ["libtorch", "libc10", "libgomp", "libcuda", "libnvrtc"].iter().any(|prefix| library.starts_with(prefix))
}

#[test]
fn atamp_needs_no_libtorch_and_the_trainer_does() {
    let atamp = needed_libraries(Path::new(env!("CARGO_BIN_EXE_atamp")));
    assert!(atamp.iter().any(|l| l.starts_with("libc.so")), "{atamp:?}");
    assert!(!atamp.iter().any(|l| is_libtorch(l)), "atamp loads libtorch: {atamp:?}");
    // The check reads real dynamic sections: the trainer's names libtorch.
    let trainer = needed_libraries(Path::new(env!("CARGO_BIN_EXE_atamp-train")));
    assert!(trainer.iter().any(|l| l.starts_with("libtorch")), "{trainer:?}");
}

#[test]
fn atamp_train_runs_the_trainer_with_its_arguments() {
    let output = atamp(&["train", "--help"]);
    assert_eq!(output.status.code(), Some(0));
    let help = text(&output.stdout);
    assert!(help.contains("--epochs") && help.contains("--raw-labels"), "{help}");
    let output = atamp(&["train", "no/such/data", "--domain", "no/such/domain", "--out", "m.safetensors"]);
    assert_eq!(output.status.code(), Some(30));
    // A trainer that is not there is an internal error naming it, never a panic.
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_atamp"))
        .args(["train", "data", "--domain", "d", "--out", "m"])
        .env("ATAMP_TRAIN", "/no/such/atamp-train")
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(40));
    let err = text(&output.stderr);
    assert!(err.contains("error[atamp::train::trainer]") && err.contains("/no/such/atamp-train"), "{err}");
}
