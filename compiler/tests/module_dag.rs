//! The crate's files import each other as a DAG: shared types live in leaf modules.

#[path = "../../tests/support/module_dag.rs"]
mod module_dag;

#[test]
fn compiler_modules_form_a_dag() {
    let src = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let graph = module_dag::graph(&src);
    assert!(graph.len() > 10, "too few modules found under {}", src.display());
    assert_eq!(module_dag::cycles(&src), Vec::<String>::new());
}
