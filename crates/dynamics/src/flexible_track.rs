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
        Ok(Self { model, line_of })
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

/// Dot product with four accumulators, so that it vectorises.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let mut acc = [0.0; 4];
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    for (x, y) in ca.zip(cb) {
        for k in 0..4 {
            acc[k] += x[k] * y[k];
        }
    }
    let mut s = (acc[0] + acc[1]) + (acc[2] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

impl RailBasis {
    /// Evaluates the modes at line `li`, position `x`; `valid = false` outside the line.
    pub fn fill(&mut self, model: &ModalModel, li: usize, x: f64) {
        let s = &model.structure;
        let Some(ip) = s.interpolation(li, x) else {
            self.valid = false;
            return;
        };
        let c = s.lines[li].component;
        self.offset = model.mode_offset(c);
        let comp = &model.components[c];
        let m = comp.modes();
        for v in [&mut self.lateral, &mut self.vertical, &mut self.twist] {
            v.clear();
            v.resize(m, 0.0);
        }
        let row = |j: usize| comp.row(s.dof_component[ip.dofs[j]].1);
        for j in 0..4 {
            let (r, w) = (row(j), ip.lateral[j]);
            self.lateral
                .iter_mut()
                .zip(r)
                .for_each(|(a, b)| *a += w * b);
            let (r, w) = (row(4 + j), ip.vertical[j]);
            self.vertical
                .iter_mut()
                .zip(r)
                .for_each(|(a, b)| *a += w * b);
        }
        for j in 0..2 {
            let (r, w) = (row(8 + j), ip.twist[j]);
            self.twist.iter_mut().zip(r).for_each(|(a, b)| *a += w * b);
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
        let (l, v, t) = (
            dot(&self.lateral, p),
            dot(&self.vertical, p),
            dot(&self.twist, p),
        );
        let (ld, vd, td) = (
            dot(&self.lateral, pdot),
            dot(&self.vertical, pdot),
            dot(&self.twist, pdot),
        );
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

/// The displacement and velocity (track y, z) of the point at (dy, dz) from the axis of line
/// `li` at `x`, from modal coordinates `p` and rates `pdot` (this component's slice found by the
/// caller through `mode_offset`). `None` outside the line.
pub fn rail_point_motion(
    model: &ModalModel,
    li: usize,
    x: f64,
    dy: f64,
    dz: f64,
    p: &[f64],
    pdot: &[f64],
) -> Option<([f64; 2], [f64; 2])> {
    let s = &model.structure;
    let ip = s.interpolation(li, x)?;
    let c = s.lines[li].component;
    let offset = model.mode_offset(c);
    let comp = &model.components[c];
    let m = comp.modes();
    let (p, pdot) = (&p[offset..offset + m], &pdot[offset..offset + m]);
    let (wy, wz) = ip.weights(dy, dz);
    let (mut u, mut v) = ([0.0; 2], [0.0; 2]);
    for (j, &d) in ip.dofs.iter().enumerate() {
        if wy[j] == 0.0 && wz[j] == 0.0 {
            continue;
        }
        let row = comp.row(s.dof_component[d].1);
        let (mut dj, mut vj) = (0.0, 0.0);
        for ((phi, a), b) in row.iter().zip(p).zip(pdot) {
            dj += phi * a;
            vj += phi * b;
        }
        u[0] += wy[j] * dj;
        u[1] += wz[j] * dj;
        v[0] += wy[j] * vj;
        v[1] += wz[j] * vj;
    }
    Some((u, v))
}

/// Adds to `modal_force` the generalised forces of a force `force` (track y, z; N, acting on the
/// rail) at the point (dy, dz) from the axis of line `li` at `x`. Returns false outside the line.
pub fn add_rail_force(
    model: &ModalModel,
    li: usize,
    x: f64,
    dy: f64,
    dz: f64,
    force: [f64; 2],
    modal_force: &mut [f64],
) -> bool {
    let s = &model.structure;
    let Some(ip) = s.interpolation(li, x) else {
        return false;
    };
    let c = s.lines[li].component;
    let offset = model.mode_offset(c);
    let comp = &model.components[c];
    let m = comp.modes();
    let f = &mut modal_force[offset..offset + m];
    let (wy, wz) = ip.weights(dy, dz);
    for (j, &d) in ip.dofs.iter().enumerate() {
        let g = wy[j] * force[0] + wz[j] * force[1];
        if g == 0.0 {
            continue;
        }
        let row = comp.row(s.dof_component[d].1);
        for (fr, phi) in f.iter_mut().zip(row) {
            *fr += g * phi;
        }
    }
    true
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
