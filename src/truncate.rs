//! Shortening text for messages, logs and figures, counted in characters (never cutting a
//! UTF-8 sequence): the one place for it.

/// The first `keep` characters of `s`, followed by "…" when anything was cut.
pub fn truncate(s: &str, keep: usize) -> String {
    match s.char_indices().nth(keep) {
        Some((i, _)) => format!("{}…", &s[..i]),
        None => s.to_string(),
    }
}

/// `s` fitted into at most `max` characters: when it is longer, its first `max − 1`
/// characters with trailing whitespace removed, then "…".
pub fn fit(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        return s.to_string();
    }
    let t: String = s.chars().take(max.saturating_sub(1)).collect();
    format!("{}…", t.trim_end())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truncate_and_fit_count_characters() {
        assert_eq!(truncate("abc", 3), "abc");
        assert_eq!(truncate("abcd", 3), "abc…");
        assert_eq!(truncate("γγγγ", 2), "γγ…");
        assert_eq!(fit("abcd", 4), "abcd");
        assert_eq!(fit("ab cdef", 4), "ab…");
        assert_eq!(fit("abcdef", 4), "abc…");
        assert_eq!(fit("abcdef", 4).chars().count(), 4);
    }
}
