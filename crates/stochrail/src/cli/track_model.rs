//! Options of the flexible track model shared by `simulate --track flexible` and the `track`
//! commands: cut-off, mesh, cache; building the modal model for plain track or a turnout.

use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use stochrail_dynamics::{CoupledSystem, FlexibleTrack, Track};
use stochrail_track::structure::{StructureOptions, default_cache_dir};

/// The flexible track model's options.
#[derive(Debug, Clone, Args)]
pub struct ModelArgs {
    /// Beam element length (m), a divisor of the sleeper spacing; default 0.3 (0.15 for accuracy
    /// near 2 kHz).
    #[arg(long, value_name = "M")]
    pub element: Option<f64>,
    /// Modal damping ratio of every mode (default 0.02).
    #[arg(long, value_name = "ZETA")]
    pub modal_damping: Option<f64>,
    /// Folder of the modal cache (default $STOCHRAIL_CACHE, else $XDG_CACHE_HOME/stochrail, else
    /// ~/.cache/stochrail).
    #[arg(long, value_name = "DIR")]
    pub cache: Option<PathBuf>,
    /// Always compute the modes (neither read nor write the cache).
    #[arg(long)]
    pub no_cache: bool,
}

impl ModelArgs {
    /// The overrides: modal cut-off `fmax` (Hz) and the model's range along the track.
    pub fn options(
        &self,
        fmax: Option<f64>,
        range: Option<(f64, f64)>,
    ) -> Result<StructureOptions> {
        if let Some(f) = fmax
            && !(f.is_finite() && f > 0.0 && f <= 20_000.0)
        {
            anyhow::bail!("modal cut-off {f} Hz: expected Hz in (0, 20000]");
        }
        if let Some(h) = self.element
            && !(h.is_finite() && h > 0.0 && h <= 1.0)
        {
            anyhow::bail!("--element {h}: expected metres in (0, 1]");
        }
        if let Some(z) = self.modal_damping
            && !(z.is_finite() && (0.0..1.0).contains(&z))
        {
            anyhow::bail!("--modal-damping {z}: expected a ratio in [0, 1)");
        }
        Ok(StructureOptions {
            fmax_hz: fmax,
            element_length_m: self.element,
            range_m: range,
            modal_damping: self.modal_damping,
        })
    }

    /// The cache folder, `None` with `--no-cache`.
    pub fn cache_dir(&self) -> Option<PathBuf> {
        if self.no_cache {
            None
        } else {
            self.cache.clone().or_else(default_cache_dir)
        }
    }
}

/// The flexible track under `system`'s rails (its plain track or turnout), carrying every wheelset
/// over a run of `length` m from the system's start (5 m margin each end); reports the model on
/// stderr. The range is in mileage, so it does not depend on the speed.
pub fn flexible_track_for(
    system: &CoupledSystem,
    args: &ModelArgs,
    fmax: Option<f64>,
    length: f64,
) -> Result<FlexibleTrack> {
    let layout = &system.vehicle.layout;
    let behind = (0..stochrail_vehicle::WHEELSETS)
        .map(|i| layout.wheelset_x(i) - layout.wheelset_x(0))
        .fold(0.0, f64::min);
    let start = system.wheelset_mileage(0.0, 0, 0.0);
    let (lo, hi) = (start + behind - 5.0, start + length + 5.0);
    let cache = args.cache_dir();
    let started = std::time::Instant::now();
    let flex = match &system.track {
        Track::Plain(t) => {
            FlexibleTrack::for_plain(t, &args.options(fmax, Some((lo, hi)))?, cache.as_deref())?
        }
        Track::Turnout(t) => {
            let range = t.turnout.structure.as_ref().map(|s| {
                // The description's range, widened if the run needs more.
                (s.from_m.min(lo), s.to_m.max(hi))
            });
            FlexibleTrack::for_turnout(&t.turnout, &args.options(fmax, range)?, cache.as_deref())
                .with_context(|| format!("turnout {}: flexible track", t.turnout.name))?
        }
    };
    report(
        &flex.model,
        started.elapsed().as_secs_f64(),
        cache.is_some(),
    );
    Ok(flex)
}

/// One line on stderr about a modal model.
pub fn report(model: &stochrail_track::structure::ModalModel, seconds: f64, cached: bool) {
    let s = &model.structure;
    eprintln!(
        "track model: {} rails, {} baseplates, {} DOFs in {} components, {} modes ≤ {} Hz, residual ≤ {:.1e}; {} in {:.1} s (hash {})",
        s.lines.len(),
        s.plates.len(),
        s.dofs,
        s.components.len(),
        model.modes(),
        model.fmax,
        model
            .components
            .iter()
            .map(|c| c.residual_max)
            .fold(0.0, f64::max),
        if model.seconds == 0.0 && cached {
            "read from the cache"
        } else {
            "computed"
        },
        seconds,
        &model.hash[..16.min(model.hash.len())]
    );
}
