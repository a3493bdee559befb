//! JSON read back with every number bit for bit: what the shards of a sweep need so that the
//! merged summary is computed from the very numbers of the whole run.
//!
//! serde_json writes an `f64` as the shortest decimal that reads back as the same double
//! (the Ryū algorithm), but without its `float_roundtrip` feature it reads decimals of more
//! than about 15 digits with a fast method that is not correctly rounded: measured, 29 599
//! of 100 000 doubles drawn uniformly over their finite bit patterns came back different.
//! The feature is not switched on, since it would also change how every scenario and wheel
//! file is read (the 18 m curve's outputs moved in their last digits when it was tried).
//! [`parse`] therefore reads the JSON structure itself and each number with Rust's
//! correctly rounded `str::parse::<f64>` (integers as `u64`/`i64`), strings through
//! serde_json, into a [`serde_json::Value`], which holds the `f64` exactly and hands it on
//! unchanged to `serde_json::from_value`.

use anyhow::{Context, Result, bail};
use serde_json::{Map, Number, Value};

/// Deepest nesting read (the shard files nest four levels).
const MAX_DEPTH: usize = 64;

/// Reads the JSON text `text`, numbers correctly rounded.
pub fn parse(text: &str) -> Result<Value> {
    let mut p = Parser {
        text,
        bytes: text.as_bytes(),
        at: 0,
    };
    let v = p.value(0)?;
    if p.peek().is_some() {
        bail!(
            "unexpected characters after the JSON value at byte {}",
            p.at
        );
    }
    Ok(v)
}

struct Parser<'a> {
    text: &'a str,
    bytes: &'a [u8],
    at: usize,
}

impl Parser<'_> {
    /// The next byte after white space, not consumed.
    fn peek(&mut self) -> Option<u8> {
        while let Some(b' ' | b'\t' | b'\n' | b'\r') = self.bytes.get(self.at) {
            self.at += 1;
        }
        self.bytes.get(self.at).copied()
    }

    fn expect(&mut self, c: u8) -> Result<()> {
        if self.peek() != Some(c) {
            bail!("expected '{}' at byte {}", c as char, self.at);
        }
        self.at += 1;
        Ok(())
    }

    fn value(&mut self, depth: usize) -> Result<Value> {
        if depth > MAX_DEPTH {
            bail!("nested deeper than {MAX_DEPTH} levels at byte {}", self.at);
        }
        match self.peek() {
            Some(b'{') => {
                self.at += 1;
                let mut map = Map::new();
                if self.peek() == Some(b'}') {
                    self.at += 1;
                    return Ok(Value::Object(map));
                }
                // Each pass consumes a member, so the loop ends within the text's length.
                loop {
                    let key = self.string()?;
                    self.expect(b':')?;
                    map.insert(key, self.value(depth + 1)?);
                    if self.end_or_comma(b'}')? {
                        return Ok(Value::Object(map));
                    }
                }
            }
            Some(b'[') => {
                self.at += 1;
                let mut items = Vec::new();
                if self.peek() == Some(b']') {
                    self.at += 1;
                    return Ok(Value::Array(items));
                }
                loop {
                    items.push(self.value(depth + 1)?);
                    if self.end_or_comma(b']')? {
                        return Ok(Value::Array(items));
                    }
                }
            }
            Some(b'"') => Ok(Value::String(self.string()?)),
            Some(b't') => self.word("true", Value::Bool(true)),
            Some(b'f') => self.word("false", Value::Bool(false)),
            Some(b'n') => self.word("null", Value::Null),
            Some(_) => self.number(),
            None => bail!("unexpected end of the JSON text"),
        }
    }

    /// After an item: `true` at the closing `end`, `false` after a comma.
    fn end_or_comma(&mut self, end: u8) -> Result<bool> {
        match self.peek() {
            Some(b',') => {
                self.at += 1;
                Ok(false)
            }
            Some(c) if c == end => {
                self.at += 1;
                Ok(true)
            }
            _ => bail!("expected ',' or '{}' at byte {}", end as char, self.at),
        }
    }

    fn word(&mut self, word: &str, v: Value) -> Result<Value> {
        if !self.text[self.at..].starts_with(word) {
            bail!("unexpected characters at byte {}", self.at);
        }
        self.at += word.len();
        Ok(v)
    }

    /// A string, its escapes decoded by serde_json.
    fn string(&mut self) -> Result<String> {
        if self.peek() != Some(b'"') {
            bail!("expected a string at byte {}", self.at);
        }
        let start = self.at;
        let mut end = start + 1;
        while let Some(&b) = self.bytes.get(end) {
            match b {
                b'"' => break,
                b'\\' => end += 2,
                _ => end += 1,
            }
        }
        if end >= self.bytes.len() {
            bail!("unterminated string at byte {start}");
        }
        self.at = end + 1;
        serde_json::from_str(&self.text[start..=end])
            .with_context(|| format!("the string at byte {start}"))
    }

    /// A number: an integer as `u64`/`i64`, else a correctly rounded `f64`.
    fn number(&mut self) -> Result<Value> {
        let start = self.at;
        while let Some(b'0'..=b'9' | b'-' | b'+' | b'.' | b'e' | b'E') = self.bytes.get(self.at) {
            self.at += 1;
        }
        let token = &self.text[start..self.at];
        let bad = || format!("{token:?} at byte {start} is not a JSON number");
        let integer = !token.contains(['.', 'e', 'E']);
        let n = match (integer, token.parse::<u64>(), token.parse::<i64>()) {
            (true, Ok(u), _) => Number::from(u),
            (true, _, Ok(i)) => Number::from(i),
            _ => token
                .parse::<f64>()
                .ok()
                .and_then(Number::from_f64)
                .with_context(bad)?,
        };
        if token.is_empty() || token.starts_with('+') {
            bail!(bad());
        }
        Ok(Value::Number(n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_what_serde_json_reads() {
        // Numbers serde_json also reads exactly (few digits), with every other kind of value.
        let text = r#" { "a": [1, -2, 18446744073709551615, 0.5, -2.25e3, 1e-7, true, false, null],
            "s": "tab\t \"quoted\" \u00e9 \ud83d\ude00 back\\slash", "o": {}, "e": [] } "#;
        let ours = parse(text).unwrap();
        assert_eq!(ours, serde_json::from_str::<Value>(text).unwrap());
        assert_eq!(ours["a"][2].as_u64(), Some(u64::MAX));
    }

    /// Doubles from a xorshift over their bit patterns (every exponent, 17-digit mantissas)
    /// come back bit for bit after serde_json writes them.
    #[test]
    fn every_double_comes_back_bit_for_bit() {
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut checked = 0;
        while checked < 20_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = f64::from_bits(state);
            if !x.is_finite() {
                continue;
            }
            checked += 1;
            let text = serde_json::to_string(&vec![x]).unwrap();
            let back = parse(&text).unwrap()[0].as_f64().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{text}");
        }
    }

    #[test]
    fn malformed_text_is_an_error() {
        for bad in [
            "[1,",
            "{\"a\" 1}",
            "[1] x",
            "\"open",
            "+1",
            "1.2.3",
            "tru",
            "[",
            "",
        ] {
            assert!(parse(bad).is_err(), "{bad:?}");
        }
        let deep = "[".repeat(100) + &"]".repeat(100);
        assert!(
            parse(&deep)
                .unwrap_err()
                .to_string()
                .contains("nested deeper")
        );
    }
}
