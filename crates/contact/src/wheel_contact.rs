//! One wheel's contact with the rails under it: patch search, normal contact (Hertz or strips),
//! normal damping, creepages from the kinematics, creep forces (FASTSIM), and the forces on the
//! wheel per patch, per rail and in total, in the track frame.

use std::fmt;
use std::str::FromStr;

use crate::error::ContactError;
use crate::fastsim::{
    CreepForce, Creepages, FastsimGrid, Flexibilities, TractionBound, fastsim, fastsim_strips,
};
use crate::gap::{PoseFrame, WheelsetPose};
use crate::hertz::HertzTable;
use crate::kalker::kalker_coefficients;
use crate::kik_piotrowski::{
    InterpenetrationStrip, StripSolution, VIRTUAL_PENETRATION, solve_strips,
};
use crate::material::Material;
use crate::placement::{PlacedRail, PlacedWheel};
use crate::search::{PatchGeometry, SearchSettings, SearchWorkspace, search_patches};

/// The normal contact model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum NormalModel {
    /// Hertz: an ellipse from the relative curvatures at the closest point, the exact elliptic
    /// integral solution (tabulated), F = C·δ^{3/2}.
    #[default]
    Hertz,
    /// The Kik–Piotrowski strip model (non-Hertzian), FASTSIM strip by strip.
    Strip,
}

impl fmt::Display for NormalModel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            NormalModel::Hertz => "hertz",
            NormalModel::Strip => "strip",
        })
    }
}

impl FromStr for NormalModel {
    type Err = ContactError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "hertz" => Ok(NormalModel::Hertz),
            "strip" => Ok(NormalModel::Strip),
            _ => Err(ContactError::Input(format!(
                "unknown normal contact model '{s}': expected hertz or strip"
            ))),
        }
    }
}

/// Everything that decides how contact forces are computed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContactModel {
    /// Normal model (default Hertz).
    pub normal: NormalModel,
    /// Wheel and rail steel.
    pub material: Material,
    /// Friction coefficient μ (default 0.4, the seed's).
    pub friction: f64,
    /// Normal damping d (N·s/m; default 1e5, the seed's): N = N_elastic + d·δ̇, only while
    /// penetrating and never pulling.
    pub damping: f64,
    /// FASTSIM traction bound (default parabolic, Kalker 1982).
    pub bound: TractionBound,
    /// FASTSIM grid of Hertzian patches.
    pub grid: FastsimGrid,
    /// FASTSIM elements along each strip of a strip-model patch (default 20).
    pub strip_elements: usize,
    /// Strips of a strip-model patch, at most (default 40).
    pub max_strips: usize,
    /// Virtual penetration factor ε of the strip model (default 0.55).
    pub virtual_penetration: f64,
    /// Smallest lateral relative curvature B used by Hertz (1/m; default 0.5, a 1 m radius):
    /// conformal or concave contacts would make B ≤ 0, where the Hertz ellipse does not exist.
    pub min_lateral_curvature: f64,
    /// Patch search.
    pub search: SearchSettings,
}

impl Default for ContactModel {
    fn default() -> Self {
        Self {
            normal: NormalModel::Hertz,
            material: Material::STEEL,
            friction: 0.4,
            damping: 1e5,
            bound: TractionBound::Parabolic,
            grid: FastsimGrid::default(),
            strip_elements: 20,
            max_strips: 40,
            virtual_penetration: VIRTUAL_PENETRATION,
            min_lateral_curvature: 0.5,
            search: SearchSettings::default(),
        }
    }
}

impl ContactModel {
    /// Checks the settings.
    pub fn check(&self) -> Result<(), ContactError> {
        if !(self.friction.is_finite() && self.friction >= 0.0) {
            return Err(ContactError::Input(format!(
                "friction coefficient μ = {}: expected ≥ 0",
                self.friction
            )));
        }
        if !(self.damping.is_finite() && self.damping >= 0.0) {
            return Err(ContactError::Input(format!(
                "normal damping {} N·s/m: expected ≥ 0",
                self.damping
            )));
        }
        if !(self.virtual_penetration > 0.0 && self.virtual_penetration <= 1.0) {
            return Err(ContactError::Input(format!(
                "virtual penetration factor ε = {}: expected in (0, 1]",
                self.virtual_penetration
            )));
        }
        if self.strip_elements == 0 || self.max_strips == 0 {
            return Err(ContactError::Input(
                "strip model needs at least one strip and element".into(),
            ));
        }
        Ok(())
    }
}

/// The motion of the wheelset in the track frame (x along the track, y left, z up).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WheelsetMotion {
    /// Pose relative to the track.
    pub pose: WheelsetPose,
    /// Reference speed along the track V (m/s, > 0): creepages are relative to it.
    pub speed: f64,
    /// Velocity of the wheelset centre relative to the reference moving at V (m/s): [ẋ, ẏ, ż].
    pub velocity: [f64; 3],
    /// Angular velocity in the track frame (rad/s), including the spin about the axle.
    pub angular_velocity: [f64; 3],
}

impl WheelsetMotion {
    /// A wheelset rolling at speed `speed` with the spin of nominal rolling radius `radius` about its
    /// axle, no other motion.
    pub fn rolling(pose: WheelsetPose, speed: f64, radius: f64) -> Self {
        let frame_axle = {
            let (sr, cr) = pose.roll.sin_cos();
            let (sy, cy) = pose.yaw.sin_cos();
            [-sy * cr, cy * cr, sr]
        };
        let spin = speed / radius;
        Self {
            pose,
            speed,
            velocity: [0.0; 3],
            angular_velocity: frame_axle.map(|a| spin * a),
        }
    }
}

/// One patch with its forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchForce {
    /// Where the patch is.
    pub geometry: PatchGeometry,
    /// Normal penetration (m; ≤ 0: a tracked near miss, no force).
    pub penetration: f64,
    /// Normal force including damping (N, ≥ 0).
    pub normal_force: f64,
    /// Creepages.
    pub creepage: Creepages,
    /// Creep forces in the contact plane (on the wheel; N, N·m).
    pub creep: CreepForce,
    /// Semi-axis along x (Hertz) or largest strip half-length (m).
    pub half_length: f64,
    /// Lateral semi-axis (Hertz) or half the lateral extent (strip) (m).
    pub half_width: f64,
    /// Peak normal pressure (Pa).
    pub peak_pressure: f64,
    /// Contact point on the wheel's undeformed surface, track frame (m).
    pub position: [f64; 3],
    /// Unit normal (into the wheel) in the track frame.
    pub normal: [f64; 3],
    /// Unit lateral tangent of the contact plane in the track frame (towards +y on both sides).
    pub lateral: [f64; 3],
    /// Total force of the rail on the wheel at this patch, track frame (N).
    pub force: [f64; 3],
}

/// The contact of one wheel: its patches and the force sums.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct WheelContact {
    /// Every patch (tracked near misses included, with zero force).
    pub patches: Vec<PatchForce>,
    /// Force of each rail on the wheel (track frame, N), in the order of the rails.
    pub per_rail: Vec<[f64; 3]>,
    /// Total force of the rails on the wheel (track frame, N).
    pub total: [f64; 3],
}

/// Reusable buffers of a wheel evaluation (no allocation once warmed up).
#[derive(Debug, Clone, Default)]
pub struct ContactWorkspace {
    search: SearchWorkspace,
    geometry: Vec<PatchGeometry>,
    strips: Vec<InterpenetrationStrip>,
    strip_solution: StripSolution,
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Evaluates the contact of `wheel` (moving as `motion`) against its `rails` with `model`, into
/// `out`.
pub fn evaluate_wheel(
    wheel: &PlacedWheel,
    rails: &[PlacedRail],
    motion: &WheelsetMotion,
    model: &ContactModel,
    ws: &mut ContactWorkspace,
    out: &mut WheelContact,
) -> Result<(), ContactError> {
    search_wheel(wheel, rails, motion, model, ws, out)?;
    patch_forces(wheel, rails, motion, model, ws, out)
}

/// [`evaluate_wheel`] for rails whose velocity and slope along the track (the only properties
/// the search does not read) are costly and needed only where a patch lies: after the search,
/// `complete(k, &mut rails[k])` is called once for every rail k that has a patch (in increasing
/// k), then the patches' forces are computed. With `complete` setting what it would have set
/// before the call, the result is the same bits as [`evaluate_wheel`]'s.
pub fn evaluate_wheel_completing(
    wheel: &PlacedWheel,
    rails: &mut [PlacedRail],
    motion: &WheelsetMotion,
    model: &ContactModel,
    ws: &mut ContactWorkspace,
    out: &mut WheelContact,
    mut complete: impl FnMut(usize, &mut PlacedRail),
) -> Result<(), ContactError> {
    search_wheel(wheel, rails, motion, model, ws, out)?;
    // The patches are ordered by rail.
    let mut last = None;
    for g in &ws.geometry {
        if last != Some(g.rail) {
            complete(g.rail, &mut rails[g.rail]);
            last = Some(g.rail);
        }
    }
    patch_forces(wheel, rails, motion, model, ws, out)
}

/// The search step of [`evaluate_wheel`]: `out` cleared and sized, the patches' geometry in `ws`.
fn search_wheel(
    wheel: &PlacedWheel,
    rails: &[PlacedRail],
    motion: &WheelsetMotion,
    model: &ContactModel,
    ws: &mut ContactWorkspace,
    out: &mut WheelContact,
) -> Result<(), ContactError> {
    if !(motion.speed.is_finite() && motion.speed > 0.0) {
        return Err(ContactError::Input(format!(
            "reference speed {} m/s: expected > 0 (creepages are relative to it)",
            motion.speed
        )));
    }
    out.patches.clear();
    out.per_rail.clear();
    out.per_rail.resize(rails.len(), [0.0; 3]);
    out.total = [0.0; 3];
    ws.geometry.clear();
    search_patches(
        wheel,
        rails,
        &motion.pose,
        &model.search,
        &mut ws.search,
        &mut ws.geometry,
    );
    Ok(())
}

/// The force step of [`evaluate_wheel`]: every patch of `ws` (from [`search_wheel`]) into `out`.
fn patch_forces(
    wheel: &PlacedWheel,
    rails: &[PlacedRail],
    motion: &WheelsetMotion,
    model: &ContactModel,
    ws: &mut ContactWorkspace,
    out: &mut WheelContact,
) -> Result<(), ContactError> {
    let s = wheel.side.sign();
    let centre = [0.0, motion.pose.y, motion.pose.z];
    for k in 0..ws.geometry.len() {
        let g = ws.geometry[k];
        // Contact frame: e_x along the track, e_y the rail surface's tangent in the cross-section
        // (towards +y), e_n its normal (up, into the wheel). θ is the slope angle in the track frame.
        let theta = s * g.angle;
        let (st, ct) = theta.sin_cos();
        let e_x = [1.0, 0.0, 0.0];
        let e_y = [0.0, ct, st];
        let e_n = [0.0, -st, ct];
        // The wheel's own surface point (the rail surface lies a penetration above it): the
        // creepages are those of the undeformed wheel, so pure rolling at the rolling radius gives
        // ξ = 0 whatever the penetration.
        let position = [g.x, s * g.u, g.z + g.gap];
        let arm = [
            position[0] - centre[0],
            position[1] - centre[1],
            position[2] - centre[2],
        ];
        let w = motion.angular_velocity;
        let spin_part = cross(w, arm);
        // Velocity of the wheel's material point relative to the rail's (at rest unless the
        // track is flexible).
        let rail_velocity = rails[g.rail].velocity;
        let v = [
            motion.speed + motion.velocity[0] + spin_part[0],
            motion.velocity[1] + spin_part[1] - rail_velocity[0],
            motion.velocity[2] + spin_part[2] - rail_velocity[1],
        ];
        let creepage = Creepages {
            xi: dot(v, e_x) / motion.speed,
            eta: dot(v, e_y) / motion.speed,
            phi: dot(w, e_n) / motion.speed,
        };
        let (cos_g, abs_cos) = (g.angle.cos(), g.angle.cos().abs());
        let penetration = -g.gap * abs_cos;
        // A rail that changes along the track (lowered switch and point rails, a receding stock
        // rail, a falling wing rail) rises or falls under the rolling wheel: its surface moves along
        // the normal at (V + ẋ)·∂h/∂x·cos θ. Only the rate of penetration sees it, not the
        // creepages (the rail's material does not move).
        // A flexible rail deflected along the track rises under the wheel in the same way, at
        // (V + ẋ)·(∂u/∂x)·n: with the vibration velocity ∂u/∂t (already in v) this is the rail
        // point's total rate of change under the moving wheel, zero for a deflection that travels
        // with a constant load over uniform track.
        let rail = &rails[g.rail];
        let rolling = motion.speed + motion.velocity[0];
        let approach_rate = -dot(v, e_n)
            + rolling
                * (rail.height_rate_along(g.u) * ct
                    + rail.slope[0] * e_n[1]
                    + rail.slope[1] * e_n[2]);
        let mut patch = PatchForce {
            geometry: g,
            penetration,
            normal_force: 0.0,
            creepage,
            creep: CreepForce::default(),
            half_length: 0.0,
            half_width: 0.0,
            peak_pressure: 0.0,
            position,
            normal: e_n,
            lateral: e_y,
            force: [0.0; 3],
        };
        if penetration > 0.0 {
            let radius_x = g.rolling_radius / cos_g.abs().max(1e-3);
            let elastic = match model.normal {
                NormalModel::Hertz => {
                    let a_curv = 0.5 / radius_x;
                    let b_curv = (0.5 * (g.wheel_curvature + g.rail_curvature))
                        .max(model.min_lateral_curvature);
                    let (hz, force) = HertzTable::global().from_approach(
                        a_curv,
                        b_curv,
                        penetration,
                        &model.material,
                    );
                    patch.half_length = hz.a;
                    patch.half_width = hz.b;
                    patch.peak_pressure = hz.p0;
                    force
                }
                NormalModel::Strip => {
                    sample_strips(
                        wheel,
                        &rails[g.rail],
                        &motion.pose,
                        &g,
                        radius_x,
                        model,
                        &mut ws.strips,
                    );
                    solve_strips(
                        &ws.strips,
                        penetration,
                        model.virtual_penetration,
                        &model.material,
                        &mut ws.strip_solution,
                    );
                    patch.half_length = ws.strip_solution.half_length;
                    patch.half_width = 0.5 * ws.strip_solution.width;
                    patch.peak_pressure = ws.strip_solution.peak_pressure;
                    ws.strip_solution.normal_force
                }
            };
            // Damping only while penetrating, and the contact never pulls.
            let normal = (elastic + model.damping * approach_rate).max(0.0);
            if normal > 0.0 && elastic > 0.0 {
                let ratio = normal / elastic;
                patch.normal_force = normal;
                patch.peak_pressure *= ratio;
                patch.creep = match model.normal {
                    NormalModel::Hertz => {
                        let (a, b) = (patch.half_length, patch.half_width);
                        let c = kalker_coefficients(a, b, model.material.nu)?;
                        let flex = Flexibilities::kalker(a, b, &c, model.material.g);
                        fastsim(
                            a,
                            b,
                            normal,
                            model.friction,
                            &creepage,
                            &flex,
                            model.grid,
                            model.bound,
                        )?
                    }
                    NormalModel::Strip => {
                        for strip in &mut ws.strip_solution.strips {
                            strip.p0 *= ratio;
                        }
                        // Flexibilities of the equivalent ellipse: the central half-length and
                        // the width that gives the patch's area (Piotrowski & Kik 2008).
                        let area: f64 = ws
                            .strip_solution
                            .strips
                            .iter()
                            .map(|p| 2.0 * p.half_length * p.width)
                            .sum();
                        let a = ws.strip_solution.half_length;
                        let b = area / (std::f64::consts::PI * a);
                        let c = kalker_coefficients(a, b, model.material.nu)?;
                        let flex = Flexibilities::kalker(a, b, &c, model.material.g);
                        fastsim_strips(
                            &ws.strip_solution.strips,
                            model.friction,
                            &creepage,
                            &flex,
                            model.strip_elements,
                        )?
                    }
                };
            }
        }
        let n = patch.normal_force;
        patch.force = [
            patch.creep.fx * e_x[0] + patch.creep.fy * e_y[0] + n * e_n[0],
            patch.creep.fx * e_x[1] + patch.creep.fy * e_y[1] + n * e_n[1],
            patch.creep.fx * e_x[2] + patch.creep.fy * e_y[2] + n * e_n[2],
        ];
        for i in 0..3 {
            out.per_rail[g.rail][i] += patch.force[i];
            out.total[i] += patch.force[i];
        }
        out.patches.push(patch);
    }
    Ok(())
}

/// Samples the interpenetration strips of a strip-model patch: from the closest point outwards on
/// both sides until the separation exceeds the virtual penetration, at a stride that keeps the strip
/// count at most `model.max_strips`. Lateral positions and widths are measured in the contact plane
/// (divided by cos γ), separations along the normal (multiplied by cos γ).
fn sample_strips(
    wheel: &PlacedWheel,
    rail: &PlacedRail,
    pose: &WheelsetPose,
    g: &PatchGeometry,
    radius_x: f64,
    model: &ContactModel,
    out: &mut Vec<InterpenetrationStrip>,
) {
    out.clear();
    let frame = PoseFrame::new(wheel, pose);
    let cos_g = g.angle.cos().abs().max(1e-3);
    let delta0 = model.virtual_penetration * (-g.gap * cos_g);
    let dy = wheel.table.dy();
    let n = wheel.table.len();
    let j0 = g.node.round().clamp(0.0, (n - 1) as f64) as usize;
    let sep = |j: usize| (frame.node_gap(wheel, rail, j).gap - g.gap) * cos_g;
    // Extent: step outwards by the coarse stride until the separation exceeds δ0 (or the table
    // ends); the strips then cover that many nodes on each side.
    let step = model.search.stride.max(1);
    let reach = |dir: isize| -> usize {
        let mut d = 0usize;
        loop {
            let next = d + step;
            let jn = j0 as isize + dir * next as isize;
            if jn < 0 || jn >= n as isize {
                return d;
            }
            if sep(jn as usize) > delta0 {
                return next;
            }
            d = next;
        }
    };
    let (left, right) = (reach(-1), reach(1));
    let span = left + right + 1;
    let stride = span.div_ceil(model.max_strips).max(1);
    let width = stride as f64 * dy / cos_g;
    let mut j = j0 as isize - ((left / stride) * stride) as isize;
    while j <= (j0 + right) as isize {
        if j >= 0 && (j as usize) < n {
            let ju = j as usize;
            let separation = sep(ju).max(0.0);
            if separation < delta0 {
                out.push(InterpenetrationStrip {
                    y: (j - j0 as isize) as f64 * dy / cos_g,
                    width,
                    separation,
                    radius: radius_x
                        * (wheel.radius_at(wheel.table.y(ju)).unwrap_or(wheel.radius)
                            / g.rolling_radius),
                });
            }
        }
        j += stride as isize;
    }
}

/// The outline of a patch for drawing: (lateral position in the contact plane relative to the
/// closest point, half-length) per strip. Hertz patches are sampled from their ellipse; strip-model
/// patches are re-solved (not for the hot path).
pub fn patch_outline(
    wheel: &PlacedWheel,
    rail: &PlacedRail,
    pose: &WheelsetPose,
    patch: &PatchForce,
    model: &ContactModel,
) -> Vec<(f64, f64)> {
    if patch.normal_force <= 0.0 {
        return Vec::new();
    }
    match model.normal {
        NormalModel::Hertz => (0..=60)
            .map(|i| {
                let t = -1.0 + 2.0 * i as f64 / 60.0;
                (
                    t * patch.half_width,
                    patch.half_length * (1.0 - t * t).max(0.0).sqrt(),
                )
            })
            .collect(),
        NormalModel::Strip => {
            let g = &patch.geometry;
            let radius_x = g.rolling_radius / g.angle.cos().abs().max(1e-3);
            let mut strips = Vec::new();
            sample_strips(wheel, rail, pose, g, radius_x, model, &mut strips);
            let mut solution = StripSolution::default();
            solve_strips(
                &strips,
                patch.penetration,
                model.virtual_penetration,
                &model.material,
                &mut solution,
            );
            // Closed at both ends of the lateral extent.
            let mut outline: Vec<(f64, f64)> = Vec::with_capacity(solution.strips.len() + 2);
            if let (Some(first), Some(last)) = (solution.strips.first(), solution.strips.last()) {
                outline.push((first.y - 0.5 * first.width, 0.0));
                outline.extend(solution.strips.iter().map(|s| (s.y, s.half_length)));
                outline.push((last.y + 0.5 * last.width, 0.0));
            }
            outline
        }
    }
}
