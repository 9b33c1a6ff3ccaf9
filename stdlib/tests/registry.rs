//! The registry and the `.atamp` declarations name the same builtins, in the same modules.

use std::collections::BTreeSet;

#[test]
fn every_declared_builtin_has_an_implementation_and_vice_versa() {
    let declared: BTreeSet<(String, String)> = atamp_compiler::stdlib::stdlib()
        .builtins
        .iter()
        .map(|(name, signature)| (name.clone(), signature.module.clone()))
        .collect();
    let implemented: BTreeSet<(String, String)> =
        atamp_stdlib::registry().iter().map(|b| (b.name.to_string(), b.module.to_string())).collect();
    let missing: Vec<_> = declared.difference(&implemented).collect();
    let undeclared: Vec<_> = implemented.difference(&declared).collect();
    assert!(missing.is_empty(), "declared without implementation: {missing:?}");
    assert!(undeclared.is_empty(), "implemented without declaration: {undeclared:?}");
    assert_eq!(atamp_stdlib::registry().len(), declared.len(), "a builtin is registered twice");
}

#[test]
fn builtins_are_found_with_or_without_the_prefix() {
    assert_eq!(atamp_stdlib::find("std/blocks-route").map(|b| b.name), Some("std/blocks-route"));
    assert_eq!(atamp_stdlib::find("Blocks-Route").map(|b| b.name), Some("std/blocks-route"));
    assert!(atamp_stdlib::find("std/teleport").is_none());
}

#[test]
fn no_builtin_imports_the_registry() -> Result<(), Box<dyn std::error::Error>> {
    // The registry imports every builtin; a builtin that imported it back would make a cycle, so
    // what both need (the call's `Context`) lives in its own leaf module.
    // Builtins' own submodules (as `grid/`) are builtins' code too.
    let mut folders = vec![std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src/builtins")];
    let mut checked = 0;
    while let Some(folder) = folders.pop() {
        for entry in std::fs::read_dir(&folder)? {
            let path = entry?.path();
            if path.is_dir() {
                folders.push(path);
                continue;
            }
            let text = std::fs::read_to_string(&path)?;
            assert!(!text.contains("crate::registry"), "{} imports the registry", path.display());
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} builtin files found");
    Ok(())
}
