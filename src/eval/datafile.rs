//! The values `#read` takes from a data file: floats, vectors `<a, b, c>` of 2 to 5
//! components and double-quoted strings, separated by commas (a missing comma is
//! accepted, as POV-Ray accepts it). Comments are skipped. Nothing else is allowed:
//! no expressions and no identifiers, only a sign before a number.

use super::value::{Value, Vector};

/// A data file's text and how far `#read` has got in it.
#[derive(Debug)]
pub(crate) struct DataReader {
    text: String,
    pos: usize,
}

impl DataReader {
    pub(crate) fn new(text: String) -> DataReader {
        DataReader { text, pos: 0 }
    }

    /// The next value, `None` at the end of the file, or what is wrong with the text
    /// there and its line number.
    pub(crate) fn next_value(&mut self) -> Result<Option<Value>, (usize, String)> {
        self.skip_blank();
        if self.peek() == Some(',') {
            self.pos += 1;
            self.skip_blank();
        }
        let Some(c) = self.peek() else { return Ok(None) };
        let value = match c {
            '"' => self.string()?,
            '<' => {
                self.pos += 1;
                let mut comps = Vec::new();
                loop {
                    self.skip_blank();
                    comps.push(self.number()?);
                    self.skip_blank();
                    match self.peek() {
                        Some(',') => self.pos += 1,
                        Some('>') => {
                            self.pos += 1;
                            break;
                        }
                        _ => return Err(self.fail("expected `,` or `>` in a vector")),
                    }
                }
                if !(2..=5).contains(&comps.len()) {
                    return Err(self.fail(&format!("a vector has 2 to 5 components, found {}", comps.len())));
                }
                Value::Vector(Vector::new(&comps))
            }
            _ => Value::Float(self.number()?),
        };
        // The comma after a value belongs to it, so that the end of the file is seen
        // only when no value is left.
        self.skip_blank();
        if self.peek() == Some(',') {
            self.pos += 1;
        }
        Ok(Some(value))
    }

    fn peek(&self) -> Option<char> {
        self.text[self.pos..].chars().next()
    }

    fn rest(&self) -> &str {
        &self.text[self.pos..]
    }

    /// Skips white space and `//` and `/* */` comments (block comments nest).
    fn skip_blank(&mut self) {
        loop {
            let rest = &self.text[self.pos..];
            let trimmed = rest.trim_start();
            let skip = rest.len() - trimmed.len();
            let comment = if trimmed.starts_with("//") {
                trimmed.find('\n').unwrap_or(trimmed.len())
            } else if trimmed.starts_with("/*") {
                block_comment_len(trimmed.as_bytes())
            } else {
                self.pos += skip;
                return;
            };
            self.pos += skip + comment;
        }
    }

    /// A float literal with an optional sign: `-1`, `+.5`, `1e-3`.
    fn number(&mut self) -> Result<f64, (usize, String)> {
        let rest = self.rest();
        let bytes = rest.as_bytes();
        let mut i = 0;
        if matches!(bytes.first(), Some(b'-' | b'+')) {
            i += 1;
        }
        let digits = |i: &mut usize| {
            let start = *i;
            while bytes.get(*i).is_some_and(u8::is_ascii_digit) {
                *i += 1;
            }
            *i > start
        };
        let mut any = digits(&mut i);
        if bytes.get(i) == Some(&b'.') {
            i += 1;
            any |= digits(&mut i);
        }
        if any && matches!(bytes.get(i), Some(b'e' | b'E')) {
            let mut j = i + 1;
            if matches!(bytes.get(j), Some(b'-' | b'+')) {
                j += 1;
            }
            if digits(&mut j) {
                i = j;
            }
        }
        let parsed = if any { rest[..i].parse::<f64>().ok() } else { None };
        match parsed {
            Some(f) => {
                self.pos += i;
                Ok(f)
            }
            None => {
                let word: String = rest.chars().take_while(|c| !c.is_whitespace() && *c != ',').take(20).collect();
                Err(self.fail(&format!("expected a number, a vector or a string, found `{word}`")))
            }
        }
    }

    /// A double-quoted string on one line, with the scene language's escapes.
    fn string(&mut self) -> Result<Value, (usize, String)> {
        let body = &self.rest()[1..];
        let mut escaped = false;
        for (i, c) in body.char_indices() {
            match c {
                '\n' | '\r' => break,
                '\\' if !escaped => escaped = true,
                '"' if !escaped => {
                    let text = crate::syntax::lower_expr::unescape(&body[..i]);
                    self.pos += 1 + i + 1;
                    return Ok(Value::Str(text.into()));
                }
                _ => escaped = false,
            }
        }
        Err(self.fail("a string that does not end on its line"))
    }

    fn fail(&self, message: &str) -> (usize, String) {
        let line = self.text[..self.pos].matches('\n').count() + 1;
        (line, message.to_string())
    }
}

/// The length of the block comment `text` starts with (to the end if it never closes).
fn block_comment_len(text: &[u8]) -> usize {
    let mut depth = 0usize;
    let mut i = 0;
    while i < text.len() {
        if text[i..].starts_with(b"/*") {
            depth += 1;
            i += 2;
        } else if text[i..].starts_with(b"*/") {
            depth -= 1;
            i += 2;
            if depth == 0 {
                break;
            }
        } else {
            i += 1;
        }
    }
    i
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(text: &str) -> Result<Vec<String>, (usize, String)> {
        let mut r = DataReader::new(text.into());
        let mut out = Vec::new();
        while let Some(v) = r.next_value()? {
            out.push(match v {
                Value::Float(f) => f.to_string(),
                Value::Vector(v) => format!("{:?}", v.components()),
                Value::Str(s) => format!("{s:?}"),
                other => other.type_name(),
            });
        }
        Ok(out)
    }

    #[test]
    fn reads_values_and_comments() {
        let got = all("\"a\\\"b\", -1.5e1, <1,2,-3> // c\n/* x /* y */ */ +.5,").unwrap();
        assert_eq!(got, ["\"a\\\"b\"", "-15", "[1.0, 2.0, -3.0]", "0.5"]);
    }

    #[test]
    fn reports_the_line() {
        assert_eq!(all("1,\n2,\nfoo").unwrap_err().0, 3);
        assert!(all("<1>").unwrap_err().1.contains("2 to 5"));
        assert!(all("\"open").is_err());
    }
}
