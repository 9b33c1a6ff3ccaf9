//! Where the cursor is in the list structure, read from the text itself, so that completion and
//! signature help work in a file that does not parse while it is being typed: the lists that
//! enclose the cursor, each with its head and how many elements come before the cursor, and the
//! partial word under it.

/// One list enclosing the cursor.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Frame {
    /// Byte offset of its `(`.
    pub open: usize,
    /// Its first element, when that is a word (`and`, `:action`, `reached`).
    pub head: Option<String>,
    /// How many whole elements it has before the cursor, the head included.
    pub before: usize,
    /// The word just before the cursor's element, if the element before it is a word.
    pub previous: Option<String>,
}

/// The cursor's place.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Cursor {
    /// The lists around the cursor, innermost last.
    pub frames: Vec<Frame>,
    /// The part of the word under the cursor before it (empty between words).
    pub prefix: String,
    /// Byte offset where that word starts.
    pub prefix_start: usize,
    /// Whether the cursor is inside a comment or string, where nothing is completed.
    pub in_literal: bool,
}

impl Cursor {
    /// The innermost list.
    pub fn innermost(&self) -> Option<&Frame> {
        self.frames.last()
    }
}

/// Reads `text` up to byte `offset`.
pub fn at(text: &str, offset: usize) -> Cursor {
    let offset = offset.min(text.len());
    let bytes = text.as_bytes();
    let mut frames: Vec<Frame> = Vec::new();
    let mut index = 0;
    let mut cursor = Cursor::default();
    while index < offset {
        match bytes[index] {
            b';' => {
                let end = text[index..].find('\n').map_or(text.len(), |n| index + n);
                if end >= offset {
                    cursor.in_literal = true;
                    break;
                }
                index = end;
            }
            b'"' => {
                let end = text[index + 1..].find(['"', '\n']).map_or(text.len(), |n| index + 1 + n);
                if end >= offset {
                    cursor.in_literal = true;
                    break;
                }
                index = end + 1;
                element(&mut frames, None);
            }
            b'(' => {
                frames.push(Frame { open: index, ..Frame::default() });
                index += 1;
            }
            b')' => {
                frames.pop();
                element(&mut frames, None);
                index += 1;
            }
            byte if byte.is_ascii_whitespace() => index += 1,
            _ => {
                let start = index;
                while index < bytes.len() && !is_delimiter(bytes[index]) {
                    index += 1;
                }
                if index >= offset {
                    cursor.prefix = text[start..offset].to_string();
                    cursor.prefix_start = start;
                    break;
                }
                element(&mut frames, Some(text[start..index].to_string()));
            }
        }
    }
    if cursor.prefix.is_empty() {
        cursor.prefix_start = offset;
    }
    cursor.frames = frames;
    cursor
}

/// Counts one whole element of the innermost list.
fn element(frames: &mut [Frame], word: Option<String>) {
    if let Some(frame) = frames.last_mut() {
        if frame.before == 0 {
            frame.head = word.clone();
        }
        frame.before += 1;
        frame.previous = word;
    }
}

fn is_delimiter(byte: u8) -> bool {
    byte.is_ascii_whitespace() || matches!(byte, b'(' | b')' | b';' | b'"')
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_enclosing_lists_and_the_partial_word() {
        let text = "(define (domain d)\n  (:action a :parameters (?x - bl";
        let cursor = at(text, text.len());
        assert_eq!(cursor.prefix, "bl");
        let heads: Vec<&str> = cursor.frames.iter().filter_map(|f| f.head.as_deref()).collect();
        assert_eq!(heads, ["define", ":action", "?x"]);
        let inner = cursor.innermost().cloned().unwrap_or_default();
        assert_eq!(inner.before, 2);
        assert_eq!(inner.previous.as_deref(), Some("-"));
    }

    #[test]
    fn closed_lists_count_as_one_element_and_comments_are_skipped() {
        let text = "(and (p ?x) ; (q\n  (r ";
        let cursor = at(text, text.len());
        let inner = cursor.innermost().cloned().unwrap_or_default();
        assert_eq!(inner.head.as_deref(), Some("r"));
        assert_eq!(inner.before, 1);
        assert_eq!(cursor.frames[0].before, 2);
        assert!(at("; a comment", 5).in_literal);
    }
}
