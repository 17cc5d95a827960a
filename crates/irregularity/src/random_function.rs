//! The low-dimensional random-field model: the random-function spectral representation of Liu,
//! Liu & Peng (2016), "Random function based spectral representation of stationary and
//! non-stationary stochastic processes", Probabilistic Engineering Mechanics 45, 115–126.
//!
//! The spectral representation x(s) = Σ_k √(S(f_k)Δf) (X_k cos 2πf_k s + Y_k sin 2πf_k s) gives
//! the target spectrum whenever the X_k, Y_k are standard orthonormal: zero mean, E[X_j X_k] =
//! E[Y_j Y_k] = δ_jk, E[X_j Y_k] = 0. Liu et al. make them functions of two elementary random
//! variables, X_k = cas(n_k Θ₁), Y_k = cas(n_k Θ₂) with cas t = cos t + sin t and Θ₁, Θ₂
//! independent and uniform on [−π, π]: E[cas(mΘ) cas(nΘ)] = δ_mn for positive integers m, n, so
//! any distinct positive integers n_k keep the set orthonormal, and a point set of a few hundred
//! points in [0,1]² then stands for the whole random field in a PDEM analysis.
//!
//! Choices made here (not from the paper), with their reasons:
//! * The four components use disjoint sets of integers n_k out of 1…4N, so every X, Y of one
//!   component is orthogonal to every X, Y of another: the components are uncorrelated with each
//!   other at every lag, as the track-level spectra assume, while sharing the same Θ's.
//! * The integers are put in a fixed pseudo-random order (ChaCha8 from [`ORDERING_SEED`], Fisher–
//!   Yates) rather than n_k = k: with n_k = k and equally spaced f_k every sample would be the
//!   correlation function shifted by ±Θ/(2πΔf), a few pulses rather than an irregular profile.
//! * With 4 elementary variables, vertical profile and cross level use (Θ₁, Θ₂), alignment and
//!   gauge (Θ₃, Θ₄); with 2, all four use (Θ₁, Θ₂).
//!
//! Only second-order properties (the ensemble PSD) are guaranteed; the samples are not exactly
//! Gaussian.
//!
//! **On a point set.** The orthonormality above is over the continuous Θ's (Monte Carlo). Over the n
//! points of a PDEM lattice it holds only for integers whose lattice frequencies differ
//! ([`crate::LatticeLayout`]), and an n-point ensemble can carry at most n − 1 orthonormal
//! coefficients at all. [`RandomFunctionField::new`] takes as many terms as asked (integers up to
//! 4N): on n points its coefficients alias, and the ensemble's variance at a station is then off by
//! about √(2/n) (≈ 8 % for 300 points), as if the points were n Monte Carlo samples.
//! [`RandomFunctionField::on_lattice`] chooses the integers from the lattice's free frequency pairs
//! instead, at most (n − 1)/8 log-spaced terms per component, so that the point set reproduces the
//! field's mean and covariance exactly at every station and lag, and Monte Carlo over continuous
//! Θ's samples the same field.

use rand::{RngCore, SeedableRng};
use rand_chacha::ChaCha8Rng;

use crate::band::WavelengthBand;
use crate::component::TrackComponent;
use crate::error::IrregularityError;
use crate::lattice_layout::LatticeLayout;
use crate::mileage_grid::MileageGrid;
use crate::spectral_model::SpectralModel;
use crate::spectrum::Spectrum;
use crate::synthesis::synthesize;
use crate::track_irregularity::TrackIrregularity;

/// Seed of the fixed ordering of the integers n_k. Changing it changes every sample.
pub const ORDERING_SEED: u64 = 0x5354_4f43_4852_4149; // "STOCHRAI"

/// The random field: a point θ ∈ [0,1]^dims gives one sample.
#[derive(Debug, Clone, PartialEq)]
pub struct RandomFunctionField {
    model: SpectralModel,
    dims: usize,
    /// n_k of each component's X_k and Y_k.
    orders_x: [Vec<u64>; 4],
    orders_y: [Vec<u64>; 4],
}

/// Free frequency pairs one term takes: X and Y of four components, two coefficients per pair.
const PAIRS_PER_TERM: usize = 4;

fn shuffle<T>(v: &mut [T], rng: &mut ChaCha8Rng) {
    for i in (1..v.len()).rev() {
        let j = (rng.next_u64() % (i as u64 + 1)) as usize;
        v.swap(i, j);
    }
}

fn check_dims(dims: usize) -> Result<(), IrregularityError> {
    if dims != 2 && dims != 4 {
        return Err(IrregularityError::Input(format!(
            "{dims} elementary random variables: expected 2 or 4"
        )));
    }
    Ok(())
}

/// The components whose X (or Y) coefficients variable `v` of a `dims`-variable field carries.
fn components_of(dims: usize, v: usize) -> Vec<TrackComponent> {
    use TrackComponent::{Alignment, CrossLevel, Gauge, VerticalProfile};
    match (dims, v / 2) {
        (2, _) => TrackComponent::ALL.to_vec(),
        (_, 0) => vec![VerticalProfile, CrossLevel],
        _ => vec![Alignment, Gauge],
    }
}

impl RandomFunctionField {
    /// The field of `model` driven by `dims` (2 or 4) elementary variables.
    pub fn new(model: SpectralModel, dims: usize) -> Result<Self, IrregularityError> {
        check_dims(dims)?;
        let n = model.terms();
        let mut all: Vec<u64> = (1..=4 * n as u64).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(ORDERING_SEED);
        shuffle(&mut all, &mut rng);
        let orders: [Vec<u64>; 4] = std::array::from_fn(|c| all[c * n..(c + 1) * n].to_vec());
        Ok(Self {
            model,
            dims,
            orders_x: orders.clone(),
            orders_y: orders,
        })
    }

    /// The most terms per component a field on `layout` can carry exactly: each term takes an X
    /// and a Y of each of the four components, each coefficient one of the two integers of a free
    /// frequency pair, so N = ⌊free pairs / 4⌋.
    pub fn lattice_capacity(layout: &LatticeLayout) -> usize {
        layout.free_pairs().len() / PAIRS_PER_TERM
    }

    /// The field of `spectrum` over `band` for a PDEM point set on `layout`, with `terms`
    /// logarithmically spaced terms per component (default and most:
    /// [`Self::lattice_capacity`]): the free frequency pairs of the lattice are shuffled (ChaCha8
    /// from [`ORDERING_SEED`]) and dealt to the variables, each pair giving its variable the two
    /// integers a with a·h ≡ ±r (mod n), which are then shuffled over that variable's
    /// coefficients. Every coefficient then has its own lattice frequencies, so over the n points
    /// E[X_j X_k] = E[Y_j Y_k] = δ_jk and E[X_j Y_k] = 0 hold exactly, like over continuous Θ's.
    pub fn on_lattice(
        spectrum: Spectrum,
        band: WavelengthBand,
        layout: &LatticeLayout,
        terms: Option<usize>,
    ) -> Result<Self, IrregularityError> {
        let dims = layout.theta_generators().len();
        check_dims(dims)?;
        let mut pairs = layout.free_pairs();
        let free = pairs.len();
        let capacity = free / PAIRS_PER_TERM;
        let terms = terms.unwrap_or(capacity);
        if capacity == 0 {
            return Err(IrregularityError::Input(format!(
                "a {}-point set carries no spectral term exactly (each term takes 4 of its {} free frequency pairs); use at least {} points",
                layout.size(),
                free,
                layout.points_for(1)
            )));
        }
        if terms == 0 || terms > capacity {
            return Err(IrregularityError::Input(format!(
                "{terms} spectral terms on a {}-point set: it carries at most {capacity} per component exactly (8 coefficients per term, {} free frequency pairs of 2); use more points or fewer terms",
                layout.size(),
                free
            )));
        }
        let model = SpectralModel::logarithmic(spectrum, band, terms)?;
        let mut rng = ChaCha8Rng::seed_from_u64(ORDERING_SEED);
        shuffle(&mut pairs, &mut rng);
        let mut orders_x: [Vec<u64>; 4] = Default::default();
        let mut orders_y: [Vec<u64>; 4] = Default::default();
        let mut next = pairs.into_iter();
        for (v, &h) in layout.theta_generators().iter().enumerate() {
            let components = components_of(dims, v);
            let needed = components.len() * terms;
            let mut integers = Vec::with_capacity(needed);
            while integers.len() < needed {
                let Some(r) = next.next() else {
                    return Err(IrregularityError::Input(
                        "the lattice ran out of free frequency pairs".into(),
                    ));
                };
                let n = layout.size() as u64;
                integers.push(layout.integer_of(r, h));
                integers.push(layout.integer_of(n - r, h));
            }
            shuffle(&mut integers, &mut rng);
            for (i, c) in components.iter().enumerate() {
                let chunk = integers[i * terms..(i + 1) * terms].to_vec();
                if v % 2 == 0 {
                    orders_x[c.index()] = chunk;
                } else {
                    orders_y[c.index()] = chunk;
                }
            }
        }
        Ok(Self {
            model,
            dims,
            orders_x,
            orders_y,
        })
    }

    /// The discretised spectrum.
    pub fn model(&self) -> &SpectralModel {
        &self.model
    }

    /// Number of elementary random variables.
    pub fn dims(&self) -> usize {
        self.dims
    }

    /// The elementary variables (Θ_x, Θ_y) of `component`, by index into θ.
    fn variables(&self, component: TrackComponent) -> (usize, usize) {
        let pair = match (self.dims, component) {
            (4, TrackComponent::Alignment | TrackComponent::Gauge) => 1,
            _ => 0,
        };
        (2 * pair, 2 * pair + 1)
    }

    /// X_k, Y_k of `component` at the point θ ∈ [0,1]^dims.
    pub fn coefficients(
        &self,
        theta: &[f64],
        component: TrackComponent,
    ) -> Result<(Vec<f64>, Vec<f64>), IrregularityError> {
        if theta.len() != self.dims || theta.iter().any(|t| !(0.0..=1.0).contains(t)) {
            return Err(IrregularityError::Input(format!(
                "point {theta:?}: expected {} coordinates in [0, 1]",
                self.dims
            )));
        }
        let big_theta = |t: f64| std::f64::consts::PI * (2.0 * t - 1.0);
        let (ix, iy) = self.variables(component);
        let (tx, ty) = (big_theta(theta[ix]), big_theta(theta[iy]));
        let cas = |t: f64| t.cos() + t.sin();
        let x = self.orders_x[component.index()]
            .iter()
            .map(|&m| cas(m as f64 * tx))
            .collect();
        let y = self.orders_y[component.index()]
            .iter()
            .map(|&m| cas(m as f64 * ty))
            .collect();
        Ok((x, y))
    }

    /// The sample at the point θ ∈ [0,1]^dims on `grid`. The same θ gives bitwise the same sample.
    pub fn sample(
        &self,
        theta: &[f64],
        grid: &MileageGrid,
    ) -> Result<TrackIrregularity, IrregularityError> {
        self.model.check_grid(grid)?;
        let mut components: [Vec<f64>; 4] = Default::default();
        for c in TrackComponent::ALL {
            let (x, y) = self.coefficients(theta, c)?;
            components[c.index()] = synthesize(
                self.model.frequencies(),
                self.model.amplitudes(c),
                &x,
                &y,
                grid,
            );
        }
        Ok(TrackIrregularity::new(grid.mileages(), components))
    }
}
