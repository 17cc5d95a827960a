//! The flexible track in the coupled run: the modal coordinates of the track model appended to
//! the vehicle's coordinates, the rail displacement and velocity under every wheel from them, the
//! contact forces projected back onto the modes (DESIGN.md §2.4 coupling, seed eqs. 1–9).
//!
//! A rail's cross-section moves with the beam: a point at (dy, dz) from the axis by
//! (v − dz φ, w + dy φ) across the track and by −dy θ_z − dz θ_y along it. The contact search sees the rail translated by the motion of its head at
//! the point where the wheel last touched it (the previous evaluation of the same buffer, two
//! steps back; the head centre before the first contact); the head's rotation by φ (≲ 10⁻³ rad)
//! is not applied to its profile. The generalised forces use the actual contact points, so the
//! virtual work of the contact forces on the modes equals that on the rail points: the
//! longitudinal creep force too, through the rotation of the cross-section (its moment about the
//! rail's axes). The rail's slope along the track under the wheel enters the contact's rate of
//! penetration (issue 13): a wheel rolling over a deflected rail sees it rise at V·∂w/∂x.

use std::path::Path;
use std::sync::Arc;

use stochrail_contact::Side;
use stochrail_track::Turnout;
use stochrail_track::structure::{
    ModalModel, PointInterpolation, StructureOptions, axis_y_of, obtain_modes, plain_structure,
    turnout_structure,
};

use crate::error::DynamicsError;
use crate::track_model::PlainTrack;

/// The modal track model and which of its beams carries each rail of the contact layer.
#[derive(Debug, Clone, PartialEq)]
pub struct FlexibleTrack {
    /// The modes (shared by every sample of a study).
    pub model: Arc<ModalModel>,
    /// For each side and each rail slot of the side (plain track: slot 0; turnout: the index in
    /// the side's rail names), the beam line.
    pub line_of: [Vec<usize>; 2],
    /// The mode shapes of each component in single precision, same layout as
    /// `ModalComponent::shapes`: the hot path reads these (half the memory traffic; the rail
    /// displacement is a sum of ~2000 terms of ~1e-3 m, so 7 digits per term leave it accurate to
    /// ~1e-10 m). Shared, so that cloning a system for each sample of a study copies nothing.
    pub shapes32: Arc<Vec<Vec<f32>>>,
}

impl FlexibleTrack {
    /// Binds `model` to the rails: `names[side]` are the side's rail names (slots), `line[side][k]`
    /// the beam line name of slot k.
    pub fn new(model: Arc<ModalModel>, lines: [Vec<String>; 2]) -> Result<Self, DynamicsError> {
        let mut line_of: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
        for side in Side::BOTH {
            for name in &lines[side] {
                let li = model.structure.line(name).ok_or_else(|| {
                    DynamicsError::Input(format!(
                        "flexible track: rail body {name} is not in the track model"
                    ))
                })?;
                line_of[side].push(li);
            }
        }
        let shapes32 = Arc::new(
            model
                .components
                .iter()
                .map(|c| c.shapes.iter().map(|&v| v as f32).collect())
                .collect(),
        );
        Ok(Self {
            model,
            line_of,
            shapes32,
        })
    }

    /// The flexible model of plain track `track` (one rail per side, the model's range and mesh
    /// from `options`), its modes from `cache` when there.
    pub fn for_plain(
        track: &PlainTrack,
        options: &StructureOptions,
        cache: Option<&Path>,
    ) -> Result<Self, DynamicsError> {
        let axis = Side::BOTH.map(|s| track.sides[s].first().map_or(0.0, axis_y_of));
        let (file, structure) =
            plain_structure(options, axis).map_err(|e| DynamicsError::Track(e.to_string()))?;
        let model = obtain_modes(structure, &file, cache)
            .map_err(|e| DynamicsError::Track(e.to_string()))?;
        // The plain track's beam lines are named after their sides.
        let lines = Side::BOTH.map(|s| vec![s.name().to_string()]);
        Self::new(Arc::new(model), lines)
    }

    /// The flexible model of `turnout` (its `[structure]` with `options`), modes from `cache`
    /// when there. Every rail name of a side is carried by the rail body that has it as a stretch.
    pub fn for_turnout(
        turnout: &Turnout,
        options: &StructureOptions,
        cache: Option<&Path>,
    ) -> Result<Self, DynamicsError> {
        let (file, structure) =
            turnout_structure(turnout, options).map_err(|e| DynamicsError::Track(e.to_string()))?;
        let mut lines: [Vec<String>; 2] = [Vec::new(), Vec::new()];
        for (si, side) in [Side::Left, Side::Right].into_iter().enumerate() {
            for name in turnout.names(side) {
                let carriers: Vec<&str> = turnout.lines[si]
                    .iter()
                    .filter(|l| l.stretches.iter().any(|s| s.name == *name))
                    .map(|l| l.line.as_str())
                    .collect();
                match carriers.as_slice() {
                    [one] => lines[si].push(one.to_string()),
                    _ => {
                        return Err(DynamicsError::Track(format!(
                            "{}: rail {name} belongs to {} rail bodies; the flexible track needs exactly one",
                            turnout.source,
                            carriers.len()
                        )));
                    }
                }
            }
        }
        let model = obtain_modes(structure, &file, cache)
            .map_err(|e| DynamicsError::Track(e.to_string()))?;
        Self::new(Arc::new(model), lines)
    }

    /// Number of modal coordinates.
    pub fn modes(&self) -> usize {
        self.model.modes()
    }
}

/// Per-evaluation buffers of the flexible track.
#[derive(Debug, Clone, Default)]
pub struct FlexibleBuffers {
    /// Generalised modal forces.
    pub modal_force: Vec<f64>,
    /// Lateral position (track y) of the last contact on each rail slot, `[wheelset][side][slot]`.
    pub last_contact_y: Vec<[Vec<f64>; 2]>,
    /// The mode values at the rail point under each wheel, `[wheelset][side][k]` for the k-th
    /// rail present there.
    pub basis: Vec<[Vec<RailBasis>; 2]>,
    /// Per rail point of one wheel: the summed coefficients of its element's rows in the
    /// generalised forces of its patches (`None`: no loaded patch).
    pub coefficients: Vec<Option<[f64; 10]>>,
}

/// How one point of a rail's axis moves with the modes: the element's 10 DOFs (their rows of
/// the component's mode shapes) and the beam interpolation there. A point at (dy, dz) from the
/// axis moves by (v − dz φ, w + dy φ) across the track and by −dy θ_z − dz θ_y along it (plane
/// sections: θ the cross-section rotations); its displacement changes along the track at
/// (v′ − dz φ′, w′ + dy φ′). A force (F_x, F_y, F_z) there does the generalised work of its
/// components on those displacements. Every quantity is a combination of the 10 dot products of
/// the DOF rows with the modal coordinates (and velocities), so nothing per mode is stored: using
/// the basis is 20 multiply-adds per mode for the motion and 10 per force, over contiguous rows.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RailBasis {
    /// Whether the point lies on the model (else the rail is rigid there).
    pub valid: bool,
    /// First global mode of the component.
    pub offset: usize,
    /// The component.
    component: usize,
    /// Local index (row of the mode shapes) of each of the element's 10 DOFs.
    rows: [usize; 10],
    /// The interpolation at the point.
    ip: Option<PointInterpolation>,
    /// Offsets (dy, dz) from the axis of the point whose motion was last taken (the coupled
    /// system's record, for the velocity it computes later).
    pub(crate) at: (f64, f64),
}

/// Displacement, velocity and slope along the track of a rail point (track frame, m, m/s, m/m).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RailPointMotion {
    /// Displacement (track y, z).
    pub displacement: [f64; 2],
    /// Velocity (track y, z).
    pub velocity: [f64; 2],
    /// ∂(displacement)/∂x: how the deflected rail rises or shifts along the track.
    pub slope: [f64; 2],
    /// Displacement along the track (x) of the point, from the rotation of the cross-section.
    pub longitudinal: f64,
}

fn sum4(w: &[f64; 4], d: &[f64]) -> f64 {
    w[0] * d[0] + w[1] * d[1] + w[2] * d[2] + w[3] * d[3]
}

/// The dot products of `K` f32 rows with `x` in one pass over `x`, four lanes per row: lane l of
/// row k sums the modes i ≡ l (mod 4) in order, the lanes are combined as (l0 + l1) + (l2 + l3)
/// and the tail (n mod 4) is added after. The result of a row depends only on that row and `x`,
/// not on K or on the other rows, so any grouping of the rows gives the same bits.
#[inline(always)]
fn dot_rows<const K: usize>(rows: [&[f32]; K], x: &[f64]) -> [f64; K] {
    let n = x.len();
    let (xc, xt) = x.as_chunks::<4>();
    // Every row cut to x's chunk count, so that the loop below needs no bounds checks.
    let rows = rows.map(|r| {
        let (rc, rt) = r[..n].as_chunks::<4>();
        (&rc[..xc.len()], rt)
    });
    let mut acc = [[0.0f64; 4]; K];
    for (i, xv) in xc.iter().enumerate() {
        for (a, (rc, _)) in acc.iter_mut().zip(&rows) {
            let r = &rc[i];
            for lane in 0..4 {
                a[lane] += f64::from(r[lane]) * xv[lane];
            }
        }
    }
    let mut sum = acc.map(|a| (a[0] + a[1]) + (a[2] + a[3]));
    for (s, (_, rt)) in sum.iter_mut().zip(&rows) {
        for (&r, &xv) in rt.iter().zip(xt) {
            *s += f64::from(r) * xv;
        }
    }
    sum
}

/// The 10 dot products of the element's rows with `x` (five rows per pass over `x`).
fn dot10(rows: &[&[f32]; 10], x: &[f64]) -> [f64; 10] {
    let a = dot_rows([rows[0], rows[1], rows[2], rows[3], rows[4]], x);
    let b = dot_rows([rows[5], rows[6], rows[7], rows[8], rows[9]], x);
    [a[0], a[1], a[2], a[3], a[4], b[0], b[1], b[2], b[3], b[4]]
}

/// The rail point's motion from the 10 nodal values `d` (rows · p) and `dv` (rows · ṗ).
fn point_motion(
    ip: &PointInterpolation,
    dy: f64,
    dz: f64,
    d: &[f64; 10],
    dv: &[f64; 10],
) -> RailPointMotion {
    let point = |lat: &[f64; 4], ver: &[f64; 4], tw: &[f64; 2], d: &[f64; 10]| {
        let t = tw[0] * d[8] + tw[1] * d[9];
        [sum4(lat, &d[0..4]) - dz * t, sum4(ver, &d[4..8]) + dy * t]
    };
    RailPointMotion {
        displacement: point(&ip.lateral, &ip.vertical, &ip.twist, d),
        velocity: point(&ip.lateral, &ip.vertical, &ip.twist, dv),
        slope: point(&ip.lateral_slope, &ip.vertical_slope, &ip.twist_slope, d),
        longitudinal: -dy * sum4(&ip.lateral_rotation, &d[0..4])
            - dz * sum4(&ip.vertical_rotation, &d[4..8]),
    }
}

impl RailBasis {
    /// Locates line `li` at `x`; `valid = false` outside the line.
    pub fn fill(&mut self, flex: &FlexibleTrack, li: usize, x: f64) {
        let model = &flex.model;
        let s = &model.structure;
        let Some(ip) = s.interpolation(li, x) else {
            self.valid = false;
            self.ip = None;
            return;
        };
        self.component = s.lines[li].component;
        self.offset = model.mode_offset(self.component);
        self.rows = ip.dofs.map(|d| s.dof_component[d].1);
        self.ip = Some(ip);
        self.valid = true;
    }

    /// The element's 10 rows of the component's single-precision mode shapes, each of length m
    /// (the component's mode count).
    fn rows<'a>(&self, flex: &'a FlexibleTrack) -> [&'a [f32]; 10] {
        let m = flex.model.components[self.component].modes();
        let shapes = &flex.shapes32[self.component];
        self.rows.map(|d| &shapes[d * m..(d + 1) * m])
    }

    /// The component's slice of the modal vector `x` (all modes of the model).
    fn local<'a>(&self, flex: &FlexibleTrack, x: &'a [f64]) -> &'a [f64] {
        let m = flex.model.components[self.component].modes();
        &x[self.offset..self.offset + m]
    }

    /// Motion of the point at (dy, dz) from the axis for modal coordinates `p` and velocities
    /// `pdot` (all modes of the model). Zero where the basis is not valid.
    pub fn motion(
        &self,
        flex: &FlexibleTrack,
        dy: f64,
        dz: f64,
        p: &[f64],
        pdot: &[f64],
    ) -> RailPointMotion {
        let Some(ip) = &self.ip else {
            return RailPointMotion::default();
        };
        let rows = self.rows(flex);
        let d = dot10(&rows, self.local(flex, p));
        let dv = dot10(&rows, self.local(flex, pdot));
        point_motion(ip, dy, dz, &d, &dv)
    }

    /// [`Self::motion`] without the velocity (left zero): the 10 dot products with `p` only,
    /// half the work. The displacement, slope and longitudinal motion are the same bits as
    /// `motion`'s; [`Self::velocity`] gives the rest where it is needed.
    pub fn displacement(
        &self,
        flex: &FlexibleTrack,
        dy: f64,
        dz: f64,
        p: &[f64],
    ) -> RailPointMotion {
        let Some(ip) = &self.ip else {
            return RailPointMotion::default();
        };
        let d = dot10(&self.rows(flex), self.local(flex, p));
        let mut motion = point_motion(ip, dy, dz, &d, &[0.0; 10]);
        motion.velocity = [0.0; 2];
        motion
    }

    /// The velocity of the point at (dy, dz) (track y, z) for modal velocities `pdot`: the same
    /// bits as `motion(…).velocity`.
    pub fn velocity(&self, flex: &FlexibleTrack, dy: f64, dz: f64, pdot: &[f64]) -> [f64; 2] {
        let Some(ip) = &self.ip else {
            return [0.0; 2];
        };
        let dv = dot10(&self.rows(flex), self.local(flex, pdot));
        point_motion(ip, dy, dz, &dv, &dv).displacement
    }

    /// The 10 coefficients of the element's rows in the generalised forces of `force` (track x,
    /// y, z; on the rail) at (dy, dz): F_y, F_z on (v − dz φ, w + dy φ), F_x on the
    /// cross-section's rotation. Zero where the basis is not valid.
    pub fn force_coefficients(&self, dy: f64, dz: f64, force: [f64; 3]) -> [f64; 10] {
        let Some(ip) = &self.ip else {
            return [0.0; 10];
        };
        let [fx, fy, fz] = force;
        let mut c = [0.0; 10];
        for j in 0..4 {
            c[j] = fy * ip.lateral[j] - fx * dy * ip.lateral_rotation[j];
            c[4 + j] = fz * ip.vertical[j] - fx * dz * ip.vertical_rotation[j];
        }
        let torque = dy * fz - dz * fy;
        c[8] = torque * ip.twist[0];
        c[9] = torque * ip.twist[1];
        c
    }

    /// Adds the generalised forces of `force` (track x, y, z; on the rail) at (dy, dz).
    pub fn add_force(
        &self,
        flex: &FlexibleTrack,
        dy: f64,
        dz: f64,
        force: [f64; 3],
        modal_force: &mut [f64],
    ) {
        if self.ip.is_none() {
            return;
        }
        let c = self.force_coefficients(dy, dz, force);
        self.add_rows(flex, &c, modal_force);
    }

    /// Adds ∂/∂x of the generalised forces of a constant `force` (track y, z; on the rail) at
    /// (dy, dz) as its point moves along the track: with it, a load moving at V changes the
    /// modal force at V·∂f/∂x, whose quasi-static response is ṗ_r = V·∂f_r/∂x / ω_r² (the
    /// track's steady state under a moving vehicle, where the deflection travels with the loads).
    pub fn add_force_gradient(
        &self,
        flex: &FlexibleTrack,
        dy: f64,
        dz: f64,
        force: [f64; 2],
        modal_force: &mut [f64],
    ) {
        let Some(ip) = &self.ip else {
            return;
        };
        let [fy, fz] = force;
        let mut c = [0.0; 10];
        for j in 0..4 {
            c[j] = fy * ip.lateral_slope[j];
            c[4 + j] = fz * ip.vertical_slope[j];
        }
        let torque = dy * fz - dz * fy;
        c[8] = torque * ip.twist_slope[0];
        c[9] = torque * ip.twist_slope[1];
        self.add_rows(flex, &c, modal_force);
    }

    /// modal_force += Σ_j c_j · (row j of the mode shapes), in one pass over the modes: each
    /// mode gets ((f + Σ_{j<4}) + Σ_{4≤j<8}) + Σ_{j≥8}, each partial sum from left to right.
    /// Nothing where the basis is not valid.
    pub fn add_rows(&self, flex: &FlexibleTrack, c: &[f64; 10], modal_force: &mut [f64]) {
        if self.ip.is_none() {
            return;
        }
        let m = flex.model.components[self.component].modes();
        let f = &mut modal_force[self.offset..self.offset + m];
        let [r0, r1, r2, r3, r4, r5, r6, r7, r8, r9] = self.rows(flex);
        for (i, fr) in f.iter_mut().enumerate() {
            let a = c[0] * f64::from(r0[i])
                + c[1] * f64::from(r1[i])
                + c[2] * f64::from(r2[i])
                + c[3] * f64::from(r3[i]);
            let b = c[4] * f64::from(r4[i])
                + c[5] * f64::from(r5[i])
                + c[6] * f64::from(r6[i])
                + c[7] * f64::from(r7[i]);
            let t = c[8] * f64::from(r8[i]) + c[9] * f64::from(r9[i]);
            *fr = ((*fr + a) + b) + t;
        }
    }
}

/// Modal accelerations: p̈ = f − 2ζω ṗ − ω² p for every mode.
pub fn modal_acceleration(
    model: &ModalModel,
    p: &[f64],
    pdot: &[f64],
    force: &[f64],
    out: &mut [f64],
) {
    let mut k = 0;
    for comp in &model.components {
        for r in 0..comp.modes() {
            let w = comp.omega[r];
            out[k] = force[k] - 2.0 * comp.damping[r] * w * pdot[k] - w * w * p[k];
            k += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;
    use crate::irregularity::Irregularities;
    use crate::track_model::PlainTrack;
    use stochrail_profile::standard::builtin;

    /// Flexible plain track, 30 m, modes up to 800 Hz.
    fn flexible() -> FlexibleTrack {
        let rail = builtin("CHN60").unwrap().unwrap();
        let track = PlainTrack::new(&rail, 1.435, 0.016, Irregularities::none()).unwrap();
        let options = StructureOptions {
            fmax_hz: Some(800.0),
            range_m: Some((-15.0, 15.0)),
            ..Default::default()
        };
        FlexibleTrack::for_plain(&track, &options, None).unwrap()
    }

    /// The projection as it was written before the kernels were regrouped: two rows per pass
    /// against p and ṗ, four lanes each, (l0 + l1) + (l2 + l3), then the tail.
    fn reference_dot_pair(rows: [&[f32]; 2], p: &[f64], pdot: &[f64]) -> [f64; 4] {
        let n = p.len();
        let mut acc = [[0.0f64; 4]; 4];
        let n4 = n - n % 4;
        for k in (0..n4).step_by(4) {
            for lane in 0..4 {
                let i = k + lane;
                let (a, b) = (f64::from(rows[0][i]), f64::from(rows[1][i]));
                acc[0][lane] += a * p[i];
                acc[1][lane] += a * pdot[i];
                acc[2][lane] += b * p[i];
                acc[3][lane] += b * pdot[i];
            }
        }
        let mut sum = acc.map(|a| (a[0] + a[1]) + (a[2] + a[3]));
        for i in n4..n {
            let (a, b) = (f64::from(rows[0][i]), f64::from(rows[1][i]));
            sum[0] += a * p[i];
            sum[1] += a * pdot[i];
            sum[2] += b * p[i];
            sum[3] += b * pdot[i];
        }
        sum
    }

    /// The former three passes over f: rows 0–3, rows 4–7, rows 8–9.
    fn reference_add_rows(rows: &[&[f32]; 10], c: &[f64; 10], f: &mut [f64]) {
        for first in [0, 4] {
            for (i, fr) in f.iter_mut().enumerate() {
                *fr += c[first] * f64::from(rows[first][i])
                    + c[first + 1] * f64::from(rows[first + 1][i])
                    + c[first + 2] * f64::from(rows[first + 2][i])
                    + c[first + 3] * f64::from(rows[first + 3][i]);
            }
        }
        for (i, fr) in f.iter_mut().enumerate() {
            *fr += c[8] * f64::from(rows[8][i]) + c[9] * f64::from(rows[9][i]);
        }
    }

    #[test]
    fn regrouped_projection_is_bitwise_the_former_one() {
        let flex = flexible();
        let n = flex.modes();
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let mut basis = RailBasis::default();
        for trial in 0..30 {
            basis.fill(&flex, trial % 2, -12.0 + 24.0 * (rnd() + 0.5));
            assert!(basis.valid);
            let p: Vec<f64> = (0..n).map(|_| 1e-3 * rnd()).collect();
            let v: Vec<f64> = (0..n).map(|_| 1e-1 * rnd()).collect();
            let (dy, dz) = (0.04 * rnd(), 0.095 + 0.01 * rnd());
            let rows = basis.rows(&flex);
            let (pl, vl) = (basis.local(&flex, &p), basis.local(&flex, &v));
            let (mut d, mut dv) = ([0.0; 10], [0.0; 10]);
            for j in (0..10).step_by(2) {
                let [a, av, b, bv] = reference_dot_pair([rows[j], rows[j + 1]], pl, vl);
                (d[j], dv[j], d[j + 1], dv[j + 1]) = (a, av, b, bv);
            }
            let ip = basis.ip.as_ref().unwrap();
            let want = point_motion(ip, dy, dz, &d, &dv);
            // Every path: both vectors in one pass, one at a time, the velocity alone.
            let full = basis.motion(&flex, dy, dz, &p, &v);
            let split = basis.displacement(&flex, dy, dz, &p);
            let velocity = basis.velocity(&flex, dy, dz, &v);
            let bits = |m: &RailPointMotion| {
                [
                    m.displacement[0],
                    m.displacement[1],
                    m.slope[0],
                    m.slope[1],
                    m.longitudinal,
                ]
                .map(f64::to_bits)
            };
            assert_eq!(bits(&full), bits(&want), "trial {trial}");
            assert_eq!(bits(&split), bits(&want), "trial {trial}");
            assert_eq!(
                full.velocity.map(f64::to_bits),
                want.velocity.map(f64::to_bits)
            );
            assert_eq!(velocity.map(f64::to_bits), want.velocity.map(f64::to_bits));
            assert_eq!(dot10(&rows, pl).map(f64::to_bits), d.map(f64::to_bits));
            // One pass of add_rows is the former three.
            let c = basis.force_coefficients(dy, dz, [3e4 * rnd(), 2e4 * rnd(), 8e4 * rnd()]);
            let start: Vec<f64> = (0..n).map(|_| rnd()).collect();
            let (mut got, mut want_f) = (start.clone(), start);
            basis.add_rows(&flex, &c, &mut got);
            let (o, m) = (basis.offset, rows[0].len());
            reference_add_rows(&rows, &c, &mut want_f[o..o + m]);
            assert!(
                got.iter()
                    .zip(&want_f)
                    .all(|(a, b)| a.to_bits() == b.to_bits())
            );
        }
    }

    #[test]
    fn summed_patch_coefficients_equal_the_patches_one_by_one() {
        let flex = flexible();
        let n = flex.modes();
        let mut basis = RailBasis::default();
        basis.fill(&flex, 1, 3.21);
        let patches = [
            (0.012, 0.093, [1.2e3, -4.0e3, -6.1e4]),
            (-0.021, 0.101, [-3.0e2, 1.9e4, -2.2e4]),
        ];
        let (mut one_by_one, mut summed) = (vec![0.0; n], vec![0.0; n]);
        let mut sum = [0.0; 10];
        for (dy, dz, force) in patches {
            basis.add_force(&flex, dy, dz, force, &mut one_by_one);
            let c = basis.force_coefficients(dy, dz, force);
            sum.iter_mut().zip(c).for_each(|(s, c)| *s += c);
        }
        basis.add_rows(&flex, &sum, &mut summed);
        let scale = one_by_one.iter().fold(0.0f64, |m, f| m.max(f.abs()));
        assert!(scale > 0.0);
        for (a, b) in one_by_one.iter().zip(&summed) {
            assert!((a - b).abs() <= 1e-12 * scale, "{a} vs {b}");
        }
    }
}
