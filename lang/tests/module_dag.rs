//! The crate's files import each other as a DAG: shared types live in leaf modules.

#[path = "../../tests/support/module_dag.rs"]
mod module_dag;

#[test]
fn lang_modules_form_a_dag() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = module_dag::graph(&src);
    assert!(graph.len() > 10, "too few modules found under {}", src.display());
    assert_eq!(module_dag::cycles(&src), Vec::<String>::new());
}

#[test]
fn a_cycle_between_two_files_is_found() {
    let dir = std::env::temp_dir().join(format!("atamp-module-dag-{}", std::process::id()));
    std::fs::create_dir_all(dir.join("a")).unwrap();
    std::fs::write(dir.join("lib.rs"), "//! root\npub mod a;\npub mod b;\npub use a::X;\n").unwrap();
    std::fs::write(dir.join("a.rs"), "//! a\nmod inner;\npub use inner::Y;\nuse crate::b::{self, Z};\n")
        .unwrap();
    std::fs::write(dir.join("a/inner.rs"), "//! inner\nuse super::super::b::Z;\n").unwrap();
    std::fs::write(
        dir.join("b.rs"),
        "//! b\npub struct Z;\nfn f() { crate::a::g(); }\n#[cfg(test)]\nmod tests { use crate::c; }\n",
    )
    .unwrap();
    let cycles = module_dag::cycles(&dir);
    std::fs::remove_dir_all(&dir).unwrap();
    assert_eq!(cycles, ["a -> b -> a"]);
}
