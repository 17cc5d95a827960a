//! # stochrail-irregularity — random track irregularities
//!
//! * Spectra ([`Spectrum`]): the German high-speed spectra of low and high disturbance and the
//!   Chinese ballastless-track spectrum TB/T 3352-2014 (built in, from `data/irregularity/`), and
//!   user spectra from a CSV table; each gives the one-sided PSD of the four track-level
//!   components ([`TrackComponent`]: vertical profile, alignment, cross level, gauge).
//! * A band of wavelengths ([`WavelengthBand`], e.g. 1–120 m) outside which the spectra are cut.
//! * Samples on a mileage grid: the low-dimensional random field of Liu, Liu & Peng (2016)
//!   ([`RandomFunctionField`]: a point θ ∈ [0,1]² or [0,1]⁴ gives one sample, for PDEM point
//!   sets), and the classical random-phase representation with a seed ([`RandomPhaseField`], for
//!   Monte Carlo). A sample ([`TrackIrregularity`]) gives the rail deviations in the column order of
//!   `stochrail_dynamics::Irregularities` and of the irregularities CSV.
//! * Verification: Welch PSD estimates ([`welch`], [`ensemble_mean`]) compared octave by octave
//!   with the target ([`octave_comparison`]).
//!
//! Units and conventions: SI throughout. Spatial frequency f = 1/λ in cycles/m, Ω = 2πf in rad/m;
//! every PSD is one-sided, S(f) in m²/(1/m), with S(Ω)dΩ = S(f)df, so a component's variance is
//! ∫ S(f) df over the band. Cross level is the height difference left − right (m), gauge the gauge
//! deviation (m, + wide). Rail deviations: lateral + to the left, vertical + up; left/right from
//! the track level: lateral = alignment ± gauge/2, vertical = profile ± cross level/2.

mod band;
mod component;
mod error;
mod fft;
mod german;
mod lattice_layout;
mod mileage_grid;
mod octave;
mod power_law;
mod psd_estimate;
mod random_function;
mod random_phase;
mod spectral_model;
mod spectrum;
mod synthesis;
mod table_spectrum;
mod tbt3352;
mod track_irregularity;

pub use band::WavelengthBand;
pub use component::TrackComponent;
pub use error::IrregularityError;
pub use german::{Disturbance, GermanSpectrum};
pub use lattice_layout::{LatticeLayout, RESERVED_MULTIPLES};
pub use mileage_grid::{MAX_POINTS, MileageGrid};
pub use octave::{OctaveComparison, octave_comparison};
pub use psd_estimate::{PsdEstimate, ensemble_mean, welch};
pub use random_function::{ORDERING_SEED, RandomFunctionField};
pub use random_phase::RandomPhaseField;
pub use spectral_model::{MAX_TERMS, Spacing, SpectralModel};
pub use spectrum::{BUILTIN_SPECTRA, Spectrum};
pub use table_spectrum::{FREQUENCY_COLUMN, PSD_COLUMNS, TableSpectrum};
pub use tbt3352::Tbt3352Spectrum;
pub use track_irregularity::TrackIrregularity;
