//! A random track irregularity field in a study (issue 18, stage 2): the `[irregularity]` section
//! names the spectrum and band, and the field's elementary variables are ordinary one-dimensional
//! `[[random]]` entries `irregularity_theta_1`, `irregularity_theta_2` (and `_3`, `_4` for four),
//! each uniform on [0, 1]. The point set is then built, weighted, compared with Monte Carlo and
//! post-processed as for any parameters, combined with inside distance, friction or speed; each
//! sample's θ's give its irregularities (`stochrail_irregularity::RandomFunctionField`), added to
//! the track of that sample.
//!
//! ```toml
//! [irregularity]
//! spectrum = "german-low"   # german-high, tbt3352, or a CSV table (relative to the study file)
//! band_m = [1.0, 120.0]     # wavelengths (m) [default: 1–120 m, narrowed to the spectrum's range]
//! taper_m = 10.0            # half-cosine fade in/out at the ends of the run [default: 10]
//!
//! [[random]]
//! parameter = "irregularity_theta_1"
//! distribution = "uniform"
//! lower = 0.0
//! upper = 1.0
//! # … and irregularity_theta_2 likewise
//! ```
//!
//! The irregularities cover wheelset 1's run, `run.start_m` to `start_m + length_m`, every λ_min/8
//! (the rails are linear between points and the contact uses their slopes), faded in from ideal
//! track so every sample starts in equilibrium.

use serde::{Deserialize, Serialize};
use stochrail_dynamics::{Irregularities, Track};
use stochrail_irregularity::{
    LatticeLayout, MileageGrid, RandomFunctionField, Spectrum, WavelengthBand,
};
use stochrail_pdem::PointMethod;
use stochrail_pdem::lattice::best_korobov_lattice;

use crate::choices::{DistributionKind, RandomParameterName};
use crate::error::StudyError;
use crate::study_file::StudyFile;

/// The elementary variables, in order.
pub const THETAS: [RandomParameterName; 4] = [
    RandomParameterName::IrregularityTheta1,
    RandomParameterName::IrregularityTheta2,
    RandomParameterName::IrregularityTheta3,
    RandomParameterName::IrregularityTheta4,
];

/// `[irregularity]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct IrregularitySection {
    /// `german-low`, `german-high`, `tbt3352` or a CSV table.
    pub spectrum: String,
    /// Wavelength band [λ_min, λ_max] (m).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub band_m: Option<[f64; 2]>,
    /// Spectral terms per component, logarithmically spaced over the band [default and most: what
    /// the point set carries exactly, ⌊free frequency pairs / 4⌋ ≈ (count − 1)/8].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub terms: Option<usize>,
    /// Fade in/out length (m).
    #[serde(default = "taper")]
    pub taper_m: f64,
}

fn taper() -> f64 {
    10.0
}

/// The random field of a study and where its θ's sit among the study's parameters.
#[derive(Debug, Clone)]
pub struct RandomIrregularity {
    field: RandomFunctionField,
    grid: MileageGrid,
    taper_m: f64,
    positions: Vec<usize>,
}

impl RandomIrregularity {
    /// The field of `study`, or `None` when it has no `[irregularity]`; errors as
    /// `irregularity: …` or `random[k] (…): …` for what [`check`] refuses.
    pub fn from_study(study: &StudyFile) -> Result<Option<Self>, String> {
        let positions: Vec<usize> = THETAS
            .iter()
            .filter_map(|t| study.random.iter().position(|p| p.parameter == *t))
            .collect();
        let Some(section) = &study.irregularity else {
            return match positions.first() {
                Some(&k) => Err(format!(
                    "random[{k}] ({}): needs an [irregularity] section naming the spectrum",
                    study.random[k].parameter
                )),
                None => Ok(None),
            };
        };
        let dims = positions.len();
        let contiguous = THETAS[..dims]
            .iter()
            .all(|t| study.random.iter().any(|p| p.parameter == *t));
        if !(dims == 2 || dims == 4) || !contiguous {
            return Err(format!(
                "[irregularity]: expected [[random]] entries irregularity_theta_1 and _2 (or _1 to _4), found {dims} of them{}",
                if contiguous {
                    ""
                } else {
                    " not numbered from 1"
                }
            ));
        }
        for &k in &positions {
            let p = &study.random[k];
            if p.distribution != DistributionKind::Uniform
                || p.lower != Some(0.0)
                || p.upper != Some(1.0)
            {
                return Err(format!(
                    "random[{k}] ({}): expected distribution = \"uniform\", lower = 0.0, upper = 1.0 (the field maps θ ∈ [0, 1] itself)",
                    p.parameter
                ));
            }
        }
        let at = |e: String| format!("irregularity: {e}");
        let spectrum = Spectrum::from_name_or_file(&section.spectrum)
            .map_err(|e| at(format!("spectrum: {e}")))?;
        let band = match section.band_m {
            Some([lo, hi]) => {
                WavelengthBand::new(lo, hi).map_err(|e| at(format!("band_m: {e}")))?
            }
            None => spectrum.default_band().map_err(|e| at(e.to_string()))?,
        };
        if study.points.method == PointMethod::Gf {
            return Err(
                "points.method = \"gf\": the random field's harmonics are chosen for the lattice of the point set, and gf moves the points off it; use glp or inverse-cdf".to_string(),
            );
        }
        // GLP points of a non-uniform parameter carry its density as their probabilities (eqs.
        // 13–14); unequal probabilities weight the field's harmonics unequally over the lattice,
        // and it no longer reproduces the field's covariance. Inverse-CDF points keep them equal.
        if study.points.method == PointMethod::Glp
            && let Some((k, p)) = study
                .random
                .iter()
                .enumerate()
                .find(|(_, p)| p.distribution != DistributionKind::Uniform)
        {
            return Err(format!(
                "random[{k}] ({}): a {} parameter gives GLP points unequal probabilities, under which the random field's points no longer reproduce its covariance; use [points] method = \"inverse-cdf\" (equal probabilities) or a uniform distribution",
                p.parameter, p.distribution
            ));
        }
        // The lattice the study's points are built on: the field's harmonics are chosen so that
        // its points reproduce the field's covariance exactly (RandomFunctionField::on_lattice).
        let n = study.points.count;
        let vector = best_korobov_lattice(n, study.random.len()).vector;
        let theta = positions.iter().map(|&k| vector[k]).collect();
        let others = (0..study.random.len())
            .filter(|k| !positions.contains(k))
            .map(|k| vector[k])
            .collect();
        let layout = LatticeLayout::new(n, theta, others).map_err(|e| at(e.to_string()))?;
        let field = RandomFunctionField::on_lattice(spectrum, band, &layout, section.terms)
            .map_err(|e| at(format!("terms: {e}")))?;
        let grid = MileageGrid::new(study.run.start_m, study.run.length_m, band.min_m() / 8.0)
            .map_err(|e| at(e.to_string()))?;
        if !(section.taper_m.is_finite() && section.taper_m >= 0.0) {
            return Err(at(format!(
                "taper_m = {}: expected metres ≥ 0",
                section.taper_m
            )));
        }
        Ok(Some(Self {
            field,
            grid,
            taper_m: section.taper_m,
            positions,
        }))
    }

    /// Spectral terms per component of the field.
    pub fn terms(&self) -> usize {
        self.field.model().terms()
    }

    /// The irregularities of the sample with `parameters` (the study's random values in order).
    pub fn irregularities(&self, parameters: &[f64]) -> Result<Irregularities, StudyError> {
        let theta: Vec<f64> = self
            .positions
            .iter()
            .map(|&k| parameters.get(k).copied().unwrap_or(f64::NAN))
            .collect();
        let sample = self
            .field
            .sample(&theta, &self.grid)?
            .tapered(self.taper_m)?;
        Ok(Irregularities::new(
            sample.mileage().to_vec(),
            sample.rail_deviations(),
        )?)
    }

    /// `track` with the sample's irregularities added to its own.
    pub fn on_track(&self, track: Track, parameters: &[f64]) -> Result<Track, StudyError> {
        let sample = self.irregularities(parameters)?;
        Ok(match track {
            Track::Plain(mut t) => {
                t.irregularities = t.irregularities.plus(&sample);
                Track::Plain(t)
            }
            Track::Turnout(mut t) => {
                t.irregularities = t.irregularities.plus(&sample);
                Track::Turnout(t)
            }
        })
    }
}

/// The study-file check: `Err(problem)` for a field the [`RandomIrregularity`] would refuse.
pub fn check(study: &StudyFile) -> Result<(), String> {
    RandomIrregularity::from_study(study).map(|_| ())
}
