//! The results of one GDEE solution and the files they are written to: `pdf.nc`, `stats.csv` and
//! the density map figure. Shared by the study, `stochrail gdee` and `stochrail demo pdem`.

use std::fmt::Write as _;
use std::path::Path;
use stochrail_io::{Num, OptNum};

use stochrail_io::atomic::write_atomically;
use stochrail_io::netcdf::{Variable, write_netcdf};
use stochrail_pdem::{
    DensityEvolution, DensityField, DensityStatistics, FieldMethod, Grid, Histories,
    STANDARD_QUANTILES, deposit_pieces, point_set_moments,
};
use stochrail_plot::{
    Colormap, Curve, CurveStyle, DensityMap, DensityMapFigure, write_density_map,
};

use crate::error::StudyError;

/// Names and units of the axes, for files and figures.
#[derive(Debug, Clone)]
pub struct Axes {
    /// Name of the evolution coordinate (first CSV column).
    pub t_name: String,
    /// Its unit, if known.
    pub t_units: Option<String>,
    /// Name of the response.
    pub x_name: String,
    /// Its unit, if known.
    pub x_units: Option<String>,
}

impl Axes {
    fn t_label(&self) -> String {
        label(&self.t_name, self.t_units.as_deref())
    }
    fn x_label(&self) -> String {
        label(&self.x_name, self.x_units.as_deref())
    }
}

fn label(name: &str, units: Option<&str>) -> String {
    match units {
        Some(u) => format!("{name} ({u})"),
        None => name.to_string(),
    }
}

/// The columns of `stats.csv` after the coordinate.
pub const STATS_COLUMNS: &str = "mean,std,p01,p05,p50,p95,p99,mass,atom_value,atom_probability,point_mean,point_std,mass_through_edges,mass_absorbed,mass_trimmed";

/// Cells of each station's grid in files and figures when the stations have grids of their own.
pub const OUTPUT_CELLS: usize = 200;

/// The density with its statistics at every station.
pub struct DensityResults {
    /// The density.
    pub field: DensityField,
    /// Statistics of the density at each station (quantiles at [`STANDARD_QUANTILES`]).
    pub stats: Vec<DensityStatistics>,
    /// Exact point-set mean and std at each station.
    pub point_moments: Vec<(f64, f64)>,
}

impl DensityResults {
    /// Computes the statistics of a fixed-grid `evolution` and the point-set moments.
    pub fn new(evolution: DensityEvolution, histories: &Histories, probability: &[f64]) -> Self {
        let method = if evolution.bandwidth.is_empty() {
            FieldMethod::TvdFixedGrid
        } else {
            FieldMethod::Kernel
        };
        Self::from_field(
            DensityField::from_evolution(evolution, method),
            histories,
            probability,
        )
    }

    /// Computes the statistics of `field` (of the whole distribution, atom included) and the
    /// point-set moments of `histories`.
    pub fn from_field(field: DensityField, histories: &Histories, probability: &[f64]) -> Self {
        let stats = field
            .densities
            .iter()
            .map(|d| d.statistics(&STANDARD_QUANTILES))
            .collect();
        let mut row = Vec::with_capacity(histories.points());
        let point_moments = field
            .stations
            .iter()
            .map(|&k| {
                histories.row_into(k, &mut row);
                point_set_moments(&row, probability)
            })
            .collect();
        Self {
            field,
            stats,
            point_moments,
        }
    }

    /// The station grids and densities written to files and drawn: each station's own grid of
    /// [`OUTPUT_CELLS`] cells, or the common grid of a fixed-grid method.
    pub fn output_grids(&self) -> (Vec<Grid>, Vec<f64>) {
        self.field.on_station_grids(OUTPUT_CELLS)
    }

    /// The worst |total mass − Σ P| over the stations.
    pub fn worst_mass_error(&self, total: f64) -> f64 {
        self.field
            .densities
            .iter()
            .map(|d| (d.mass.total() - total).abs())
            .fold(0.0, f64::max)
    }

    /// Writes `stats.csv`: `t,mean,std,p01,p05,p50,p95,p99,mass,atom_value,atom_probability` (the
    /// first column named after the evolution coordinate), then the point-set moments and the rest
    /// of the mass balance. Mean, std and quantiles are those of the whole distribution, atom
    /// included; `mass` is its total probability; the atom columns are empty where there is none.
    pub fn write_stats_csv(&self, path: &Path, coordinate_name: &str) -> Result<(), StudyError> {
        let mut out = String::new();
        let _ = writeln!(out, "{coordinate_name},{STATS_COLUMNS}");
        for (s, st) in self.stats.iter().enumerate() {
            let m = &self.field.densities[s].mass;
            let (pm, ps) = self.point_moments[s];
            let _ = write!(
                out,
                "{},{},{}",
                Num(self.field.t[s]),
                Num(st.mean),
                Num(st.std)
            );
            for q in &st.quantiles {
                let _ = write!(out, ",{}", Num(*q));
            }
            let (av, ap) = (
                OptNum(st.atom.map(|a| a.value)),
                OptNum(st.atom.map(|a| a.probability)),
            );
            let _ = writeln!(
                out,
                ",{},{av},{ap},{},{},{},{},{}",
                Num(st.mass),
                Num(pm),
                Num(ps),
                Num(m.through_edges),
                Num(m.absorbed),
                Num(m.trimmed)
            );
        }
        Ok(write_atomically(path, out.as_bytes())?)
    }

    /// Writes `pdf.nc`: the density per station with its coordinates, the statistics, the atom
    /// and the mass balance per station (CF-1.8). A field on one common grid has the coordinate
    /// variable `x(x)`; a field whose stations have grids of their own has dimensions
    /// `(station, cell)` and the auxiliary coordinate `x(station, cell)`.
    pub fn write_netcdf(
        &self,
        path: &Path,
        axes: &Axes,
        global: &[(&str, String)],
    ) -> Result<(), StudyError> {
        let e = &self.field;
        let (grids, density) = self.output_grids();
        let common = e.common_grid().is_some();
        let cells = grids.first().map_or(0, |g| g.cells());
        let x: Vec<f64> = if common {
            grids.first().map(|g| g.centres()).unwrap_or_default()
        } else {
            grids.iter().flat_map(|g| g.centres()).collect()
        };
        let column = |f: &dyn Fn(usize) -> f64| (0..e.station_count()).map(f).collect::<Vec<f64>>();
        let mean = column(&|s| self.stats[s].mean);
        let std = column(&|s| self.stats[s].std);
        let quantiles: Vec<Vec<f64>> = (0..STANDARD_QUANTILES.len())
            .map(|i| column(&|s| self.stats[s].quantiles[i]))
            .collect();
        let mass = column(&|s| e.densities[s].mass.in_grid);
        let edges = column(&|s| e.densities[s].mass.through_edges);
        let absorbed = column(&|s| e.densities[s].mass.absorbed);
        let atom_value = column(&|s| self.stats[s].atom.map_or(f64::NAN, |a| a.value));
        let atom_probability = column(&|s| self.stats[s].atom.map_or(0.0, |a| a.probability));
        let point_mean = column(&|s| self.point_moments[s].0);
        let point_std = column(&|s| self.point_moments[s].1);
        let with_units = |long: &str, units: Option<&str>| {
            let mut a = vec![("long_name", long.to_string())];
            if let Some(u) = units {
                a.push(("units", u.to_string()));
            }
            a
        };
        let x_units = axes.x_units.as_deref();
        let pdf_units = x_units.map(|u| format!("1/{u}"));
        let quantile_names = ["p01", "p05", "p50", "p95", "p99"];
        let (cell_dim, x_dims): (&str, &[&str]) = if common {
            ("x", &["x"])
        } else {
            ("cell", &["station", "cell"])
        };
        let pdf_dims: &[&str] = if common {
            &["station", "x"]
        } else {
            &["station", "cell"]
        };
        let mut pdf_attributes = with_units(
            &format!("probability density of {}", axes.x_name),
            pdf_units.as_deref(),
        );
        if !common {
            pdf_attributes.push(("coordinates", "t x".to_string()));
        }
        let mut variables = vec![
            Variable {
                name: "t",
                dims: &["station"],
                data: &e.t,
                attributes: with_units(&axes.t_name, axes.t_units.as_deref()),
            },
            Variable {
                name: "x",
                dims: x_dims,
                data: &x,
                attributes: with_units(&format!("{} (cell centres)", axes.x_name), x_units),
            },
            Variable {
                name: "pdf",
                dims: pdf_dims,
                data: &density,
                attributes: pdf_attributes,
            },
            Variable {
                name: "mean",
                dims: &["station"],
                data: &mean,
                attributes: with_units("mean of the distribution (atom included)", x_units),
            },
            Variable {
                name: "std",
                dims: &["station"],
                data: &std,
                attributes: with_units(
                    "standard deviation of the distribution (atom included)",
                    x_units,
                ),
            },
        ];
        for (name, data) in quantile_names.iter().zip(&quantiles) {
            variables.push(Variable {
                name,
                dims: &["station"],
                data,
                attributes: with_units(&format!("quantile {name} of the distribution"), x_units),
            });
        }
        variables.extend([
            Variable {
                name: "mass",
                dims: &["station"],
                data: &mass,
                attributes: with_units("probability of the continuous part", Some("1")),
            },
            Variable {
                name: "atom_value",
                dims: &["station"],
                data: &atom_value,
                attributes: with_units("value taken with positive probability (atom)", x_units),
            },
            Variable {
                name: "atom_probability",
                dims: &["station"],
                data: &atom_probability,
                attributes: with_units("probability of the atom", Some("1")),
            },
            Variable {
                name: "mass_through_edges",
                dims: &["station"],
                data: &edges,
                attributes: with_units("probability that left through the grid ends", Some("1")),
            },
            Variable {
                name: "mass_absorbed",
                dims: &["station"],
                data: &absorbed,
                attributes: with_units(
                    "probability absorbed by the barriers (first passage)",
                    Some("1"),
                ),
            },
            Variable {
                name: "point_mean",
                dims: &["station"],
                data: &point_mean,
                attributes: with_units("probability-weighted mean of the point values", x_units),
            },
            Variable {
                name: "point_std",
                dims: &["station"],
                data: &point_std,
                attributes: with_units("probability-weighted std of the point values", x_units),
            },
        ]);
        let mut attrs = vec![
            ("Conventions", "CF-1.8".to_string()),
            ("source", format!("stochrail {}", env!("CARGO_PKG_VERSION"))),
            ("density_method", format!("{:?}", e.method)),
        ];
        if let Some(g) = e.common_grid() {
            attrs.extend([
                ("grid_lo", g.lo().to_string()),
                ("grid_hi", g.hi().to_string()),
                ("grid_cells", g.cells().to_string()),
            ]);
        } else {
            attrs.push(("grid_cells", cells.to_string()));
        }
        attrs.extend(global.iter().cloned());
        Ok(write_netcdf(
            path,
            &[("station", e.station_count()), (cell_dim, cells)],
            &variables,
            &attrs,
        )?)
    }

    /// Draws the density map with the mean curve (and the p05/p95 curves).
    pub fn write_figure(
        &self,
        png: &Path,
        svg: &Path,
        axes: &Axes,
        title: &str,
        colormap: Colormap,
        extra: Vec<Curve>,
    ) -> Result<(), StudyError> {
        self.write_figure_with(
            png,
            svg,
            axes,
            title,
            colormap,
            extra,
            &FigureOptions::default(),
        )
    }

    /// Draws the density map with the mean and p05/p95 curves and the `extra` curves (or the
    /// density alone, see [`FigureOptions`]).
    ///
    /// A field on one common grid is drawn as it is, with one colour scale. A field whose stations
    /// have grids of their own (sized to the local spread) is drawn on a common display grid that
    /// covers every station: each station's probability per display cell (the atom added to its
    /// cell) divided by the largest at that station, so that a narrow density shows as brightly
    /// as a wide one.
    #[allow(clippy::too_many_arguments)]
    pub fn write_figure_with(
        &self,
        png: &Path,
        svg: &Path,
        axes: &Axes,
        title: &str,
        colormap: Colormap,
        extra: Vec<Curve>,
        options: &FigureOptions,
    ) -> Result<(), StudyError> {
        let e = &self.field;
        let mean: Vec<f64> = self.stats.iter().map(|s| s.mean).collect();
        let p05: Vec<f64> = self.stats.iter().map(|s| s.quantiles[1]).collect();
        let p95: Vec<f64> = self.stats.iter().map(|s| s.quantiles[3]).collect();
        let curves = if options.density_only {
            Vec::new()
        } else {
            let mut curves = vec![
                Curve {
                    label: "mean".into(),
                    t: &e.t,
                    y: &mean,
                    style: CurveStyle::Solid,
                },
                Curve {
                    label: "p05, p95".into(),
                    t: &e.t,
                    y: &p05,
                    style: CurveStyle::Dotted,
                },
                Curve {
                    label: String::new(),
                    t: &e.t,
                    y: &p95,
                    style: CurveStyle::Dotted,
                },
            ];
            curves.extend(extra);
            curves
        };
        let (display, colour_limit, colour_label) = match e.common_grid() {
            Some(g) => {
                let (_, density) = self.output_grids();
                (
                    (g, density),
                    None,
                    match axes.x_units.as_deref() {
                        Some(u) => format!("probability density (1/{u})"),
                        None => "probability density".to_string(),
                    },
                )
            }
            None => (
                self.display_grid(&curves)?,
                Some(1.0),
                "probability per cell / largest at the station (bands widened by ±0.4 % of the axis)"
                    .to_string(),
            ),
        };
        let (grid, density) = display;
        let mut figure = DensityMapFigure::new(DensityMap {
            t: &e.t,
            x_lo: grid.lo(),
            x_hi: grid.hi(),
            cells: grid.cells(),
            density: &density,
        });
        figure.curves = curves;
        figure.title = title.to_string();
        figure.t_label = axes.t_label();
        figure.x_label = axes.x_label();
        figure.colour_label = colour_label;
        figure.colour_limit = colour_limit;
        figure.peak_pixels = colour_limit.is_some();
        figure.colormap = colormap;
        Ok(write_density_map(&figure, Some(png), Some(svg))?)
    }

    /// The field on one display grid over where each station's probability lies (all but
    /// [`DISPLAY_TAIL`] each side), its atoms and the curves: per
    /// station the probability of each display cell (atom included) over the largest. Each
    /// station is deposited from its own form (exact pieces or its native grid), not from the
    /// coarser output grid of the files.
    fn display_grid(&self, curves: &[Curve]) -> Result<(Grid, Vec<f64>), StudyError> {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        for (d, st) in self.field.densities.iter().zip(&self.stats) {
            // Where all but DISPLAY_TAIL of the station's probability lies each side, not the
            // whole support: the characteristics estimate of a many-parameter study spreads a
            // point with a steep gradient over a wide, faint interval, and the union of such
            // supports over the run made the axis ten times the density's width.
            let cdf = d.cdf();
            let (a, b) = (cdf.quantile(DISPLAY_TAIL), cdf.quantile(1.0 - DISPLAY_TAIL));
            if a.is_finite() && b.is_finite() {
                lo = lo.min(a);
                hi = hi.max(b);
            }
            if let Some(a) = st.atom {
                lo = lo.min(a.value);
                hi = hi.max(a.value);
            }
        }
        for c in curves {
            for &y in c.y.iter().filter(|y| y.is_finite()) {
                lo = lo.min(y);
                hi = hi.max(y);
            }
        }
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(StudyError::EmptyDensity);
        }
        let span = if hi > lo {
            hi - lo
        } else {
            lo.abs().max(1e-12)
        };
        let (lo, hi) = (lo - 0.03 * span, hi + 0.03 * span);
        let grid = Grid::new(lo, hi, DISPLAY_CELLS)?;
        let mut out = vec![0.0; self.field.station_count() * DISPLAY_CELLS];
        let dx = grid.dx();
        let mut undilated = vec![0.0; DISPLAY_CELLS];
        for ((d, st), row) in self
            .field
            .densities
            .iter()
            .zip(&self.stats)
            .zip(out.chunks_exact_mut(DISPLAY_CELLS))
        {
            // Densities: the atom enters as its probability over the cell width, so that every
            // cell holds its probability over dx before the normalisation.
            // Pieces beyond the axis are left out (a point mass beyond it would otherwise be
            // drawn in the end cell).
            let (axis_lo, axis_hi) = (grid.lo(), grid.hi());
            let positive: Vec<(f64, f64, f64)> = d
                .pieces()
                .iter()
                .copied()
                .filter(|p| p.2 > 0.0 && p.1 >= axis_lo && p.0 <= axis_hi)
                .collect();
            deposit_pieces(&positive, &grid, row);
            if let Some(a) = st.atom {
                let j = (((a.value - lo) / dx).floor().max(0.0) as usize).min(DISPLAY_CELLS - 1);
                row[j] += a.probability / dx;
            }
            let top = row.iter().copied().fold(0.0, f64::max);
            if top > 0.0 {
                for v in row.iter_mut() {
                    *v /= top;
                }
            }
            // A band narrower than a few pixels (a wheel force whose spread is 0.5 % of its
            // range) would vanish: each cell shows the largest value within DILATE cells.
            undilated.copy_from_slice(row);
            for (j, v) in row.iter_mut().enumerate() {
                let (a, b) = (
                    j.saturating_sub(DILATE),
                    (j + DILATE + 1).min(DISPLAY_CELLS),
                );
                *v = undilated[a..b].iter().copied().fold(0.0, f64::max);
            }
        }
        Ok((grid, out))
    }
}

/// The probability each side of every station that the display axis may leave out (its p01 and
/// p99 bound the axis): a characteristics estimate spreads the steepest points' faint intervals
/// far beyond every simulated value, and even 0.1 % of them set the axis to five times the band.
const DISPLAY_TAIL: f64 = 1e-2;
/// Cells of the display grid of a field with per-station grids.
const DISPLAY_CELLS: usize = 700;
/// Display cells each side over which a narrow band is widened (0.4 % of the axis each side).
const DILATE: usize = 3;

/// Options of [`DensityResults::write_figure_with`].
#[derive(Debug, Clone, Default)]
pub struct FigureOptions {
    /// Draw the density alone, without the mean and quantile curves (a narrow band would vanish
    /// under them; the study draws them in a figure of their own).
    pub density_only: bool,
}

/// The running extreme (`pick` = min or max) of `y` over a centred window of width `w` in `t`.
pub fn running_envelope(t: &[f64], y: &[f64], w: f64, pick: fn(f64, f64) -> f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(y.len());
    let (mut a, mut b) = (0, 0);
    for (i, &ti) in t.iter().enumerate() {
        while t[a] < ti - 0.5 * w {
            a += 1;
        }
        while b + 1 < t.len() && t[b + 1] <= ti + 0.5 * w {
            b += 1;
        }
        let v = y[a..=b.max(i)]
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .reduce(pick)
            .unwrap_or(f64::NAN);
        out.push(v);
    }
    out
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use stochrail_pdem::station_density::ExactPart;
    use stochrail_pdem::{MassBalance, SolverStatistics, StationDensity};

    fn station(pieces: Vec<(f64, f64, f64)>, lo: f64, hi: f64) -> StationDensity {
        StationDensity {
            grid: Grid::new(lo, hi, 10).unwrap(),
            values: vec![0.0; 10],
            atom: None,
            exact: Some(ExactPart { pieces }),
            mass: MassBalance {
                in_grid: 1.0,
                ..MassBalance::default()
            },
        }
    }

    /// Regression (issue 18, the turnout study with a random field): one faint, wide
    /// characteristics interval of a steep point set the display axis to ten times the density's
    /// width at every station, squashing the density into a line. The axis now leaves out
    /// DISPLAY_TAIL of each station's probability each side, and what lies beyond is not drawn.
    #[test]
    fn a_faint_wide_piece_does_not_set_the_display_axis() {
        let densities = vec![
            station(
                vec![(-1.0, 1.0, 0.9995), (-100.0, 100.0, 0.0005)],
                -100.0,
                100.0,
            ),
            station(vec![(-0.5, 1.5, 1.0), (70.0, 70.0, 0.0)], -0.5, 1.5),
        ];
        let stats = densities
            .iter()
            .map(|d| d.statistics(&STANDARD_QUANTILES))
            .collect();
        let results = DensityResults {
            field: DensityField {
                stations: vec![0, 1],
                t: vec![0.0, 1.0],
                densities,
                statistics: SolverStatistics::default(),
                method: FieldMethod::Characteristics,
            },
            stats,
            point_moments: vec![(0.0, 1.0); 2],
        };
        let (grid, cells) = results.display_grid(&[]).unwrap();
        // The 1 % quantiles: within [-1, 1.5], plus 3 % margins.
        assert!(grid.lo() > -1.2 && grid.lo() < -1.0, "{}", grid.lo());
        assert!(grid.hi() > 1.5 && grid.hi() < 1.7, "{}", grid.hi());
        // Each station still shows its band at full brightness.
        for row in cells.chunks_exact(DISPLAY_CELLS) {
            assert!((row.iter().copied().fold(0.0, f64::max) - 1.0).abs() < 1e-12);
        }
    }
}
