//! Running a study end to end: the plan, the shared parts built once (car, track, modal model),
//! every sample not yet finished in the output folder run on a pool of the caller's size and
//! written the moment it is finished (resume, shards, cancellation between samples), then, once
//! every sample is there, the post-processing, the manifest and the report.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::AtomicBool;
use std::time::Instant;

use crate::error::{Context, StudyError, file_error};
use crate::finish::{Finish, Timings};
use crate::outcome::StudyOutcome;
use crate::plan::{
    DEFAULT_MC_SAMPLES, DEFAULT_MC_SEED, PlannedSample, SampleMethod, Shard, check_lowpass,
    extra_runs, plan, study_hash,
};
use crate::plan_manifest::{PlanManifest, recorded_hashes};
use crate::progress::{Progress, ProgressFn};
use crate::responses::available;
use crate::run_samples::{SampleRun, finished_with_hash, missing_samples};
use crate::sample_store::samples_dir;
use crate::shared::Shared;
use crate::study_file::StudyFile;
use crate::track_model::TrackModelOptions;

/// The output folder of a PDEM study when none is given.
pub const DEFAULT_OUT: &str = "study-out";
/// The output folder of a Monte Carlo study when none is given.
pub const DEFAULT_OUT_MC: &str = "study-out-mc";

/// How the samples are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Sampling {
    /// PDEM representative points; `points` overrides the study's `[points] count`.
    Pdem {
        /// Number of points, `None` for the study's.
        points: Option<usize>,
    },
    /// Monte Carlo (verification): pseudo-random samples from a seeded stream.
    MonteCarlo {
        /// Number of samples (at least 2).
        samples: usize,
        /// Seed of the generator.
        seed: u64,
    },
}

impl Default for Sampling {
    fn default() -> Self {
        Sampling::Pdem { points: None }
    }
}

impl Sampling {
    /// Monte Carlo with the command line's count and seed.
    pub fn monte_carlo() -> Self {
        Sampling::MonteCarlo {
            samples: DEFAULT_MC_SAMPLES,
            seed: DEFAULT_MC_SEED,
        }
    }

    /// The plan's method for `study`.
    pub fn method(&self, study: &StudyFile) -> SampleMethod {
        match *self {
            Sampling::Pdem { points } => SampleMethod::Pdem {
                points: points.unwrap_or(study.points.count),
            },
            Sampling::MonteCarlo { samples, seed } => SampleMethod::MonteCarlo { samples, seed },
        }
    }

    /// The default output folder: [`DEFAULT_OUT`] or [`DEFAULT_OUT_MC`].
    pub fn default_out(&self) -> PathBuf {
        PathBuf::from(match self {
            Sampling::Pdem { .. } => DEFAULT_OUT,
            Sampling::MonteCarlo { .. } => DEFAULT_OUT_MC,
        })
    }
}

/// What to do with samples already in the output folder.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Resume {
    /// Keep the finished samples of the same study; a folder with another study is refused.
    #[default]
    IfSameStudy,
    /// Discard the samples there and start afresh.
    Fresh,
    /// Resume; a folder without a study is an error.
    Required,
}

/// How [`run_study`] runs a study.
pub struct RunOptions {
    /// The output folder.
    pub out: PathBuf,
    /// Worker threads of the study's own pool (`None`: one per core). Results do not depend on
    /// it.
    pub threads: Option<usize>,
    /// How the samples are chosen.
    pub sampling: Sampling,
    /// What to do with samples already in `out`.
    pub resume: Resume,
    /// Run only this share of the samples (join the shares with [`crate::merge_shards`]).
    pub shard: Option<Shard>,
    /// With Monte Carlo: a PDEM study's output folder to compare the statistics with.
    pub compare: Option<PathBuf>,
    /// The flexible track model's options (mesh, damping, cache).
    pub track_model: TrackModelOptions,
    /// The command line (or any words) recorded in the manifest.
    pub command: Vec<String>,
    /// Receives the progress events, if given.
    pub progress: Option<ProgressFn>,
    /// When set (by another thread), no new sample starts; [`run_study`] then returns
    /// [`StudyError::Cancelled`] with the finished samples stored.
    pub cancel: Option<Arc<AtomicBool>>,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            out: PathBuf::from(DEFAULT_OUT),
            threads: None,
            sampling: Sampling::default(),
            resume: Resume::default(),
            shard: None,
            compare: None,
            track_model: TrackModelOptions::default(),
            command: Vec::new(),
            progress: None,
            cancel: None,
        }
    }
}

impl std::fmt::Debug for RunOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RunOptions")
            .field("out", &self.out)
            .field("threads", &self.threads)
            .field("sampling", &self.sampling)
            .field("resume", &self.resume)
            .field("shard", &self.shard)
            .field("compare", &self.compare)
            .field("track_model", &self.track_model)
            .field("command", &self.command)
            .field("progress", &self.progress.is_some())
            .field("cancel", &self.cancel)
            .finish()
    }
}

/// A pool of `threads` workers (one per core for `None`), the caller's own: the global pool is
/// never touched.
pub(crate) fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool, StudyError> {
    rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| StudyError::ThreadPool {
            threads: threads.unwrap_or(0),
            reason: e.to_string(),
        })
}

/// Runs `study` as `options` say: plans it, runs the samples not yet finished in `options.out`
/// (those of `options.shard` only, if given) and, once every sample of the plan is there,
/// post-processes it. Errors name the study file (`study.origin`).
pub fn run_study(study: &StudyFile, options: &RunOptions) -> Result<StudyOutcome, StudyError> {
    pool(options.threads)?.install(|| run_in_pool(study, options))
}

fn run_in_pool(study: &StudyFile, options: &RunOptions) -> Result<StudyOutcome, StudyError> {
    let started = Instant::now();
    let report = |event: Progress| {
        if let Some(p) = &options.progress {
            p(&event);
        }
    };
    let monte_carlo = matches!(options.sampling, Sampling::MonteCarlo { .. });
    if options.compare.is_some() && !monte_carlo {
        return Err(StudyError::CompareNeedsMonteCarlo);
    }
    // Before any sample runs: the PDEM folder to compare with must hold samples of the same
    // question (issue 15: it was checked only after every Monte Carlo sample had run).
    if let Some(dir) = &options.compare
        && crate::comparison::read_pdem_samples(dir, study)?.is_empty()
    {
        return Err(StudyError::NoPdemSamples { dir: dir.clone() });
    }
    if let Sampling::Pdem {
        points: Some(points),
    } = options.sampling
        && study.irregularity.is_some()
        && points != study.points.count
    {
        return Err(StudyError::PointsOverrideWithIrregularity {
            points,
            count: study.points.count,
        });
    }
    let method = options.sampling.method(study);
    let planned = plan(study, method)?;
    // Before any work: the response filter must lie below every sample's Nyquist frequency
    // (the extra runs included).
    let extra_plan = if monte_carlo {
        Vec::new()
    } else {
        extra_runs(study)
    };
    let origin = || study.origin.name.clone();
    check_lowpass(study, planned.iter().chain(&extra_plan)).with_context(origin)?;
    let hash = study_hash(study, method, &planned);
    let out = options.out.as_path();
    if out.exists() && !out.is_dir() {
        return Err(StudyError::OutIsAFile {
            out: out.to_path_buf(),
        });
    }
    let recorded = recorded_hashes(out);
    match (&recorded, options.resume) {
        (Some((r, _)), Resume::IfSameStudy | Resume::Required) if *r != hash => {
            return Err(StudyError::AnotherStudy {
                out: out.to_path_buf(),
                recorded: r[..12.min(r.len())].to_string(),
                hash: hash[..12].to_string(),
            });
        }
        (_, Resume::Fresh) => discard(out)?,
        (None, Resume::Required) => {
            return Err(StudyError::NothingToResume {
                out: out.to_path_buf(),
            });
        }
        _ => {}
    }
    if options
        .cancel
        .as_deref()
        .is_some_and(|c| c.load(std::sync::atomic::Ordering::SeqCst))
    {
        let done = finished_with_hash(&samples_dir(out), &hash).len();
        return Err(StudyError::Cancelled {
            done: done.min(planned.len()),
            planned: planned.len(),
        });
    }
    report(Progress::Planned {
        study: study.name.clone(),
        samples: planned.len(),
        method,
        out: out.to_path_buf(),
    });
    let shared_started = Instant::now();
    let shared = Shared::build(study, &options.track_model)?;
    if let Some(line) = &shared.track_report {
        report(Progress::TrackModel {
            report: line.clone(),
        });
    }
    let shared_s = shared_started.elapsed().as_secs_f64();
    PlanManifest::new(study, method, &planned, &hash, &shared.modal_hash).write(out)?;
    let dir = samples_dir(out);
    let mine: Vec<PlannedSample> = match options.shard {
        None => planned.clone(),
        Some(s) => planned
            .iter()
            .filter(|p| s.takes(p.index))
            .cloned()
            .collect(),
    };
    let already = finished_with_hash(&dir, &hash).len();
    if already > 0 {
        report(Progress::Resuming { finished: already });
    }
    let runner = SampleRun {
        shared: &shared,
        study,
        hash: &hash,
        dir: &dir,
        progress: options.progress.as_deref(),
        cancel: options.cancel.as_deref(),
    };
    let cancelled = || StudyError::Cancelled {
        done: planned.len() - missing_samples(&planned, &dir, &hash).len(),
        planned: planned.len(),
    };
    let samples_started = Instant::now();
    let ran = runner.run(&mine, "samples")?;
    if runner.cancelled() {
        return Err(cancelled());
    }
    let extra_plan = if options.shard.is_none_or(|s| s.index == 1) {
        extra_plan
    } else {
        Vec::new()
    };
    runner.run(&extra_plan, "extra runs")?;
    if runner.cancelled() {
        return Err(cancelled());
    }
    let samples_s = samples_started.elapsed().as_secs_f64();
    let missing = missing_samples(&planned, &dir, &hash);
    let mut outcome = StudyOutcome {
        study: study.name.clone(),
        out: out.to_path_buf(),
        planned: planned.len(),
        ran,
        finished: planned.len() - missing.len(),
        results: None,
    };
    if !missing.is_empty() {
        return Ok(outcome);
    }
    report(Progress::PostProcessing {
        samples: planned.len(),
    });
    let finish = Finish {
        study,
        shared: &shared,
        planned: &planned,
        extra_plan: &extra_plan,
        out,
        method,
        compare: options.compare.as_deref(),
        command: &options.command,
    };
    outcome.results = Some(finish.run(Timings {
        started,
        shared_s,
        samples_s,
    })?);
    Ok(outcome)
}

fn discard(out: &Path) -> Result<(), StudyError> {
    let dir = samples_dir(out);
    if dir.exists() {
        std::fs::remove_dir_all(&dir).map_err(file_error(&dir, "cannot remove the old samples"))?;
    }
    Ok(())
}

/// A response a study's run offers.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResponseInfo {
    /// Its name in `[responses] names`.
    pub name: String,
    /// Its SI unit.
    pub unit: String,
    /// What it is.
    pub description: String,
}

/// The responses the run of `study` offers (the named responses that resolve, then every
/// channel), from the system with every random parameter at its mean.
pub fn list_responses(
    study: &StudyFile,
    track_model: &TrackModelOptions,
) -> Result<Vec<ResponseInfo>, StudyError> {
    let shared = Shared::build(study, track_model)?;
    let means: Vec<f64> = study.distributions()?.iter().map(|d| d.mean()).collect();
    let system = shared.system(study, &means)?;
    Ok(available(&stochrail_dynamics::channel_set(&system))
        .into_iter()
        .map(|(name, unit, description)| ResponseInfo {
            name,
            unit,
            description,
        })
        .collect())
}
