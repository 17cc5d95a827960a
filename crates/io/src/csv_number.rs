//! Numbers in the CSV files stochrail writes: the shortest text that reads back as the same
//! `f64` (Rust's `{}` and `{:e}` both give the shortest round-trip digits), in plain notation for
//! magnitudes in [1e-5, 1e16) and otherwise whichever notation is shorter — `-6.07e-11`, not `-0.0000000000607`, and `1e300`, not 301
//! digits — with −0 written `0` (a sign that means nothing to a reader) and `NaN`, `inf`, `-inf`
//! as Rust writes them.

use std::fmt;

/// A number as the CSV files write it (see the module).
#[derive(Debug, Clone, Copy)]
pub struct Num(pub f64);

impl fmt::Display for Num {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let x = self.0;
        if x == 0.0 {
            return f.write_str("0");
        }
        if !x.is_finite() {
            return write!(f, "{x}");
        }
        let plain = format!("{x}");
        // Plain notation over the magnitudes results have (a reader expects 0.001, not 1e-3).
        if (1e-5..1e16).contains(&x.abs()) {
            return f.write_str(&plain);
        }
        let exponent = format!("{x:e}");
        f.write_str(if exponent.len() < plain.len() {
            &exponent
        } else {
            &plain
        })
    }
}

/// An optional number: empty when absent.
#[derive(Debug, Clone, Copy)]
pub struct OptNum(pub Option<f64>);

impl fmt::Display for OptNum {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.0 {
            Some(x) => Num(x).fmt(f),
            None => Ok(()),
        }
    }
}

/// The `i`-th point `start + i·step` of a grid, rounded to the decimals of `step` (and six more),
/// so that a grid of 0.5 mm steps writes `-0.009`, not `-0.009000000000000001`: the rounding is a
/// division by a power of ten, whose result is the double nearest the decimal value.
pub fn grid_point(start: f64, step: f64, i: usize) -> f64 {
    let x = start + i as f64 * step;
    if !(x.is_finite() && step.is_finite() && step > 0.0) {
        return x;
    }
    let decimals = (6.0 - step.log10().floor()).clamp(0.0, 15.0) as i32;
    let scale = 10f64.powi(decimals);
    let r = (x * scale).round() / scale;
    // Far from the decimals' range (a huge start) the rounding would lose digits: keep x.
    if (r - x).abs() <= 1e-6 * step { r } else { x }
}

/// Appends `x` to `out` exactly as `write!(out, "{x:e}")` would (the shortest round-trip digits in
/// exponent notation: `1.5e0`, `-6.07e-11`, `0e0`, `NaN`, `inf`), about three times faster: the
/// digits come from Ryu (also the shortest round-trip digits, the closest to the value among
/// them — the same as Rust's), rewritten into Rust's layout. The channel CSV writes millions.
pub fn push_exponent(out: &mut String, x: f64) {
    if !x.is_finite() {
        out.push_str(if x.is_nan() {
            "NaN"
        } else if x > 0.0 {
            "inf"
        } else {
            "-inf"
        });
        return;
    }
    if x == 0.0 {
        out.push_str(if x.is_sign_negative() { "-0e0" } else { "0e0" });
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x.abs()).as_bytes();
    // Ryu writes `ddd.ddd`, `0.000ddd` or `d.ddde-x`: its significant digits (without leading
    // and trailing zeros) and the exponent of the first one.
    let (mantissa, exponent) = match text.iter().position(|&b| b == b'e') {
        Some(i) => (&text[..i], parse_exponent(&text[i + 1..])),
        None => (text, 0),
    };
    let mut digits = [0u8; 24];
    let (mut len, mut point, mut before_point) = (0usize, 0i32, true);
    for &b in mantissa {
        if b == b'.' {
            before_point = false;
            continue;
        }
        if before_point {
            point += 1;
        }
        if len == 0 && b == b'0' {
            point -= 1;
        } else if len < digits.len() {
            digits[len] = b;
            len += 1;
        }
    }
    while len > 1 && digits[len - 1] == b'0' {
        len -= 1;
    }
    let mut e = point - 1 + exponent;
    // Ryu breaks an exact tie between two shortest candidates towards the even one, Rust's
    // formatter upwards: where x lies exactly halfway above the digits, take the upper ones.
    let value = digits[..len]
        .iter()
        .fold(0u64, |v, &d| v * 10 + u64::from(d - b'0'));
    if halfway_above(x.abs(), value, e - (len as i32 - 1)) {
        let mut i = len;
        loop {
            if i == 0 {
                // 9…9 + 1: a power of ten.
                digits[0] = b'1';
                len = 1;
                e += 1;
                break;
            }
            i -= 1;
            if digits[i] == b'9' {
                digits[i] = b'0';
            } else {
                digits[i] += 1;
                break;
            }
        }
        while len > 1 && digits[len - 1] == b'0' {
            len -= 1;
        }
    }
    // Rust's layout: sign, d[.ddd], e, exponent (at most three digits: |e| ≤ 324).
    let mut text = [0u8; 40];
    let mut n = 0;
    let mut put = |b: u8| {
        text[n] = b;
        n += 1;
    };
    if x < 0.0 {
        put(b'-');
    }
    put(digits[0]);
    if len > 1 {
        put(b'.');
        for &d in &digits[1..len] {
            put(d);
        }
    }
    put(b'e');
    if e < 0 {
        put(b'-');
    }
    let a = e.unsigned_abs();
    if a >= 100 {
        put(b'0' + (a / 100) as u8);
    }
    if a >= 10 {
        put(b'0' + (a / 10 % 10) as u8);
    }
    put(b'0' + (a % 10) as u8);
    out.push_str(std::str::from_utf8(&text[..n]).unwrap_or_default());
}

/// The decimal exponent after Ryu's `e` (an optional `-`, digits).
fn parse_exponent(text: &[u8]) -> i32 {
    let (negative, digits) = match text.split_first() {
        Some((b'-', rest)) => (true, rest),
        _ => (false, text),
    };
    let v = digits
        .iter()
        .fold(0i32, |v, &d| v * 10 + i32::from(d - b'0'));
    if negative { -v } else { v }
}

/// Whether x (finite, > 0) equals (d + ½)·10^e exactly: with x = m·2^k (m odd), whether
/// m·2^k = (2d + 1)·5^e·2^(e − 1), i.e. k = e − 1 and m = (2d + 1)·5^e (e ≥ 0) or
/// m·5^(−e) = 2d + 1 (e < 0); products beyond 128 bits cannot be equal.
fn halfway_above(x: f64, d: u64, e: i32) -> bool {
    let bits = x.to_bits();
    let (biased, fraction) = ((bits >> 52) as i32, bits & ((1 << 52) - 1));
    let (mut m, mut k) = if biased == 0 {
        (fraction, -1074)
    } else {
        (fraction | (1 << 52), biased - 1075)
    };
    let zeros = m.trailing_zeros();
    m >>= zeros;
    k += zeros as i32;
    if k != e - 1 {
        return false;
    }
    let odd = u128::from(2 * d + 1);
    let five_power = |n: u32| 5u128.checked_pow(n);
    if e >= 0 {
        five_power(e.unsigned_abs()).and_then(|p| p.checked_mul(odd)) == Some(u128::from(m))
    } else {
        five_power(e.unsigned_abs()).and_then(|p| p.checked_mul(u128::from(m))) == Some(odd)
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    #[test]
    fn numbers_are_the_shortest_text_that_reads_back_the_same() {
        for (x, text) in [
            (0.0, "0"),
            (-0.0, "0"),
            (1.5, "1.5"),
            (-6.067497266205681e-11, "-6.067497266205681e-11"),
            (1e300, "1e300"),
            (123456.0, "123456"),
            (1e21, "1e21"),
            (0.001, "0.001"),
            (f64::NAN, "NaN"),
            (f64::NEG_INFINITY, "-inf"),
        ] {
            assert_eq!(Num(x).to_string(), text);
        }
        for x in [
            0.1,
            1.0 / 3.0,
            -2.2250738585072014e-308,
            5e-324,
            f64::MAX,
            0.004999999999999999,
        ] {
            let back: f64 = Num(x).to_string().parse().unwrap();
            assert_eq!(back.to_bits(), x.to_bits(), "{x}");
        }
        assert_eq!(OptNum(None).to_string(), "");
    }

    #[test]
    fn push_exponent_writes_what_the_exponent_format_writes() {
        let mut text = String::new();
        let mut check = |x: f64| {
            text.clear();
            push_exponent(&mut text, x);
            assert_eq!(text, format!("{x:e}"), "{:016x}", x.to_bits());
        };
        for x in [
            0.0,
            -0.0,
            1.0,
            -1.0,
            1.5,
            10.0,
            100.0,
            123456.0,
            0.001,
            1e-5,
            1e-7,
            1e15,
            1e16,
            1e17,
            1e21,
            1e300,
            -6.067497266205681e-11,
            0.1,
            1.0 / 3.0,
            5e-324,
            -2.2250738585072014e-308,
            f64::MAX,
            f64::MIN_POSITIVE,
            0.004999999999999999,
            9007199254740993.0,
            // Exact ties between two shortest candidates (Rust takes the upper one).
            f64::from_bits(0x4318_0467_b3a7_ed6d),
            1690060720831323.25,
            0.125,
            2.5,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ] {
            check(x);
        }
        // Random bit patterns (every exponent) and random values of the channels' magnitudes.
        let mut state = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..200_000 {
            check(f64::from_bits(next()));
            let r = next();
            let mantissa = (r >> 11) as f64 / (1u64 << 53) as f64;
            let scale = 10f64.powi((r % 24) as i32 - 12);
            check((mantissa - 0.5) * scale);
            // Short decimals (few digits), where ties between shortest candidates would show.
            check(((r % 100_000) as f64 - 50_000.0) * 10f64.powi((r >> 40) as i32 % 9 - 6));
        }
    }

    #[test]
    fn grid_points_have_no_float_noise() {
        assert_eq!(Num(grid_point(-0.01, 0.0005, 2)).to_string(), "-0.009");
        assert_eq!(Num(grid_point(0.0, 0.1, 17)).to_string(), "1.7");
        assert_eq!(Num(grid_point(-30.0, 0.01, 3001)).to_string(), "0.01");
        // A step that is no decimal: the grid point as computed, to round-off.
        let x = grid_point(0.0, 1.0 / 3.0, 3);
        assert!((x - 1.0).abs() < 1e-15);
    }
}
