//! The evolving probability density `p(x, t)` at the output stations, with its mass balance.

use crate::grid::Grid;
use crate::statistics::{DensityStatistics, density_statistics};

/// Where the probability mass is at a station. All terms are probabilities (dimensionless) and add
/// up to the total assigned probability (1 for a normalised point set) within round-off.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MassBalance {
    /// Mass on the grid: Σ p_i Δx.
    pub in_grid: f64,
    /// Mass that has left through the two ends of the grid so far.
    pub through_edges: f64,
    /// Mass absorbed by the barriers so far (first-passage probability).
    pub absorbed: f64,
    /// Mass dropped by the moving window where the density fell below the trim tolerance.
    pub trimmed: f64,
    /// Mass in the atom of a mixed distribution (see [`crate::atom`]).
    pub in_atom: f64,
}

impl MassBalance {
    /// Sum of all terms: the total probability, conserved by the scheme.
    pub fn total(&self) -> f64 {
        self.in_grid + self.through_edges + self.absorbed + self.trimmed + self.in_atom
    }

    pub(crate) fn add(&mut self, other: &MassBalance) {
        self.in_grid += other.in_grid;
        self.through_edges += other.through_edges;
        self.absorbed += other.absorbed;
        self.trimmed += other.trimmed;
        self.in_atom += other.in_atom;
    }
}

/// Work done by a solver, for benchmarks and snapshot tests of the method's behaviour.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SolverStatistics {
    /// Rows of the history advanced, summed over the points.
    pub point_rows: u64,
    /// Finite-difference sub-steps, summed over the points.
    pub substeps: u64,
    /// Cell updates, summed over the points and sub-steps.
    pub cell_updates: u64,
    /// Widest moving window (cells) seen.
    pub max_window: usize,
    /// Largest number of sub-steps one point needed for one row.
    pub max_substeps_per_row: u64,
}

impl SolverStatistics {
    pub(crate) fn merge(&mut self, other: &SolverStatistics) {
        self.point_rows += other.point_rows;
        self.substeps += other.substeps;
        self.cell_updates += other.cell_updates;
        self.max_window = self.max_window.max(other.max_window);
        self.max_substeps_per_row = self.max_substeps_per_row.max(other.max_substeps_per_row);
    }
}

/// The density `p(x, t)` of the response at the output stations (eq. 18: the sum over the points of
/// the solutions of eq. 15).
#[derive(Debug, Clone, PartialEq)]
pub struct DensityEvolution {
    /// The response grid.
    pub grid: Grid,
    /// Row indices of the history at which the density was stored.
    pub stations: Vec<usize>,
    /// The evolution coordinate at the stations.
    pub t: Vec<f64>,
    /// Density, row-major `[station][cell]`, in 1/(unit of the response).
    pub density: Vec<f64>,
    /// Mass balance at each station.
    pub mass: Vec<MassBalance>,
    /// Kernel bandwidth at each station (kernel method only; empty for the TVD scheme).
    pub bandwidth: Vec<f64>,
    /// Work done.
    pub statistics: SolverStatistics,
}

impl DensityEvolution {
    /// Number of stations.
    pub fn station_count(&self) -> usize {
        self.stations.len()
    }

    /// The density at station `s` (one value per cell).
    pub fn row(&self, s: usize) -> &[f64] {
        let n = self.grid.cells();
        &self.density[s * n..(s + 1) * n]
    }

    /// Mean, standard deviation, quantiles and mass of the density at station `s`.
    pub fn statistics_at(&self, s: usize, quantiles: &[f64]) -> DensityStatistics {
        density_statistics(&self.grid, self.row(s), quantiles)
    }

    /// The smallest density value anywhere (negative only for non-TVD schemes).
    pub fn min_density(&self) -> f64 {
        self.density.iter().copied().fold(f64::INFINITY, f64::min)
    }
}
