//! # stochrail-pdem — the probability density evolution method
//!
//! The Probability Density Evolution Method (PDEM) of Li & Chen turns a small set of deterministic
//! responses `X(θ_q, t)`, one per *representative point* `θ_q` with *assigned probability* `P_q`, into
//! the probability density `p(x, t)` of the response. It needs two ingredients, and this crate provides
//! both, knowing nothing about railways:
//!
//! 1. **Representative points** ([`point_set`]): the seed's number-theoretic rank-1 lattice (eq. 10),
//!    hyperball screening (eq. 11), the affine map to the parameter box (eq. 12) and the assigned
//!    probabilities (eqs. 13–14); Korobov generating vectors for `s ≥ 2`; exact 1-D Voronoi probabilities;
//!    inverse-CDF points; the GF-discrepancy rearrangement.
//! 2. **The generalized density evolution equation** (GDEE, eq. 15), `∂p/∂t + Ẋ(θ_q, t) ∂p/∂x = 0`,
//!    solved for each point by a two-sided flux-limited TVD finite-difference scheme ([`gdee`]) from the
//!    initial condition `p = P_q δ(x − x_0)` (eq. 16), and summed over the points (eq. 18). A kernel
//!    (δ-sequence) estimator ([`kernel`]) is the alternative of the same family.
//!
//! On top: statistics of the density ([`statistics`]), the equivalent extreme-value distribution and
//! failure probabilities ([`extreme_value`]), Monte Carlo helpers for verification ([`monte_carlo`]) and
//! the canonical test problems with exact answers ([`cases`]).
//!
//! Units: the crate is unit-agnostic. The evolution coordinate `t` may be time (s) or mileage (m); the
//! response `x` carries the unit of the histories it is given.

pub mod atom;
pub mod cases;
pub mod cdf;
pub mod characteristics;
pub mod comoving;
pub mod density;
pub mod discrepancy;
pub mod distribution;
pub mod error;
pub mod extreme_value;
pub mod gdee;
pub mod gf_rearrangement;
pub mod grid;
pub mod histories;
pub mod kernel;
pub mod lattice;
pub mod limiter;
pub mod monte_carlo;
mod point_evolution;
pub mod point_set;
pub mod station_density;
pub mod statistics;
pub mod voronoi;

pub use atom::AtomRule;
pub use cdf::Cdf;
pub use characteristics::{CharacteristicsSettings, PointParameters, characteristics_density};
pub use comoving::{TvdSettings, solve_gdee_comoving};
pub use density::{DensityEvolution, MassBalance, SolverStatistics};
pub use distribution::Distribution;
pub use error::PdemError;
pub use gdee::{
    Barriers, GdeeSettings, TimeStepping, UpdateRegion, evenly_spaced_stations, solve_gdee,
};
pub use grid::{CellWidthChoice, Grid, default_cells, default_grid, default_range};
pub use histories::Histories;
pub use kernel::{Bandwidth, kernel_density};
pub use limiter::Limiter;
pub use point_set::{Assignment, PointMethod, PointSet, PointSetOptions, representative_points};
pub use station_density::{Atom, DensityField, FieldMethod, StationDensity, deposit_pieces};
pub use statistics::{DensityStatistics, STANDARD_QUANTILES, point_set_moments};
