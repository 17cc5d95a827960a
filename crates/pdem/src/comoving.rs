//! The seed's TVD scheme in the frame of the point cloud, on a grid sized from the cloud's width.
//!
//! For point q the GDEE `∂p_q/∂t + Ẋ_q(t) ∂p_q/∂x = 0` has a velocity independent of x, so its exact
//! solution is a rigid shift and all the widening a finite-difference scheme produces is its own
//! diffusion. That diffusion grows with the distance each density travels in cells: on a fixed grid,
//! a wheel force oscillating by ±5 kN at the sleeper-passing frequency moves every point by tens of
//! cells per sleeper, thousands of times, while the points differ by a few hundred newtons.
//!
//! The change of variable `ξ = x − m(t)`, with `m(t)` the probability-weighted mean of the points
//! outside the atom, is exact: point q's density moves in ξ with the velocity `Ẋ_q − ṁ`, its motion
//! relative to the cloud. A common oscillation costs nothing; only the points' relative motion is
//! diffused. The grid in ξ is aligned on multiples of its cell width Δ, unbounded (each point keeps
//! a window of cells, so nothing leaves through an edge), and Δ is set from the cloud:
//!
//! - wanted Δ = median gap between adjacent sorted point values / `cells_per_gap`, clamped to
//!   [R/`max_cells_across`, R/`min_cells_across`] with R the cloud's range. One gap per cell is the
//!   resolution the point set itself has: much finer turns the points' deltas into separate strands,
//!   much coarser smears them together (DESIGN.md §2.7);
//! - the grid is rezoned when the wanted Δ differs from the current one by more than `rezone_factor`
//!   (hysteresis: every rezone spreads a density over at most one new cell), each point's density
//!   remapped conservatively (cell masses split by overlap);
//! - every row is split into the fewest sub-steps that keep the Courant number within `cfl`.
//!
//! Points in the atom (see [`crate::atom`]) carry no density; a point that leaves the atom starts a
//! fresh delta at its value. The frame, the grid schedule and the atom membership depend on the
//! point values only, so they are computed first and the points then evolve independently in
//! parallel; each station is summed in point order, bitwise the same for any thread count.

use rayon::prelude::*;

use crate::atom::{AtomRule, atom_value, in_atom};
use crate::density::{MassBalance, SolverStatistics};
use crate::error::PdemError;
use crate::gdee::check_inputs;
use crate::grid::Grid;
use crate::histories::Histories;
use crate::limiter::Limiter;
use crate::station_density::{Atom, DensityField, FieldMethod, StationDensity};

/// Settings of the co-moving TVD solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TvdSettings {
    /// Flux limiter (default superbee).
    pub limiter: Limiter,
    /// Largest Courant number of a sub-step, in (0, 1]; default 0.95.
    pub cfl: f64,
    /// Cells per median gap of adjacent point values (default 1).
    pub cells_per_gap: f64,
    /// Fewest cells across the range of the cloud (default 32).
    pub min_cells_across: f64,
    /// Most cells across the range of the cloud (default 2000).
    pub max_cells_across: f64,
    /// Rezone when the wanted cell width differs from the current one by more than this factor
    /// (default 2).
    pub rezone_factor: f64,
    /// Trim tolerance of a point's window, relative to its initial peak density (default 1e-13).
    pub trim: f64,
    /// How the atom is found (default automatically).
    pub atom: AtomRule,
}

impl Default for TvdSettings {
    fn default() -> Self {
        Self {
            limiter: Limiter::Superbee,
            cfl: 0.95,
            cells_per_gap: 1.0,
            min_cells_across: 32.0,
            max_cells_across: 2000.0,
            rezone_factor: 2.0,
            trim: 1e-13,
            atom: AtomRule::Auto,
        }
    }
}

/// Solves the GDEE of every point in the frame of the cloud and returns the distribution at the
/// history rows `stations`.
pub fn solve_gdee_comoving(
    histories: &Histories,
    probability: &[f64],
    stations: &[usize],
    settings: &TvdSettings,
) -> Result<DensityField, PdemError> {
    check_inputs(histories, probability, stations)?;
    check_settings(settings)?;
    let atom = atom_value(histories, settings.atom);
    let frame = Frame::new(histories, probability, atom, settings);
    let is_station = {
        let mut v = vec![false; histories.rows()];
        for &k in stations {
            v[k] = true;
        }
        v
    };
    let points: Vec<PointTrack> = (0..histories.points())
        .into_par_iter()
        .map(|q| {
            let mut track = PointTrack::default();
            track.evolve(
                histories.point(q),
                probability[q],
                atom,
                &frame,
                &is_station,
                settings,
            );
            track
        })
        .collect();

    let mut statistics = SolverStatistics::default();
    for p in &points {
        statistics.merge(&p.stats);
    }
    let densities = stations
        .par_iter()
        .enumerate()
        .map(|(s, &k)| assemble(s, k, &points, histories, probability, atom, &frame))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(DensityField {
        stations: stations.to_vec(),
        t: stations.iter().map(|&k| histories.t()[k]).collect(),
        densities,
        statistics,
        method: FieldMethod::Tvd,
    })
}

fn check_settings(s: &TvdSettings) -> Result<(), PdemError> {
    let bad = |what: &str, v: f64, expected: &str| {
        Err(PdemError::InvalidSettings(format!(
            "{what} is {v}, expected {expected}"
        )))
    };
    if !(s.cfl > 0.0 && s.cfl <= 1.0) {
        return bad("CFL number", s.cfl, "a value in (0, 1]");
    }
    if !(s.cells_per_gap.is_finite() && s.cells_per_gap > 0.0) {
        return bad("cells per gap", s.cells_per_gap, "a value > 0");
    }
    if !(s.min_cells_across >= 2.0 && s.max_cells_across >= s.min_cells_across) {
        return bad(
            "cells across the cloud",
            s.min_cells_across,
            "2 ≤ min ≤ max",
        );
    }
    if s.max_cells_across.is_nan() || s.max_cells_across > 1e6 {
        return bad("most cells across the cloud", s.max_cells_across, "≤ 1e6");
    }
    if !(s.rezone_factor.is_finite() && s.rezone_factor > 1.0) {
        return bad("rezone factor", s.rezone_factor, "a value > 1");
    }
    if !(s.trim >= 0.0 && s.trim < 1e-3) {
        return bad("trim tolerance", s.trim, "a value in [0, 1e-3)");
    }
    Ok(())
}

/// The frame `m(t)` and the cell width Δ at every row.
struct Frame {
    mean: Vec<f64>,
    dx: Vec<f64>,
}

impl Frame {
    fn new(
        histories: &Histories,
        probability: &[f64],
        atom: Option<f64>,
        settings: &TvdSettings,
    ) -> Self {
        let rows = histories.rows();
        let mut mean = Vec::with_capacity(rows);
        let mut dx = Vec::with_capacity(rows);
        let mut row = Vec::with_capacity(histories.points());
        let mut free: Vec<f64> = Vec::with_capacity(histories.points());
        let mut gaps: Vec<f64> = Vec::with_capacity(histories.points());
        let (lo, hi) = histories.value_range();
        // Width of the grid while the cloud has no extent yet (all points at one value).
        let floor = 1e-6 * lo.abs().max(hi.abs()).max(f64::MIN_POSITIVE);
        let mut current: Option<f64> = None;
        let mut last_mean = 0.0;
        // Largest range of the cloud since it was last empty: TVD densities never contract, so the
        // cells stay wide enough for the widest of them.
        let mut widest: f64 = 0.0;
        for k in 0..rows {
            histories.row_into(k, &mut row);
            let (mut w, mut wx) = (0.0, 0.0);
            free.clear();
            for (&x, &p) in row.iter().zip(probability) {
                if !in_atom(x, atom) {
                    w += p;
                    wx += p * x;
                    free.push(x);
                }
            }
            let m = if w > 0.0 { wx / w } else { last_mean };
            last_mean = m;
            mean.push(m);
            free.sort_by(f64::total_cmp);
            let range = match (free.first(), free.last()) {
                (Some(a), Some(b)) => b - a,
                _ => 0.0,
            };
            widest = if free.is_empty() {
                0.0
            } else {
                widest.max(range)
            };
            let coarsest_needed = widest / settings.max_cells_across;
            if range > 0.0 {
                gaps.clear();
                gaps.extend(free.windows(2).map(|p| p[1] - p[0]).filter(|g| *g > 0.0));
                let mid = gaps.len() / 2;
                let (_, median, _) = gaps.select_nth_unstable_by(mid, f64::total_cmp);
                let wanted = (*median / settings.cells_per_gap)
                    .min(range / settings.min_cells_across)
                    .max(coarsest_needed);
                current = match current {
                    Some(c)
                        if wanted <= c * settings.rezone_factor
                            && wanted >= c / settings.rezone_factor =>
                    {
                        Some(c)
                    }
                    _ => Some(wanted),
                };
            } else if let Some(c) = current
                && c < coarsest_needed
            {
                current = Some(coarsest_needed);
            }
            dx.push(current.unwrap_or(floor));
        }
        // Rows before the cloud first has an extent take the first width it gets.
        if let Some(first) = dx.iter().position(|&d| d != floor) {
            let d = dx[first];
            for v in &mut dx[..first] {
                *v = d;
            }
        }
        Self { mean, dx }
    }
}

/// Ghost cells kept on each side of a window: a face flux reads two cells upwind, and a sub-step
/// widens the density by up to two cells.
const PAD: usize = 4;

/// One point's density through the run, with snapshots at the stations.
#[derive(Default)]
struct PointTrack {
    /// Cell values; `buf[i]` is global cell `first + i`.
    buf: Vec<f64>,
    first: i64,
    /// Non-zero range `[lo, hi)` in `buf`; empty when the point carries no density.
    lo: usize,
    hi: usize,
    flux: Vec<f64>,
    /// Current cell width.
    dx: f64,
    trim_density: f64,
    /// Mass dropped by trimming so far.
    trimmed: f64,
    stats: SolverStatistics,
    /// Per station: (first global cell, length, offset in `snap_values`, trimmed mass so far).
    snaps: Vec<(i64, usize, usize, f64)>,
    snap_values: Vec<f64>,
}

impl PointTrack {
    fn active(&self) -> bool {
        self.hi > self.lo
    }

    fn evolve(
        &mut self,
        x: &[f64],
        probability: f64,
        atom: Option<f64>,
        frame: &Frame,
        is_station: &[bool],
        settings: &TvdSettings,
    ) {
        for k in 0..x.len() {
            if k > 0 && frame.dx[k] != frame.dx[k - 1] && self.active() {
                self.rezone(frame.dx[k - 1], frame.dx[k]);
            }
            if in_atom(x[k], atom) {
                // The point's probability is in the atom: its density (less what was trimmed)
                // leaves the grid.
                self.clear();
            } else if !self.active() {
                if probability > 0.0 {
                    self.start(x[k] - frame.mean[k], probability, frame.dx[k], settings);
                }
            } else {
                let d = (x[k] - x[k - 1]) - (frame.mean[k] - frame.mean[k - 1]);
                self.advance(d, frame.dx[k], settings);
            }
            if is_station[k] {
                self.snapshot();
            }
        }
    }

    fn clear(&mut self) {
        for v in &mut self.buf[self.lo..self.hi] {
            *v = 0.0;
        }
        self.lo = 0;
        self.hi = 0;
    }

    /// A delta of mass `probability` at ξ, split linearly over the two nearest cell centres.
    fn start(&mut self, xi: f64, probability: f64, dx: f64, settings: &TvdSettings) {
        let s = xi / dx - 0.5;
        let i = s.floor();
        let w = s - i;
        let height = probability / dx;
        self.dx = dx;
        self.trim_density = settings.trim * height;
        self.place(i as i64, 2);
        let at = (i as i64 - self.first) as usize;
        self.buf[at] = (1.0 - w) * height;
        self.buf[at + 1] = w * height;
        self.lo = at;
        self.hi = at + 2;
        self.trim();
    }

    /// Makes `buf` hold global cells `[cell − PAD, cell + len + PAD)`, keeping the current values.
    fn place(&mut self, cell: i64, len: usize) {
        // The cells needed: the wanted ones and, when active, the current ones, each with PAD.
        let (mut lo_cell, mut hi_cell) = (cell - PAD as i64, cell + (len + PAD) as i64);
        if self.active() {
            lo_cell = lo_cell.min(self.first + self.lo as i64 - PAD as i64);
            hi_cell = hi_cell.max(self.first + self.hi as i64 + PAD as i64);
        }
        if lo_cell >= self.first && hi_cell <= self.first + self.buf.len() as i64 {
            return;
        }
        // Rebuild with slack, copying the active cells.
        let slack = ((hi_cell - lo_cell) as usize).max(16);
        let new_first = lo_cell - slack as i64;
        let mut buf = vec![0.0; (hi_cell - lo_cell) as usize + 2 * slack];
        if self.active() {
            let len = self.hi - self.lo;
            let off = (self.first + self.lo as i64 - new_first) as usize;
            buf[off..off + len].copy_from_slice(&self.buf[self.lo..self.hi]);
            self.lo = off;
            self.hi = off + len;
        }
        self.buf = buf;
        self.first = new_first;
    }

    /// Moves the density by `d` on cells of width `dx`.
    fn advance(&mut self, d: f64, dx: f64, settings: &TvdSettings) {
        self.stats.point_rows += 1;
        if d == 0.0 {
            return;
        }
        let n_sub = ((d.abs() / (settings.cfl * dx)).ceil() as u64).max(1);
        self.stats.max_substeps_per_row = self.stats.max_substeps_per_row.max(n_sub);
        let r = d / (n_sub as f64 * dx);
        for _ in 0..n_sub {
            match settings.limiter {
                Limiter::Superbee => self.substep(r, Limiter::Superbee),
                Limiter::Minmod => self.substep(r, Limiter::Minmod),
                Limiter::VanLeer => self.substep(r, Limiter::VanLeer),
                Limiter::Upwind => self.substep(r, Limiter::Upwind),
                Limiter::LaxWendroff => self.substep(r, Limiter::LaxWendroff),
            }
        }
    }

    /// One sub-step of the two-sided flux-limited scheme (see [`crate::point_evolution`]).
    #[inline(always)]
    fn substep(&mut self, r: f64, limiter: Limiter) {
        let cell = self.first + self.lo as i64;
        self.place(cell, self.hi - self.lo);
        let (a, b) = (self.lo - 2, self.hi + 2);
        let p = &mut self.buf;
        self.flux.resize(b - a + 1, 0.0);
        let flux = &mut self.flux[..b - a + 1];
        let half = 0.5 * r.abs() * (1.0 - r.abs());
        // Face k lies between cells a + k − 1 and a + k.
        if r > 0.0 {
            for (k, fl) in flux.iter_mut().enumerate() {
                let s = a + k;
                let d = p[s] - p[s - 1];
                let d_up = p[s - 1] - p[s - 2];
                *fl = r * p[s - 1] + half * limiter.limited_difference(d_up, d);
            }
        } else {
            for (k, fl) in flux.iter_mut().enumerate() {
                let s = a + k;
                let d = p[s] - p[s - 1];
                let d_up = p[s + 1] - p[s];
                *fl = r * p[s] + half * limiter.limited_difference(d_up, d);
            }
        }
        for (k, v) in p[a..b].iter_mut().enumerate() {
            *v -= flux[k + 1] - flux[k];
        }
        self.lo = a;
        self.hi = b;
        self.trim();
        self.stats.substeps += 1;
        self.stats.cell_updates += (b - a) as u64;
        self.stats.max_window = self.stats.max_window.max(self.hi - self.lo);
    }

    fn trim(&mut self) {
        let tol = self.trim_density;
        while self.lo < self.hi && self.buf[self.lo].abs() <= tol {
            self.trimmed += self.buf[self.lo] * self.dx;
            self.buf[self.lo] = 0.0;
            self.lo += 1;
        }
        while self.hi > self.lo && self.buf[self.hi - 1].abs() <= tol {
            self.trimmed += self.buf[self.hi - 1] * self.dx;
            self.buf[self.hi - 1] = 0.0;
            self.hi -= 1;
        }
    }

    /// Remaps the density from cells of width `from` to cells of width `to`, conserving each
    /// cell's mass (split by overlap).
    fn rezone(&mut self, from: f64, to: f64) {
        let cells: Vec<(f64, f64, f64)> = (self.lo..self.hi)
            .map(|i| {
                let j = (self.first + i as i64) as f64;
                (j * from, (j + 1.0) * from, self.buf[i] * from)
            })
            .collect();
        let (Some(lo), Some(hi)) = (cells.first().map(|c| c.0), cells.last().map(|c| c.1)) else {
            return;
        };
        let j0 = (lo / to).floor() as i64;
        let j1 = (hi / to).ceil() as i64;
        let len = (j1 - j0).max(1) as usize;
        self.clear();
        self.place(j0, len);
        let off = (j0 - self.first) as usize;
        for &(a, b, mass) in &cells {
            if mass == 0.0 {
                continue;
            }
            let k0 = (a / to).floor() as i64;
            let k1 = ((b / to).ceil() as i64).max(k0 + 1);
            for k in k0..k1 {
                let overlap = (b.min((k + 1) as f64 * to) - a.max(k as f64 * to)).max(0.0);
                self.buf[off + (k - j0) as usize] += mass * overlap / (b - a) / to;
            }
        }
        self.lo = off;
        self.hi = off + len;
        self.dx = to;
        self.trim_density *= from / to;
        self.trim();
    }

    fn snapshot(&mut self) {
        let offset = self.snap_values.len();
        if self.active() {
            self.snap_values
                .extend_from_slice(&self.buf[self.lo..self.hi]);
            self.snaps.push((
                self.first + self.lo as i64,
                self.hi - self.lo,
                offset,
                self.trimmed,
            ));
        } else {
            self.snaps.push((0, 0, offset, self.trimmed));
        }
    }
}

/// Sums station `s` (history row `k`) over the points, in point order.
fn assemble(
    s: usize,
    k: usize,
    points: &[PointTrack],
    histories: &Histories,
    probability: &[f64],
    atom: Option<f64>,
    frame: &Frame,
) -> Result<StationDensity, PdemError> {
    let dx = frame.dx[k];
    let (mut lo, mut hi) = (i64::MAX, i64::MIN);
    let mut atom_mass = 0.0;
    let mut trimmed = 0.0;
    for (q, p) in points.iter().enumerate() {
        let (first, len, _, tr) = p.snaps[s];
        trimmed += tr;
        if len > 0 {
            lo = lo.min(first);
            hi = hi.max(first + len as i64);
        }
        if in_atom(histories.value(q, k), atom) {
            atom_mass += probability[q];
        }
    }
    let (lo, hi) = if lo < hi {
        (lo, hi.max(lo + 2))
    } else {
        // Nothing on the grid: an empty grid around the atom (or the frame).
        let c = ((atom.unwrap_or(frame.mean[k]) - frame.mean[k]) / dx).floor() as i64;
        (c - 1, c + 1)
    };
    let cells = (hi - lo) as usize;
    let mut values = vec![0.0; cells];
    for p in points {
        let (first, len, offset, _) = p.snaps[s];
        if len == 0 {
            continue;
        }
        let at = (first - lo) as usize;
        for (v, w) in values[at..at + len]
            .iter_mut()
            .zip(&p.snap_values[offset..offset + len])
        {
            *v += w;
        }
    }
    let m = frame.mean[k];
    let grid = Grid::new(m + lo as f64 * dx, m + hi as f64 * dx, cells)?;
    let in_grid = values.iter().sum::<f64>() * dx;
    Ok(StationDensity {
        grid,
        values,
        atom: (atom_mass > 0.0).then(|| Atom {
            value: atom.unwrap_or(0.0),
            probability: atom_mass,
        }),
        exact: None,
        mass: MassBalance {
            in_grid,
            in_atom: atom_mass,
            trimmed,
            ..MassBalance::default()
        },
    })
}
