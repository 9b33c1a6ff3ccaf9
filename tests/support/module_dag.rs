//! The module graph of a crate, read from its source: an edge for every `use crate::…`,
//! `use super::…` and inline `crate::…` path from one file to another, and the cycles in it.
//!
//! Shared types belong in leaf modules, so that a crate's files import each other as a DAG (a
//! cycle between two files means a type is in the wrong one). Any crate's tests can include this
//! file with `#[path]` and call [`cycles`] on their `src` folder.

#![allow(dead_code)]

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The crate's modules by path (`["check", "domain"]` for `src/check/domain.rs`; `[]` for the
/// crate root), each with the modules its code refers to.
pub type Graph = BTreeMap<Vec<String>, Vec<Vec<String>>>;

/// Every cycle of the module graph of the crate whose sources are in `src`, each as the module
/// names along it (`check -> imports -> check`). Empty when the imports form a DAG.
pub fn cycles(src: &Path) -> Vec<String> {
    let graph = graph(src);
    let mut found = Vec::new();
    let mut state: BTreeMap<&Vec<String>, u8> = BTreeMap::new();
    for start in graph.keys() {
        let mut path = Vec::new();
        visit(&graph, start, &mut state, &mut path, &mut found);
    }
    found
}

/// Depth-first search colouring modules grey (1) on the path and black (2) when done; an edge to a
/// grey module closes a cycle.
fn visit<'g>(
    graph: &'g Graph,
    module: &'g Vec<String>,
    state: &mut BTreeMap<&'g Vec<String>, u8>,
    path: &mut Vec<&'g Vec<String>>,
    found: &mut Vec<String>,
) {
    match state.get(module) {
        Some(2) => return,
        Some(1) => {
            let from = path.iter().position(|m| *m == module).unwrap_or(0);
            let names: Vec<String> = path[from..].iter().chain([&module]).map(|m| display(m)).collect();
            found.push(names.join(" -> "));
            return;
        }
        _ => {}
    }
    state.insert(module, 1);
    path.push(module);
    for target in graph.get(module).into_iter().flatten() {
        if let Some((key, _)) = graph.get_key_value(target) {
            visit(graph, key, state, path, found);
        }
    }
    path.pop();
    state.insert(module, 2);
}

fn display(module: &[String]) -> String {
    if module.is_empty() {
        "crate".to_string()
    } else {
        module.join("::")
    }
}

/// The module graph of the crate in `src`.
pub fn graph(src: &Path) -> Graph {
    let mut files = Vec::new();
    rust_files(src, &mut files);
    let modules: Vec<Vec<String>> = files.iter().map(|file| module_of(src, file)).collect();
    let mut graph = Graph::new();
    for (file, module) in files.iter().zip(&modules) {
        let text = std::fs::read_to_string(file).unwrap_or_default();
        let mut targets: Vec<Vec<String>> = referenced_paths(&text, module)
            .into_iter()
            .filter_map(|path| resolve(&path, &modules))
            .filter(|target| target != module)
            .collect();
        targets.sort();
        targets.dedup();
        graph.insert(module.clone(), targets);
    }
    graph
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else { return };
    let mut entries: Vec<PathBuf> = entries.flatten().map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// `src/check/domain.rs` is `["check", "domain"]`; `lib.rs`, `main.rs` and `mod.rs` name their
/// folder.
fn module_of(src: &Path, file: &Path) -> Vec<String> {
    let relative = file.strip_prefix(src).unwrap_or(file).with_extension("");
    let mut parts: Vec<String> =
        relative.components().map(|c| c.as_os_str().to_string_lossy().into_owned()).collect();
    if parts.len() == 1 && matches!(parts[0].as_str(), "lib" | "main")
        || parts.last().is_some_and(|p| p == "mod")
    {
        parts.pop();
    }
    parts
}

/// The absolute paths (from the crate root) that a file's code refers to. The file's code stops at
/// its `#[cfg(test)]` module, whose `super` is the file itself. Re-exports of the module's own
/// children (`pub use child::Item`, how a parent presents its folder) are not edges: the child is
/// part of the parent.
fn referenced_paths(text: &str, module: &[String]) -> Vec<Vec<String>> {
    let code: String = text
        .lines()
        .take_while(|line| !line.trim_start().starts_with("#[cfg(test)]"))
        .map(|line| match line.find("//") {
            Some(at) => &line[..at],
            None => line,
        })
        .collect::<Vec<_>>()
        .join("\n");
    let mut paths = Vec::new();
    for statement in use_statements(&code) {
        let is_pub = statement.starts_with("pub");
        let body = statement.find("use ").map_or("", |at| statement[at + 4..].trim());
        for path in expand(body) {
            let Some(absolute) = absolute(&path, module) else { continue };
            let child_of_self = absolute.len() > module.len() && absolute.starts_with(module);
            if is_pub && child_of_self {
                continue;
            }
            paths.push(absolute);
        }
    }
    // Inline paths such as `crate::shapes::shape_of(…)` in expressions.
    for (at, _) in code.match_indices("crate::") {
        let preceded_by_word = code[..at].chars().last().is_some_and(|c| c.is_alphanumeric() || c == '_');
        if preceded_by_word {
            continue;
        }
        let rest: String =
            code[at..].chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':').collect();
        if let Some(absolute) = absolute(&rest.split("::").map(str::to_string).collect::<Vec<_>>(), module) {
            paths.push(absolute);
        }
    }
    paths
}

/// The `use` statements of `code`, each whole (from `use` or `pub … use` to its `;`).
fn use_statements(code: &str) -> Vec<String> {
    let mut statements = Vec::new();
    let mut current: Option<String> = None;
    for line in code.lines() {
        let trimmed = line.trim();
        if current.is_none() {
            let starts = trimmed.starts_with("use ")
                || (trimmed.starts_with("pub") && trimmed.contains(" use ") && !trimmed.contains('='));
            if !starts {
                continue;
            }
            current = Some(String::new());
        }
        if let Some(statement) = current.as_mut() {
            statement.push_str(trimmed);
            statement.push(' ');
            if trimmed.ends_with(';') {
                statements.push(statement.trim().trim_end_matches(';').trim().to_string());
                current = None;
            }
        }
    }
    statements
}

/// `a::{b, c::{d, e}}` as the paths `a::b`, `a::c::d`, `a::c::e`, each split into segments.
fn expand(tree: &str) -> Vec<Vec<String>> {
    let tree = tree.trim();
    let Some(open) = tree.find('{') else {
        let path = tree.split(" as ").next().unwrap_or(tree).trim();
        return vec![path.split("::").map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect()];
    };
    let prefix: Vec<String> =
        tree[..open].split("::").map(|s| s.trim().to_string()).filter(|s| !s.is_empty()).collect();
    let inner = tree[open + 1..].trim_end().trim_end_matches('}');
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0usize, 0usize);
    for (i, c) in inner.char_indices() {
        match c {
            '{' => depth += 1,
            '}' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                parts.push(&inner[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&inner[start..]);
    parts
        .into_iter()
        .filter(|part| !part.trim().is_empty())
        .flat_map(expand)
        .map(|tail| prefix.iter().cloned().chain(tail).collect())
        .collect()
}

/// A path's segments from the crate root, or `None` for another crate's path.
fn absolute(path: &[String], module: &[String]) -> Option<Vec<String>> {
    let first = path.first()?;
    let rest = &path[1..];
    match first.as_str() {
        "crate" => Some(rest.to_vec()),
        "self" => Some(module.iter().cloned().chain(rest.iter().cloned()).collect()),
        "super" => {
            let mut base = module.to_vec();
            base.pop();
            let mut rest = rest;
            while rest.first().is_some_and(|s| s == "super") {
                base.pop();
                rest = &rest[1..];
            }
            Some(base.into_iter().chain(rest.iter().cloned()).collect())
        }
        _ => None,
    }
}

/// The longest prefix of `path` that is one of the crate's modules (the root when none is).
fn resolve(path: &[String], modules: &[Vec<String>]) -> Option<Vec<String>> {
    (0..=path.len()).rev().map(|n| path[..n].to_vec()).find(|prefix| modules.contains(prefix))
}
