//! The flexible track in the coupled run: the modal coordinates of the track model appended to
//! the vehicle's coordinates, the rail displacement and velocity under every wheel from them, the
//! contact forces projected back onto the modes (DESIGN.md §2.4 coupling, seed eqs. 1–9).
//!
//! A rail's cross-section moves with the beam: a point at (dy, dz) from the axis by
//! (v − dz φ, w + dy φ). The contact search sees the rail translated by the motion of its head at
//! the point where the wheel last touched it (the previous evaluation of the same buffer, two
//! steps back; the head centre before the first contact); the head's rotation by φ (≲ 10⁻³ rad)
//! is not applied to its profile. The generalised forces use the actual contact points, so the
//! virtual work of the contact forces on the modes equals that on the rail points.

use std::path::Path;
use std::sync::Arc;

use stochrail_contact::Side;
use stochrail_track::Turnout;
use stochrail_track::structure::{
    ModalModel, StructureOptions, axis_y_of, obtain_modes, plain_structure, turnout_structure,
};

use crate::error::DynamicsError;
use crate::system::PlainTrack;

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
        for side in 0..2 {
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
        let axis = [0, 1].map(|s| track.sides[s].first().map_or(0.0, axis_y_of));
        let (file, structure) =
            plain_structure(options, axis).map_err(|e| DynamicsError::Track(e.to_string()))?;
        let model = obtain_modes(structure, &file, cache)
            .map_err(|e| DynamicsError::Track(e.to_string()))?;
        Self::new(Arc::new(model), [vec!["left".into()], vec!["right".into()]])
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
}

/// The modes of one component evaluated at one point of a rail's axis: lateral displacement
/// L_r, vertical displacement V_r and twist T_r of every mode. A point at (dy, dz) from the axis
/// moves by Σ (L_r − dz T_r) p_r laterally and Σ (V_r + dy T_r) p_r vertically; a force (F_y, F_z)
/// there does the generalised work F_y L_r + F_z V_r + (dy F_z − dz F_y) T_r on mode r. Filling it
/// is 10 multiply-adds per mode, using it 6 (motion) + 3 (force): contiguous, vectorisable loops.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RailBasis {
    /// Whether the point lies on the model (else the rail is rigid there).
    pub valid: bool,
    /// First global mode of the component.
    pub offset: usize,
    /// L_r.
    pub lateral: Vec<f64>,
    /// V_r.
    pub vertical: Vec<f64>,
    /// T_r.
    pub twist: Vec<f64>,
}

impl RailBasis {
    /// Evaluates the modes at line `li`, position `x`; `valid = false` outside the line.
    pub fn fill(&mut self, flex: &FlexibleTrack, li: usize, x: f64) {
        let model = &flex.model;
        let s = &model.structure;
        let Some(ip) = s.interpolation(li, x) else {
            self.valid = false;
            return;
        };
        let c = s.lines[li].component;
        self.offset = model.mode_offset(c);
        let m = model.components[c].modes();
        let shapes = &flex.shapes32[c];
        for v in [&mut self.lateral, &mut self.vertical, &mut self.twist] {
            v.clear();
            v.resize(m, 0.0);
        }
        let row = |j: usize| {
            let d = s.dof_component[ip.dofs[j]].1;
            &shapes[d * m..(d + 1) * m]
        };
        // One pass per output vector (four rows fused), so each is written once.
        let fused4 = |out: &mut Vec<f64>, first: usize, w: &[f64; 4]| {
            let (r0, r1, r2, r3) = (row(first), row(first + 1), row(first + 2), row(first + 3));
            for ((((o, a), b), c), d) in out.iter_mut().zip(r0).zip(r1).zip(r2).zip(r3) {
                *o = w[0] * f64::from(*a)
                    + w[1] * f64::from(*b)
                    + w[2] * f64::from(*c)
                    + w[3] * f64::from(*d);
            }
        };
        fused4(&mut self.lateral, 0, &ip.lateral);
        fused4(&mut self.vertical, 4, &ip.vertical);
        let (r0, r1) = (row(8), row(9));
        for ((o, a), b) in self.twist.iter_mut().zip(r0).zip(r1) {
            *o = ip.twist[0] * f64::from(*a) + ip.twist[1] * f64::from(*b);
        }
        self.valid = true;
    }

    /// Displacement and velocity (track y, z) of the point at (dy, dz) from the axis.
    pub fn motion(&self, dy: f64, dz: f64, p: &[f64], pdot: &[f64]) -> ([f64; 2], [f64; 2]) {
        let m = self.lateral.len();
        let (p, pdot) = (
            &p[self.offset..self.offset + m],
            &pdot[self.offset..self.offset + m],
        );
        // The six dot products in one pass, four lanes each (so it vectorises).
        let mut acc = [[0.0f64; 4]; 6];
        let n4 = m - m % 4;
        for k in (0..n4).step_by(4) {
            for lane in 0..4 {
                let r = k + lane;
                let (a, b, c) = (self.lateral[r], self.vertical[r], self.twist[r]);
                let (x, y) = (p[r], pdot[r]);
                acc[0][lane] += a * x;
                acc[1][lane] += b * x;
                acc[2][lane] += c * x;
                acc[3][lane] += a * y;
                acc[4][lane] += b * y;
                acc[5][lane] += c * y;
            }
        }
        let mut sum = acc.map(|a| (a[0] + a[1]) + (a[2] + a[3]));
        for r in n4..m {
            let (a, b, c) = (self.lateral[r], self.vertical[r], self.twist[r]);
            sum[0] += a * p[r];
            sum[1] += b * p[r];
            sum[2] += c * p[r];
            sum[3] += a * pdot[r];
            sum[4] += b * pdot[r];
            sum[5] += c * pdot[r];
        }
        let [l, v, t, ld, vd, td] = sum;
        ([l - dz * t, v + dy * t], [ld - dz * td, vd + dy * td])
    }

    /// Adds the generalised forces of `force` (track y, z; on the rail) at (dy, dz).
    pub fn add_force(&self, dy: f64, dz: f64, force: [f64; 2], modal_force: &mut [f64]) {
        let m = self.lateral.len();
        let f = &mut modal_force[self.offset..self.offset + m];
        let (gl, gv, gt) = (force[0], force[1], dy * force[1] - dz * force[0]);
        for (((fr, l), v), t) in f
            .iter_mut()
            .zip(&self.lateral)
            .zip(&self.vertical)
            .zip(&self.twist)
        {
            *fr += gl * l + gv * v + gt * t;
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
