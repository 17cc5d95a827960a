//! Errors of the study crate.
//!
//! Every message names the file, field, option or sample at fault and what was expected. An
//! error raised inside a step carries that step as [`StudyError::Context`] (the study file, the
//! sample, the response), so the chain of messages, outermost first, reads like the command
//! line's one-line errors: `error: study.toml: random[0] (inside_distance_m): std = -0.001:
//! expected > 0`. [`StudyError::one_line`] joins it.

use std::path::PathBuf;

use stochrail_contact::ContactError;
use stochrail_dynamics::DynamicsError;
use stochrail_io::IoError;
use stochrail_pdem::PdemError;
use stochrail_plot::PlotError;
use stochrail_profile::ProfileError;
use stochrail_track::TrackError;
use stochrail_vehicle::VehicleError;

/// Everything that can go wrong in a study or a run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A step that failed: `context` says which (a file, a sample, a response), `source` why.
    #[error("{context}")]
    Context {
        /// What was being done.
        context: String,
        /// What went wrong.
        source: Box<StudyError>,
    },
    /// The run was cancelled through [`crate::RunOptions::cancel`]: no new sample started, the
    /// finished ones are stored (run again to resume).
    #[error(
        "cancelled: {done} of {planned} samples finished and kept; run the study again to resume"
    )]
    Cancelled {
        /// Samples of the plan finished in the output folder.
        done: usize,
        /// Samples in the plan.
        planned: usize,
    },

    // --- the study file ---
    /// A study file that cannot be read.
    #[error("{}: cannot read the study file: {reason}", path.display())]
    ReadStudyFile {
        /// The file.
        path: PathBuf,
        /// The system's error.
        reason: std::io::Error,
    },
    /// A study file that is not valid TOML or does not fit the study's tables.
    #[error("{file}{}: {message}", line.map_or(String::new(), |l| format!(":{l}")))]
    StudyFileSyntax {
        /// The study's name in messages (its path).
        file: String,
        /// Line of the problem, where the parser knows it.
        line: Option<usize>,
        /// The parser's message.
        message: String,
    },
    /// A value of the study file outside what it may be; `problem` names the field and what was
    /// expected.
    #[error("{file}{}: {problem}", line.map_or(String::new(), |l| format!(":{l}")))]
    StudyFile {
        /// The study's name in messages (its path).
        file: String,
        /// Line of the field (of its table when the field is left to its default), where written.
        line: Option<usize>,
        /// The field, its value and what was expected.
        problem: String,
    },
    /// A random parameter's distribution that cannot be built.
    #[error("{problem}")]
    Distribution {
        /// The field and what was expected.
        problem: String,
        /// The key at fault (`std`, `lower`), where one is.
        field: Option<&'static str>,
    },
    /// `[responses] lowpass_hz` at or above the Nyquist frequency of a sample, or not a frequency.
    #[error("{problem}")]
    Lowpass {
        /// The value and what was expected.
        problem: String,
    },

    // --- responses and samples ---
    /// A response name that is neither a named response nor a channel of the run.
    #[error(
        "unknown response \"{name}\": expected a named response (ws1_yq, ws1_unloading, ws1_axle_lateral_force, ws1_q_<rail>, ws1_q_switch_wing) or a channel of this run (see `stochrail study --list-responses`)"
    )]
    UnknownResponse {
        /// The name asked for.
        name: String,
    },
    /// A response whose channel the run did not record.
    #[error("response {response}: the run has no channel {channel}")]
    MissingChannel {
        /// The response.
        response: String,
        /// The channel.
        channel: String,
    },
    /// The Gaussian low-pass of a response at or above the Nyquist frequency of its samples.
    #[error(
        "response {response}: [responses] lowpass_hz = {hz}: expected a cut-off below the Nyquist frequency of the channel sampling V/(2·pitch) = {nyquist:.6} Hz (V = {speed} m/s, pitch = {pitch} m)"
    )]
    LowpassAboveNyquist {
        /// The response.
        response: String,
        /// The cut-off (Hz).
        hz: f64,
        /// The Nyquist frequency (Hz).
        nyquist: f64,
        /// The running speed (m/s).
        speed: f64,
        /// The channel pitch (m).
        pitch: f64,
    },
    /// A sample file whose size does not fit its record.
    #[error(
        "{}: {bytes} bytes, expected {expected} ({responses} responses × {rows} rows)",
        path.display()
    )]
    SampleSize {
        /// The `.bin` file.
        path: PathBuf,
        /// Its size.
        bytes: usize,
        /// The size its record implies.
        expected: usize,
        /// Responses in the record.
        responses: usize,
        /// Rows in the record.
        rows: usize,
    },
    /// A stored sample whose data do not fit its record (or cannot be read).
    #[error("{}: {problem}", path.display())]
    DamagedSample {
        /// The file at fault.
        path: PathBuf,
        /// What is wrong with it.
        problem: String,
    },
    /// An output folder given as the path of an existing file.
    #[error("{}: exists and is a file: expected an output folder (new, or of the same study)", out.display())]
    OutIsAFile {
        /// The path given.
        out: PathBuf,
    },
    /// A shard with a damaged sample: the merge is refused before anything is written.
    #[error(
        "{problem}: the shard is damaged, nothing was merged (its study run again recomputes the sample)"
    )]
    DamagedShard {
        /// The damaged sample's message, naming the shard's file.
        problem: String,
    },
    /// Samples whose runs stopped before their end (their densities cannot be evolved).
    #[error(
        "{count} sample(s) did not finish their run, so the density cannot be evolved: {list}; their channels are in {}",
        dir.display()
    )]
    UnfinishedSamples {
        /// How many.
        count: usize,
        /// Index, parameters and why, per sample.
        list: String,
        /// The samples folder.
        dir: PathBuf,
    },
    /// A random parameter the car cannot take.
    #[error("random parameter {parameter} cannot be applied")]
    NotApplicable {
        /// The parameter.
        parameter: String,
    },
    /// Post-processing without samples.
    #[error("no sample to post-process")]
    NoSamples,
    /// Two samples of different lengths.
    #[error("sample {sample} has {rows} rows, sample {first} has {first_rows}: not the same run")]
    RowsDiffer {
        /// The sample that differs.
        sample: usize,
        /// Its rows.
        rows: usize,
        /// The first sample.
        first: usize,
        /// Its rows.
        first_rows: usize,
    },
    /// A response value that is NaN or infinite at a station.
    #[error("response {response}: sample {sample} has a non-finite value at {mileage:.2} m")]
    NonFinite {
        /// The response.
        response: String,
        /// The sample.
        sample: usize,
        /// The station (m).
        mileage: f64,
    },

    // --- the car, the track, the turnout ---
    /// A profile that is neither built in nor a file.
    #[error("'{spec}' is neither a built-in profile ({built_in}) nor an existing file")]
    NotAProfile {
        /// The name or path given.
        spec: String,
        /// The built-in names, comma-separated.
        built_in: String,
    },
    /// A wheel profile where a rail is expected, or the reverse.
    #[error("{spec} is a {found} profile where a {expected} is expected")]
    WrongProfileKind {
        /// The name or path given.
        spec: String,
        /// What it is.
        found: &'static str,
        /// What was asked for.
        expected: &'static str,
    },
    /// A vehicle file that cannot be read.
    #[error("{}: cannot read the vehicle file", path.display())]
    ReadVehicleFile {
        /// The file.
        path: PathBuf,
        /// The system's error.
        source: std::io::Error,
    },
    /// A turnout that is neither built in nor a readable description.
    #[error("turnout \"{spec}\": not a built-in turnout ({built_in}) or a readable turnout file")]
    Turnout {
        /// The name or path given.
        spec: String,
        /// The built-in names, comma-separated.
        built_in: String,
        /// Why it could not be read.
        source: TrackError,
    },
    /// A route the turnout's data do not describe.
    #[error(
        "route {route}: turnout {turnout} describes only the {routes} route (the diverging route is not in its data)"
    )]
    Route {
        /// The route asked for.
        route: String,
        /// The turnout.
        turnout: String,
        /// The routes it describes, comma-separated.
        routes: String,
    },
    /// A direction the turnout's data do not describe.
    #[error("direction {direction}: turnout {turnout} describes only {directions}")]
    Direction {
        /// The direction asked for.
        direction: String,
        /// The turnout.
        turnout: String,
        /// The directions it describes, comma-separated.
        directions: String,
    },
    /// An option of the car, the run or the track model outside its range; `option` is the
    /// command line's flag.
    #[error("{option} {value}: expected {expected}")]
    OutOfRange {
        /// The flag (`--speed`, `--element`, …).
        option: &'static str,
        /// The value given.
        value: f64,
        /// What it may be, with its unit.
        expected: &'static str,
    },
    /// An inside distance outside [`crate::defaults::INSIDE_DISTANCE_LIMITS_M`].
    #[error("inside distance {problem}")]
    InsideDistance {
        /// The value and what was expected.
        problem: String,
    },
    /// A dip that is not `MILEAGE:DEPTH:LENGTH` in metres.
    #[error("--dip {text}: {problem}")]
    Dip {
        /// The dip as given.
        text: String,
        /// What is wrong with it.
        problem: String,
    },
    /// A modal cut-off outside (0, 20000] Hz.
    #[error("modal cut-off {hz} Hz: expected Hz in (0, 20000]")]
    ModalCutoff {
        /// The cut-off given (Hz).
        hz: f64,
    },
    /// A turnout study whose run does not reach the turnout.
    #[error(
        "wheelset 1 runs from {start_m} m to {end_m} m, never over the panels of turnout {turnout} ({from_m:.2} m to {to_m:.2} m from the switch toe): expected start_m and length_m that cover them (e.g. start_m = {} m, length_m = {} m)",
        (from_m - 30.0).round(), (to_m - from_m + 60.0).round()
    )]
    RunMissesTurnout {
        /// The turnout.
        turnout: String,
        /// Wheelset 1's start (m).
        start_m: f64,
        /// Wheelset 1's end (m).
        end_m: f64,
        /// The panels' start (m from the toe).
        from_m: f64,
        /// The panels' end (m from the toe).
        to_m: f64,
    },
    /// An option of plain track given for a run through a turnout.
    #[error("{option} does not apply with --turnout: the turnout's data set gives its rails")]
    NotOnTurnout {
        /// The flag.
        option: &'static str,
    },
    /// The flexible model of a turnout that cannot be built.
    #[error("turnout {turnout}: flexible track")]
    FlexibleTurnout {
        /// The turnout.
        turnout: String,
        /// Why.
        source: DynamicsError,
    },

    // --- output folders, resume, shards, merge ---
    /// A file or folder that cannot be read, written, created, copied or removed.
    #[error("{}: {action}", path.display())]
    File {
        /// The file or folder.
        path: PathBuf,
        /// What could not be done (`cannot read`, `cannot create the output folder`, …).
        action: &'static str,
        /// The system's error.
        source: std::io::Error,
    },
    /// A JSON file that does not hold what it should.
    #[error("{}: {what}", path.display())]
    Json {
        /// The file.
        path: PathBuf,
        /// What it should hold (`not a sample record`, …).
        what: &'static str,
        /// The parser's error.
        source: serde_json::Error,
    },
    /// A record that cannot be serialised (cannot happen for the study's types).
    #[error("cannot serialise {what}")]
    Serialise {
        /// What.
        what: &'static str,
        /// The serialiser's error.
        source: serde_json::Error,
    },
    /// An output folder that holds the samples of another study.
    #[error(
        "{}: holds another study (hash {recorded} ≠ {hash}): give --fresh to replace it or choose another --out",
        out.display()
    )]
    AnotherStudy {
        /// The output folder.
        out: PathBuf,
        /// The first digits of the hash recorded there.
        recorded: String,
        /// The first digits of this study's hash.
        hash: String,
    },
    /// `--resume` on a folder without a study.
    #[error("--resume: {} holds no study to resume (no study.json)", out.display())]
    NothingToResume {
        /// The output folder.
        out: PathBuf,
    },
    /// `--compare` without Monte Carlo.
    #[error("--compare DIR compares a Monte Carlo study with a PDEM one: give --method mc")]
    CompareNeedsMonteCarlo,
    /// A shard that is not K/N with 1 ≤ K ≤ N.
    #[error("--shard {text}: expected K/N with 1 ≤ K ≤ N, e.g. 3/10")]
    Shard {
        /// The shard as given.
        text: String,
    },
    /// A worker pool that cannot be built.
    #[error("--threads {threads}: {reason}")]
    ThreadPool {
        /// Threads asked for.
        threads: usize,
        /// The pool builder's message.
        reason: String,
    },
    /// A folder given to merge that is not a study output folder.
    #[error("{}: not a study output folder (no study.json)", dir.display())]
    NotAStudyFolder {
        /// The folder.
        dir: PathBuf,
    },
    /// Shards of different studies.
    #[error("{} and {}: different studies (hash {first_hash} ≠ {hash})", first.display(), dir.display())]
    DifferentStudies {
        /// The first shard.
        first: PathBuf,
        /// The shard that differs.
        dir: PathBuf,
        /// The first digits of the first shard's study hash.
        first_hash: String,
        /// The first digits of this shard's.
        hash: String,
    },
    /// Shards whose samples ran on different modal track models.
    #[error(
        "{} and {}: the shards used different modal track models (hash {first_hash} ≠ {hash}); their samples cannot be merged",
        first.display(),
        dir.display()
    )]
    DifferentModalModels {
        /// The first shard.
        first: PathBuf,
        /// The shard that differs.
        dir: PathBuf,
        /// The first digits of the first shard's modal hash.
        first_hash: String,
        /// The first digits of this shard's.
        hash: String,
    },
    /// A merge with samples of the plan missing in every shard.
    #[error(
        "merge: {missing} of {planned} samples missing (first: {first:?}); run their shards first"
    )]
    MissingSamples {
        /// How many are missing.
        missing: usize,
        /// Samples in the plan.
        planned: usize,
        /// The first (at most 10) missing indices.
        first: Vec<usize>,
    },

    // --- the comparison with a PDEM study ---
    /// A PDEM study that asks another question than this Monte Carlo one.
    #[error(
        "{}: the PDEM study's [{part}] differs from this study's: not the same question",
        plan.display()
    )]
    PlanDiffers {
        /// The PDEM study's `study.json`.
        plan: PathBuf,
        /// The table that differs.
        part: &'static str,
    },
    /// A PDEM folder without a finished sample.
    #[error("{}: no finished PDEM sample to compare with", dir.display())]
    NoPdemSamples {
        /// The folder.
        dir: PathBuf,
    },
    /// A PDEM study over another run (rows or start).
    #[error(
        "{}: the PDEM study has {rows} rows from {start} m, this one {our_rows} rows from {our_start} m: not the same run",
        dir.display()
    )]
    RunsDiffer {
        /// The PDEM folder.
        dir: PathBuf,
        /// Its rows.
        rows: usize,
        /// Its first mileage (m).
        start: f64,
        /// This study's rows.
        our_rows: usize,
        /// This study's first mileage (m).
        our_start: f64,
    },
    /// A density map of an empty density.
    #[error("the density is empty at every station: nothing to draw")]
    EmptyDensity,

    // --- the layers below ---
    /// The PDEM engine.
    #[error(transparent)]
    Pdem(#[from] PdemError),
    /// The coupled run.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The wheel–rail contact.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// The track and turnout.
    #[error(transparent)]
    Track(#[from] TrackError),
    /// The profiles.
    #[error(transparent)]
    Profile(#[from] ProfileError),
    /// The vehicle.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
    /// Result files.
    #[error(transparent)]
    Io(#[from] IoError),
    /// Figures.
    #[error(transparent)]
    Plot(#[from] PlotError),
    /// Random track irregularities.
    #[error(transparent)]
    Irregularity(#[from] stochrail_irregularity::IrregularityError),
    /// `--points` on a study with a random irregularity field, whose harmonics are chosen for the
    /// file's `[points] count`.
    #[error(
        "{points} points: the random irregularity field's harmonics are chosen for the lattice of [points] count = {count} (so that its points reproduce the field exactly), and another count would break that; change count in the study file instead"
    )]
    PointsOverrideWithIrregularity {
        /// The `--points` asked for.
        points: usize,
        /// The file's count.
        count: usize,
    },
}

impl StudyError {
    /// The chain of messages on one line, outermost first, joined by `: ` (what the command line
    /// prints after `error: `).
    pub fn one_line(&self) -> String {
        let mut parts = vec![self.to_string()];
        let mut source = std::error::Error::source(self);
        while let Some(s) = source {
            parts.push(s.to_string());
            source = s.source();
        }
        parts.join(": ")
    }

    /// The innermost study error under the contexts (e.g. [`StudyError::Cancelled`]).
    pub fn root(&self) -> &StudyError {
        match self {
            StudyError::Context { source, .. } => source.root(),
            other => other,
        }
    }
}

/// `with_context` for results whose error becomes a [`StudyError`].
pub(crate) trait Context<T> {
    /// Wraps the error in [`StudyError::Context`] with the message `context()`.
    fn with_context<F: FnOnce() -> String>(self, context: F) -> Result<T, StudyError>;
}

impl<T, E: Into<StudyError>> Context<T> for Result<T, E> {
    fn with_context<F: FnOnce() -> String>(self, context: F) -> Result<T, StudyError> {
        self.map_err(|e| StudyError::Context {
            context: context(),
            source: Box::new(e.into()),
        })
    }
}

/// A file error for [`StudyError::File`].
pub(crate) fn file_error(
    path: impl Into<PathBuf>,
    action: &'static str,
) -> impl FnOnce(std::io::Error) -> StudyError {
    let path = path.into();
    move |source| StudyError::File {
        path,
        action,
        source,
    }
}
