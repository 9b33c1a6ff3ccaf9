//! The syntax of a search string: `name(arg, key=value, …)`, lists `[a, b]`, numbers and bare
//! words, each node with its byte span in the string so errors can point into it.

use std::ops::Range;

use super::SpecError;

/// A node of a search string.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// What it is.
    pub kind: ExprKind,
    /// Where it is in the string.
    pub span: Range<usize>,
}

/// The kinds of nodes.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// `name(args)`; a bare name is a call without arguments only where a component is expected.
    Call {
        /// The component's name.
        name: String,
        /// Its arguments in order.
        arguments: Vec<Argument>,
        /// Whether it was written with parentheses.
        parenthesised: bool,
    },
    /// `[a, b, …]`.
    List(Vec<Expr>),
    /// A number.
    Number(f64),
}

/// One argument: positional, or `key=value`.
#[derive(Clone, Debug, PartialEq)]
pub struct Argument {
    /// The key and its span, for a keyword argument.
    pub key: Option<(String, Range<usize>)>,
    /// The value.
    pub value: Expr,
}

/// A recursive-descent parser over the bytes of the string.
struct Parser<'s> {
    text: &'s str,
    at: usize,
}

/// Parses a whole search string.
pub fn parse(text: &str) -> Result<Expr, SpecError> {
    let mut parser = Parser { text, at: 0 };
    let expr = parser.expr()?;
    parser.skip_space();
    if parser.at < text.len() {
        return Err(SpecError::new(
            "atamp::search::syntax",
            "unexpected text after the search expression",
            parser.at..text.len(),
            "a search string is one expression, e.g. `lazy_gbfs(ff())`",
        ));
    }
    Ok(expr)
}

impl Parser<'_> {
    fn peek(&self) -> Option<u8> {
        self.text.as_bytes().get(self.at).copied()
    }

    fn skip_space(&mut self) {
        while self.peek().is_some_and(|b| b.is_ascii_whitespace()) {
            self.at += 1;
        }
    }

    fn expected(&self, what: &str) -> SpecError {
        // The span covers the whole character found, so it always falls on character boundaries.
        let end = if self.at < self.text.len() { self.next_boundary() } else { self.at };
        let found = match self.peek() {
            None => "the end of the string".to_string(),
            Some(_) => format!("`{}`", &self.text[self.at..self.next_boundary()]),
        };
        SpecError::new(
            "atamp::search::syntax",
            &format!("expected {what}, found {found}"),
            self.at..end,
            "components are written `name(option, key=value)`, lists `[a, b]`",
        )
    }

    /// The end of the character at the cursor.
    fn next_boundary(&self) -> usize {
        let mut end = self.at + 1;
        while end < self.text.len() && !self.text.is_char_boundary(end) {
            end += 1;
        }
        end.min(self.text.len())
    }

    fn word(&mut self) -> Option<(String, Range<usize>)> {
        let start = self.at;
        while self.peek().is_some_and(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-' || b == b'.') {
            self.at += 1;
        }
        (self.at > start).then(|| (self.text[start..self.at].to_string(), start..self.at))
    }

    fn expr(&mut self) -> Result<Expr, SpecError> {
        self.skip_space();
        let start = self.at;
        match self.peek() {
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                self.skip_space();
                if self.peek() == Some(b']') {
                    self.at += 1;
                    return Ok(Expr { kind: ExprKind::List(items), span: start..self.at });
                }
                loop {
                    items.push(self.expr()?);
                    self.skip_space();
                    match self.peek() {
                        Some(b',') => self.at += 1,
                        Some(b']') => {
                            self.at += 1;
                            return Ok(Expr { kind: ExprKind::List(items), span: start..self.at });
                        }
                        _ => return Err(self.expected("`,` or `]`")),
                    }
                }
            }
            Some(b) if b.is_ascii_alphanumeric() || b == b'-' || b == b'.' || b == b'_' => {
                let Some((word, span)) = self.word() else { return Err(self.expected("a component")) };
                if let Ok(number) = word.parse::<f64>() {
                    return Ok(Expr { kind: ExprKind::Number(number), span });
                }
                self.skip_space();
                if self.peek() != Some(b'(') {
                    let kind = ExprKind::Call { name: word, arguments: Vec::new(), parenthesised: false };
                    return Ok(Expr { kind, span });
                }
                self.at += 1;
                let arguments = self.arguments()?;
                let kind = ExprKind::Call { name: word, arguments, parenthesised: true };
                Ok(Expr { kind, span: start..self.at })
            }
            _ => Err(self.expected("a component, a number or a list")),
        }
    }

    /// The arguments after `(`, through the closing `)`.
    fn arguments(&mut self) -> Result<Vec<Argument>, SpecError> {
        let mut arguments = Vec::new();
        self.skip_space();
        if self.peek() == Some(b')') {
            self.at += 1;
            return Ok(arguments);
        }
        loop {
            self.skip_space();
            let save = self.at;
            let mut key = None;
            if let Some((word, span)) = self.word() {
                self.skip_space();
                if self.peek() == Some(b'=') {
                    self.at += 1;
                    key = Some((word, span));
                } else {
                    self.at = save;
                }
            }
            let value = self.expr()?;
            arguments.push(Argument { key, value });
            self.skip_space();
            match self.peek() {
                Some(b',') => self.at += 1,
                Some(b')') => {
                    self.at += 1;
                    return Ok(arguments);
                }
                _ => return Err(self.expected("`,` or `)`")),
            }
        }
    }
}
