//! A rail's section properties as the beam element needs them.

use super::structure_file::SectionFile;
use super::timoshenko::{BendingElement, TorsionElement};

/// Beam properties of a rail (SI units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailSection {
    /// Vertical bending stiffness EI_v (N·m²).
    pub ei_vertical: f64,
    /// Lateral bending stiffness EI_l (N·m²).
    pub ei_lateral: f64,
    /// Shear stiffness κGA of vertical bending (N).
    pub shear_vertical: f64,
    /// Shear stiffness κGA of lateral bending (N).
    pub shear_lateral: f64,
    /// Mass per length ρA (kg/m).
    pub mass_per_length: f64,
    /// Rotary inertia per length of vertical bending ρI_v (kg·m).
    pub rotary_vertical: f64,
    /// Rotary inertia per length of lateral bending ρI_l (kg·m).
    pub rotary_lateral: f64,
    /// Torsional stiffness GJ (N·m²).
    pub torsional_stiffness: f64,
    /// Polar inertia per length ρI₀ (kg·m).
    pub polar_inertia: f64,
    /// Depth of the axis below the rail top (m).
    pub axis_below_top: f64,
    /// Depth of the foot below the axis (m).
    pub foot_below_axis: f64,
    /// Foot width (m).
    pub foot_width: f64,
}

impl From<&SectionFile> for RailSection {
    fn from(s: &SectionFile) -> Self {
        Self {
            ei_vertical: s.youngs_modulus_pa * s.i_vertical_m4,
            ei_lateral: s.youngs_modulus_pa * s.i_lateral_m4,
            shear_vertical: s.shear_coefficient_vertical * s.shear_modulus_pa * s.area_m2,
            shear_lateral: s.shear_coefficient_lateral * s.shear_modulus_pa * s.area_m2,
            mass_per_length: s.density_kg_m3 * s.area_m2,
            rotary_vertical: s.density_kg_m3 * s.i_vertical_m4,
            rotary_lateral: s.density_kg_m3 * s.i_lateral_m4,
            torsional_stiffness: s.shear_modulus_pa * s.torsion_constant_m4,
            polar_inertia: s.density_kg_m3 * s.polar_m4,
            axis_below_top: s.axis_below_top_m,
            foot_below_axis: s.foot_below_axis_m,
            foot_width: s.foot_width_m,
        }
    }
}

impl RailSection {
    /// The vertical-bending element of length `l`.
    pub fn vertical(&self, l: f64) -> BendingElement {
        BendingElement {
            length: l,
            bending_stiffness: self.ei_vertical,
            shear_stiffness: self.shear_vertical,
            mass_per_length: self.mass_per_length,
            rotary_inertia_per_length: self.rotary_vertical,
        }
    }

    /// The lateral-bending element of length `l`.
    pub fn lateral(&self, l: f64) -> BendingElement {
        BendingElement {
            length: l,
            bending_stiffness: self.ei_lateral,
            shear_stiffness: self.shear_lateral,
            mass_per_length: self.mass_per_length,
            rotary_inertia_per_length: self.rotary_lateral,
        }
    }

    /// The torsion element of length `l`.
    pub fn torsion(&self, l: f64) -> TorsionElement {
        TorsionElement {
            length: l,
            torsional_stiffness: self.torsional_stiffness,
            polar_inertia_per_length: self.polar_inertia,
        }
    }
}
