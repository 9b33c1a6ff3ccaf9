//! The crate's reason to exist: planning reads model files through it without linking
//! libtorch, so none of its dependencies may be tch, torch-sys or atamp-learn (which links both).

use crate::support::TestResult;

/// The names of the crate's dependencies of every kind, read from its own Cargo.toml: the keys
/// of each `[…dependencies]` table (`[dependencies]`, `[dev-dependencies]`,
/// `[build-dependencies]`, `[target.….dependencies]`).
fn dependency_names(manifest: &str) -> Vec<String> {
    let mut names = Vec::new();
    let mut in_dependencies = false;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            in_dependencies = line.trim_matches(|c| c == '[' || c == ']').ends_with("dependencies");
        } else if in_dependencies && !line.is_empty() && !line.starts_with('#') {
            if let Some((key, _)) = line.split_once('=') {
                names.push(key.trim().split('.').next().unwrap_or_default().trim_matches('"').to_owned());
            }
        }
    }
    names
}

#[test]
fn the_crate_does_not_depend_on_libtorch() -> TestResult {
    let manifest = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))?;
    let names = dependency_names(&manifest);
    // The reader itself must see the dependencies, or the check below checks nothing.
    assert!(names.iter().any(|name| name == "safetensors"), "no dependencies read: {names:?}");
    for name in &names {
        let forbidden = name == "tch" || name.contains("torch") || name == "atamp-learn";
        assert!(!forbidden, "atamp-estimator depends on `{name}`, which links libtorch");
    }
    Ok(())
}

#[test]
fn the_reader_sees_every_kind_of_dependency() {
    let manifest = "[package]\nname = \"x\"\n[dependencies]\nserde.workspace = true\n\
                    [target.'cfg(unix)'.dependencies]\ntorch-sys = \"1\"\n[dev-dependencies]\n\
                    # a comment\ntch = { version = \"1\" }\n[lints]\nworkspace = true\n";
    assert_eq!(dependency_names(manifest), ["serde", "torch-sys", "tch"]);
}
