//! The exact-characteristics estimate of the density: each point's probability carried along its
//! own trajectory and spread over the image of its probability cell.
//!
//! Each point's GDEE (seed eq. 15) has a velocity that depends on t only, so its characteristics are
//! the trajectory `X(θ_q, t)` itself and the exact solution is `P_q δ(x − X(θ_q, t))`: the density of
//! the response is the image of the probability of Θ under the map θ ↦ X(θ, t). The point set
//! samples that map; this estimate interpolates it over each point's probability cell and pushes the
//! cell's probability forward, with no grid in the evolution and so no numerical diffusion at all.
//!
//! - **One random parameter.** The points are ordered by θ; point q owns the probability interval
//!   `[U_q, U_q + P_q]` (U the cumulative probability) and sits at its middle `u_q`. X is
//!   interpolated linearly in u between neighbouring points, so each half-cell's probability is
//!   spread uniformly over the x-interval between `X_q` and X at the cell edge. At the two ends of the
//!   point set, and beside a point in the atom, the half-cell is extrapolated with the slope of the
//!   other side, so no density lies beyond a sample by more than `P_q/(P_q + P_{q±1})` times the
//!   distance to its neighbour (at most that distance); where no sample lies beyond the atom
//!   value, no edge crosses it (no negative force below a rail's 0 N). The estimate is exact for X piecewise linear
//!   in u and converges to the exact density as points are added.
//! - **Several random parameters.** Each point's cell is taken as a cube in the standardised
//!   parameters (side from the distance to its nearest neighbours), X linear over it with the gradient
//!   of a least-squares fit to the nearest points that are not in the atom; the image is replaced by
//!   the uniform interval of the same mean and variance, `X_q ± |∇X|·ℓ/2`; the intervals' centres are
//!   then drawn towards the mean so that the density keeps the points' variance (the intervals
//!   would add theirs on top of it; see `keep_point_variance`).
//!
//! Points in the atom (see [`crate::atom`]) carry their probability to the atom, never to the
//! density.

use rayon::prelude::*;

use crate::atom::{AtomRule, atom_value, in_atom};
use crate::density::{MassBalance, SolverStatistics};
use crate::error::PdemError;
use crate::gdee::check_inputs;
use crate::histories::Histories;
use crate::station_density::{
    Atom, DensityField, ExactPart, FieldMethod, StationDensity, deposit_pieces, pieces_support,
    support_grid,
};

/// Settings of the characteristics estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CharacteristicsSettings {
    /// Cells of each station's output grid over the support of its density (statistics are exact,
    /// independent of it); default 200.
    pub cells: usize,
    /// How the atom is found (default: automatically).
    pub atom: AtomRule,
}

impl Default for CharacteristicsSettings {
    fn default() -> Self {
        Self {
            cells: 200,
            atom: AtomRule::Auto,
        }
    }
}

/// The parameters of the points, point-major: `values[q·dimension + d]`.
#[derive(Debug, Clone, Copy)]
pub struct PointParameters<'a> {
    /// Number of random parameters s.
    pub dimension: usize,
    /// The values.
    pub values: &'a [f64],
}

/// The characteristics estimate of the density at the history rows `stations`.
pub fn characteristics_density(
    histories: &Histories,
    probability: &[f64],
    parameters: PointParameters,
    stations: &[usize],
    settings: &CharacteristicsSettings,
) -> Result<DensityField, PdemError> {
    check_inputs(histories, probability, stations)?;
    let n = histories.points();
    let s = parameters.dimension;
    if s == 0 || parameters.values.len() != n * s {
        return Err(PdemError::InvalidSettings(format!(
            "{} parameter values for {n} points of dimension {s}",
            parameters.values.len()
        )));
    }
    if let Some(v) = parameters.values.iter().find(|v| !v.is_finite()) {
        return Err(PdemError::InvalidSettings(format!(
            "parameter value {v} is not finite"
        )));
    }
    if settings.cells < 3 {
        return Err(PdemError::InvalidSettings(format!(
            "need at least 3 output cells, got {}",
            settings.cells
        )));
    }
    let atom = atom_value(histories, settings.atom);
    let geometry = if s == 1 {
        CellGeometry::ordered(parameters.values, probability)
    } else {
        CellGeometry::neighbours(parameters.values, s, n)
    };
    let densities = stations
        .par_iter()
        .map_init(
            || Vec::with_capacity(n),
            |values, &k| {
                histories.row_into(k, values);
                station(values, probability, atom, &geometry, settings.cells)
            },
        )
        .collect::<Result<Vec<StationDensity>, _>>()?;
    Ok(DensityField {
        stations: stations.to_vec(),
        t: stations.iter().map(|&k| histories.t()[k]).collect(),
        densities,
        statistics: SolverStatistics::default(),
        method: FieldMethod::Characteristics,
    })
}

/// What does not change along the run: the order of the points in θ (s = 1) or their neighbours
/// and cell sizes (s ≥ 2).
enum CellGeometry {
    Ordered {
        /// Point indices in increasing θ.
        order: Vec<usize>,
        /// Cumulative probability at the start of each ordered point's cell.
        start: Vec<f64>,
    },
    Neighbours {
        /// Per point: (neighbour, standardised offset θ_j − θ_q) nearest first.
        near: Vec<Vec<(usize, Vec<f64>)>>,
        /// Per point: cell side ℓ in standardised units.
        side: Vec<f64>,
    },
}

impl CellGeometry {
    fn ordered(theta: &[f64], probability: &[f64]) -> Self {
        let mut order: Vec<usize> = (0..theta.len()).collect();
        order.sort_by(|&a, &b| theta[a].total_cmp(&theta[b]).then(a.cmp(&b)));
        let mut start = Vec::with_capacity(order.len());
        let mut u = 0.0;
        for &q in &order {
            start.push(u);
            u += probability[q];
        }
        Self::Ordered { order, start }
    }

    fn neighbours(theta: &[f64], s: usize, n: usize) -> Self {
        // Standardise each parameter by its spread over the points.
        let mut scale = vec![1.0; s];
        for (d, sc) in scale.iter_mut().enumerate() {
            let mean = (0..n).map(|q| theta[q * s + d]).sum::<f64>() / n as f64;
            let var = (0..n)
                .map(|q| (theta[q * s + d] - mean).powi(2))
                .sum::<f64>()
                / n as f64;
            if var > 0.0 {
                *sc = var.sqrt();
            }
        }
        let k = (2 * s + 2).min(n.saturating_sub(1));
        let mut near = Vec::with_capacity(n);
        let mut side = Vec::with_capacity(n);
        let ball = unit_ball_volume(s);
        for q in 0..n {
            let mut all: Vec<(f64, usize)> = (0..n)
                .filter(|&j| j != q)
                .map(|j| {
                    let d2 = (0..s)
                        .map(|d| ((theta[j * s + d] - theta[q * s + d]) / scale[d]).powi(2))
                        .sum::<f64>();
                    (d2, j)
                })
                .collect();
            all.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
            all.truncate(k);
            // The ball through the k-th neighbour holds about k cells.
            let r = all.last().map_or(0.0, |a| a.0.sqrt());
            side.push((ball * r.powi(s as i32) / k.max(1) as f64).powf(1.0 / s as f64));
            near.push(
                all.into_iter()
                    .map(|(_, j)| {
                        (
                            j,
                            (0..s)
                                .map(|d| (theta[j * s + d] - theta[q * s + d]) / scale[d])
                                .collect(),
                        )
                    })
                    .collect(),
            );
        }
        Self::Neighbours { near, side }
    }
}

fn unit_ball_volume(s: usize) -> f64 {
    // V_s = π^{s/2}/Γ(s/2 + 1), by the recursion V_s = 2π/s · V_{s−2}.
    let mut v = if s.is_multiple_of(2) { 1.0 } else { 2.0 };
    let mut d = if s.is_multiple_of(2) { 2 } else { 3 };
    while d <= s {
        v *= 2.0 * std::f64::consts::PI / d as f64;
        d += 2;
    }
    v
}

/// The distribution at one station from the point values `x` (point order).
fn station(
    x: &[f64],
    probability: &[f64],
    atom: Option<f64>,
    geometry: &CellGeometry,
    cells: usize,
) -> Result<StationDensity, PdemError> {
    let mut pieces: Vec<(f64, f64, f64)> = Vec::with_capacity(2 * x.len());
    let mut atom_mass = 0.0;
    match geometry {
        CellGeometry::Ordered { order, start } => {
            let m = order.len();
            // Whether any sample lies below / above the atom value at this station.
            let (below, above) = atom.map_or((true, true), |a| {
                (x.iter().any(|&v| v < a), x.iter().any(|&v| v > a))
            });
            let free = |i: usize| !in_atom(x[order[i]], atom);
            let u = |i: usize| start[i] + 0.5 * probability[order[i]];
            for i in 0..m {
                let q = order[i];
                let (xq, pq) = (x[q], probability[q]);
                if !free(i) {
                    atom_mass += pq;
                    continue;
                }
                let left = (i > 0 && free(i - 1)).then(|| i - 1);
                let right = (i + 1 < m && free(i + 1)).then_some(i + 1);
                // Slope dX/du towards a neighbour.
                let slope = |j: usize| (x[order[j]] - xq) / (u(j) - u(i));
                let half = 0.5 * pq;
                // X at the cell's lower (u = start) and upper (u = start + P) edges.
                let lower = match (left, right) {
                    (Some(j), _) => Some(xq - slope(j) * half),
                    (None, Some(j)) => Some(xq - slope(j) * half),
                    (None, None) => None,
                };
                let upper = match (right, left) {
                    (Some(j), _) => Some(xq + slope(j) * half),
                    (None, Some(j)) => Some(xq + slope(j) * half),
                    (None, None) => None,
                };
                // Where no sample lies beyond the atom value, no edge crosses it: the atom bounds a
                // one-sided response (0 N of a rail out of contact), and a steep take-up
                // extrapolated past it put density below 0 N, where no sample can be.
                let bound = |e: f64| match atom {
                    Some(a) if !below && xq > a => e.max(a),
                    Some(a) if !above && xq < a => e.min(a),
                    _ => e,
                };
                let (lower, upper) = (lower.map(bound), upper.map(bound));
                for edge in [lower, upper] {
                    match edge {
                        Some(e) if e.is_finite() => pieces.push((xq.min(e), xq.max(e), half)),
                        _ => pieces.push((xq, xq, half)),
                    }
                }
            }
        }
        CellGeometry::Neighbours { near, side } => {
            for (q, (&xq, &pq)) in x.iter().zip(probability).enumerate() {
                if in_atom(xq, atom) {
                    atom_mass += pq;
                    continue;
                }
                let w = gradient_norm(x, q, &near[q], atom).map_or(0.0, |g| 0.5 * g * side[q]);
                pieces.push((xq - w, xq + w, pq));
            }
            keep_point_variance(&mut pieces);
        }
    }
    let continuous: f64 = pieces.iter().map(|p| p.2).sum();
    // No continuous part: an empty grid around the atom.
    let centre = atom.unwrap_or(0.0);
    let (lo, hi) = pieces_support(&pieces).unwrap_or((centre, centre));
    let grid = support_grid(lo, hi, cells).ok_or_else(|| {
        PdemError::InvalidGrid(format!("no grid of {cells} cells over [{lo}, {hi}]"))
    })?;
    let mut values = vec![0.0; grid.cells()];
    deposit_pieces(&pieces, &grid, &mut values);
    Ok(StationDensity {
        grid,
        values,
        atom: (atom_mass > 0.0).then(|| Atom {
            value: atom.unwrap_or(0.0),
            probability: atom_mass,
        }),
        exact: Some(ExactPart { pieces }),
        mass: MassBalance {
            in_grid: continuous,
            in_atom: atom_mass,
            ..MassBalance::default()
        },
    })
}

/// Makes the intervals' mixture keep the points' mean and variance. The points are a quadrature of
/// the response's distribution: their weighted variance V estimates its variance without bias,
/// and spreading each point over its interval (variance w²/3) adds the mean within-interval
/// variance W on top, so the mixture's variance was V + W. Where the response varies faster in
/// θ than the points resolve (a random irregularity field of many harmonics), the fitted
/// gradients are large and W was 15–20 % of V: the density's standard deviation 8.5 % above the
/// points' and Monte Carlo's. As in variance-corrected kernel estimates (Jones 1991), the centres
/// are drawn towards the mean by c = √(1 − W/V), so that c²V + W = V; where W ≥ V the centres
/// meet at the mean and the widths are scaled by √(V/W) instead. The mean is unchanged, and every
/// centre stays between its point and the mean, so within the points' range.
fn keep_point_variance(pieces: &mut [(f64, f64, f64)]) {
    let p: f64 = pieces.iter().map(|c| c.2).sum();
    if p.is_nan() || p <= 0.0 {
        return;
    }
    let centre = |c: &(f64, f64, f64)| 0.5 * (c.0 + c.1);
    let mean = pieces.iter().map(|c| c.2 * centre(c)).sum::<f64>() / p;
    let v = pieces
        .iter()
        .map(|c| c.2 * (centre(c) - mean).powi(2))
        .sum::<f64>()
        / p;
    let w = pieces
        .iter()
        .map(|c| c.2 * (0.5 * (c.1 - c.0)).powi(2) / 3.0)
        .sum::<f64>()
        / p;
    if !(w > 0.0 && v.is_finite() && w.is_finite()) {
        return;
    }
    let (shrink, scale) = if w < v {
        ((1.0 - w / v).sqrt(), 1.0)
    } else {
        (0.0, (v / w).sqrt())
    };
    for c in pieces.iter_mut() {
        let (m, h) = (centre(c), 0.5 * (c.1 - c.0) * scale);
        let m = mean + shrink * (m - mean);
        (c.0, c.1) = (m - h, m + h);
    }
}

/// |∇X| at point q from a least-squares fit to its nearest neighbours outside the atom, or `None`
/// when too few of them are.
fn gradient_norm(
    x: &[f64],
    q: usize,
    near: &[(usize, Vec<f64>)],
    atom: Option<f64>,
) -> Option<f64> {
    let s = near.first()?.1.len();
    // Normal equations AᵀA g = Aᵀb, s × s, solved by Gaussian elimination with pivoting.
    let mut ata = vec![0.0; s * s];
    let mut atb = vec![0.0; s];
    let mut used = 0;
    for (j, offset) in near {
        if in_atom(x[*j], atom) {
            continue;
        }
        used += 1;
        let b = x[*j] - x[q];
        for r in 0..s {
            atb[r] += offset[r] * b;
            for c in 0..s {
                ata[r * s + c] += offset[r] * offset[c];
            }
        }
    }
    if used < s {
        return None;
    }
    let g = solve_small(&mut ata, &mut atb, s)?;
    Some(g.iter().map(|v| v * v).sum::<f64>().sqrt())
}

fn solve_small(a: &mut [f64], b: &mut [f64], s: usize) -> Option<Vec<f64>> {
    for col in 0..s {
        let pivot =
            (col..s).max_by(|&i, &j| a[i * s + col].abs().total_cmp(&a[j * s + col].abs()))?;
        if a[pivot * s + col].abs() < 1e-300 {
            return None;
        }
        for c in 0..s {
            a.swap(col * s + c, pivot * s + c);
        }
        b.swap(col, pivot);
        for r in col + 1..s {
            let f = a[r * s + col] / a[col * s + col];
            for c in col..s {
                a[r * s + c] -= f * a[col * s + c];
            }
            b[r] -= f * b[col];
        }
    }
    let mut g = vec![0.0; s];
    for r in (0..s).rev() {
        let sum: f64 = (r + 1..s).map(|c| a[r * s + c] * g[c]).sum();
        g[r] = (b[r] - sum) / a[r * s + r];
    }
    g.iter().all(|v| v.is_finite()).then_some(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn linear_map_of_a_uniform_is_exact() -> Result<(), PdemError> {
        // Θ uniform on [0, 1] by 10 equal cells, X = 3θ + 1: the density is uniform on [1, 4].
        let n = 10;
        let theta: Vec<f64> = (0..n).map(|i| (i as f64 + 0.5) / n as f64).collect();
        let p = vec![0.1; n];
        let h = Histories::from_fn(vec![0.0, 1.0], n, |q, t| (3.0 * theta[q] + 1.0) * (1.0 + t))?;
        let field = characteristics_density(
            &h,
            &p,
            PointParameters {
                dimension: 1,
                values: &theta,
            },
            &[0, 1],
            &CharacteristicsSettings::default(),
        )?;
        let st = field.densities[0].statistics(&[0.25, 0.5]);
        assert!((st.mean - 2.5).abs() < 1e-12);
        assert!((st.std - 3.0 / 12f64.sqrt()).abs() < 1e-12);
        assert!((st.quantiles[0] - 1.75).abs() < 1e-12);
        let st = field.densities[1].statistics(&[0.5]);
        assert!((st.quantiles[0] - 5.0).abs() < 1e-12);
        Ok(())
    }
}
