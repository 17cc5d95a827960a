//! Profiles named on the command line: a built-in name or a file path, wherever a profile is asked.

use std::path::Path;

use anyhow::{Result, bail};
use clap::{Args, ValueEnum};
use stochrail_profile::readers::text::{LengthUnit, TextConvention};
use stochrail_profile::readers::{ReadOptions, read_profile_file};
use stochrail_profile::standard::{BUILT_IN, builtin};
use stochrail_profile::{Inclination, Profile, ProfileKind};

/// How undeclared text profile files and rail files are read.
#[derive(Debug, Clone, Args)]
pub struct ProfileFileOptions {
    /// Length unit of text profile files that do not declare one (`# units: mm`).
    #[arg(long, value_enum, default_value_t = Units::M)]
    pub text_units: Units,
    /// Direction of z in text profile files that do not declare one (`# z: down`).
    #[arg(long, value_enum, default_value_t = ZDirection::Up)]
    pub text_z: ZDirection,
    /// Declares a rail file upright (its 1:40 inclination NOT in the points), so that --cant
    /// rotates it; by default rail files are taken to have it built in.
    #[arg(long)]
    pub rail_upright: bool,
}

impl Default for ProfileFileOptions {
    /// The command line's defaults: metres, z up, rail inclination built in.
    fn default() -> Self {
        Self {
            text_units: Units::M,
            text_z: ZDirection::Up,
            rail_upright: false,
        }
    }
}

/// Length units of a text profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Units {
    /// Metres.
    M,
    /// Millimetres.
    Mm,
}

/// Direction of the z axis in a text profile.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ZDirection {
    /// z up.
    Up,
    /// z down.
    Down,
}

/// Loads `spec` (a built-in name or a file) expecting a profile of `kind`.
pub fn load_profile(
    spec: &str,
    kind: ProfileKind,
    options: &ProfileFileOptions,
) -> Result<Profile> {
    let profile = match builtin(spec) {
        Some(p) => p?,
        None => {
            let path = Path::new(spec);
            if !path.exists() {
                bail!(
                    "'{spec}' is neither a built-in profile ({}) nor an existing file",
                    BUILT_IN.join(", ")
                );
            }
            // The reader's errors already name the file and line.
            read_file(path, kind, options)?
        }
    };
    if profile.kind() != kind {
        bail!(
            "{spec} is a {} profile where a {} is expected",
            kind_name(profile.kind()),
            kind_name(kind)
        );
    }
    Ok(profile)
}

fn kind_name(kind: ProfileKind) -> &'static str {
    match kind {
        ProfileKind::Wheel => "wheel",
        ProfileKind::Rail => "rail",
    }
}

fn read_file(path: &Path, kind: ProfileKind, options: &ProfileFileOptions) -> Result<Profile> {
    let units = match options.text_units {
        Units::M => LengthUnit::Metre,
        Units::Mm => LengthUnit::Millimetre,
    };
    let inclination = if options.rail_upright {
        Inclination::Upright
    } else {
        Inclination::BuiltIn
    };
    let read = ReadOptions {
        text: TextConvention::fallback(
            Some(kind),
            units,
            options.text_z == ZDirection::Down,
            inclination,
        ),
        kind: Some(kind),
        ..ReadOptions::default()
    };
    let mut data = read_profile_file(path, &read)?;
    if options.rail_upright && data.kind == ProfileKind::Rail {
        // SIMPACK and MiniProf files cannot say; the user's declaration decides.
        data.inclination = Inclination::Upright;
    }
    Ok(Profile::new(data)?)
}
