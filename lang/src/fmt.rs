//! The canonical formatter: prints the lossless tree back with one layout, keeping every comment
//! and (collapsed to one) every blank line, and never changing a token.
//!
//! Layout: a list that fits in [`WIDTH`] columns and holds no comment stays on one line;
//! otherwise its head (and, for `define`, `:action`, quantifiers and the like, the word after
//! it) stays on the opening line and every other element starts a line indented two spaces
//! more than the line the list opened on. Inside a broken list, runs of plain atoms are packed
//! (`a b c - type` stays one line) and a `:key` keeps its value on its line. The result is
//! checked before it is returned: it must parse to the same tree with the same comments.

use crate::cst::{Item, ItemKind, Tree};
use crate::diagnostic::ParseError;
use crate::fold::fold;

/// The line width the formatter fills to.
pub const WIDTH: usize = 100;

/// Why a file could not be formatted.
#[derive(Debug)]
pub enum FormatError {
    /// The file has syntax errors; it is left as it is.
    Syntax(Vec<ParseError>),
    /// The formatted text would not mean the same as the input: a bug in the formatter, caught
    /// before any file is written.
    NotPreserved(String),
}

/// Formats `src`, or says why it cannot.
pub fn format(src: &str) -> Result<String, FormatError> {
    let parsed = crate::parse(src);
    if parsed.has_errors() {
        return Err(FormatError::Syntax(parsed.errors));
    }
    let output = print_tree(src, &parsed.tree);
    let reparsed = crate::parse(&output);
    if reparsed.has_errors() {
        return Err(FormatError::NotPreserved(format!("output does not parse: {:?}", reparsed.errors)));
    }
    if reparsed.file != parsed.file {
        return Err(FormatError::NotPreserved("output parses to a different tree".into()));
    }
    let (before, after) = (count_comments(&parsed.tree.items), count_comments(&reparsed.tree.items));
    if before != after {
        return Err(FormatError::NotPreserved(format!("{before} comments became {after}")));
    }
    Ok(output)
}

/// The number of comments anywhere in `items`.
pub fn count_comments(items: &[Item]) -> usize {
    items
        .iter()
        .map(|item| match &item.kind {
            ItemKind::Comment { .. } => 1,
            ItemKind::List(children) => count_comments(children),
            _ => 0,
        })
        .sum()
}

/// Prints a tree in canonical layout.
pub fn print_tree(src: &str, tree: &Tree) -> String {
    let mut printer = Printer { src, out: String::new(), line_indent: 0, line_start: 0 };
    let mut previous: Option<&Item> = None;
    for item in &tree.items {
        if let Some(prev) = previous {
            let trailing = matches!(item.kind, ItemKind::Comment { trailing: true });
            if trailing {
                printer.out.push(' ');
            } else {
                let both_forms = !prev.is_comment() && !item.is_comment();
                printer.newline(0, item.blank_before || both_forms);
            }
        }
        printer.item(item);
        previous = Some(item);
    }
    if !printer.out.is_empty() {
        printer.out.push('\n');
    }
    printer.out
}

/// Heads whose next element stays on the opening line: `(define (domain d)`, `(:action move`,
/// `(forall (?x - t)`.
const TWO_WORD_HEADS: &[&str] = &[
    "define", "forall", "exists", "when", ":action", ":derived", ":test", ":observe", ":task", ":nodes",
    ":edges", ":place", ":region", ":shape", ":sampler", ":robot", ":builtin",
];

/// Heads whose lists always break, since keyword forms read better one key a line.
const ALWAYS_BROKEN: &[&str] =
    &["define", ":action", ":sampler", ":task", ":place", ":nodes", ":edges", ":builtin"];

/// Heads of typed lists, which break when they hold more than one typed group, one group a line.
const TYPED_LISTS: &[&str] = &[":types", ":constants", ":objects"];

struct Printer<'s> {
    src: &'s str,
    out: String,
    /// Indentation of the line being written.
    line_indent: usize,
    /// Byte offset in `out` where the current line starts.
    line_start: usize,
}

impl Printer<'_> {
    fn text(&self, item: &Item) -> &str {
        self.src.get(item.span.start..item.span.end).unwrap_or_default()
    }

    /// The current column, in characters.
    fn column(&self) -> usize {
        self.out[self.line_start..].chars().count()
    }

    fn newline(&mut self, indent: usize, blank: bool) {
        if blank {
            self.out.push('\n');
        }
        self.out.push('\n');
        self.line_start = self.out.len();
        self.out.extend(std::iter::repeat_n(' ', indent));
        self.line_indent = indent;
    }

    /// The width of `item` on one line, or `None` if it holds a comment.
    fn flat_width(&self, item: &Item) -> Option<usize> {
        match &item.kind {
            ItemKind::Atom | ItemKind::Str => Some(self.text(item).chars().count()),
            ItemKind::Comment { .. } => None,
            ItemKind::List(children) => {
                let mut width = 2 + children.len().saturating_sub(1);
                for child in children {
                    width += self.flat_width(child)?;
                }
                Some(width)
            }
        }
    }

    fn item(&mut self, item: &Item) {
        match &item.kind {
            ItemKind::Atom | ItemKind::Str => {
                let text = self.text(item).to_string();
                self.out.push_str(&text);
            }
            ItemKind::Comment { .. } => {
                let text = self.text(item).trim_end().to_string();
                self.out.push_str(&text);
            }
            ItemKind::List(children) => self.list(children, item),
        }
    }

    fn head(&self, children: &[Item]) -> Option<String> {
        children.first().filter(|c| matches!(c.kind, ItemKind::Atom)).map(|c| fold(self.text(c)).into_owned())
    }

    fn list(&mut self, children: &[Item], item: &Item) {
        let head = self.head(children);
        let several_groups = || children.iter().filter(|c| self.text(c) == "-").count() > 1;
        let forced = head
            .as_deref()
            .is_some_and(|h| ALWAYS_BROKEN.contains(&h) || (TYPED_LISTS.contains(&h) && several_groups()));
        if !forced {
            if let Some(width) = self.flat_width(item) {
                if self.column() + width <= WIDTH {
                    self.flat(item);
                    return;
                }
            }
        }
        let indent = self.line_indent;
        let child_indent = indent + 2;
        let header_len = match head.as_deref() {
            Some(h) if TWO_WORD_HEADS.contains(&h) => 2,
            _ => 1,
        };
        self.out.push('(');
        // Whether the line must end before the next element (after a comment).
        let mut must_break = false;
        // The element last written on the current line, if the line is not fresh.
        let mut last_on_line: Option<&Item> = None;
        for (index, child) in children.iter().enumerate() {
            if let ItemKind::Comment { trailing } = child.kind {
                if trailing && index > 0 {
                    self.out.push(' ');
                } else {
                    self.newline(child_indent, child.blank_before);
                }
                self.item(child);
                must_break = true;
                last_on_line = None;
                continue;
            }
            let in_header = index < header_len && children[..index].iter().all(|c| !c.is_comment());
            let joins = in_header
                || (!must_break
                    && !child.blank_before
                    && (index > header_len || self.text(child) == "-")
                    && last_on_line.is_some_and(|previous| self.joins_line(previous, child)));
            if index > 0 {
                if joins {
                    self.out.push(' ');
                } else {
                    self.newline(child_indent, child.blank_before);
                }
            }
            self.item(child);
            must_break = false;
            last_on_line = Some(child);
        }
        if must_break {
            self.newline(indent, false);
        }
        self.out.push(')');
    }

    /// Whether `next` continues the line whose last element is `previous`.
    fn joins_line(&self, previous: &Item, next: &Item) -> bool {
        let previous_text = self.text(previous);
        let is_plain_atom = |item: &Item, text: &str| {
            matches!(item.kind, ItemKind::Atom | ItemKind::Str) && !text.starts_with(':')
        };
        if matches!(previous.kind, ItemKind::Atom) && previous_text == "-" {
            return true; // the type after `-` in a typed list
        }
        if matches!(previous.kind, ItemKind::Atom) && previous_text.starts_with(':') {
            // `:key value`, unless the next element is another key.
            return !(matches!(next.kind, ItemKind::Atom) && self.text(next).starts_with(':'));
        }
        let next_text = self.text(next);
        if matches!(next.kind, ItemKind::Atom) && next_text == "-" {
            // `(f ?x) - number`: a type marker stays with what it types.
            return self.column() + 2 <= WIDTH;
        }
        if is_plain_atom(previous, previous_text) && is_plain_atom(next, next_text) {
            // Pack runs of atoms, but end the line after a typed group's type.
            let previous_is_type = self.preceded_by_dash(previous);
            let fits = self.column() + 1 + next_text.chars().count() <= WIDTH;
            return fits && !previous_is_type;
        }
        false
    }

    /// Whether the text just before `item` in the output is `- ` (so `item` is a type).
    fn preceded_by_dash(&self, item: &Item) -> bool {
        let text = self.text(item);
        self.out.strip_suffix(text).is_some_and(|before| before.ends_with(" - "))
    }

    fn flat(&mut self, item: &Item) {
        match &item.kind {
            ItemKind::List(children) => {
                self.out.push('(');
                for (index, child) in children.iter().enumerate() {
                    if index > 0 {
                        self.out.push(' ');
                    }
                    self.flat(child);
                }
                self.out.push(')');
            }
            _ => self.item(item),
        }
    }
}
