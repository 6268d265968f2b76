//! Where a value of a JSON document is: the 1-based line and column of the
//! value at a path such as `[2].target.rotation`, so that a problem found
//! after parsing (a wrong length, a rotation that is not one) is reported
//! at its place in the file, as a syntax error is. serde_json keeps no spans;
//! this is a small scanner over the text, run only when there is an error.

/// One step of a path: an array index or an object key.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Step<'a> {
    /// `[k]`.
    Index(usize),
    /// `.key`.
    Key(&'a str),
}

/// The line and column (1-based) of the value at `path`, if the document has one there.
pub(crate) fn locate(text: &str, path: &[Step]) -> Option<(usize, usize)> {
    let bytes = text.as_bytes();
    let mut at = skip_space(bytes, 0);
    for step in path {
        at = match (*step, bytes.get(at)?) {
            (Step::Index(k), b'[') => nth_element(bytes, at, k)?,
            (Step::Key(key), b'{') => member(bytes, at, key)?,
            _ => return None,
        };
    }
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    Some((line, column))
}

fn skip_space(b: &[u8], mut at: usize) -> usize {
    while at < b.len() && b[at].is_ascii_whitespace() {
        at += 1;
    }
    at
}

/// The end of the value starting at `at` (which is not whitespace).
fn skip_value(b: &[u8], at: usize) -> Option<usize> {
    match *b.get(at)? {
        b'"' => skip_string(b, at),
        open @ (b'[' | b'{') => {
            let close = if open == b'[' { b']' } else { b'}' };
            let mut i = skip_space(b, at + 1);
            if b.get(i) == Some(&close) {
                return Some(i + 1);
            }
            loop {
                if open == b'{' {
                    i = skip_string(b, i)?;
                    i = skip_space(b, i);
                    (b.get(i) == Some(&b':')).then_some(())?;
                    i = skip_space(b, i + 1);
                }
                i = skip_space(b, skip_value(b, i)?);
                match b.get(i)? {
                    b',' => i = skip_space(b, i + 1),
                    c if *c == close => return Some(i + 1),
                    _ => return None,
                }
            }
        }
        _ => {
            let mut i = at;
            while i < b.len() && !matches!(b[i], b',' | b']' | b'}') && !b[i].is_ascii_whitespace() {
                i += 1;
            }
            Some(i)
        }
    }
}

fn skip_string(b: &[u8], at: usize) -> Option<usize> {
    (b.get(at) == Some(&b'"')).then_some(())?;
    let mut i = at + 1;
    while i < b.len() {
        match b[i] {
            b'\\' => i += 2,
            b'"' => return Some(i + 1),
            _ => i += 1,
        }
    }
    None
}

/// The start of element `k` of the array at `at`.
fn nth_element(b: &[u8], at: usize, k: usize) -> Option<usize> {
    let mut i = skip_space(b, at + 1);
    for _ in 0..k {
        i = skip_space(b, skip_value(b, i)?);
        (b.get(i) == Some(&b',')).then_some(())?;
        i = skip_space(b, i + 1);
    }
    (b.get(i) != Some(&b']')).then_some(i)
}

/// The start of the value of member `key` of the object at `at`.
fn member(b: &[u8], at: usize, key: &str) -> Option<usize> {
    let mut i = skip_space(b, at + 1);
    while b.get(i) == Some(&b'"') {
        let end = skip_string(b, i)?;
        let name = std::str::from_utf8(&b[i + 1..end - 1]).ok()?;
        i = skip_space(b, end);
        (b.get(i) == Some(&b':')).then_some(())?;
        i = skip_space(b, i + 1);
        if name == key {
            return Some(i);
        }
        i = skip_space(b, skip_value(b, i)?);
        match b.get(i)? {
            b',' => i = skip_space(b, i + 1),
            _ => return None,
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::{Step, locate};

    #[test]
    fn finds_values_by_path() {
        let text = "[\n  {\"q\": [1, 2],\n   \"target\": {\"position\": [0, 0, 1],\n              \"rotation\": [[1,0,0],[0,1,0],[0,0,1]]}},\n  {\"q\": [\"a\\\"b\", 3]}\n]";
        assert_eq!(locate(text, &[Step::Index(0), Step::Key("q")]), Some((2, 9)));
        assert_eq!(
            locate(text, &[Step::Index(0), Step::Key("target"), Step::Key("rotation")]),
            Some((4, 27))
        );
        assert_eq!(
            locate(
                text,
                &[
                    Step::Index(0),
                    Step::Key("target"),
                    Step::Key("rotation"),
                    Step::Index(2)
                ]
            ),
            Some((4, 44))
        );
        assert_eq!(
            locate(text, &[Step::Index(1), Step::Key("q"), Step::Index(1)]),
            Some((5, 18))
        );
        assert_eq!(locate(text, &[Step::Index(2)]), None);
        assert_eq!(locate(text, &[Step::Index(0), Step::Key("qd")]), None);
        assert_eq!(locate(text, &[Step::Index(0), Step::Key("q"), Step::Key("x")]), None);
    }
}
