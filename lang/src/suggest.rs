//! Did-you-mean: the edit distance between two words and the closest of a set of candidates,
//! shared by every diagnostic that suggests a name (the language's, the compiler's and the
//! search strings').

use crate::fold::fold;

/// The candidate closest to `word` by edit distance (ignoring case), if it is close enough to
/// be a plausible typo: at most a third of the word's length.
pub fn closest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let word = fold(word);
    let limit = (word.chars().count() / 3).max(1);
    candidates
        .iter()
        .map(|c| (edit_distance(&word, &fold(c)), *c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// The first of `candidates` nearest to `word` (case counts), if it is at most `limit` edits
/// away: for names a user types exactly, such as the components of a search string.
pub fn nearest<'a>(
    word: &str,
    candidates: impl IntoIterator<Item = &'a str>,
    limit: usize,
) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (edit_distance(word, c), c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// Levenshtein distance, in characters.
pub fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current = vec![0; b.len() + 1];
    for (i, ca) in a.chars().enumerate() {
        current[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous[j] + usize::from(ca != *cb);
            current[j + 1] = substitution.min(previous[j + 1] + 1).min(current[j] + 1);
        }
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn closest_finds_typos_only() {
        assert_eq!(closest("hodling", &["holding", "hand-empty"]), Some("holding"));
        assert_eq!(closest(":actoin", &[":action", ":types"]), Some(":action"));
        assert_eq!(closest("xyz", &["holding"]), None);
    }

    #[test]
    fn nearest_takes_the_first_of_equally_near_candidates_within_the_limit() {
        assert_eq!(nearest("lazy_gbf", ["eager_gbfs", "lazy_gbfs"], 3), Some("lazy_gbfs"));
        assert_eq!(nearest("ab", ["ax", "ay"], 1), Some("ax"));
        assert_eq!(nearest("FF", ["ff"], 1), None);
        assert_eq!(nearest("xyz", ["holding"], 3), None);
    }

    #[test]
    fn edit_distance_is_levenshtein() {
        assert_eq!(edit_distance("kitten", "sitting"), 3);
        assert_eq!(edit_distance("", "abc"), 3);
    }
}
