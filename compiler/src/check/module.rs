//! Checking a `(define (module …) …)`: every word of every builtin's signature is a kind, every
//! width is one, and no builtin is declared twice. The embedded stdlib's modules are checked by
//! the same code in a test, so a broken declaration never ships.

use atamp_lang::ast;

use super::reporter::Reporter;
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::stdlib::{kinds_of, width_of, Kind};

/// Checks one module definition.
pub fn check_module(module: &ast::Module, reporter: &mut Reporter<'_>) {
    let mut names: Vec<String> = Vec::new();
    for builtin in &module.builtins {
        let key = builtin.signature.name.key().to_string();
        if names.contains(&key) {
            reporter.error(
                CompileErrorKind::Duplicate {
                    kind: NameKind::Builtin,
                    name: builtin.signature.name.text.clone(),
                },
                builtin.signature.name.span,
            );
        }
        names.push(key);
        for group in &builtin.signature.parameters {
            if let Err(word) = kinds_of(group.type_.as_ref()) {
                reporter.error(
                    CompileErrorKind::InvalidSignature { detail: format!("`{}` is not a kind", word.text) },
                    word.span,
                );
            }
        }
        if let Some(result) = &builtin.result {
            if Kind::from_word(result.key()).is_none() {
                reporter.error(
                    CompileErrorKind::InvalidSignature { detail: format!("`{}` is not a kind", result.text) },
                    result.span,
                );
            }
        }
        if let Some(width) = &builtin.width {
            if width_of(width).is_none() {
                reporter.error(
                    CompileErrorKind::InvalidSignature {
                        detail: "this width is not a whole number above 0, `classes` or `pose`".into(),
                    },
                    width.span(),
                );
            }
        }
    }
}
