//! The sample plan of a study: PDEM representative points with their assigned probabilities or
//! Monte Carlo samples from a seeded ChaCha8 stream, the extra deterministic runs, the shard a
//! machine takes, and the hash a resumed or merged study must match.

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};
use stochrail_pdem::{PointSetOptions, monte_carlo, representative_points};

use crate::choices::RandomParameterName;
use crate::error::StudyError;
use crate::study_file::StudyFile;

/// Index of the first extra (deterministic) run.
pub const EXTRA_BASE: usize = 1_000_000;
/// Monte Carlo sample count of the command line.
pub const DEFAULT_MC_SAMPLES: usize = 2000;
/// Monte Carlo seed of the command line.
pub const DEFAULT_MC_SEED: u64 = 20261213;

/// How the samples are chosen. Its `Debug` text enters the study hash, so it stays as it is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case", tag = "method")]
pub enum SampleMethod {
    /// PDEM representative points with assigned probabilities.
    Pdem {
        /// Number of points.
        points: usize,
    },
    /// Monte Carlo: pseudo-random samples, equal weights.
    MonteCarlo {
        /// Number of samples.
        samples: usize,
        /// Seed of the generator (ChaCha8).
        seed: u64,
    },
}

impl SampleMethod {
    /// Whether this is Monte Carlo.
    pub fn is_monte_carlo(&self) -> bool {
        matches!(self, SampleMethod::MonteCarlo { .. })
    }

    /// `PDEM, 100 points` or `Monte Carlo, 2000 samples, seed 20261213`.
    pub fn describe(&self) -> String {
        match self {
            SampleMethod::Pdem { points } => format!("PDEM, {points} points"),
            SampleMethod::MonteCarlo { samples, seed } => {
                format!("Monte Carlo, {samples} samples, seed {seed}")
            }
        }
    }
}

/// One planned sample.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PlannedSample {
    /// Index.
    pub index: usize,
    /// Parameter values, in the order of the study's `[[random]]`.
    pub parameters: Vec<f64>,
    /// Probability.
    pub probability: f64,
}

/// The sample plan.
pub fn plan(study: &StudyFile, method: SampleMethod) -> Result<Vec<PlannedSample>, StudyError> {
    let dists = study.distributions()?;
    let s = dists.len();
    Ok(match method {
        SampleMethod::Pdem { points } => {
            let options = PointSetOptions {
                method: study.points.method,
                ..PointSetOptions::default()
            };
            let set = representative_points(&dists, points, &options)?;
            (0..set.len())
                .map(|q| PlannedSample {
                    index: q,
                    parameters: set.point(q).to_vec(),
                    probability: set.probability[q],
                })
                .collect()
        }
        SampleMethod::MonteCarlo { samples, seed } => {
            let values = monte_carlo::sample(&dists, samples, seed);
            (0..samples)
                .map(|q| PlannedSample {
                    index: q,
                    parameters: values[q * s..(q + 1) * s].to_vec(),
                    probability: 1.0 / samples as f64,
                })
                .collect()
        }
    })
}

/// The extra deterministic runs (`[extra] inside_distance_m`), indices from [`EXTRA_BASE`]: every
/// other random parameter at its mean.
pub fn extra_runs(study: &StudyFile) -> Vec<PlannedSample> {
    let Some(k) = study
        .random
        .iter()
        .position(|p| p.parameter == RandomParameterName::InsideDistance)
    else {
        return Vec::new();
    };
    study
        .extra
        .inside_distance_m
        .iter()
        .enumerate()
        .map(|(j, d)| {
            let mut parameters: Vec<f64> = study
                .random
                .iter()
                .map(|p| p.distribution().map(|d| d.mean()).unwrap_or(f64::NAN))
                .collect();
            // In the order of the `[[random]]` entries, as every sample (the system takes them so):
            // the figures label the extra runs by `extra_inside_distance`.
            parameters[k] = *d;
            PlannedSample {
                index: EXTRA_BASE + j,
                parameters,
                probability: 0.0,
            }
        })
        .collect()
}

/// Share `index` of `count` of the samples (1 ≤ index ≤ count): the samples whose index is
/// ≡ index − 1 (mod count). The extra runs go with share 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    /// This share, from 1.
    pub index: usize,
    /// Shares in all.
    pub count: usize,
}

impl Shard {
    /// Share `index` of `count`, checked.
    pub fn new(index: usize, count: usize) -> Result<Self, StudyError> {
        if count >= 1 && (1..=count).contains(&index) {
            Ok(Self { index, count })
        } else {
            Err(StudyError::Shard {
                text: format!("{index}/{count}"),
            })
        }
    }

    /// Parses `K/N`.
    pub fn parse(text: &str) -> Result<Self, StudyError> {
        let parsed = text
            .split_once('/')
            .and_then(|(k, n)| Some((k.trim().parse().ok()?, n.trim().parse().ok()?)));
        match parsed {
            Some((k, n)) => Self::new(k, n).map_err(|_| StudyError::Shard {
                text: text.to_string(),
            }),
            None => Err(StudyError::Shard {
                text: text.to_string(),
            }),
        }
    }

    /// Whether the sample with `index` is in this share.
    pub fn takes(&self, index: usize) -> bool {
        index % self.count == self.index - 1
    }
}

/// The running speed (km/h) of the sample with `parameters`: the random one if the speed is
/// random, else the run's (as [`crate::shared::Shared::system`] assigns them).
pub fn sample_speed_kmh(study: &StudyFile, parameters: &[f64]) -> f64 {
    study
        .random
        .iter()
        .zip(parameters)
        .find(|(p, _)| p.parameter == RandomParameterName::Speed)
        .map_or(study.run.speed_kmh, |(_, v)| *v)
}

/// Checks `[responses] lowpass_hz` against the channel sampling of every sample in `samples`
/// (its Nyquist frequency V/(2·pitch) at the slowest of their speeds), before any of them runs.
pub fn check_lowpass<'a>(
    study: &StudyFile,
    samples: impl IntoIterator<Item = &'a PlannedSample>,
) -> Result<(), StudyError> {
    study
        .responses
        .check_lowpass(
            samples
                .into_iter()
                .map(|p| sample_speed_kmh(study, &p.parameters)),
            study.run.pitch_m,
        )
        .map_err(|problem| StudyError::Lowpass { problem })
}

/// The hash of a study and its sample plan: a resumed or merged study must match it.
pub fn study_hash(study: &StudyFile, method: SampleMethod, planned: &[PlannedSample]) -> String {
    let mut h = Sha256::new();
    // The GDEE settings only shape the post-processing: samples stay valid when they change.
    let mut samples_only = serde_json::to_value(study).unwrap_or_default();
    if let Some(map) = samples_only.as_object_mut() {
        map.remove("gdee");
    }
    h.update(samples_only.to_string().as_bytes());
    // The random irregularity field's design is not in the file: samples of the former field
    // (integers 1…4N, uniform terms) must not be resumed as samples of the lattice field.
    if study.irregularity.is_some() {
        h.update(b"irregularity field: on the lattice, log-spaced (issue 18)");
    }
    h.update(format!("{method:?}").as_bytes());
    for p in planned {
        for v in &p.parameters {
            h.update(v.to_le_bytes());
        }
        h.update(p.probability.to_le_bytes());
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn shards_take_every_nth_sample_and_refuse_bad_shares() {
        let s = Shard::parse(" 3 / 10").unwrap();
        assert_eq!(
            s,
            Shard {
                index: 3,
                count: 10
            }
        );
        assert!(s.takes(2) && s.takes(12) && !s.takes(3));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            let e = Shard::parse(bad).unwrap_err().to_string();
            assert_eq!(
                e,
                format!("--shard {bad}: expected K/N with 1 ≤ K ≤ N, e.g. 3/10")
            );
        }
    }

    #[test]
    fn the_sample_method_keeps_its_debug_text_for_the_hash() {
        assert_eq!(
            format!("{:?}", SampleMethod::Pdem { points: 7 }),
            "Pdem { points: 7 }"
        );
        assert_eq!(
            format!(
                "{:?}",
                SampleMethod::MonteCarlo {
                    samples: 24,
                    seed: 1
                }
            ),
            "MonteCarlo { samples: 24, seed: 1 }"
        );
    }
}
