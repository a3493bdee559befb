//! Floats written as `{:e}` writes them (`1.2345e-5`, `3e0`, `-2.5e12`: the shortest
//! digits that read back to the same double, one before the point, no `+` in the
//! exponent), without `core::fmt`: the time-history CSV writes some 1.7 million of them per
//! 0.5 s case, and the formatting machinery cost more than the digits.
//!
//! The digits come from `zmij` (V. Zverovich's Żmij, a Ryū-family shortest round-trip
//! conversion; the crate is the one serde_json uses). Shortest round-trip digits with ties
//! broken to the closest decimal are unique (Steele & White 1990; Adams, "Ryū", PLDI 2018),
//! so they are the digits of the standard library's Grisu/Dragon `{:e}`; only the layout
//! differs (`zmij` writes `0.001` or `1e-7`), and it is re-laid here. Two shortest
//! candidates can be equally close only when the double's exact decimal expansion has at
//! most 18 significant digits (`(D + ½)·10^e`, D of at most 17 digits); the standard library
//! rounds such ties up where `zmij` does not, so those values, zero and the non-finite ones
//! go through `core::fmt` (rare: large integers, short binary fractions).

/// Appends `v` to `out` exactly as `write!(out, "{v:e}")` would.
pub fn push_lower_exp(out: &mut Vec<u8>, v: f64) {
    if v == 0.0 || !v.is_finite() || short_exact_expansion(v) {
        out.extend_from_slice(format!("{v:e}").as_bytes());
        return;
    }
    let mut buffer = zmij::Buffer::new();
    let text = buffer.format_finite(v).as_bytes();
    // Laid out in a stack buffer and appended at once.
    let mut laid = Laid::default();
    let text = match text.split_first() {
        Some((b'-', rest)) => {
            laid.push(b'-');
            rest
        }
        _ => text,
    };
    let (leading, rest, exponent) = match text.iter().position(|&b| b == b'e') {
        // `1.234e-7`, `5e22`: the mantissa is already `{:e}`'s; only the exponent differs
        // (`e+22`, `e-07` are written `e22`, `e-7`).
        Some(e) => {
            let fraction = text[..e].get(2..).unwrap_or_default();
            (text[0], fraction, parse_exponent(&text[e + 1..]))
        }
        // `123.45`, `0.00123`, `12300000.0`: the digits after the leading zeros.
        None => {
            let point = text.iter().position(|&b| b == b'.').unwrap_or(text.len());
            let (int, fraction) = (&text[..point], text.get(point + 1..).unwrap_or_default());
            if int == b"0" {
                let zeros = fraction.iter().take_while(|&&d| d == b'0').count();
                let digits = &fraction[zeros..];
                (digits[0], &digits[1..], -(zeros as i32) - 1)
            } else {
                laid.finish(int[0], &int[1..], fraction, point as i32 - 1, out);
                return;
            }
        }
    };
    laid.finish(leading, rest, &[], exponent, out);
}

/// A number's text being laid out (at most 25 bytes: sign, 17 digits, point, `e-324`).
#[derive(Default)]
struct Laid {
    bytes: [u8; 32],
    len: usize,
}

impl Laid {
    fn push(&mut self, b: u8) {
        self.bytes[self.len] = b;
        self.len += 1;
    }

    fn extend(&mut self, bytes: &[u8]) {
        self.bytes[self.len..self.len + bytes.len()].copy_from_slice(bytes);
        self.len += bytes.len();
    }

    /// Ends the text with the digit `leading`, the point and the digits `first` then
    /// `second` without their trailing zeros (no point if none is left), `e` and the
    /// `exponent`, and appends it to `out`.
    fn finish(
        mut self,
        leading: u8,
        first: &[u8],
        second: &[u8],
        exponent: i32,
        out: &mut Vec<u8>,
    ) {
        let trim = |d: &[u8]| d.len() - d.iter().rev().take_while(|&&b| b == b'0').count();
        let second = &second[..trim(second)];
        let first = if second.is_empty() {
            &first[..trim(first)]
        } else {
            first
        };
        self.push(leading);
        if !first.is_empty() || !second.is_empty() {
            self.push(b'.');
            self.extend(first);
            self.extend(second);
        }
        self.push(b'e');
        self.extend(itoa(exponent, &mut [0u8; 8]));
        // The whole buffer in a few vector moves (not a call to `memcpy` for a few bytes),
        // the bytes past the text cut.
        let len = out.len() + self.len;
        out.extend_from_slice(&self.bytes);
        out.truncate(len);
    }
}

/// Whether the exact decimal expansion of `v` (finite, not zero) may have at most 18
/// significant digits. `|v| = m 2^k`, m odd: for k < 0 the expansion is `m 5^-k 10^k`, whose
/// digits are those of `m 5^-k` (no trailing zeros: it is odd), fewer than 19 when
/// `log2 m − k log2 5 < 18 log2 10`; for k ≥ 0 an integer, below 10¹⁸ when
/// `log2 m + k < 18 log2 10`, or with trailing zeros if 5 divides m. With `bits − 1 ≤ log2 m`
/// the test errs on the side of `core::fmt`.
fn short_exact_expansion(v: f64) -> bool {
    let bits = v.abs().to_bits();
    let (biased, fraction) = ((bits >> 52) as i32, bits & ((1 << 52) - 1));
    let (mut m, mut k) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | 1 << 52, biased - 1075)
    };
    let zeros = m.trailing_zeros();
    m >>= zeros;
    k += zeros as i32;
    let log2_m_floor = f64::from(63 - m.leading_zeros() as i32);
    let limit = 18.0 * std::f64::consts::LOG2_10;
    if k >= 0 {
        log2_m_floor + f64::from(k) < limit || m % 5 == 0
    } else {
        log2_m_floor - f64::from(k) * 5f64.log2() < limit
    }
}

/// The exponent after `e` (`-7`, `+35`, `12`).
fn parse_exponent(text: &[u8]) -> i32 {
    let (sign, digits) = match text.split_first() {
        Some((b'-', rest)) => (-1, rest),
        Some((b'+', rest)) => (1, rest),
        _ => (1, text),
    };
    sign * digits
        .iter()
        .fold(0i32, |e, &d| 10 * e + i32::from(d - b'0'))
}

/// `e` in decimal (|e| < 10⁷), in `buf`.
fn itoa(e: i32, buf: &mut [u8; 8]) -> &[u8] {
    let mut i = buf.len();
    let mut m = e.unsigned_abs();
    loop {
        i -= 1;
        buf[i] = b'0' + (m % 10) as u8;
        m /= 10;
        if m == 0 {
            break;
        }
    }
    if e < 0 {
        i -= 1;
        buf[i] = b'-';
    }
    &buf[i..]
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn check(v: f64) {
        let mut out = Vec::new();
        push_lower_exp(&mut out, v);
        assert_eq!(String::from_utf8(out).unwrap(), format!("{v:e}"), "{v:?}");
    }

    #[test]
    fn same_text_as_lower_exp() {
        // Edge values: powers of ten either side of zmij's switch between plain and
        // exponent layouts, integers, the extremes, subnormals, signed zeros, non-finite.
        for v in [
            1.0,
            -1.0,
            0.1,
            0.001,
            1e-5,
            1e-7,
            1e15,
            1e16,
            1e17,
            123456.0,
            43210.1,
            5.444310685350916e14,
            9.007199254740993e15,
            // A tie between two 17-digit candidates (…598.2 and …598.3).
            1_038_166_784_977_598f64 + 0.25,
            0.5,
            0.375,
            f64::MAX,
            f64::MIN_POSITIVE,
            5e-324,
            1.2e-322,
            0.0,
            -0.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
        ] {
            check(v);
            check(-v);
        }
        for e in -330..=310 {
            check(10f64.powi(e));
            check(3.7 * 10f64.powi(e));
        }
        // Random bit patterns (every exponent) and values of the time history's sizes.
        let mut rng = rand_pcg::Pcg64::seed_from_u64(20);
        for _ in 0..200_000 {
            check(f64::from_bits(rng.random::<u64>()));
            check(rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-12..6)));
        }
    }
}
