//! The Sperling ride index Wz of a carbody acceleration record, as GB/T 5599-2019 (Annex E)
//! states it, after Sperling's index (Garg & Dukkipati, *Dynamics of Railway Vehicle Systems*,
//! 1984): each spectral line `i` of the window's discrete Fourier transform, of amplitude
//! `A_i` (m/s²) at frequency `f_i` (Hz), scores
//!
//! ```text
//! W_i = 3.57 · (A_i³ / f_i · F(f_i))^(1/10),
//! ```
//!
//! and the lines add as `Wz = (Σ W_i¹⁰)^(1/10)` over 0.5–40 Hz. With `A` in cm/s² the constant is
//! Sperling's 0.896 (0.896 · 100^0.3 = 3.567). `F(f)` is the frequency weighting: vertical
//! 0.325 f² (0.5–5.9 Hz), 400/f² (5.9–20 Hz), 1 above 20 Hz; lateral 0.8 f² (0.5–5.4 Hz),
//! 650/f² (5.4–26 Hz), 1 above 26 Hz. Wz is dimensionless.
//!
//! The window is 5 s of running ([`SPERLING_WINDOW_S`], GB/T 5599-2019's sample length, the same
//! as UIC 513's; Zhang et al., J. Tongji Univ. 2023, doi 10.11908/j.issn.0253-374x.22146). The
//! lines are those of a plain (rectangular-window) DFT: the mean drops out of every line but the
//! zeroth, and a sinusoid on a line gives its amplitude exactly, so the index of a sum of
//! sinusoids is the standard's energy sum. The cubic sum depends on the window length (Deng et
//! al., Veh. Syst. Dyn. 2020, doi 10.1080/00423114.2019.1677923): compare indices over one length.

use std::f64::consts::PI;

/// Length of the Sperling window (s).
pub const SPERLING_WINDOW_S: f64 = 5.0;
/// Lowest frequency line that counts (Hz).
pub const SPERLING_MIN_HZ: f64 = 0.5;
/// Shortest window a study may ask for (s): its line spacing 1/T reaches the 0.5 Hz band edge.
pub const MIN_SPERLING_WINDOW_S: f64 = 1.0 / SPERLING_MIN_HZ;
/// Highest frequency line that counts (Hz).
pub const SPERLING_MAX_HZ: f64 = 40.0;
/// The constant of the index with the acceleration in m/s².
pub const SPERLING_CONSTANT: f64 = 3.57;

/// The direction of the vibration, which sets the frequency weighting.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SperlingDirection {
    /// Vertical vibration of the carbody.
    Vertical,
    /// Lateral vibration of the carbody.
    Lateral,
}

impl SperlingDirection {
    /// The frequency weighting `F(f)` at `f` (Hz).
    pub fn weighting(self, f: f64) -> f64 {
        let (low, knee, high, top) = match self {
            SperlingDirection::Vertical => (0.325, 5.9, 400.0, 20.0),
            SperlingDirection::Lateral => (0.8, 5.4, 650.0, 26.0),
        };
        if f < knee {
            low * f * f
        } else if f < top {
            high / (f * f)
        } else {
            1.0
        }
    }

    /// The index of one sinusoid of amplitude `a` (m/s²) at `f` (Hz): the closed form.
    pub fn line_index(self, a: f64, f: f64) -> f64 {
        SPERLING_CONSTANT * (a.powi(3) / f * self.weighting(f)).powf(0.1)
    }
}

/// The spectral lines of a window of `n` samples `dt` apart that count: `k` with
/// 0.5 Hz ≤ k/(n·dt) ≤ 40 Hz, below the Nyquist line.
fn lines(n: usize, dt: f64) -> std::ops::Range<usize> {
    let span = n as f64 * dt;
    let first = ((SPERLING_MIN_HZ * span).ceil() as usize).max(1);
    let last = ((SPERLING_MAX_HZ * span).floor() as usize).min(n.saturating_sub(1) / 2);
    first..(last + 1).max(first)
}

/// Σ A_i³ F(f_i)/f_i of a window's lines.
fn cubic_sum(
    direction: SperlingDirection,
    sums: &[(f64, f64)],
    first: usize,
    n: usize,
    dt: f64,
) -> f64 {
    let span = n as f64 * dt;
    sums.iter()
        .enumerate()
        .map(|(j, (re, im))| {
            let f = (first + j) as f64 / span;
            let a = 2.0 * re.hypot(*im) / n as f64;
            a.powi(3) / f * direction.weighting(f)
        })
        .sum()
}

/// The DFT sums of the lines `range` of `x` (rectangular window).
fn dft(x: &[f64], range: std::ops::Range<usize>) -> Vec<(f64, f64)> {
    let n = x.len() as f64;
    range
        .map(|k| {
            let w = 2.0 * PI * k as f64 / n;
            x.iter().enumerate().fold((0.0, 0.0), |(re, im), (m, v)| {
                let (s, c) = (w * m as f64).sin_cos();
                (re + v * c, im - v * s)
            })
        })
        .collect()
}

fn finite(x: &[f64]) -> Vec<f64> {
    x.iter()
        .map(|v| if v.is_finite() { *v } else { 0.0 })
        .collect()
}

/// The Sperling index of the whole record `x` (m/s², samples `dt` s apart); 0 when no line of
/// 0.5–40 Hz fits (a record shorter than 2 s at 0.5 Hz has its first line higher).
pub fn sperling_index(x: &[f64], dt: f64, direction: SperlingDirection) -> f64 {
    let x = finite(x);
    let range = lines(x.len(), dt);
    let first = range.start;
    let sums = dft(&x, range);
    SPERLING_CONSTANT * cubic_sum(direction, &sums, first, x.len(), dt).powf(0.1)
}

/// The Sperling index along the record `x` (m/s², samples `dt` s apart): at each row the index
/// of the `window_s` window centred on it, the window shifted inside the record near its ends (so
/// every row's window has the same length and frequency lines), and the whole record where it
/// is shorter than the window. The windows slide by one sample with the sliding-DFT update
/// `X_k ← (X_k − x_out + x_in)·e^{i2πk/n}`, recomputed directly every 65536 shifts against
/// rounding drift (which stays near 1e-12 relative over that many).
pub fn sliding_sperling(
    x: &[f64],
    dt: f64,
    window_s: f64,
    direction: SperlingDirection,
) -> Vec<f64> {
    let x = finite(x);
    let len = x.len();
    if len == 0 {
        return Vec::new();
    }
    let n = ((window_s / dt).round() as usize).clamp(1, len);
    let range = lines(n, dt);
    let first = range.start;
    let starts = len - n + 1;
    let mut per_start = Vec::with_capacity(starts);
    let mut sums = dft(&x[..n], range.clone());
    let turns: Vec<(f64, f64)> = range
        .clone()
        .map(|k| (2.0 * PI * k as f64 / n as f64).sin_cos())
        .map(|(s, c)| (c, s))
        .collect();
    for s in 0..starts {
        if s > 0 {
            if s % 65536 == 0 {
                sums = dft(&x[s..s + n], range.clone());
            } else {
                let delta = x[s + n - 1] - x[s - 1];
                for ((re, im), (c, sn)) in sums.iter_mut().zip(&turns) {
                    let r = *re + delta;
                    (*re, *im) = (r * c - *im * sn, r * sn + *im * c);
                }
            }
        }
        per_start.push(SPERLING_CONSTANT * cubic_sum(direction, &sums, first, n, dt).powf(0.1));
    }
    (0..len)
        .map(|k| per_start[k.saturating_sub(n / 2).min(starts - 1)])
        .collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    fn sine(a: f64, f: f64, dt: f64, n: usize, phase: f64) -> Vec<f64> {
        (0..n)
            .map(|m| a * (2.0 * PI * f * m as f64 * dt + phase).sin())
            .collect()
    }

    #[test]
    fn the_two_stated_constants_agree() {
        // 3.57 with m/s² and Sperling's 0.896 with cm/s² are the same index to their rounding
        // (3.567 against 3.57: within 0.1 %).
        let a: f64 = 0.3;
        let cm = 0.896 * (100.0 * a).powf(0.3);
        let m = SPERLING_CONSTANT * a.powf(0.3);
        assert!((cm / m - 1.0).abs() < 1e-3, "{cm} vs {m}");
    }

    #[test]
    fn a_sinusoid_on_a_line_gives_the_closed_form() {
        // 5 s at 200 Hz: lines every 0.2 Hz, so 1, 3.2, 8 and 30 Hz are lines; with an offset (the
        // mean drops out) and a phase. The DFT gives the amplitude to rounding: 1e-9 relative.
        let (dt, n) = (1.0 / 200.0, 1000);
        for direction in [SperlingDirection::Vertical, SperlingDirection::Lateral] {
            for (a, f) in [(0.3, 1.0), (0.5, 3.2), (0.2, 8.0), (1.0, 30.0)] {
                let x: Vec<f64> = sine(a, f, dt, n, 0.7).iter().map(|v| v + 0.4).collect();
                let w = sperling_index(&x, dt, direction);
                let exact = direction.line_index(a, f);
                assert!(
                    (w / exact - 1.0).abs() < 1e-9,
                    "{direction:?} {f} Hz: {w} vs {exact}"
                );
            }
        }
        // A textbook check of the closed form: 0.3 m/s² vertical at 1 Hz is 2.22.
        let w = SperlingDirection::Vertical.line_index(0.3, 1.0);
        assert!((w - 2.22).abs() < 0.01, "{w}");
    }

    #[test]
    fn two_sinusoids_add_as_the_tenth_powers() {
        let (dt, n) = (1.0 / 200.0, 1000);
        let direction = SperlingDirection::Vertical;
        let x: Vec<f64> = sine(0.3, 1.4, dt, n, 0.0)
            .iter()
            .zip(sine(0.1, 12.0, dt, n, 1.1))
            .map(|(a, b)| a + b)
            .collect();
        let w = sperling_index(&x, dt, direction);
        let exact = (direction.line_index(0.3, 1.4).powi(10)
            + direction.line_index(0.1, 12.0).powi(10))
        .powf(0.1);
        assert!((w / exact - 1.0).abs() < 1e-9, "{w} vs {exact}");
        // Each alone is smaller than both.
        assert!(w > direction.line_index(0.3, 1.4) && w > direction.line_index(0.1, 12.0));
    }

    #[test]
    fn lines_outside_the_band_do_not_count() {
        // 0.2 Hz and 60 Hz lie outside 0.5–40 Hz: the index is 0 to rounding.
        let (dt, n) = (1.0 / 200.0, 1000);
        let x: Vec<f64> = sine(1.0, 0.2, dt, n, 0.0)
            .iter()
            .zip(sine(1.0, 60.0, dt, n, 0.0))
            .map(|(a, b)| a + b)
            .collect();
        let w = sperling_index(&x, dt, SperlingDirection::Lateral);
        assert!(w < 0.05, "{w}");
    }

    #[test]
    fn the_sliding_index_matches_the_window_computed_directly() {
        // 12 s of a 2 Hz sinusoid growing along the record, 2.5 s windows at 100 Hz: every row's
        // value is its window's index computed from scratch (sliding DFT vs direct, 1e-9).
        let (dt, len, window) = (0.01, 1200, 2.5);
        let x: Vec<f64> = (0..len)
            .map(|m| {
                let t = m as f64 * dt;
                (0.1 + 0.05 * t) * (2.0 * PI * 2.0 * t).sin() + 0.02 * (2.0 * PI * 17.3 * t).cos()
            })
            .collect();
        let direction = SperlingDirection::Vertical;
        let along = sliding_sperling(&x, dt, window, direction);
        assert_eq!(along.len(), len);
        let n = 250;
        for k in [0_usize, 100, 125, 600, 1074, 1075, 1199] {
            let s = k.saturating_sub(n / 2).min(len - n);
            let direct = sperling_index(&x[s..s + n], dt, direction);
            assert!(
                (along[k] / direct - 1.0).abs() < 1e-9,
                "row {k}: {} vs {direct}",
                along[k]
            );
        }
        // The amplitude grows, so does the index.
        assert!(along[len - 1] > along[0]);
        // A record shorter than the window: its whole length, one value.
        let short = sliding_sperling(&x[..100], dt, window, direction);
        let whole = sperling_index(&x[..100], dt, direction);
        assert!(short.iter().all(|v| (v - whole).abs() < 1e-12 && *v >= 0.0));
        assert!(sliding_sperling(&[], dt, window, direction).is_empty());
    }
}
