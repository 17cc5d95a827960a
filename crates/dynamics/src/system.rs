//! The coupled system: the vehicle on the track through the contact layer. For a state it gives the
//! accelerations of every coordinate, the rates of the internal states and the contact of every
//! wheel.

use stochrail_contact::{
    ContactModel, ContactWorkspace, PlacedRail, PlacedWheel, Side, WheelContact, WheelsetMotion,
    WheelsetPose, evaluate_wheel, evaluate_wheel_completing,
};

use stochrail_profile::{DEFAULT_STEP, Profile};
use stochrail_vehicle::layout::BodyId;
use stochrail_vehicle::{Vehicle, VehicleForces, WHEELSETS};

use crate::error::DynamicsError;
use crate::flexible_track::{FlexibleBuffers, FlexibleTrack, RailBasis, modal_acceleration};
use crate::irregularity::RailDeviation;
use crate::track_model::Track;

/// The vehicle, its wheels, the track and the contact model, at a running speed.
#[derive(Debug, Clone, PartialEq)]
pub struct CoupledSystem {
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Wheels of each wheelset, [left, right].
    pub wheels: Vec<[PlacedWheel; 2]>,
    /// The track.
    pub track: Track,
    /// The contact model.
    pub contact: ContactModel,
    /// Running speed V (m/s).
    pub speed: f64,
    /// Mileage of the reference frame's origin at t = 0 (m): wheelset 1 starts at
    /// `origin + x_ws1`.
    pub origin: f64,
    /// The flexible track (modal model), `None` for rigid rails. Its modal coordinates follow
    /// the vehicle's in the state vectors.
    pub flexible: Option<FlexibleTrack>,
}

/// Buffers and results of one evaluation (reused; no allocation once warmed up).
#[derive(Debug, Clone)]
pub struct Evaluation {
    /// Accelerations of every coordinate.
    pub acceleration: Vec<f64>,
    /// Rates of the internal states.
    pub rates: Vec<f64>,
    /// Contact of every wheel, `[wheelset][side]`.
    pub wheels: Vec<[WheelContact; 2]>,
    /// Rail deviation under every wheel.
    pub deviation: Vec<[RailDeviation; 2]>,
    /// Mileage of every wheelset (m).
    pub mileage: Vec<f64>,
    /// Rails under every wheel (turnout runs; plain track uses its own), `[wheelset][side]`.
    pub rails: Vec<[Vec<PlacedRail>; 2]>,
    /// Index of each of those rails among the side's rail names.
    pub rail_slots: Vec<[Vec<usize>; 2]>,
    /// Buffers of the flexible track (empty on rigid track).
    pub flex: FlexibleBuffers,
    forces: VehicleForces,
    contact_ws: ContactWorkspace,
}

/// The loaded patches of `contact` on a flexible rail: each with its rail index k among the rails
/// present and its offsets (dy, dz) from the rail's beam axis.
fn rail_points<'a>(
    flex: &'a FlexibleTrack,
    side: Side,
    mileage: f64,
    contact: &'a WheelContact,
    slots: &'a [usize],
) -> impl Iterator<Item = (&'a stochrail_contact::PatchForce, usize, f64, f64)> + 'a {
    contact
        .patches
        .iter()
        .filter(|p| p.normal_force > 0.0)
        .filter_map(move |p| {
            let k = p.geometry.rail;
            let line = &flex.model.structure.lines[*flex.line_of[side].get(*slots.get(k)?)?];
            Some((
                p,
                k,
                p.position[1] - line.axis_y_at(mileage),
                p.position[2] + line.section.axis_below_top,
            ))
        })
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl CoupledSystem {
    /// Puts `wheel` on every wheelset of `vehicle` at `inside_distance`, over `track`.
    pub fn new(
        vehicle: Vehicle,
        wheel: &Profile,
        inside_distance: f64,
        track: impl Into<Track>,
        contact: ContactModel,
        speed: f64,
    ) -> Result<Self, DynamicsError> {
        if !(speed.is_finite() && speed > 0.0) {
            return Err(DynamicsError::Input(format!(
                "running speed {speed} m/s: expected > 0"
            )));
        }
        contact.check()?;
        let r0 = vehicle.wheel_radius();
        let mut wheels = Vec::with_capacity(WHEELSETS);
        for _ in 0..WHEELSETS {
            wheels.push([
                PlacedWheel::on_wheelset(wheel, Side::Left, inside_distance, r0, DEFAULT_STEP)?,
                PlacedWheel::on_wheelset(wheel, Side::Right, inside_distance, r0, DEFAULT_STEP)?,
            ]);
        }
        let origin = -vehicle.layout.wheelset_x(0);
        Ok(Self {
            vehicle,
            wheels,
            track: track.into(),
            contact,
            speed,
            origin,
            flexible: None,
        })
    }

    /// Runs on the flexible track `flexible` instead of rigid rails.
    pub fn with_flexible_track(mut self, flexible: FlexibleTrack) -> Self {
        self.flexible = Some(flexible);
        self
    }

    /// Number of coordinates: the vehicle's, then the track's modal coordinates.
    pub fn dof(&self) -> usize {
        self.vehicle.dof() + self.flexible.as_ref().map_or(0, |f| f.modes())
    }

    /// A fresh evaluation buffer.
    pub fn evaluation(&self) -> Evaluation {
        Evaluation {
            acceleration: vec![0.0; self.dof()],
            rates: vec![0.0; self.vehicle.internal_states()],
            wheels: (0..WHEELSETS)
                .map(|_| [WheelContact::default(), WheelContact::default()])
                .collect(),
            deviation: vec![[RailDeviation::default(); 2]; WHEELSETS],
            mileage: vec![0.0; WHEELSETS],
            rails: (0..WHEELSETS).map(|_| [Vec::new(), Vec::new()]).collect(),
            rail_slots: (0..WHEELSETS).map(|_| [Vec::new(), Vec::new()]).collect(),
            flex: match &self.flexible {
                None => FlexibleBuffers::default(),
                Some(f) => FlexibleBuffers {
                    modal_force: vec![0.0; f.modes()],
                    last_contact_y: (0..WHEELSETS)
                        .map(|_| {
                            [
                                vec![f64::NAN; f.line_of[0].len()],
                                vec![f64::NAN; f.line_of[1].len()],
                            ]
                        })
                        .collect(),
                    basis: (0..WHEELSETS).map(|_| [Vec::new(), Vec::new()]).collect(),
                    coefficients: Vec::new(),
                },
            },
            forces: self.vehicle.zero_forces(),
            contact_ws: ContactWorkspace::default(),
        }
    }

    /// Starts wheelset 1 at `mileage` (m; negative before a turnout's toe) instead of 0.
    pub fn start_at(mut self, mileage: f64) -> Self {
        self.origin = mileage - self.vehicle.layout.wheelset_x(0);
        self
    }

    /// Mileage of wheelset `i` at time `t` with longitudinal displacement `x` (m).
    pub fn wheelset_mileage(&self, t: f64, i: usize, x: f64) -> f64 {
        self.origin + self.speed * t + self.vehicle.layout.wheelset_x(i) + x
    }

    /// The pose and motion of wheelset `i` relative to the rails of `side`, which are displaced by
    /// `dev`: the rail's deviation is a translation of the rail, so it is subtracted from the
    /// wheelset's position and, through the slope along the track, from its velocity; the yaw is
    /// taken relative to the rail's direction too (the lateral slope turns it), so that a wheelset
    /// following the rail has no lateral creepage (issue 13: with the yaw absolute, η carried −y_r′).
    pub fn wheel_motion(
        &self,
        q: &[f64],
        v: &[f64],
        i: usize,
        dev: &RailDeviation,
    ) -> WheelsetMotion {
        let k = self.vehicle.layout.index(BodyId::Wheelset(i));
        let r0 = self.vehicle.wheel_radius();
        let pose = WheelsetPose {
            y: q[k + 1] - dev.lateral,
            z: r0 + q[k + 2] - dev.vertical,
            roll: q[k + 3],
            yaw: q[k + 5] - dev.lateral_slope,
        };
        let (sr, cr) = pose.roll.sin_cos();
        let (sy, cy) = pose.yaw.sin_cos();
        let axle = [-sy * cr, cy * cr, sr];
        let spin = self.speed / r0 + v[k + 4];
        WheelsetMotion {
            pose,
            speed: self.speed,
            velocity: [
                v[k],
                v[k + 1] - self.speed * dev.lateral_slope,
                v[k + 2] - self.speed * dev.vertical_slope,
            ],
            angular_velocity: [
                v[k + 3] + spin * axle[0],
                spin * axle[1],
                v[k + 5] + spin * axle[2],
            ],
        }
    }

    /// The rails under wheel `side` of wheelset `i` at `mileage`: rigid, or on flexible track
    /// translated by the rail's motion at the last contact point (`last_y`, track y per slot;
    /// NaN = the head centre) and given its velocity there, from the modal coordinates at the end
    /// of `q`, `v`. Written to `buf` where they have to be copied or moved.
    #[allow(clippy::too_many_arguments)]
    pub fn placed_rails<'a>(
        &'a self,
        side: Side,
        mileage: f64,
        q: &[f64],
        v: &[f64],
        last_y: &[f64],
        buf: &'a mut Vec<PlacedRail>,
        slots: &mut Vec<usize>,
    ) -> &'a [PlacedRail] {
        let Some(flex) = &self.flexible else {
            return self.track.rails(side, mileage, buf, slots);
        };
        let nv = self.vehicle.dof();
        // Off the hot path (the equilibrium): a throw-away mode basis.
        let mut basis = Vec::new();
        self.flexible_rails(
            flex,
            side,
            mileage,
            (&q[nv..], &v[nv..]),
            (last_y, &mut basis),
            buf,
            slots,
            true,
        );
        buf
    }

    /// [`Self::placed_rails`] on flexible track, keeping the modes evaluated at each rail point in
    /// `basis` for the generalised forces after the contact (the hot path reuses its buffers).
    /// Without `with_velocity` the rails' velocities are left for [`Self::complete_rail`] (the
    /// hot path computes them only for the rails with a patch: half the modal work of a rail
    /// point, and the only part the search does not need).
    #[allow(clippy::too_many_arguments)]
    fn flexible_rails(
        &self,
        flex: &FlexibleTrack,
        side: Side,
        mileage: f64,
        (p, pdot): (&[f64], &[f64]),
        (last_y, basis): (&[f64], &mut Vec<RailBasis>),
        buf: &mut Vec<PlacedRail>,
        slots: &mut Vec<usize>,
        with_velocity: bool,
    ) {
        match &self.track {
            Track::Plain(t) => {
                buf.clear();
                buf.extend(t.sides[side].iter().cloned());
                slots.clear();
                slots.extend(0..t.sides[side].len());
            }
            Track::Turnout(t) => {
                t.turnout.rails_at(side, mileage, buf, slots);
            }
        }
        if basis.len() < buf.len() {
            basis.resize(buf.len(), RailBasis::default());
        }
        let model = &flex.model;
        for ((rail, &slot), b) in buf.iter_mut().zip(slots.iter()).zip(basis.iter_mut()) {
            let li = flex.line_of[side][slot];
            b.fill(flex, li, mileage);
            if !b.valid {
                continue;
            }
            let line = &model.structure.lines[li];
            let axis = line.axis_y_at(mileage);
            let y = last_y
                .get(slot)
                .copied()
                .filter(|y| y.is_finite())
                .unwrap_or(axis);
            let (dy, dz) = (y - axis, line.section.axis_below_top);
            let motion = if with_velocity {
                b.motion(flex, dy, dz, p, pdot)
            } else {
                b.displacement(flex, dy, dz, p)
            };
            b.at = (dy, dz);
            rail.u_offset += rail.side.sign() * motion.displacement[0];
            rail.z_offset += motion.displacement[1];
            rail.velocity = motion.velocity;
            rail.slope = motion.slope;
        }
    }

    /// The velocity of a rail placed by [`Self::flexible_rails`] without it, at the same point
    /// (the same bits as with it).
    fn complete_rail(flex: &FlexibleTrack, basis: &RailBasis, pdot: &[f64], rail: &mut PlacedRail) {
        if basis.valid {
            let (dy, dz) = basis.at;
            rail.velocity = basis.velocity(flex, dy, dz, pdot);
        }
    }

    /// The modal velocities of the track's steady state under the contact forces of `eval` (an
    /// evaluation of this system) moving with the vehicle at its speed: ṗ_r = V·∂f_r/∂x / ω_r²,
    /// the deflection travelling with the loads (the creep forces, zero in the static
    /// equilibrium, are left out). Written to `out` (one entry per mode); zero on rigid track.
    pub fn moving_load_modal_rates(&self, eval: &Evaluation, out: &mut [f64]) {
        out.iter_mut().for_each(|r| *r = 0.0);
        let Some(flex) = &self.flexible else {
            return;
        };
        for i in 0..WHEELSETS {
            for side in Side::BOTH {
                let contact = &eval.wheels[i][side];
                let slots = &eval.rail_slots[i][side];
                for (p, k, dy, dz) in rail_points(flex, side, eval.mileage[i], contact, slots) {
                    if let Some(basis) = eval.flex.basis[i][side].get(k) {
                        basis.add_force_gradient(flex, dy, dz, [-p.force[1], -p.force[2]], out);
                    }
                }
            }
        }
        let mut k = 0;
        for comp in &flex.model.components {
            for r in 0..comp.modes() {
                out[k] *= self.speed / (comp.omega[r] * comp.omega[r]);
                k += 1;
            }
        }
    }

    /// Evaluates the accelerations, internal rates and wheel contacts at time `t` for coordinates
    /// `q`, velocities `v` and internal states `s`.
    pub fn evaluate(
        &self,
        t: f64,
        q: &[f64],
        v: &[f64],
        s: &[f64],
        out: &mut Evaluation,
    ) -> Result<(), DynamicsError> {
        let nv = self.vehicle.dof();
        self.vehicle.forces(&q[..nv], &v[..nv], s, &mut out.forces);
        out.flex.modal_force.iter_mut().for_each(|f| *f = 0.0);
        let f = &mut out.forces.generalized;
        let jy = self.vehicle.parameters.wheelset.inertia[1];
        let r0 = self.vehicle.wheel_radius();
        for i in 0..WHEELSETS {
            let k = self.vehicle.layout.index(BodyId::Wheelset(i));
            let mileage = self.wheelset_mileage(t, i, q[k]);
            out.mileage[i] = mileage;
            for side in Side::BOTH {
                let dev = self.track.irregularities().at(side, mileage);
                out.deviation[i][side] = dev;
                let motion = self.wheel_motion(q, v, i, &dev);
                let contact = &mut out.wheels[i][side];
                match &self.flexible {
                    None => {
                        let rails = self.track.rails(
                            side,
                            mileage,
                            &mut out.rails[i][side],
                            &mut out.rail_slots[i][side],
                        );
                        evaluate_wheel(
                            &self.wheels[i][side],
                            rails,
                            &motion,
                            &self.contact,
                            &mut out.contact_ws,
                            contact,
                        )?;
                    }
                    Some(flex) => {
                        let pdot = &v[nv..];
                        self.flexible_rails(
                            flex,
                            side,
                            mileage,
                            (&q[nv..], pdot),
                            (
                                &out.flex.last_contact_y[i][side],
                                &mut out.flex.basis[i][side],
                            ),
                            &mut out.rails[i][side],
                            &mut out.rail_slots[i][side],
                            false,
                        );
                        let basis = &out.flex.basis[i][side];
                        evaluate_wheel_completing(
                            &self.wheels[i][side],
                            &mut out.rails[i][side],
                            &motion,
                            &self.contact,
                            &mut out.contact_ws,
                            contact,
                            |k, rail| Self::complete_rail(flex, &basis[k], pdot, rail),
                        )?;
                    }
                }
                let centre = [0.0, motion.pose.y, motion.pose.z];
                for p in &contact.patches {
                    if p.normal_force <= 0.0 {
                        continue;
                    }
                    let arm = [
                        p.position[0] - centre[0],
                        p.position[1] - centre[1],
                        p.position[2] - centre[2],
                    ];
                    let m = cross(arm, p.force);
                    f[k] += p.force[0];
                    f[k + 1] += p.force[1];
                    f[k + 2] += p.force[2];
                    f[k + 3] += m[0] + p.creep.mz * p.normal[0];
                    f[k + 4] += m[1] + p.creep.mz * p.normal[1];
                    f[k + 5] += m[2] + p.creep.mz * p.normal[2];
                }
                if let Some(flex) = &self.flexible {
                    // The reaction on the rail, at the contact point, onto the modes: the
                    // coefficients of every patch on one rail point summed, then its element's
                    // rows added once.
                    let slots = &out.rail_slots[i][side];
                    let basis = &out.flex.basis[i][side];
                    let sums = &mut out.flex.coefficients;
                    sums.clear();
                    sums.resize(slots.len(), None);
                    for (p, k, dy, dz) in rail_points(flex, side, mileage, contact, slots) {
                        let c = basis[k].force_coefficients(
                            dy,
                            dz,
                            [-p.force[0], -p.force[1], -p.force[2]],
                        );
                        match &mut sums[k] {
                            Some(sum) => sum.iter_mut().zip(c).for_each(|(s, c)| *s += c),
                            None => sums[k] = Some(c),
                        }
                        out.flex.last_contact_y[i][side][slots[k]] = p.position[1];
                    }
                    for (b, c) in basis.iter().zip(sums.iter()) {
                        if let Some(c) = c {
                            b.add_rows(flex, c, &mut out.flex.modal_force);
                        }
                    }
                }
            }
            // Gyroscopic coupling of the spinning wheelset: with H = J_y Ω along the yawed, rolled
            // axle, dH/dt adds J_y Ω ψ̇ to the roll equation and −J_y Ω φ̇ to the yaw equation.
            let spin = self.speed / r0 + v[k + 4];
            f[k + 3] += jy * spin * v[k + 5];
            f[k + 5] -= jy * spin * v[k + 3];
        }
        let mass = self.vehicle.mass();
        for (a, (fk, m)) in out.acceleration.iter_mut().zip(f.iter().zip(mass)) {
            *a = fk / m;
        }
        out.rates.copy_from_slice(&out.forces.internal_rates);
        if let Some(flex) = &self.flexible {
            modal_acceleration(
                &flex.model,
                &q[nv..],
                &v[nv..],
                &out.flex.modal_force,
                &mut out.acceleration[nv..],
            );
        }
        Ok(())
    }
}
