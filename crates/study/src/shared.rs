//! What every sample of a study shares, built once: the car as the study's `[run]` describes it,
//! the track (plain or a turnout), the flexible track's modal model (from the cache when there)
//! and the responses resolved against the run's channels.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use stochrail_dynamics::{
    CoupledSystem, FlexibleTrack, Irregularities, Track, TurnoutTrack, channel_set,
};
use stochrail_profile::ProfileKind;
use stochrail_track::Turnout;

use crate::car_on_track::{CarOnTrack, CarOptions, load_vehicle};
use crate::choices::{RandomParameterName, TrackKind};
use crate::error::{Context, StudyError};
use crate::profile_source::{ProfileFileOptions, load_profile};
use crate::responses::{Response, resolve};
use crate::study_file::StudyFile;
use crate::track_model::{TrackModelOptions, flexible_track_for};
use crate::turnout::load_turnout;

/// Everything the samples share.
pub struct Shared {
    /// The car as resolved from the study.
    pub car: CarOnTrack,
    /// Profile-file options (defaults).
    pub files: ProfileFileOptions,
    /// The track (rigid geometry; shared turnout).
    pub track: Track,
    /// The turnout, if any.
    pub turnout: Option<Arc<Turnout>>,
    /// The flexible track, if any.
    pub flexible: Option<FlexibleTrack>,
    /// One line about the flexible track's model, if any.
    pub track_report: Option<String>,
    /// The responses.
    pub responses: Vec<Response>,
    /// Static wheel load (N).
    pub static_wheel_load: f64,
    /// Hash of the modal track model, empty on rigid track.
    pub modal_hash: String,
    /// The random irregularity field, if the study has one.
    pub random_irregularity: Option<crate::random_irregularity::RandomIrregularity>,
}

impl Shared {
    /// Builds the shared parts of `study` (the modal model once, from the cache when there).
    pub fn build(study: &StudyFile, model: &TrackModelOptions) -> Result<Self, StudyError> {
        let r = &study.run;
        let options = CarOptions {
            vehicle: (r.vehicle != "builtin").then(|| PathBuf::from(&r.vehicle)),
            wheel: Some(r.wheel.clone()),
            rail: Some(r.rail.clone()),
            inside_distance_m: Some(r.inside_distance_m),
            gauge_m: None,
            gauge_height_m: None,
            cant: None,
            contact: r.contact,
            contact_damping_ns_per_m: r.contact_damping_ns_per_m,
            friction: Some(r.friction),
            speed_kmh: Some(r.speed_kmh),
        };
        let car = options.resolve();
        let files = ProfileFileOptions::default();
        let o = &study.origin;
        // Every file and name the run gives, loaded before any work, each error at its key's line
        // (the rail too on a turnout, which brings its own sections: a wrong name is a mistake).
        if r.vehicle != "builtin" {
            load_vehicle(Some(Path::new(&r.vehicle))).with_context(|| o.at("run.vehicle"))?;
        }
        load_profile(&r.wheel, ProfileKind::Wheel, &files).with_context(|| o.at("run.wheel"))?;
        load_profile(&r.rail, ProfileKind::Rail, &files).with_context(|| o.at("run.rail"))?;
        let (system, turnout) = match &r.turnout {
            None => (
                car.system(&files, Irregularities::none())
                    .with_context(|| o.name.clone())?,
                None,
            ),
            Some(spec) => {
                let t = load_turnout(
                    spec,
                    r.route.name(),
                    r.direction.name(),
                    stochrail_track::SectionInterpolation::default(),
                )
                .map_err(|e| {
                    let key = match e {
                        StudyError::Route { .. } => "run.route",
                        StudyError::Direction { .. } => "run.direction",
                        _ => "run.turnout",
                    };
                    StudyError::Context {
                        context: o.at(key),
                        source: Box::new(e),
                    }
                })?;
                check_run_meets_turnout(study, &t)?;
                let t = Arc::new(t);
                let track = TurnoutTrack {
                    turnout: t.clone(),
                    irregularities: Irregularities::none(),
                };
                (
                    car.system_on(&files, track.into())
                        .with_context(|| o.name.clone())?,
                    Some(t),
                )
            }
        };
        let system = system.start_at(r.start_m);
        let (flexible, track_report) = if r.track == TrackKind::Flexible {
            let mut model = model.clone();
            if let Some(h) = r.element_m {
                model.element_m = Some(h);
            }
            let built = flexible_track_for(&system, &model, r.fmax_hz, r.length_m)
                .with_context(|| o.name.clone())?;
            (Some(built.track), Some(built.report))
        } else {
            (None, None)
        };
        let channels = channel_set(&system);
        let responses = study
            .responses
            .names
            .iter()
            .map(|n| {
                resolve(n, &channels)
                    .map(|r| {
                        r.with_lowpass(study.responses.lowpass_hz)
                            .with_sperling_window(study.responses.sperling_window_s)
                    })
                    .with_context(|| o.at("responses.names"))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let random_irregularity = crate::random_irregularity::RandomIrregularity::from_study(study)
            .map_err(|problem| StudyError::StudyFile {
                file: study.origin.name.clone(),
                line: study.origin.lines.line("irregularity"),
                problem,
            })?;
        Ok(Self {
            random_irregularity,
            modal_hash: flexible
                .as_ref()
                .map_or(String::new(), |f: &FlexibleTrack| f.model.hash.clone()),
            static_wheel_load: system.vehicle.static_wheel_load(),
            car,
            files,
            track: system.track.clone(),
            turnout,
            flexible,
            track_report,
            responses,
        })
    }

    /// The coupled system of one sample.
    pub fn system(
        &self,
        study: &StudyFile,
        parameters: &[f64],
    ) -> Result<CoupledSystem, StudyError> {
        let mut car = self.car.clone();
        for (p, v) in study.random.iter().zip(parameters) {
            match p.parameter {
                RandomParameterName::InsideDistance => car.inside_distance_m = *v,
                RandomParameterName::Friction => car.friction = *v,
                RandomParameterName::Speed => car.speed_kmh = *v,
                // The field's variables act through the track below.
                RandomParameterName::IrregularityTheta1
                | RandomParameterName::IrregularityTheta2
                | RandomParameterName::IrregularityTheta3
                | RandomParameterName::IrregularityTheta4 => {}
            }
        }
        let track = match &self.random_irregularity {
            Some(r) => r.on_track(self.track.clone(), parameters)?,
            None => self.track.clone(),
        };
        let system = car
            .system_on(&self.files, track)?
            .start_at(study.run.start_m);
        Ok(match &self.flexible {
            Some(f) => system.with_flexible_track(f.clone()),
            None => system,
        })
    }
}

/// A turnout study whose wheelset 1 never reaches the turnout's panels has nothing to report
/// there (its summary would be empty): refused before any work.
fn check_run_meets_turnout(study: &StudyFile, turnout: &Turnout) -> Result<(), StudyError> {
    let r = &study.run;
    let Some((from, to)) = turnout.panel_span() else {
        return Ok(());
    };
    let end = r.start_m + r.length_m;
    if r.start_m < to && end > from {
        return Ok(());
    }
    Err(StudyError::Context {
        context: study.origin.at("run.start_m"),
        source: Box::new(StudyError::RunMissesTurnout {
            turnout: turnout.name.clone(),
            start_m: r.start_m,
            end_m: end,
            from_m: from,
            to_m: to,
        }),
    })
}
