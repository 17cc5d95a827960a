//! The car on plain track as the command line describes it: vehicle file, wheel and rail profiles,
//! wheelset and track dimensions, contact model, speed. Shared by `simulate` and `vehicle modes`.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::Args;
use serde::Serialize;
use stochrail_contact::{ContactModel, NormalModel};
use stochrail_dynamics::{CoupledSystem, Irregularities, PlainTrack, Track};
use stochrail_profile::ProfileKind;
use stochrail_profile::standard::gauge_height;
use stochrail_vehicle::{Vehicle, VehicleParameters};

use super::profile_source::{ProfileFileOptions, load_profile};

/// The car and the track it runs on. Every value is optional here so that a run file can supply
/// it; [`CarOnTrack::resolve`] applies the defaults.
#[derive(Debug, Clone, Args)]
pub struct CarArgs {
    /// Vehicle description (TOML, see data/vehicles/crh380a.toml) [default: the built-in CRH380A].
    #[arg(long, value_name = "FILE")]
    pub vehicle: Option<PathBuf>,
    /// Wheel profile: a built-in name (LMA, S1002) or a file [default: LMA].
    #[arg(long, value_name = "NAME|FILE")]
    pub wheel: Option<String>,
    /// Rail profile: a built-in name (CHN60, 60E1) or a file [default: CHN60].
    #[arg(long, value_name = "NAME|FILE")]
    pub rail: Option<String>,
    /// Wheelset inside distance, flange back to flange back (m) [default: 1.353].
    #[arg(long, value_name = "M")]
    pub inside_distance: Option<f64>,
    /// Track gauge between the gauge points (m) [default: 1.435].
    #[arg(long, value_name = "M")]
    pub gauge: Option<f64>,
    /// Depth of the gauge points below the rail top (m) [default: 0.016 for CHN60, 0.014 otherwise].
    #[arg(long, value_name = "M")]
    pub gauge_height: Option<f64>,
    /// Rail inclination applied to upright rail profiles [default: 1/40 for upright profiles, none
    /// for profiles with the inclination built in].
    #[arg(long)]
    pub cant: Option<f64>,
    /// Normal contact model: hertz or strip (Kik–Piotrowski) [default: hertz].
    #[arg(long, value_name = "MODEL", value_parser = parse_model)]
    pub contact: Option<NormalModel>,
    /// Normal contact damping d (N·s/m), N = N_elastic + d·δ̇ while in contact [default: 1e5, the
    /// seed's].
    #[arg(long, value_name = "NS_PER_M", allow_hyphen_values = true)]
    pub contact_damping: Option<f64>,
    /// Coefficient of friction [default: 0.4].
    #[arg(long)]
    pub friction: Option<f64>,
    /// Running speed (km/h) [default: 400].
    #[arg(long, value_name = "KMH")]
    pub speed: Option<f64>,
    #[command(flatten)]
    pub files: ProfileFileOptions,
}

fn parse_model(s: &str) -> Result<NormalModel, String> {
    s.parse()
        .map_err(|e: stochrail_contact::ContactError| e.to_string())
}

/// The resolved car and track, as recorded in a run's manifest.
#[derive(Debug, Clone, Serialize)]
pub struct CarOnTrack {
    /// Vehicle file, or `None` for the built-in car.
    pub vehicle: Option<PathBuf>,
    /// Wheel profile name or file.
    pub wheel: String,
    /// Rail profile name or file.
    pub rail: String,
    /// Inside distance (m).
    pub inside_distance_m: f64,
    /// Gauge (m).
    pub gauge_m: f64,
    /// Gauge-point depth (m), if given.
    pub gauge_height_m: Option<f64>,
    /// Cant applied to upright rails, if given.
    pub cant: Option<f64>,
    /// Normal contact model.
    pub contact: String,
    /// Normal contact damping (N·s/m).
    pub contact_damping_ns_per_m: f64,
    /// Friction coefficient.
    pub friction: f64,
    /// Speed (km/h).
    pub speed_kmh: f64,
}

impl CarArgs {
    /// Values given here win over those of `base` (a run file's).
    pub fn over(&self, base: &CarArgs) -> CarArgs {
        CarArgs {
            vehicle: self.vehicle.clone().or_else(|| base.vehicle.clone()),
            wheel: self.wheel.clone().or_else(|| base.wheel.clone()),
            rail: self.rail.clone().or_else(|| base.rail.clone()),
            inside_distance: self.inside_distance.or(base.inside_distance),
            gauge: self.gauge.or(base.gauge),
            gauge_height: self.gauge_height.or(base.gauge_height),
            cant: self.cant.or(base.cant),
            contact: self.contact.or(base.contact),
            contact_damping: self.contact_damping.or(base.contact_damping),
            friction: self.friction.or(base.friction),
            speed: self.speed.or(base.speed),
            files: self.files.clone(),
        }
    }

    /// Applies the defaults.
    pub fn resolve(&self) -> CarOnTrack {
        CarOnTrack {
            vehicle: self.vehicle.clone(),
            wheel: self.wheel.clone().unwrap_or_else(|| "LMA".into()),
            rail: self.rail.clone().unwrap_or_else(|| "CHN60".into()),
            inside_distance_m: self.inside_distance.unwrap_or(1.353),
            gauge_m: self.gauge.unwrap_or(1.435),
            gauge_height_m: self.gauge_height,
            cant: self.cant,
            contact: self.contact.unwrap_or_default().to_string(),
            contact_damping_ns_per_m: self
                .contact_damping
                .unwrap_or(ContactModel::default().damping),
            friction: self.friction.unwrap_or(0.4),
            speed_kmh: self.speed.unwrap_or(400.0),
        }
    }
}

/// Reads a vehicle description file.
pub fn load_vehicle(path: Option<&Path>) -> Result<VehicleParameters> {
    match path {
        None => Ok(VehicleParameters::crh380a()?),
        Some(path) => {
            let text = std::fs::read_to_string(path)
                .with_context(|| format!("{}: cannot read the vehicle file", path.display()))?;
            Ok(VehicleParameters::from_toml(
                &text,
                &path.display().to_string(),
            )?)
        }
    }
}

impl CarOnTrack {
    /// Builds the coupled system over plain track with `irregularities`.
    pub fn system(
        &self,
        files: &ProfileFileOptions,
        irregularities: Irregularities,
    ) -> Result<CoupledSystem> {
        let rail = load_profile(&self.rail, ProfileKind::Rail, files)?.inclined(self.cant)?;
        let gh = self
            .gauge_height_m
            .or_else(|| gauge_height(&self.rail))
            .unwrap_or(0.014);
        let track = PlainTrack::new(&rail, self.gauge_m, gh, irregularities)?;
        self.system_on(files, track.into())
    }

    /// Builds the coupled system over `track` (the rails come from the track; the profile, gauge
    /// and cant flags of the rail do not apply).
    pub fn system_on(&self, files: &ProfileFileOptions, track: Track) -> Result<CoupledSystem> {
        let parameters = load_vehicle(self.vehicle.as_deref())?;
        let vehicle = Vehicle::new(&parameters)?;
        let wheel = load_profile(&self.wheel, ProfileKind::Wheel, files)?;
        let contact = ContactModel {
            normal: self.contact.parse()?,
            friction: self.friction,
            damping: self.contact_damping_ns_per_m,
            ..ContactModel::default()
        };
        let d = self.contact_damping_ns_per_m;
        if !(d.is_finite() && (0.0..=1e8).contains(&d)) {
            anyhow::bail!("--contact-damping {d}: expected N·s/m in [0, 1e8]");
        }
        let speed = self.speed_kmh / 3.6;
        if !(self.speed_kmh.is_finite() && self.speed_kmh > 0.0 && self.speed_kmh <= 1000.0) {
            anyhow::bail!("--speed {}: expected km/h in (0, 1000]", self.speed_kmh);
        }
        Ok(CoupledSystem::new(
            vehicle,
            &wheel,
            self.inside_distance_m,
            track,
            contact,
            speed,
        )?)
    }
}
