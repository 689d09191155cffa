//! Numbers in messages as people read them (issue 20, findings 13 and 16): shared by the exporter's
//! log, the importer, the command line and the rig emulator, so no crate needs another's to print a
//! time.

/// A number as people read it: `1e308`, not 309 digits; `0.01` stays `0.01`.
pub fn readable(value: f64) -> String {
    let magnitude = value.abs();
    if value.is_finite() && magnitude != 0.0 && !(1e-4..1e15).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

/// Every decimal number of more than 20 digits in `message` (what `{}` prints for 1e300 or 1e-300,
/// in a model's own message) rewritten in the shortest exponent form: whatever a model formats, the
/// importer's log never shows 300 digits (issue 20, findings 13 and 16). Digits inside a word (a
/// GUID, a hash) are left alone.
pub fn compact_numbers(message: &str) -> String {
    let word = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut out = String::with_capacity(message.len());
    let mut rest = message;
    let mut previous: Option<char> = None;
    while let Some(c) = rest.chars().next() {
        if c.is_ascii_digit() && !previous.is_some_and(|p| word(p) || p == '.') {
            let mut seen_dot = false;
            let len = rest
                .char_indices()
                .find(|&(k, ch)| {
                    let dot = ch == '.'
                        && !seen_dot
                        && rest[k + 1..].starts_with(|d: char| d.is_ascii_digit());
                    seen_dot |= dot;
                    !(ch.is_ascii_digit() || dot)
                })
                .map_or(rest.len(), |(k, _)| k);
            let (token, after) = rest.split_at(len);
            let digits = token.bytes().filter(u8::is_ascii_digit).count();
            let inside_word = after.starts_with(word);
            match token.parse::<f64>() {
                Ok(v) if digits > 20 && !inside_word => out.push_str(&format!("{v:e}")),
                _ => out.push_str(token),
            }
            previous = token.chars().last();
            rest = after;
        } else {
            out.push(c);
            previous = Some(c);
            rest = &rest[c.len_utf8()..];
        }
    }
    out
}

#[cfg(test)]
mod message_tests {
    use super::compact_numbers;

    #[test]
    fn long_numbers_in_a_message_are_compacted_and_the_rest_kept() {
        let huge = format!("t = {} s", 1e300);
        assert_eq!(compact_numbers(&huge), "t = 1e300 s");
        let tiny = format!("step fell to {} s (limit 1e-14)", 1e-300);
        assert_eq!(
            compact_numbers(&tiny),
            "step fell to 1e-300 s (limit 1e-14)"
        );
        let v = -9.693069114387507e21;
        let negative = format!("x = {v}, y = 0.25");
        assert_eq!(compact_numbers(&negative), format!("x = {v:e}, y = 0.25"));
        for kept in [
            "t = 0.1 s, h = 1e-3, 600.01 and 123456789012345678",
            "GUID 5a1c0e1e-7a3d-4c2b-9f4e-0a6d2b8c9e11, sweep 1234567890123456789012345abc",
            "ümlaut 3.5 — ok",
        ] {
            assert_eq!(compact_numbers(kept), kept);
        }
    }
}
