//! Typed lists: `a b - t c`, `?x ?y - (either t u) ?z`, and the groups of function signatures.

use std::iter::Peekable;

use super::tokens::{self, all, atom, cover, keyword_list};
use crate::ast::{AtomSkeleton, FunctionGroup, TypeRef, TypedGroup};
use crate::cst::Item;
use crate::span::Span;

/// `typed_names` or `typed_variables` over all of `items`, the rest of the list `within`: groups
/// of `read` items, each optionally followed by `- TYPE`. `None` when an item is neither (the
/// grammar would stop there and fail on the list's `)`).
pub(crate) fn typed_list<'i, T>(
    src: &str,
    within: &Item,
    items: impl Iterator<Item = &'i Item>,
    read: impl Fn(&str, &Item) -> Option<T>,
) -> Option<Vec<TypedGroup<T>>> {
    let mut items = items.peekable();
    let mut groups = Vec::new();
    while let Some(first) = items.next() {
        let mut group = vec![read(src, first)?];
        let mut last = first;
        while let Some(item) = items.peek() {
            let Some(value) = read(src, item) else { break };
            group.push(value);
            last = items.next()?;
        }
        let type_ = match items.peek() {
            Some(dash) if atom(src, dash) == Some("-") => {
                items.next();
                let written = items.next()?;
                last = written;
                Some(type_ref(src, written)?)
            }
            _ => None,
        };
        let untyped = type_.is_none();
        group.shrink_to_fit();
        groups.push(TypedGroup { items: group, type_, span: group_span(first, last, within, untyped) });
    }
    groups.shrink_to_fit();
    Some(groups)
}

/// `type_ref`: `(either T …)` or a name.
fn type_ref(src: &str, item: &Item) -> Option<TypeRef> {
    if item.children().is_some() {
        let names = keyword_list(src, item, "either")?;
        let types = all(names, |name| tokens::name(src, name))?;
        if types.is_empty() {
            return None;
        }
        return Some(TypeRef::Either { types, span: item.span });
    }
    tokens::name(src, item).map(TypeRef::Name)
}

/// `atom_skeleton`: `(NAME ?x - TYPE …)`.
pub(crate) fn atom_skeleton(src: &str, item: &Item) -> Option<AtomSkeleton> {
    let mut parts = tokens::list(item)?;
    let name = tokens::name(src, parts.next()?)?;
    let parameters = typed_list(src, item, parts, tokens::variable)?;
    Some(AtomSkeleton { name, parameters, span: item.span })
}

/// `function_group*` over `items`, the rest of the list `within`: signatures, each run
/// optionally followed by `- TYPE`.
pub(crate) fn function_groups<'i>(
    src: &str,
    within: &Item,
    items: impl Iterator<Item = &'i Item>,
) -> Option<Vec<FunctionGroup>> {
    let mut items: Peekable<_> = items.peekable();
    let mut groups = Vec::new();
    while let Some(first) = items.next() {
        let mut functions = vec![atom_skeleton(src, first)?];
        let mut last = first;
        while let Some(item) = items.peek() {
            if item.children().is_none() {
                break;
            }
            functions.push(atom_skeleton(src, item)?);
            last = items.next()?;
        }
        let value_type = match items.peek() {
            Some(dash) if atom(src, dash) == Some("-") => {
                items.next();
                let written = items.next()?;
                last = written;
                Some(tokens::name(src, written)?)
            }
            _ => None,
        };
        let span = group_span(first, last, within, value_type.is_none());
        functions.shrink_to_fit();
        groups.push(FunctionGroup { functions, value_type, span });
    }
    groups.shrink_to_fit();
    Some(groups)
}

/// A group's span as pest gives it: from its first item to its type; a group without a type
/// (always the list's last) also takes the spaces and comments after it, which pest skipped
/// before trying the type, up to the list's `)`.
fn group_span(first: &Item, last: &Item, within: &Item, untyped: bool) -> Span {
    if untyped {
        Span::new(first.span.start, within.span.end - 1)
    } else {
        cover(first, last)
    }
}
