//! `stochrail irregularity`: one sample of a random track irregularity — at a point θ of the
//! low-dimensional random field (the sample a PDEM point stands for) or from a seed (random
//! phases, for Monte Carlo) — with its PSD beside the target.
//!
//! Outputs in `--out DIR`: `irregularities.csv` (the rail deviations, the format
//! `simulate --irregularities` reads), `track_irregularities.csv` (the four track-level
//! components), `psd.csv` (Welch estimate and target per component) and, with `--plot`,
//! `psd_<component>.png` (log-log) and `irregularities.png`.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::Args;
use stochrail_io::atomic::write_atomically;
use stochrail_irregularity::{
    LatticeLayout, MileageGrid, PsdEstimate, RandomFunctionField, RandomPhaseField, Spacing,
    SpectralModel, Spectrum, TrackComponent, TrackIrregularity, WavelengthBand, welch,
};
use stochrail_pdem::lattice::best_korobov_lattice;
use stochrail_plot::{LinePlot, Series, SeriesStyle, write_line_plot};

/// The most terms × points of one sample (about a minute of one core).
const MAX_TERM_POINTS: f64 = 1e10;

/// Arguments of `stochrail irregularity`.
#[derive(Debug, Args)]
#[command(group = clap::ArgGroup::new("sample").required(true).args(["point", "seed"]))]
pub struct IrregularityArgs {
    /// Spectrum: german-low, german-high (German high-speed spectra), tbt3352 (Chinese
    /// ballastless track, TB/T 3352-2014), or a CSV table FILE.csv with spatial_frequency_per_m
    /// and any of vertical_profile_m2_m, alignment_m2_m, cross_level_m2_m, gauge_m2_m (one-sided,
    /// m²/(1/m)).
    #[arg(long, default_value = "german-low", value_name = "NAME|FILE.csv")]
    pub spectrum: String,
    /// Wavelength band MIN,MAX (m) [default: 1,120, narrowed to where the spectrum is defined].
    #[arg(long, value_name = "MIN,MAX", value_parser = parse_band)]
    pub band: Option<WavelengthBand>,
    /// Length of the sample (m).
    #[arg(long, default_value_t = 300.0)]
    pub length: f64,
    /// Mileage step (m), at most half the shortest wavelength.
    #[arg(long, default_value_t = 0.25)]
    pub step: f64,
    /// Mileage of the first point (m).
    #[arg(long, default_value_t = 0.0)]
    pub start: f64,
    /// Point θ of the random field, 2 or 4 coordinates in [0, 1] (as a PDEM point set gives them).
    #[arg(long, value_name = "T1,T2[,T3,T4]", value_parser = parse_point)]
    pub point: Option<Point>,
    /// Seed of a random-phase sample (Monte Carlo).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Spectral terms per component. With `--seed`: uniformly spaced [default: enough that the
    /// sample does not repeat within its length, (f_max − f_min)·length, at least 64], at most
    /// 100000. With `--point`: logarithmically spaced [default and most: what the `--points`
    /// lattice carries exactly, ⌊(N − 1)/8⌋].
    #[arg(long, value_parser = super::at_least_one)]
    pub terms: Option<usize>,
    /// Fade the written irregularities in over the first and out over the last TAPER m (half
    /// cosine), so that they join ideal track without a step and a run can start on them; the PSD
    /// is of the untapered sample. 0 for none.
    #[arg(long, default_value_t = 10.0)]
    pub taper: f64,
    /// Output folder.
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Also draw psd_<component>.png and irregularities.png.
    #[arg(long)]
    pub plot: bool,
    /// Size of the lattice the field of `--point` is built for: the `[points] count` of a study
    /// whose only random parameters are the field's θ's (the field's harmonics are chosen so that
    /// this lattice reproduces its covariance exactly; at most ⌊(N − 1)/8⌋ terms)
    #[arg(long, default_value_t = 300, value_parser = clap::value_parser!(u64).range(3..=100_000))]
    pub points: u64,
}

fn parse_band(s: &str) -> Result<WavelengthBand, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("expected MIN,MAX in metres, got '{s}'"))?;
    match v.as_slice() {
        [lo, hi] => WavelengthBand::new(*lo, *hi).map_err(|e| e.to_string()),
        _ => Err(format!("expected MIN,MAX in metres, got '{s}'")),
    }
}

/// The coordinates of `--point` (a newtype: clap would read a bare `Vec` as repeated values).
#[derive(Debug, Clone, PartialEq)]
pub struct Point(pub Vec<f64>);

fn parse_point(s: &str) -> Result<Point, String> {
    let v: Vec<f64> = s
        .split(',')
        .map(|p| p.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| format!("expected 2 or 4 numbers in [0, 1], got '{s}'"))?;
    if !(v.len() == 2 || v.len() == 4) || v.iter().any(|t| !(0.0..=1.0).contains(t)) {
        return Err(format!("expected 2 or 4 numbers in [0, 1], got '{s}'"));
    }
    Ok(Point(v))
}

/// Runs `stochrail irregularity`.
pub fn run(args: &IrregularityArgs) -> Result<()> {
    let spectrum = Spectrum::from_name_or_file(&args.spectrum).context("--spectrum")?;
    let band = match args.band {
        Some(b) => b,
        None => spectrum.default_band()?,
    };
    let grid = MileageGrid::new(args.start, args.length, args.step)
        .context("--start, --length, --step")?;
    let uniform_terms = || {
        args.terms
            .unwrap_or_else(|| SpectralModel::terms_for_length(&band, args.length))
    };
    // Each point sums every term of four components: bounded before any work is done.
    let terms = if args.point.is_some() {
        args.terms.unwrap_or(0)
    } else {
        uniform_terms()
    };
    if (terms as f64) * (grid.len() as f64) > MAX_TERM_POINTS {
        bail!(
            "--terms {terms} over {} points (--length / --step): {:.1e} term evaluations per component, at most {MAX_TERM_POINTS:.0e}",
            grid.len(),
            terms as f64 * grid.len() as f64
        );
    }
    let (sample, how, model) = match (&args.point, args.seed) {
        (Some(Point(theta)), _) => {
            let n = args.points as usize;
            let vector = best_korobov_lattice(n, theta.len()).vector;
            let layout = LatticeLayout::new(n, vector, vec![]).context("--points")?;
            let field = RandomFunctionField::on_lattice(spectrum, band, &layout, args.terms)
                .context("--terms, --points")?;
            let s = field.sample(theta, &grid).context("--point, --step")?;
            let t: Vec<String> = theta.iter().map(|v| v.to_string()).collect();
            (
                s,
                format!(
                    "random-function field (Liu, Liu & Peng 2016) on the {n}-point lattice at θ = ({})",
                    t.join(", ")
                ),
                field.model().clone(),
            )
        }
        (None, Some(seed)) => {
            let model =
                SpectralModel::new(spectrum, band, uniform_terms()).context("--band, --terms")?;
            let field = RandomPhaseField::new(model.clone());
            let s = field.sample(seed, &grid).context("--step")?;
            (s, format!("random phases, seed {seed}"), model)
        }
        (None, None) => bail!("give --point T1,T2 or --seed N"),
    };
    let written = sample.tapered(args.taper).context("--taper")?;
    let peak = written.max_abs_rail_deviation();
    if peak > 0.05 {
        bail!(
            "the sample's largest rail deviation is {:.1} mm, beyond the ±50 mm simulate accepts: check the spectrum's units (m²/(1/m))",
            peak * 1e3
        );
    }
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create the output folder {}", args.out.display()))?;
    let header = format!(
        "# stochrail irregularity: {}, wavelengths {}–{} m, {} terms per component ({}), {how}\n",
        model.spectrum().label(),
        band.min_m(),
        band.max_m(),
        model.terms(),
        spacing_label(&model)
    );
    let taper = format!(
        "# faded in and out over {} m at each end (half cosine)\n",
        args.taper
    );
    write(
        &args.out.join("irregularities.csv"),
        &rails_csv(&(header.clone() + &taper), &written),
    )?;
    write(
        &args.out.join("track_irregularities.csv"),
        &track_csv(&(header.clone() + &taper), &written),
    )?;
    let estimates = psd_estimates(&sample, args.step)?;
    write(
        &args.out.join("psd.csv"),
        &psd_csv(&header, &estimates, &model),
    )?;
    if args.plot {
        for (c, e) in TrackComponent::ALL.iter().zip(&estimates) {
            psd_figure(
                *c,
                e,
                &model,
                &args.out.join(format!("psd_{}.png", c.name())),
            )?;
        }
        rails_figure(&written, &args.out.join("irregularities.png"))?;
    }
    for c in TrackComponent::ALL {
        let x = sample.component(c);
        let sd = (x.iter().map(|v| v * v).sum::<f64>() / x.len() as f64).sqrt();
        let target = model.spectrum().band_variance(c, &band).sqrt();
        eprintln!(
            "{c}: RMS {:.3} mm (target σ over the band {:.3} mm)",
            sd * 1e3,
            target * 1e3
        );
    }
    eprintln!("wrote {}", args.out.display());
    Ok(())
}

/// The frequency spacing in words, for the CSV headers.
fn spacing_label(model: &SpectralModel) -> String {
    match model.spacing() {
        Spacing::Uniform => format!("Δf = {:.6e} 1/m", model.bin_widths()[0]),
        Spacing::Logarithmic => format!(
            "logarithmic, {:.4} bins per octave",
            model.terms() as f64 / (model.band().max_m() / model.band().min_m()).log2()
        ),
    }
}

fn write(path: &Path, text: &str) -> Result<()> {
    write_atomically(path, text.as_bytes())
        .with_context(|| format!("cannot write {}", path.display()))
}

fn rails_csv(header: &str, s: &TrackIrregularity) -> String {
    let mut out = String::from(header);
    out.push_str("# rail deviations: lateral + to the left, vertical + up; lateral = alignment ± gauge/2, vertical = profile ± cross level/2 (left +, right −)\n");
    out.push_str("mileage_m,left_lateral_m,left_vertical_m,right_lateral_m,right_vertical_m\n");
    for (m, r) in s.mileage().iter().zip(s.rail_deviations()) {
        let _ = writeln!(out, "{m},{:e},{:e},{:e},{:e}", r[0], r[1], r[2], r[3]);
    }
    out
}

fn track_csv(header: &str, s: &TrackIrregularity) -> String {
    let mut out = String::from(header);
    out.push_str("# vertical profile + up, alignment + left, cross level = left − right height, gauge + wide\n");
    out.push_str("mileage_m,vertical_profile_m,alignment_m,cross_level_m,gauge_m\n");
    for (j, m) in s.mileage().iter().enumerate() {
        let v = TrackComponent::ALL.map(|c| s.component(c)[j]);
        let _ = writeln!(out, "{m},{:e},{:e},{:e},{:e}", v[0], v[1], v[2], v[3]);
    }
    out
}

/// Welch estimates of the four components with segments of the largest power of two that gives
/// at least three half-overlapping segments (at least 8 points).
fn psd_estimates(s: &TrackIrregularity, step: f64) -> Result<Vec<PsdEstimate>> {
    let n = s.mileage().len();
    let mut segment = 8;
    while segment * 4 <= n {
        segment *= 2;
    }
    TrackComponent::ALL
        .iter()
        .map(|&c| welch(s.component(c), step, segment.min(n.max(8))).map_err(Into::into))
        .collect()
}

fn psd_csv(header: &str, estimates: &[PsdEstimate], model: &SpectralModel) -> String {
    let mut out = String::from(header);
    let _ = writeln!(
        out,
        "# one-sided PSD in m²/(1/m): Welch estimate (Hann, half overlap, {} segments) of this sample before the taper, and the target (zero outside the band)",
        estimates.first().map_or(0, |e| e.segments)
    );
    out.push_str("spatial_frequency_per_m,wavelength_m");
    for c in TrackComponent::ALL {
        let _ = write!(out, ",{}_estimate_m2_m,{}_target_m2_m", c.name(), c.name());
    }
    out.push('\n');
    let Some(first) = estimates.first() else {
        return out;
    };
    for (i, &f) in first.frequency.iter().enumerate() {
        let _ = write!(out, "{f},{}", 1.0 / f);
        for (c, e) in TrackComponent::ALL.iter().zip(estimates) {
            let target = if model.band().contains_frequency(f) {
                model.spectrum().psd(*c, f)
            } else {
                0.0
            };
            let _ = write!(out, ",{:e},{:e}", e.density[i], target);
        }
        out.push('\n');
    }
    out
}

fn psd_figure(
    c: TrackComponent,
    e: &PsdEstimate,
    model: &SpectralModel,
    path: &Path,
) -> Result<()> {
    let band = model.band();
    let (mut fx, mut fy) = (Vec::new(), Vec::new());
    for (&f, &s) in e.frequency.iter().zip(&e.density) {
        if band.contains_frequency(f) && s > 0.0 {
            fx.push(f.log10());
            fy.push(s.log10());
        }
    }
    // The target on 200 log-spaced frequencies over the band.
    let (tx, ty): (Vec<f64>, Vec<f64>) = (0..200)
        .map(|i| {
            let f = band.f_min() * (band.f_max() / band.f_min()).powf(i as f64 / 199.0);
            (
                f.log10(),
                model.spectrum().psd(c, f).max(f64::MIN_POSITIVE).log10(),
            )
        })
        .unzip();
    let mut plot = LinePlot::new(
        &format!(
            "{} PSD — {}",
            c.name().replace('_', " "),
            model.spectrum().label()
        ),
        "log₁₀ spatial frequency f (1/m)",
        "log₁₀ one-sided PSD (m²/(1/m))",
    );
    plot.series.push(Series {
        label: "this sample (Welch)".into(),
        x: &fx,
        y: &fy,
        style: SeriesStyle::Line,
    });
    plot.series.push(Series {
        label: "target".into(),
        x: &tx,
        y: &ty,
        style: SeriesStyle::Dashed,
    });
    write_line_plot(&plot, Some(path), None)
        .with_context(|| format!("cannot draw {}", path.display()))
}

fn rails_figure(s: &TrackIrregularity, path: &Path) -> Result<()> {
    let rails = s.rail_deviations();
    let columns: Vec<Vec<f64>> = (0..4)
        .map(|i| rails.iter().map(|r| r[i] * 1e3).collect())
        .collect();
    let labels = [
        "left lateral",
        "left vertical",
        "right lateral",
        "right vertical",
    ];
    let mut plot = LinePlot::new(
        "Rail irregularities (lateral + left, vertical + up)",
        "mileage (m)",
        "deviation (mm)",
    );
    for (label, y) in labels.iter().zip(&columns) {
        plot.series.push(Series {
            label: (*label).into(),
            x: s.mileage(),
            y,
            style: SeriesStyle::Line,
        });
    }
    write_line_plot(&plot, Some(path), None)
        .with_context(|| format!("cannot draw {}", path.display()))
}
