//! Reading an executable's dynamic section: the shared libraries it loads. `tests/startup.rs`
//! holds `atamp` to loading no libtorch; `trainer/tests/links.rs` includes this file to hold
//! `atamp-train` to loading it.

use std::path::Path;

/// The `DT_NEEDED` entries of a little-endian ELF64 file: the shared libraries it loads.
pub fn needed_libraries(path: &Path) -> Vec<String> {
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

/// Whether `library` is part of libtorch or what only it loads.
pub fn is_libtorch(library: &str) -> bool {
    ["libtorch", "libc10", "libgomp", "libcuda", "libnvrtc"].iter().any(|prefix| library.starts_with(prefix))
}
