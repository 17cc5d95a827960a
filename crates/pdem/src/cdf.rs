//! The cumulative distribution function of a mixed distribution: piecewise linear between knots,
//! with jumps at atoms and at point masses. Quantiles and Kolmogorov–Smirnov distances are read
//! from it exactly.

/// A right-continuous CDF given at increasing knots `x_i` by its left limit `F(x_i−)` and its value
/// `F(x_i)`; between two knots it is linear from `F(x_i)` to `F(x_{i+1}−)`. Below the first knot it
/// is 0, from the last knot on it is the total mass (which need not be 1).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Cdf {
    x: Vec<f64>,
    below: Vec<f64>,
    at: Vec<f64>,
}

impl Cdf {
    /// Builds the CDF from knots `(x, F(x−), F(x))`, which must be sorted by `x` with
    /// non-decreasing values (checked in debug builds).
    pub fn from_knots(knots: Vec<(f64, f64, f64)>) -> Self {
        debug_assert!(knots.windows(2).all(|w| w[0].0 <= w[1].0));
        let mut cdf = Self::default();
        for (x, below, at) in knots {
            cdf.x.push(x);
            cdf.below.push(below);
            cdf.at.push(at);
        }
        cdf
    }

    /// The CDF of uniform pieces `(lo, hi, mass)` (a point mass where `lo == hi`) plus point
    /// masses `(value, mass)`, built by one sweep over the sorted ends.
    pub fn from_pieces(pieces: &[(f64, f64, f64)], point_masses: &[(f64, f64)]) -> Self {
        // Events: (x, jump, slope change).
        let mut events: Vec<(f64, f64, f64)> = Vec::with_capacity(2 * pieces.len() + 1);
        for &(lo, hi, mass) in pieces {
            if mass == 0.0 {
                continue;
            }
            if hi > lo {
                let slope = mass / (hi - lo);
                events.push((lo, 0.0, slope));
                events.push((hi, 0.0, -slope));
            } else {
                events.push((lo, mass, 0.0));
            }
        }
        for &(x, mass) in point_masses {
            if mass > 0.0 {
                events.push((x, mass, 0.0));
            }
        }
        events.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut knots: Vec<(f64, f64, f64)> = Vec::with_capacity(events.len());
        let (mut f, mut slope, mut last_x) = (0.0, 0.0, f64::NEG_INFINITY);
        let mut i = 0;
        while i < events.len() {
            let x = events[i].0;
            if slope != 0.0 {
                f += slope * (x - last_x);
            }
            let below = f;
            while i < events.len() && events[i].0 == x {
                f += events[i].1;
                slope += events[i].2;
                i += 1;
            }
            // Round-off can leave a tiny slope after the last piece closes.
            if slope.abs() < 1e-300 {
                slope = 0.0;
            }
            knots.push((x, below, f));
            last_x = x;
        }
        // Keep the CDF non-decreasing against round-off in the sweep.
        let mut top = 0.0f64;
        for k in &mut knots {
            k.1 = k.1.max(top);
            k.2 = k.2.max(k.1);
            top = k.2;
        }
        Self::from_knots(knots)
    }

    /// The knots.
    pub fn knots(&self) -> impl Iterator<Item = (f64, f64, f64)> + '_ {
        (0..self.x.len()).map(|i| (self.x[i], self.below[i], self.at[i]))
    }

    /// The total mass, F(+∞).
    pub fn total(&self) -> f64 {
        self.at.last().copied().unwrap_or(0.0)
    }

    /// The smallest and largest knot (the support), or `None` when empty.
    pub fn support(&self) -> Option<(f64, f64)> {
        Some((*self.x.first()?, *self.x.last()?))
    }

    /// F(x).
    pub fn value(&self, x: f64) -> f64 {
        // Index of the first knot > x.
        let i = self.x.partition_point(|&k| k <= x);
        if i == 0 {
            return 0.0;
        }
        if i == self.x.len() {
            return self.total();
        }
        self.linear(i - 1, x)
    }

    /// F(x−), the left limit.
    pub fn left_limit(&self, x: f64) -> f64 {
        let i = self.x.partition_point(|&k| k < x);
        if i == 0 {
            return 0.0;
        }
        if i == self.x.len() {
            return self.total();
        }
        self.linear(i - 1, x)
    }

    /// F on the linear stretch after knot `i` (`x_i ≤ x < x_{i+1}`).
    fn linear(&self, i: usize, x: f64) -> f64 {
        let (x0, x1) = (self.x[i], self.x[i + 1]);
        if x <= x0 {
            return self.at[i];
        }
        let w = ((x - x0) / (x1 - x0)).clamp(0.0, 1.0);
        self.at[i] + w * (self.below[i + 1] - self.at[i])
    }

    /// The `level`-quantile of the normalised distribution: the smallest x with F(x) ≥ level·total.
    pub fn quantile(&self, level: f64) -> f64 {
        let total = self.total();
        if self.x.is_empty() || total <= 0.0 {
            return f64::NAN;
        }
        let target = level * total;
        for i in 0..self.x.len() {
            if self.below[i] >= target && i > 0 {
                // Reached on the linear stretch before knot i.
                let (f0, f1) = (self.at[i - 1], self.below[i]);
                let w = if f1 > f0 {
                    ((target - f0) / (f1 - f0)).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                return self.x[i - 1] + w * (self.x[i] - self.x[i - 1]);
            }
            if self.at[i] >= target {
                return self.x[i];
            }
        }
        self.x[self.x.len() - 1]
    }

    /// The Kolmogorov–Smirnov distance sup |F/total − G| to the empirical CDF `G` of `sorted`
    /// (equally weighted samples, sorted increasingly).
    pub fn ks_distance(&self, sorted: &[f64]) -> f64 {
        let n = sorted.len();
        let total = self.total();
        if n == 0 || total <= 0.0 {
            return f64::NAN;
        }
        let g = |x: f64| sorted.partition_point(|&s| s <= x) as f64 / n as f64;
        let g_left = |x: f64| sorted.partition_point(|&s| s < x) as f64 / n as f64;
        let mut d = 0.0f64;
        // Between consecutive checked points F is linear and G constant: the extremes sit at them.
        for &x in sorted.iter().chain(&self.x) {
            d = d.max((self.value(x) / total - g(x)).abs());
            d = d.max((self.left_limit(x) / total - g_left(x)).abs());
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn uniform_and_atom() {
        // Half the mass uniform on [0, 2], half an atom at 3.
        let cdf = Cdf::from_pieces(&[(0.0, 2.0, 0.5)], &[(3.0, 0.5)]);
        assert_eq!(cdf.total(), 1.0);
        assert!((cdf.value(1.0) - 0.25).abs() < 1e-15);
        assert_eq!(cdf.value(3.0), 1.0);
        assert_eq!(cdf.left_limit(3.0), 0.5);
        assert!((cdf.quantile(0.25) - 1.0).abs() < 1e-15);
        assert_eq!(cdf.quantile(0.75), 3.0);
        // Samples exactly at the quantiles: the KS distance is at most one sample's weight.
        let samples = [0.5, 1.5, 3.0, 3.0];
        assert!(cdf.ks_distance(&samples) <= 0.25 + 1e-15);
    }

    #[test]
    fn overlapping_pieces_add() {
        let cdf = Cdf::from_pieces(&[(0.0, 1.0, 0.5), (0.5, 1.5, 0.5)], &[]);
        assert!((cdf.value(0.75) - (0.375 + 0.125)).abs() < 1e-15);
        assert!((cdf.quantile(0.5) - 0.75).abs() < 1e-15);
    }
}
