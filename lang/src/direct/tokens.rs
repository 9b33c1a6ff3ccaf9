//! The tokens of the tree as the grammar's atomic rules read them: names, variables, numbers,
//! keywords. A check here accepts an atom only when the rule would match the whole of it.

use crate::ast::{Name, Number, Term, Variable};
use crate::cst::{Item, ItemKind};
use crate::span::Span;

/// The text of `item` when it is an atom.
pub(crate) fn atom<'s>(src: &'s str, item: &Item) -> Option<&'s str> {
    match item.kind {
        ItemKind::Atom => src.get(item.span.start..item.span.end),
        _ => None,
    }
}

/// The children of a list that are not comments, or `None` when `item` is not a list.
pub(crate) fn list(item: &Item) -> Option<impl Iterator<Item = &Item> + Clone> {
    Some(item.children()?.iter().filter(|child| !child.is_comment()))
}

/// A list's children (without comments) after its head atom, when the head is `keyword`
/// (ignoring case, as the grammar's `^"…"` keywords do).
pub(crate) fn keyword_list<'i>(
    src: &str,
    item: &'i Item,
    keyword: &str,
) -> Option<impl Iterator<Item = &'i Item> + Clone> {
    let mut children = list(item)?;
    let head = atom(src, children.next()?)?;
    head.eq_ignore_ascii_case(keyword).then_some(children)
}

fn is_name_char(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'-' || b == b'_'
}

/// `name`: a letter, then letters, digits, `-` and `_`.
pub(crate) fn is_name(text: &str) -> bool {
    let bytes = text.as_bytes();
    bytes.first().is_some_and(u8::is_ascii_alphabetic) && bytes[1..].iter().all(|&b| is_name_char(b))
}

/// `qualified_name`: names joined by `/`.
pub(crate) fn is_qualified_name(text: &str) -> bool {
    text.split('/').all(is_name)
}

/// `number`, whole: an optional `-`, digits with an optional fraction, an optional exponent.
pub(crate) fn is_number(text: &str) -> bool {
    let bytes = text.as_bytes();
    let digits =
        |from: usize| bytes[from.min(bytes.len())..].iter().take_while(|b| b.is_ascii_digit()).count();
    let mut at = usize::from(bytes.first() == Some(&b'-'));
    let whole = digits(at);
    at += whole;
    if bytes.get(at) == Some(&b'.') {
        let fraction = digits(at + 1);
        if whole == 0 && fraction == 0 {
            return false;
        }
        at += 1 + fraction;
    } else if whole == 0 {
        return false;
    }
    if matches!(bytes.get(at), Some(b'e' | b'E')) {
        let sign = usize::from(matches!(bytes.get(at + 1), Some(b'+' | b'-')));
        let exponent = digits(at + 1 + sign);
        if exponent > 0 {
            at += 1 + sign + exponent;
        }
    }
    at == bytes.len()
}

/// A `name` atom.
pub(crate) fn name(src: &str, item: &Item) -> Option<Name> {
    let text = atom(src, item)?;
    is_name(text).then(|| Name::new(text.to_string(), item.span))
}

/// A `qualified_name` atom.
pub(crate) fn qualified_name(src: &str, item: &Item) -> Option<Name> {
    let text = atom(src, item)?;
    is_qualified_name(text).then(|| Name::new(text.to_string(), item.span))
}

/// A `variable` atom; its text leaves out the `?`.
pub(crate) fn variable(src: &str, item: &Item) -> Option<Variable> {
    let text = atom(src, item)?.strip_prefix('?')?;
    is_name(text).then(|| Variable::new(text.to_string(), item.span))
}

/// A `number` atom.
pub(crate) fn number(src: &str, item: &Item) -> Option<Number> {
    let text = atom(src, item)?;
    is_number(text).then(|| Number {
        value: text.parse().unwrap_or(f64::NAN),
        text: text.to_string(),
        span: item.span,
    })
}

/// `term`: a variable or a name, in that order.
pub(crate) fn term(src: &str, item: &Item) -> Option<Term> {
    match variable(src, item) {
        Some(variable) => Some(Term::Variable(variable)),
        None => name(src, item).map(Term::Name),
    }
}

/// The span from the start of `first` to the end of `last`.
pub(crate) fn cover(first: &Item, last: &Item) -> Span {
    Span::new(first.span.start, last.span.end)
}

/// Reads every item with `read` into a vector of exactly their number: collecting through
/// `Option` would grow it by doubling, and a large domain's tree is mostly short lists.
pub(crate) fn all<'i, T>(
    items: impl Iterator<Item = &'i Item> + Clone,
    mut read: impl FnMut(&'i Item) -> Option<T>,
) -> Option<Vec<T>> {
    let mut out = Vec::with_capacity(items.clone().count());
    for item in items {
        out.push(read(item)?);
    }
    Some(out)
}
