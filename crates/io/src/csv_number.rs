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
    fn grid_points_have_no_float_noise() {
        assert_eq!(Num(grid_point(-0.01, 0.0005, 2)).to_string(), "-0.009");
        assert_eq!(Num(grid_point(0.0, 0.1, 17)).to_string(), "1.7");
        assert_eq!(Num(grid_point(-30.0, 0.01, 3001)).to_string(), "0.01");
        // A step that is no decimal: the grid point as computed, to round-off.
        let x = grid_point(0.0, 1.0 / 3.0, 3);
        assert!((x - 1.0).abs() < 1e-15);
    }
}
