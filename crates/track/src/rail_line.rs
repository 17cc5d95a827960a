//! One rail body of a turnout side: its named stretches, its key sections, and the sections
//! between them tabulated at stations along the track for the contact hot path.
//!
//! Between key sections a section is interpolated along x (DESIGN.md §2.4): its lateral extent —
//! gauge-face end g and field-face end f of the head, at the data's 23 mm depth — by PCHIP over the
//! sections' extents (monotone: a blade widens and a wing rail sets back without overshoot); its
//! surface at the normalised lateral position s = (y − g)/(f − g), which follows each section's
//! features as its faces move, by PCHIP over the sections at the same s (exact at every key
//! section, C1 along x, monotone where the sections are: the blade top lowers monotonically). The
//! seed's Bézier blending (sections of one division as control points, exact only at its ends;
//! sections outside a division joined linearly) is the alternative. Stations lie at most
//! `station_step` apart and at every key section; the query blends the two stations around x
//! linearly (PlacedRail's `next`), which is C0 and within (step²/8)·|∂²z/∂x²| of the cubic.

use std::sync::Arc;

use stochrail_contact::Side;
use stochrail_profile::ProfileTable;

use crate::error::TrackError;
use crate::interpolation::{bernstein, bezier_parameter, pchip_at};

/// How sections are interpolated along the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SectionInterpolation {
    /// Monotone piecewise cubic Hermite, exact at every key section (default).
    #[default]
    Pchip,
    /// Bézier blending per division (the seed's method).
    Bezier,
}

impl std::str::FromStr for SectionInterpolation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s.to_ascii_lowercase().as_str() {
            "pchip" => Ok(Self::Pchip),
            "bezier" => Ok(Self::Bezier),
            _ => Err(format!("'{s}': expected pchip or bezier")),
        }
    }
}

impl std::fmt::Display for SectionInterpolation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Pchip => "pchip",
            Self::Bezier => "bezier",
        })
    }
}

/// A key section: where it lies and its surface.
#[derive(Debug, Clone, PartialEq)]
pub struct KeySection {
    /// Distance from the toe (m).
    pub at: f64,
    /// Its file.
    pub file: String,
    /// Its Bézier division, if any.
    pub division: Option<String>,
    /// The head surface (profile frame, z up), upper envelope.
    pub table: Arc<ProfileTable>,
}

/// A named stretch: the rail carries this name over [from, to).
#[derive(Debug, Clone, PartialEq)]
pub struct Stretch {
    /// Rail name (`straight_switch`, …).
    pub name: Arc<str>,
    /// Start (m; −∞ if open).
    pub from: f64,
    /// End (m; +∞ if open).
    pub to: f64,
}

/// The geometry of a rail body along x.
#[derive(Debug, Clone, PartialEq)]
pub enum RailGeometry {
    /// One section wherever the rail exists.
    Constant(Arc<ProfileTable>),
    /// One section shifted laterally towards the field side by a tabulated amount (m), linear in x
    /// between the rows and held beyond them.
    Shifted {
        /// The section.
        table: Arc<ProfileTable>,
        /// Row positions (m from the toe, increasing).
        x: Vec<f64>,
        /// Shifts (m).
        shift: Vec<f64>,
    },
    /// Tabulated stations (increasing x); consecutive stations sharing a table are a held stretch.
    Stations {
        /// Station positions.
        x: Vec<f64>,
        /// Their sections.
        tables: Vec<Arc<ProfileTable>>,
    },
}

/// The rail present at some x: the section(s) to blend and the lateral shift.
#[derive(Debug, Clone, Copy)]
pub struct RailAt<'a> {
    /// Index of the stretch (its name) in the line.
    pub stretch: usize,
    /// The section at or before x.
    pub table: &'a Arc<ProfileTable>,
    /// The next station's section and its weight, when x lies between two different ones.
    pub next: Option<(&'a Arc<ProfileTable>, f64)>,
    /// Lateral shift towards the field side (m).
    pub shift: f64,
    /// The section of the station ahead and 1/(its distance from the one at or before x), where the
    /// two differ (also at a station itself): the rail's change along the track, d/dx of the
    /// surface at a fixed lateral position, for the normal contact's rate of penetration.
    pub ahead: Option<(&'a Arc<ProfileTable>, f64)>,
    /// d(shift)/dx (m/m).
    pub shift_slope: f64,
}

/// A rail body of one side.
#[derive(Debug, Clone, PartialEq)]
pub struct RailLine {
    /// Identifier (`R2`).
    pub line: String,
    /// Side.
    pub side: Side,
    /// Named stretches, contiguous.
    pub stretches: Vec<Stretch>,
    /// Key sections (empty for a shifted rail).
    pub sections: Vec<KeySection>,
    /// The geometry along x.
    pub geometry: RailGeometry,
}

impl RailLine {
    /// Where the rail exists: [start, end].
    pub fn extent(&self) -> (f64, f64) {
        (
            self.stretches[0].from,
            self.stretches[self.stretches.len() - 1].to,
        )
    }

    /// The rail at `x`, or `None` where it does not exist.
    pub fn at(&self, x: f64) -> Option<RailAt<'_>> {
        let (start, end) = self.extent();
        if x < start || x > end {
            return None;
        }
        let stretch = self
            .stretches
            .iter()
            .position(|s| x < s.to)
            .unwrap_or(self.stretches.len() - 1);
        Some(match &self.geometry {
            RailGeometry::Constant(table) => RailAt {
                stretch,
                table,
                next: None,
                shift: 0.0,
                ahead: None,
                shift_slope: 0.0,
            },
            RailGeometry::Shifted {
                table,
                x: xs,
                shift,
            } => RailAt {
                stretch,
                table,
                next: None,
                shift: linear(xs, shift, x),
                ahead: None,
                shift_slope: linear_slope(xs, shift, x),
            },
            RailGeometry::Stations { x: xs, tables } => {
                let n = xs.len();
                if x <= xs[0] {
                    RailAt {
                        stretch,
                        table: &tables[0],
                        next: None,
                        shift: 0.0,
                        ahead: None,
                        shift_slope: 0.0,
                    }
                } else if x >= xs[n - 1] {
                    RailAt {
                        stretch,
                        table: &tables[n - 1],
                        next: None,
                        shift: 0.0,
                        ahead: None,
                        shift_slope: 0.0,
                    }
                } else {
                    let k = xs.partition_point(|&s| s <= x) - 1;
                    let w = (x - xs[k]) / (xs[k + 1] - xs[k]);
                    let differ = !Arc::ptr_eq(&tables[k], &tables[k + 1]);
                    let next = (differ && w > 0.0).then_some((&tables[k + 1], w));
                    RailAt {
                        stretch,
                        table: &tables[k],
                        next,
                        shift: 0.0,
                        ahead: differ.then(|| (&tables[k + 1], 1.0 / (xs[k + 1] - xs[k]))),
                        shift_slope: 0.0,
                    }
                }
            }
        })
    }
}

/// The slope of [`linear`] at x (0 beyond the ends).
fn linear_slope(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if n < 2 || x < xs[0] || x >= xs[n - 1] {
        return 0.0;
    }
    let k = xs.partition_point(|&s| s <= x) - 1;
    (ys[k + 1] - ys[k]) / (xs[k + 1] - xs[k])
}

/// Linear interpolation in a table, held beyond its ends.
fn linear(xs: &[f64], ys: &[f64], x: f64) -> f64 {
    let n = xs.len();
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let k = xs.partition_point(|&s| s <= x) - 1;
    ys[k] + (ys[k + 1] - ys[k]) * (x - xs[k]) / (xs[k + 1] - xs[k])
}

/// The stations of a rail with several key sections.
pub fn build_stations(
    sections: &[KeySection],
    method: SectionInterpolation,
    station_step: f64,
    dy: f64,
    line: &str,
) -> Result<RailGeometry, TrackError> {
    if sections.len() == 1 {
        return Ok(RailGeometry::Constant(sections[0].table.clone()));
    }
    let xs: Vec<f64> = sections.iter().map(|s| s.at).collect();
    let mut x_out = Vec::new();
    let mut tables = Vec::new();
    let interpolator = Interpolator {
        sections,
        xs: &xs,
        method,
        dy,
    };
    for k in 0..sections.len() {
        // The key section itself: exact under PCHIP; under Bézier only at a division's ends.
        let exact = method == SectionInterpolation::Pchip || !interpolator.inside_division(k);
        x_out.push(xs[k]);
        tables.push(if exact {
            sections[k].table.clone()
        } else {
            Arc::new(interpolator.section_at(k.min(sections.len() - 2), xs[k], line)?)
        });
        if k + 1 == sections.len() {
            break;
        }
        if sections[k].file == sections[k + 1].file {
            // A held stretch: the same section at both ends (the query blends nothing).
            continue;
        }
        let m = ((xs[k + 1] - xs[k]) / station_step).ceil().max(1.0) as usize;
        for j in 1..m {
            let x = xs[k] + (xs[k + 1] - xs[k]) * j as f64 / m as f64;
            x_out.push(x);
            tables.push(Arc::new(interpolator.section_at(k, x, line)?));
        }
    }
    // Held stretches share one table, so the query can see them.
    for k in 1..tables.len() {
        if Arc::ptr_eq(&tables[k], &tables[k - 1]) {
            continue;
        }
        if tables[k] == tables[k - 1] {
            tables[k] = tables[k - 1].clone();
        }
    }
    Ok(RailGeometry::Stations { x: x_out, tables })
}

/// Interpolates sections between the key sections.
struct Interpolator<'a> {
    sections: &'a [KeySection],
    xs: &'a [f64],
    method: SectionInterpolation,
    dy: f64,
}

/// Values of one key section mapped to a normalised lateral position.
#[derive(Clone, Copy, Default)]
struct Mapped {
    z: f64,
    slope: f64,
    curvature: f64,
}

impl Interpolator<'_> {
    /// True if section `k` is an interior control point of a Bézier division.
    fn inside_division(&self, k: usize) -> bool {
        let div = |i: usize| self.sections[i].division.as_deref();
        k > 0
            && k + 1 < self.sections.len()
            && div(k).is_some()
            && div(k) == div(k - 1)
            && div(k) == div(k + 1)
    }

    /// The sections (index range) and weights that make up x in interval k.
    fn weights(&self, k: usize, x: f64, scratch: &mut Vec<f64>) -> Weights {
        match self.method {
            SectionInterpolation::Pchip => Weights::Pchip {
                lo: k.saturating_sub(1),
                hi: (k + 2).min(self.sections.len() - 1),
                k,
            },
            SectionInterpolation::Bezier => {
                let div = |i: usize| self.sections[i].division.as_deref();
                if div(k).is_some() && div(k) == div(k + 1) {
                    let mut lo = k;
                    while lo > 0 && div(lo - 1) == div(k) {
                        lo -= 1;
                    }
                    let mut hi = k + 1;
                    while hi + 1 < self.sections.len() && div(hi + 1) == div(k) {
                        hi += 1;
                    }
                    let t = bezier_parameter(&self.xs[lo..=hi], x, scratch);
                    bernstein(hi - lo, t, scratch);
                    Weights::Fixed {
                        lo,
                        w: scratch.clone(),
                    }
                } else {
                    let w = (x - self.xs[k]) / (self.xs[k + 1] - self.xs[k]);
                    Weights::Fixed {
                        lo: k,
                        w: vec![1.0 - w, w],
                    }
                }
            }
        }
    }

    /// The section at x in interval k (x_k ≤ x ≤ x_{k+1}), on the grid y = j·dy.
    fn section_at(&self, k: usize, x: f64, line: &str) -> Result<ProfileTable, TrackError> {
        let mut scratch = Vec::new();
        let weights = self.weights(k, x, &mut scratch);
        let ends = |i: usize| {
            let t = &self.sections[i].table;
            (t.y0(), t.y_end())
        };
        let g = weights.combine(self.xs, x, &|i| ends(i).0);
        let f = weights.combine(self.xs, x, &|i| ends(i).1);
        let width = f - g;
        if width.is_nan() || width <= 4.0 * self.dy {
            return Err(TrackError::Invalid {
                file: line.to_string(),
                message: format!(
                    "the interpolated section at x = {x:.4} m has no width ({:.3} mm)",
                    width * 1e3
                ),
            });
        }
        let j0 = (g / self.dy).ceil() as i64;
        let j1 = (f / self.dy).floor() as i64;
        let n = (j1 - j0 + 1).max(2) as usize;
        let (mut z, mut slope, mut curvature) = (
            Vec::with_capacity(n),
            Vec::with_capacity(n),
            Vec::with_capacity(n),
        );
        let (lo, hi) = weights.range();
        let mut mapped = vec![Mapped::default(); hi - lo + 1];
        for j in 0..n {
            let y = (j0 + j as i64) as f64 * self.dy;
            let s = ((y - g) / width).clamp(0.0, 1.0);
            for (m, i) in mapped.iter_mut().zip(lo..=hi) {
                let t = &self.sections[i].table;
                let (gi, fi) = (t.y0(), t.y_end());
                let yi = gi + s * (fi - gi);
                let scale = (fi - gi) / width;
                let (zi, si) = t.height_and_slope(yi).unwrap_or((t.heights()[0], 0.0));
                *m = Mapped {
                    z: zi,
                    slope: si * scale,
                    curvature: t.curvature_at(yi).unwrap_or(0.0) * scale * scale,
                };
            }
            z.push(weights.combine(self.xs, x, &|i| mapped[i - lo].z));
            slope.push(weights.combine(self.xs, x, &|i| mapped[i - lo].slope));
            curvature.push(weights.combine(self.xs, x, &|i| mapped[i - lo].curvature));
        }
        ProfileTable::from_samples(j0 as f64 * self.dy, self.dy, z, slope, curvature).ok_or_else(
            || TrackError::Invalid {
                file: line.to_string(),
                message: format!("cannot tabulate the section at x = {x:.4} m"),
            },
        )
    }
}

/// How the sections combine at one x.
enum Weights {
    /// PCHIP over sections lo..=hi, in interval k.
    Pchip { lo: usize, hi: usize, k: usize },
    /// Fixed weights over sections lo.. (Bézier or linear).
    Fixed { lo: usize, w: Vec<f64> },
}

impl Weights {
    fn range(&self) -> (usize, usize) {
        match self {
            Weights::Pchip { lo, hi, .. } => (*lo, *hi),
            Weights::Fixed { lo, w } => (*lo, lo + w.len() - 1),
        }
    }

    /// The interpolated value of `value(i)` (i a global section index in the range) at x.
    fn combine(&self, xs: &[f64], x: f64, value: &impl Fn(usize) -> f64) -> f64 {
        match self {
            Weights::Pchip { lo, hi, k } => {
                let local = |i: usize| value(i + lo);
                pchip_at(&xs[*lo..=*hi], &local, k - lo, x)
            }
            Weights::Fixed { lo, w } => {
                w.iter().enumerate().map(|(i, wi)| wi * value(lo + i)).sum()
            }
        }
    }
}
