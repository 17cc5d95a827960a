//! The study file (TOML): the run every sample shares, the random parameters and their
//! distributions, the representative points, the responses, the GDEE settings, the safety limits
//! and extra deterministic runs. The seed's study (`studies/seed.toml`) is built in.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use stochrail_contact::NormalModel;
use stochrail_dynamics::RunSettings;
use stochrail_pdem::{Distribution, Limiter, PointMethod};

use crate::choices::{self, Direction, DistributionKind, RandomParameterName, Route, TrackKind};
use crate::defaults;
use crate::error::StudyError;
use crate::key_lines::KeyLines;
use crate::sperling::MIN_SPERLING_WINDOW_S;

/// The built-in seed study.
pub const SEED_STUDY: &str = include_str!("../../../studies/seed.toml");

/// A study file.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StudyFile {
    /// Short name.
    pub name: String,
    /// One line saying what it is.
    #[serde(default)]
    pub description: String,
    /// The run shared by every sample.
    pub run: RunSection,
    /// Random parameters.
    pub random: Vec<RandomParameter>,
    /// Representative points.
    pub points: PointsSection,
    /// Responses.
    pub responses: ResponsesSection,
    /// GDEE settings.
    #[serde(default)]
    pub gdee: GdeeSection,
    /// Safety limits.
    #[serde(default)]
    pub safety: SafetySection,
    /// Extra deterministic runs.
    #[serde(default)]
    pub extra: ExtraSection,
    /// A random irregularity field (`random_irregularity`); absent, it is not serialised and older
    /// studies keep their hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub irregularity: Option<crate::random_irregularity::IrregularitySection>,
    /// Where the study came from, for messages (not part of the study: not serialised, not
    /// compared).
    #[serde(skip)]
    pub origin: StudyOrigin,
}

/// A study's source in messages: its name (its file, or the built-in seed study) and the line of
/// every key written in it.
#[derive(Debug, Clone, Default)]
pub struct StudyOrigin {
    /// The file's path, or what stands for it.
    pub name: String,
    /// The line of every key.
    pub lines: KeyLines,
}

impl StudyOrigin {
    /// `file:line: key` (or `file: key` when the key is not written), the prefix of a message
    /// about the value of `key` (`run.turnout`, `random[0].std`).
    pub fn at(&self, key: &str) -> String {
        match self.lines.line(key) {
            Some(l) => format!("{}:{l}: {key}", self.name),
            None => format!("{}: {key}", self.name),
        }
    }
}

impl PartialEq for StudyOrigin {
    /// Two studies are the same whatever they were read from.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// `[run]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RunSection {
    /// `builtin` or a vehicle file.
    #[serde(default = "builtin")]
    pub vehicle: String,
    /// Wheel profile.
    #[serde(default = "lma")]
    pub wheel: String,
    /// Rail profile of plain track.
    #[serde(default = "chn60")]
    pub rail: String,
    /// Turnout, absent for plain track.
    #[serde(default)]
    pub turnout: Option<String>,
    /// `flexible` (the default) or `rigid`.
    #[serde(default = "flexible")]
    pub track: TrackKind,
    /// Route [default: through].
    #[serde(default)]
    pub route: Route,
    /// Direction [default: facing].
    #[serde(default)]
    pub direction: Direction,
    /// Speed (km/h).
    pub speed_kmh: f64,
    /// Nominal inside distance (m).
    #[serde(default = "nominal_inside_distance")]
    pub inside_distance_m: f64,
    /// Friction coefficient.
    #[serde(default = "friction")]
    pub friction: f64,
    /// Normal contact model, `hertz` or `strip` (Kik–Piotrowski strips, FASTSIM per strip)
    /// [default: hertz]. Not serialised when absent, so older studies keep their hash.
    #[serde(
        default,
        skip_serializing_if = "Option::is_none",
        deserialize_with = "choices::normal_model",
        serialize_with = "choices::normal_model_name"
    )]
    pub contact: Option<NormalModel>,
    /// Normal contact damping (N·s/m) [default: 1e5, the seed's].
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub contact_damping_ns_per_m: Option<f64>,
    /// Start of wheelset 1 (m).
    #[serde(default)]
    pub start_m: f64,
    /// Distance run (m).
    pub length_m: f64,
    /// Time step (s).
    #[serde(default = "dt")]
    pub dt_s: f64,
    /// Channel pitch (m).
    #[serde(default = "pitch")]
    pub pitch_m: f64,
    /// Modal cut-off (Hz) of the flexible track, default the track description's.
    #[serde(default)]
    pub fmax_hz: Option<f64>,
    /// Element length of the flexible track (m), default the description's.
    #[serde(default)]
    pub element_m: Option<f64>,
}

fn builtin() -> String {
    "builtin".into()
}
fn lma() -> String {
    defaults::WHEEL.into()
}
fn chn60() -> String {
    defaults::RAIL.into()
}
fn flexible() -> TrackKind {
    TrackKind::Flexible
}
fn nominal_inside_distance() -> f64 {
    defaults::INSIDE_DISTANCE_M
}
fn friction() -> f64 {
    defaults::FRICTION
}
fn dt() -> f64 {
    RunSettings::default().dt
}
fn pitch() -> f64 {
    RunSettings::default().pitch
}

/// One `[[random]]` parameter.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RandomParameter {
    /// Which parameter.
    pub parameter: RandomParameterName,
    /// `uniform`, `normal`, `truncated_normal` (also read as `truncnormal`), `lognormal`.
    pub distribution: DistributionKind,
    /// Mean (normal, truncated normal: of the untruncated normal; lognormal: of the variable).
    #[serde(default)]
    pub mean: Option<f64>,
    /// Standard deviation (same conventions).
    #[serde(default)]
    pub std: Option<f64>,
    /// Lower bound.
    #[serde(default)]
    pub lower: Option<f64>,
    /// Upper bound.
    #[serde(default)]
    pub upper: Option<f64>,
    /// Lognormal: the mean of ln X, instead of `mean` and `std` of X (the parameters of
    /// `stochrail points --dist lognormal:MU_LN:SIGMA_LN`). Not serialised when absent, so older
    /// studies keep their hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mu_ln: Option<f64>,
    /// Lognormal: the standard deviation of ln X, with `mu_ln`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sigma_ln: Option<f64>,
}

/// `[points]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PointsSection {
    /// `glp`, `gf`, `inverse-cdf`.
    #[serde(
        default = "glp",
        deserialize_with = "choices::point_method",
        serialize_with = "choices::name_of"
    )]
    pub method: PointMethod,
    /// Number of representative points.
    pub count: usize,
}

fn glp() -> PointMethod {
    PointMethod::Glp
}

/// `[responses]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct ResponsesSection {
    /// Response names.
    pub names: Vec<String>,
    /// Cut-off (Hz) of a zero-phase Gaussian low-pass (ISO 16610-21: 50 % amplitude at the
    /// cut-off; `study::gaussian_filter`) for comparisons with measured or published forces (the
    /// seed's are sampled at 2 kHz, ours at 1 cm ≈ 11 kHz at 400 km/h) [default: none].
    ///
    /// It applies to the force responses that are not already filtered by their standard: unit N
    /// and one channel or a sum of channels as they are — the per-rail wheel forces
    /// `ws<i>_q_<rail>`, `ws<i>_q_switch_wing` and force channels such as `ws<i>_left_q` or
    /// `ws<i>_left_y_force`. Not to Y/Q and the unloading ratio (their 20 Hz Butterworth), the
    /// axle lateral force (its 2 m sliding mean), displacements, angles or any other unit. The
    /// filter runs along each sample's channels (spacing pitch/V in time) and must lie below
    /// their Nyquist frequency V/(2·pitch) at every sample's speed. The filtered values are what
    /// the samples store, so the cut-off is part of the study hash; absent, it is not serialised
    /// and older studies keep their hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lowpass_hz: Option<f64>,
    /// Length (s) of the sliding window of the Sperling ride indices `carbody_y_sperling` and
    /// `carbody_z_sperling` [default: 5 s, GB/T 5599-2019's and UIC 513's sample length]. At least
    /// 2 s, so the window's frequency lines reach down to the index's 0.5 Hz band edge. The cubic
    /// line sum depends on the window, so compare indices over one length. Part of the study hash
    /// when given; absent, it is not serialised and older studies keep their hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sperling_window_s: Option<f64>,
}

impl ResponsesSection {
    /// Checks `lowpass_hz` (if any) against the channel sampling at the slowest of `speeds_kmh`
    /// (the speeds the samples run at) and the channel pitch `pitch_m`.
    pub fn check_lowpass(
        &self,
        speeds_kmh: impl IntoIterator<Item = f64>,
        pitch_m: f64,
    ) -> std::result::Result<(), String> {
        let Some(hz) = self.lowpass_hz else {
            return Ok(());
        };
        if !(hz.is_finite() && hz > 0.0) {
            return Err(format!(
                "[responses] lowpass_hz = {hz}: expected a finite cut-off frequency in Hz > 0"
            ));
        }
        let slowest = speeds_kmh.into_iter().fold(f64::INFINITY, f64::min);
        if slowest.is_infinite() {
            return Ok(());
        }
        let nyquist = slowest / 3.6 / (2.0 * pitch_m);
        if hz >= nyquist {
            return Err(format!(
                "[responses] lowpass_hz = {hz}: expected a cut-off in Hz below the Nyquist frequency of the channel sampling V/(2·pitch) = {nyquist:.1} Hz (V = {slowest:.1} km/h, the study's slowest speed; pitch = {pitch_m} m)"
            ));
        }
        Ok(())
    }
}

/// `[gdee]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GdeeSection {
    /// How the density is evolved (see [`GdeeMethod`]).
    #[serde(default)]
    pub method: GdeeMethod,
    /// TVD limiter.
    #[serde(
        default = "superbee",
        deserialize_with = "choices::limiter",
        serialize_with = "choices::name_of"
    )]
    pub limiter: Limiter,
    /// Station pitch along the mileage (m).
    #[serde(default = "station_pitch")]
    pub station_pitch_m: f64,
    /// Cells of each station's grid in the files (`characteristics`, `tvd`; default 200) or of
    /// the one fixed grid (`tvd-fixed`, `kernel`; default the grid rule).
    #[serde(default)]
    pub cells: Option<usize>,
    /// Atoms (a value taken with positive probability, 0 N on a rail out of contact) reported
    /// apart from the density (`characteristics`, `tvd`); default true.
    #[serde(default = "yes")]
    pub atoms: bool,
    /// Window (m) over which the figures draw p05/p95 as envelopes (default 0.6 m, a sleeper
    /// spacing: the forces oscillate at the sleeper-passing frequency).
    #[serde(default = "envelope_window")]
    pub envelope_window_m: f64,
}

/// How the density of a response is evolved.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq, Default)]
#[serde(rename_all = "kebab-case")]
pub enum GdeeMethod {
    /// Exact characteristics: each point's probability carried along its own trajectory over the
    /// image of its probability cell (no numerical diffusion). The default: it agrees best with
    /// Monte Carlo on the verification studies (ARCHITECTURE.md).
    #[default]
    Characteristics,
    /// The seed's TVD scheme in the frame of the point cloud, on grids sized from its spread.
    Tvd,
    /// The seed's TVD scheme on one fixed grid over the whole run (reproduces the paper's method,
    /// with its accumulated diffusion).
    TvdFixed,
    /// A kernel estimate of the weighted points (Silverman's bandwidth), on one fixed grid.
    Kernel,
}

impl Default for GdeeSection {
    fn default() -> Self {
        Self {
            method: GdeeMethod::default(),
            limiter: superbee(),
            station_pitch_m: station_pitch(),
            cells: None,
            atoms: true,
            envelope_window_m: envelope_window(),
        }
    }
}

fn yes() -> bool {
    true
}
fn envelope_window() -> f64 {
    0.6
}
fn superbee() -> Limiter {
    Limiter::Superbee
}
fn station_pitch() -> f64 {
    0.05
}

/// `[safety]`.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct SafetySection {
    /// Derailment quotient Y/Q limit.
    #[serde(default = "point_eight")]
    pub derailment_quotient: f64,
    /// Unloading ratio limit.
    #[serde(default = "point_eight")]
    pub unloading_ratio: f64,
    /// Axle lateral force limit (N); default 10 kN + P0/3.
    #[serde(default)]
    pub axle_lateral_force_n: Option<f64>,
}

impl Default for SafetySection {
    fn default() -> Self {
        Self {
            derailment_quotient: 0.8,
            unloading_ratio: 0.8,
            axle_lateral_force_n: None,
        }
    }
}

fn point_eight() -> f64 {
    0.8
}

/// `[extra]`: deterministic runs at chosen values.
#[derive(Debug, Clone, Deserialize, Serialize, PartialEq, Default)]
#[serde(deny_unknown_fields)]
pub struct ExtraSection {
    /// Inside distances (m).
    #[serde(default)]
    pub inside_distance_m: Vec<f64>,
}

/// Where a study file came from (for messages and relative paths).
#[derive(Debug, Clone)]
pub struct StudySource {
    /// Name in messages.
    pub name: String,
    /// Folder for relative paths.
    pub folder: PathBuf,
    /// The text.
    pub text: String,
}

impl StudySource {
    /// The built-in seed study.
    pub fn seed() -> Self {
        Self {
            name: "built-in seed study (studies/seed.toml)".into(),
            folder: PathBuf::new(),
            text: SEED_STUDY.to_string(),
        }
    }

    /// A study given as TOML text, `name` standing for it in messages; relative paths (the
    /// vehicle file) are taken from the working folder.
    pub fn text(name: &str, text: &str) -> Self {
        Self {
            name: name.to_string(),
            folder: PathBuf::new(),
            text: text.to_string(),
        }
    }

    /// A study file.
    pub fn file(path: &Path) -> Result<Self, StudyError> {
        let text = std::fs::read_to_string(path).map_err(|reason| StudyError::ReadStudyFile {
            path: path.to_path_buf(),
            reason,
        })?;
        Ok(Self {
            name: path.display().to_string(),
            folder: path.parent().unwrap_or(Path::new(".")).to_path_buf(),
            text,
        })
    }
}

impl StudyFile {
    /// Parses and checks a study.
    pub fn parse(source: &StudySource) -> Result<Self, StudyError> {
        let text = &source.text;
        let mut file: StudyFile = toml::from_str(text).map_err(|e| {
            let line = e
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            StudyError::StudyFileSyntax {
                file: source.name.clone(),
                line,
                message: e.message().trim().to_string(),
            }
        })?;
        file.origin = StudyOrigin {
            name: source.name.clone(),
            lines: KeyLines::scan(text),
        };
        // Files named in the study are found beside it, whatever the working folder; a built-in
        // name stays a name (a file of that name beside the study is not used).
        let r = &mut file.run;
        let beside = |spec: &mut String, built_in: bool| {
            let p = Path::new(spec.as_str());
            if !built_in && p.is_relative() {
                *spec = source.folder.join(p).display().to_string();
            }
        };
        let vehicle_built_in = r.vehicle == "builtin";
        beside(&mut r.vehicle, vehicle_built_in);
        for spec in [&mut r.wheel, &mut r.rail] {
            let built_in = stochrail_profile::standard::builtin_data(spec).is_some();
            beside(spec, built_in);
        }
        if let Some(t) = &mut r.turnout {
            let built_in = matches!(
                stochrail_track::TurnoutSource::from_spec(t),
                stochrail_track::TurnoutSource::BuiltIn(_)
            );
            beside(t, built_in);
        }
        if let Some(section) = &mut file.irregularity {
            let p = Path::new(&section.spectrum);
            if section.spectrum.to_ascii_lowercase().ends_with(".csv") && p.is_relative() {
                section.spectrum = source.folder.join(p).display().to_string();
            }
        }
        file.check()?;
        Ok(file)
    }

    fn check(&self) -> Result<(), StudyError> {
        let bad = |key: &str, problem: String| -> Result<(), StudyError> {
            Err(StudyError::StudyFile {
                file: self.origin.name.clone(),
                line: self.origin.lines.line(key),
                problem,
            })
        };
        let r = &self.run;
        if !(r.speed_kmh.is_finite() && r.speed_kmh > 0.0 && r.speed_kmh <= 1000.0) {
            return bad(
                "run.speed_kmh",
                format!(
                    "run.speed_kmh = {}: expected km/h in (0, 1000]",
                    r.speed_kmh
                ),
            );
        }
        if !(r.length_m.is_finite() && r.length_m > 0.0 && r.length_m <= 100_000.0) {
            return bad(
                "run.length_m",
                format!(
                    "run.length_m = {}: expected metres in (0, 100000]",
                    r.length_m
                ),
            );
        }
        if !(r.dt_s > 0.0 && r.dt_s <= 1e-3) {
            return bad(
                "run.dt_s",
                format!("run.dt_s = {}: expected seconds in (0, 1e-3]", r.dt_s),
            );
        }
        if !(r.pitch_m > 0.0 && r.pitch_m <= 1.0) {
            return bad(
                "run.pitch_m",
                format!("run.pitch_m = {}: expected metres in (0, 1]", r.pitch_m),
            );
        }
        if let Err(m) = defaults::check_inside_distance(r.inside_distance_m) {
            return bad(
                "run.inside_distance_m",
                format!("run.inside_distance_m = {m}"),
            );
        }
        if let Some(d) = r.contact_damping_ns_per_m
            && !(d.is_finite() && (0.0..=1e8).contains(&d))
        {
            return bad(
                "run.contact_damping_ns_per_m",
                format!("run.contact_damping_ns_per_m = {d}: expected N·s/m in [0, 1e8]"),
            );
        }
        if !(r.friction > 0.0 && r.friction <= 1.0) {
            return bad(
                "run.friction",
                format!("run.friction = {}: expected in (0, 1]", r.friction),
            );
        }
        if !r.start_m.is_finite() {
            return bad(
                "run.start_m",
                "run.start_m: expected a finite mileage (m)".into(),
            );
        }
        if self.random.is_empty() {
            return bad("random", "no [[random]] parameter".into());
        }
        for (k, p) in self.random.iter().enumerate() {
            if self.random[..k].iter().any(|o| o.parameter == p.parameter) {
                return bad(
                    &format!("random[{k}].parameter"),
                    format!("random[{k}]: {} appears twice", p.parameter),
                );
            }
            let d = match p.distribution() {
                Ok(d) => d,
                Err(e) => {
                    let key = match &e {
                        StudyError::Distribution { field: Some(f), .. } => {
                            format!("random[{k}].{f}")
                        }
                        _ => format!("random[{k}]"),
                    };
                    return bad(&key, format!("random[{k}] ({}): {e}", p.parameter));
                }
            };
            if let Err((key, m)) = check_support(k, p, &d) {
                return bad(&key, m);
            }
        }
        if self.points.count < 2 {
            return bad(
                "points.count",
                format!(
                    "points.count = {}: expected at least 2 points (a single point has no spread to estimate)",
                    self.points.count
                ),
            );
        }
        if self.responses.names.is_empty() {
            return bad("responses.names", "responses.names: no response".into());
        }
        for (k, n) in self.responses.names.iter().enumerate() {
            if self.responses.names[..k].contains(n) {
                return bad(
                    "responses.names",
                    format!("responses.names: {n:?} appears twice: expected each response once"),
                );
            }
        }
        // Against the slowest speed the file allows; a random speed without a lower bound is
        // checked against the planned samples before they run (`run_study::check_lowpass`).
        let slowest = match self
            .random
            .iter()
            .find(|p| p.parameter == RandomParameterName::Speed)
        {
            None => Some(r.speed_kmh),
            Some(p) => p
                .distribution()
                .ok()
                .map(|d| d.support().0)
                .filter(|lo| *lo > 0.0),
        };
        if let Err(m) = self.responses.check_lowpass(slowest, r.pitch_m) {
            return bad("responses.lowpass_hz", m);
        }
        if let Some(w) = self.responses.sperling_window_s
            && !(w.is_finite() && (MIN_SPERLING_WINDOW_S..=600.0).contains(&w))
        {
            return bad(
                "responses.sperling_window_s",
                format!(
                    "responses.sperling_window_s = {w}: expected seconds in [{MIN_SPERLING_WINDOW_S}, 600] (the window's lines must reach the index's 0.5 Hz band edge)"
                ),
            );
        }
        let w = self.gdee.envelope_window_m;
        if !(w.is_finite() && (0.0..=100.0).contains(&w)) {
            return bad(
                "gdee.envelope_window_m",
                format!("gdee.envelope_window_m = {w}: expected metres in [0, 100]"),
            );
        }
        let sp = self.gdee.station_pitch_m;
        if !(sp >= r.pitch_m * (1.0 - 1e-9) && sp <= 10.0) {
            return bad(
                "gdee.station_pitch_m",
                format!("gdee.station_pitch_m = {sp}: expected metres in [run.pitch_m, 10]"),
            );
        }
        let ratio = sp / r.pitch_m;
        if (ratio - ratio.round()).abs() > 1e-6 {
            return bad(
                "gdee.station_pitch_m",
                format!(
                    "gdee.station_pitch_m = {sp}: expected a multiple of run.pitch_m = {}",
                    r.pitch_m
                ),
            );
        }
        if let Some(c) = self.gdee.cells
            && !(20..=20_000).contains(&c)
        {
            return bad(
                "gdee.cells",
                format!("gdee.cells = {c}: expected 20 to 20000"),
            );
        }
        let s = &self.safety;
        if !(s.derailment_quotient > 0.0 && s.unloading_ratio > 0.0 && s.unloading_ratio <= 1.0) {
            return bad(
                "safety",
                "safety: expected derailment_quotient > 0 and unloading_ratio in (0, 1]".into(),
            );
        }
        if let Some(h) = s.axle_lateral_force_n
            && (h <= 0.0 || h.is_nan())
        {
            return bad(
                "safety.axle_lateral_force_n",
                format!("safety.axle_lateral_force_n = {h}: expected N > 0"),
            );
        }
        if let Err(m) = crate::random_irregularity::check(self) {
            // Messages start with their key (`irregularity.spectrum = …`).
            let first = m.split([' ', ':']).next().unwrap_or("irregularity");
            let key = first
                .strip_prefix('[')
                .and_then(|k| k.strip_suffix(']'))
                .unwrap_or(first)
                .to_string();
            return bad(&key, m);
        }
        for (k, d) in self.extra.inside_distance_m.iter().enumerate() {
            if let Err(m) = defaults::check_inside_distance(*d) {
                return bad(
                    &format!("extra.inside_distance_m[{k}]"),
                    format!("extra.inside_distance_m[{k}] = {m}"),
                );
            }
        }
        Ok(())
    }

    /// The distributions of the random parameters, in order.
    pub fn distributions(&self) -> Result<Vec<Distribution>, StudyError> {
        self.random.iter().map(|p| p.distribution()).collect()
    }
}

/// The physical limits of a parameter, the same the nominal value in `[run]` is checked with:
/// `(lower, upper, lower included, upper included, unit)`.
fn limits(p: RandomParameterName) -> (f64, f64, bool, bool, &'static str) {
    match p {
        RandomParameterName::InsideDistance => (
            defaults::INSIDE_DISTANCE_LIMITS_M.0,
            defaults::INSIDE_DISTANCE_LIMITS_M.1,
            false,
            false,
            "metres ",
        ),
        RandomParameterName::Friction => (0.0, 1.0, false, true, ""),
        RandomParameterName::Speed => (0.0, 1000.0, false, true, "km/h "),
        RandomParameterName::IrregularityTheta1
        | RandomParameterName::IrregularityTheta2
        | RandomParameterName::IrregularityTheta3
        | RandomParameterName::IrregularityTheta4 => (0.0, 1.0, true, true, ""),
    }
}

/// Checks that every value the points can take of `[[random]]` entry `k` lies within the limits of
/// its parameter: the support `[lower, upper]` of a bounded law; for an unbounded normal or
/// lognormal, the range the representative points reach, `±B` standard deviations (`B` the points'
/// border, [`PointSetOptions::border`](stochrail_pdem::PointSetOptions::border)).
fn check_support(k: usize, p: &RandomParameter, d: &Distribution) -> Result<(), (String, String)> {
    let (lo, hi, lo_in, hi_in, unit) = limits(p.parameter);
    let inside =
        |x: f64| x.is_finite() && (x > lo || (lo_in && x == lo)) && (x < hi || (hi_in && x == hi));
    let expected = format!(
        "{unit}in {}{lo}, {hi}{} (the limits of run.{})",
        if lo_in { '[' } else { '(' },
        if hi_in { ']' } else { ')' },
        p.parameter
    );
    let at = format!("random[{k}] ({}, {})", p.parameter, p.distribution);
    let border = stochrail_pdem::PointSetOptions::default().border;
    match *d {
        Distribution::Uniform { lo: a, hi: b }
        | Distribution::TruncatedNormal { lo: a, hi: b, .. } => {
            for (key, x) in [("lower", a), ("upper", b)] {
                if !inside(x) {
                    return Err((
                        format!("random[{k}].{key}"),
                        format!("{at}: {key} = {x}: expected {expected}"),
                    ));
                }
            }
        }
        Distribution::Normal { mean, std } => {
            let (a, b) = (mean - border * std, mean + border * std);
            if !(inside(a) && inside(b)) {
                return Err((
                    format!("random[{k}].std"),
                    format!(
                        "{at}: mean = {mean}, std = {std}: the points reach mean ± {border} std = [{a}, {b}]: expected {expected}; use a smaller std or truncated_normal with lower and upper"
                    ),
                ));
            }
        }
        Distribution::LogNormal { mu_ln, sigma_ln } => {
            let (a, b) = (
                (mu_ln - border * sigma_ln).exp(),
                (mu_ln + border * sigma_ln).exp(),
            );
            if !(inside(a) && inside(b)) {
                let keys = if p.mu_ln.is_some() {
                    "mu_ln, sigma_ln"
                } else {
                    "mean, std"
                };
                return Err((
                    format!("random[{k}]"),
                    format!(
                        "{at}: {keys}: the points reach exp(mu_ln ± {border} sigma_ln) = [{a}, {b}]: expected {expected}; use a smaller spread or truncated_normal with lower and upper"
                    ),
                ));
            }
        }
    }
    Ok(())
}

impl RandomParameter {
    /// The distribution.
    pub fn distribution(&self) -> Result<Distribution, StudyError> {
        let invalid = |problem: String| StudyError::Distribution {
            problem,
            field: None,
        };
        let need = |v: Option<f64>, what: &'static str| -> Result<f64, StudyError> {
            match v {
                Some(x) if x.is_finite() => Ok(x),
                _ => Err(StudyError::Distribution {
                    problem: format!("{} needs a finite {what}", self.distribution),
                    field: Some(what),
                }),
            }
        };
        let positive = |v: f64, what: &'static str| -> Result<f64, StudyError> {
            if v > 0.0 {
                Ok(v)
            } else {
                Err(StudyError::Distribution {
                    problem: format!("{what} = {v}: expected > 0"),
                    field: Some(what),
                })
            }
        };
        let d = match self.distribution {
            DistributionKind::Uniform => {
                Distribution::uniform(need(self.lower, "lower")?, need(self.upper, "upper")?)
            }
            DistributionKind::Normal => Distribution::normal(
                need(self.mean, "mean")?,
                positive(need(self.std, "std")?, "std")?,
            ),
            DistributionKind::TruncatedNormal => Distribution::truncated_normal(
                need(self.mean, "mean")?,
                positive(need(self.std, "std")?, "std")?,
                need(self.lower, "lower")?,
                need(self.upper, "upper")?,
            ),
            DistributionKind::Lognormal if self.mu_ln.is_some() || self.sigma_ln.is_some() => {
                if self.mean.is_some() || self.std.is_some() {
                    return Err(invalid(
                        "lognormal takes mean and std (of the variable) or mu_ln and sigma_ln (of its logarithm), not both".into(),
                    ));
                }
                Distribution::lognormal(
                    need(self.mu_ln, "mu_ln")?,
                    positive(need(self.sigma_ln, "sigma_ln")?, "sigma_ln")?,
                )
            }
            DistributionKind::Lognormal => {
                let (m, s) = (
                    positive(need(self.mean, "mean")?, "mean")?,
                    positive(need(self.std, "std")?, "std")?,
                );
                let sigma2 = (1.0 + (s / m).powi(2)).ln();
                Distribution::lognormal(m.ln() - 0.5 * sigma2, sigma2.sqrt())
            }
        };
        if self.distribution != DistributionKind::Lognormal
            && (self.mu_ln.is_some() || self.sigma_ln.is_some())
        {
            return Err(invalid(format!(
                "mu_ln and sigma_ln apply to lognormal, not {}",
                self.distribution
            )));
        }
        d.map_err(|e| invalid(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::plan::{SampleMethod, study_hash};

    fn seed_with(lowpass: Option<&str>) -> Result<StudyFile, StudyError> {
        let mut source = StudySource::seed();
        if let Some(v) = lowpass {
            source.text = source.text.replacen(
                "[responses]\n",
                &format!("[responses]\nlowpass_hz = {v}\n"),
                1,
            );
            assert!(source.text.contains("lowpass_hz"));
        }
        StudyFile::parse(&source)
    }

    #[test]
    fn lowpass_hz_absent_keeps_the_serialised_study_and_present_changes_its_hash() {
        let method = SampleMethod::Pdem { points: 1 };
        let plain = seed_with(None).unwrap();
        assert_eq!(plain.responses.lowpass_hz, None);
        let value = serde_json::to_value(&plain).unwrap();
        let keys: Vec<&String> = value["responses"].as_object().unwrap().keys().collect();
        assert_eq!(keys, ["names"]);
        let filtered = seed_with(Some("1000.0")).unwrap();
        assert_eq!(filtered.responses.lowpass_hz, Some(1000.0));
        let other = seed_with(Some("500.0")).unwrap();
        let hashes = [&plain, &filtered, &other].map(|s| study_hash(s, method, &[]));
        assert_ne!(hashes[0], hashes[1]);
        assert_ne!(hashes[1], hashes[2]);
        // It survives the round trip through study.json (merge reads the study back).
        let back: StudyFile =
            serde_json::from_value(serde_json::to_value(&filtered).unwrap()).unwrap();
        assert_eq!(back, filtered);
    }

    fn seed_with_sperling_window(value: &str) -> Result<StudyFile, StudyError> {
        let mut source = StudySource::seed();
        source.text = source.text.replacen(
            "[responses]\n",
            &format!("[responses]\nsperling_window_s = {value}\n"),
            1,
        );
        StudyFile::parse(&source)
    }

    #[test]
    fn sperling_window_s_is_hashed_when_given_and_refused_below_the_band_edge() {
        let method = SampleMethod::Pdem { points: 1 };
        let plain = seed_with(None).unwrap();
        let five = seed_with_sperling_window("5.0").unwrap();
        let ten = seed_with_sperling_window("10.0").unwrap();
        assert_eq!(ten.responses.sperling_window_s, Some(10.0));
        let hashes = [&plain, &five, &ten].map(|s| study_hash(s, method, &[]));
        assert_ne!(hashes[0], hashes[1]);
        assert_ne!(hashes[1], hashes[2]);
        for bad in ["1.5", "0.0", "-5.0", "nan", "inf", "1e4"] {
            let err = seed_with_sperling_window(bad).unwrap_err().to_string();
            assert!(
                err.contains("responses.sperling_window_s") && err.contains("expected seconds"),
                "{bad}: {err}"
            );
        }
        assert!(seed_with_sperling_window("2.0").is_ok());
    }

    #[test]
    fn one_lognormal_by_its_moments_or_by_the_log_parameters_of_the_command_line() {
        let by = |fields: &str| {
            let text = SEED_STUDY.to_string();
            let start = text.find("[[random]]").unwrap();
            let end = start + text[start..].find("\n\n").unwrap();
            let mut source = StudySource::seed();
            source.text = format!(
                "{}[[random]]\nparameter = \"friction\"\n{fields}{}",
                &text[..start],
                &text[end..]
            );
            StudyFile::parse(&source).map(|s| s.random[0].distribution().unwrap())
        };
        // ln X ~ N(mu, sigma): mean e^{mu + sigma²/2}, std mean·√(e^{sigma²} − 1).
        let (mu, sigma) = (-0.92f64, 0.1f64);
        let mean = (mu + 0.5 * sigma * sigma).exp();
        let std = mean * ((sigma * sigma).exp() - 1.0).sqrt();
        let a = by(&format!(
            "distribution = \"lognormal\"\nmu_ln = {mu}\nsigma_ln = {sigma}\n"
        ))
        .unwrap();
        let b = by(&format!(
            "distribution = \"lognormal\"\nmean = {mean}\nstd = {std}\n"
        ))
        .unwrap();
        assert!((a.mean() - b.mean()).abs() < 1e-12 && (a.std() - b.std()).abs() < 1e-12);
        let both = by(&format!(
            "distribution = \"lognormal\"\nmean = {mean}\nmu_ln = {mu}\nsigma_ln = {sigma}\n"
        ))
        .unwrap_err()
        .to_string();
        assert!(both.contains("not both"), "{both}");
        let normal = by("distribution = \"normal\"\nmean = 0.4\nstd = 0.01\nmu_ln = 1.0\n")
            .unwrap_err()
            .to_string();
        assert!(
            normal.contains("apply to lognormal, not normal"),
            "{normal}"
        );
    }

    #[test]
    fn lowpass_hz_is_checked_against_the_nyquist_frequency_of_the_channels() {
        // The seed: 400 km/h at 1 cm, Nyquist frequency 5555.6 Hz.
        assert!(seed_with(Some("5555.0")).is_ok());
        for bad in ["5556.0", "0.0", "-1.0", "nan", "inf"] {
            let e = seed_with(Some(bad)).unwrap_err().to_string();
            assert!(e.contains("[responses] lowpass_hz = "), "{bad}: {e}");
            assert!(e.contains("studies/seed.toml"), "{bad}: {e}");
        }
        let speeds = |lo: f64| {
            ResponsesSection {
                names: vec!["ws1_left_q".into()],
                lowpass_hz: Some(1000.0),
                sperling_window_s: None,
            }
            .check_lowpass([300.0, lo, 250.0], 0.01)
        };
        // 1000 Hz needs V > 2 · 0.01 m · 1000 Hz = 20 m/s = 72 km/h at every sample.
        assert!(speeds(73.0).is_ok());
        let e = speeds(72.0).unwrap_err();
        assert!(e.contains("= 1000.0 Hz (V = 72.0 km/h"), "{e}");
    }
}
