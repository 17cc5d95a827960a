//! # stochrail-contact — wheel–rail contact
//!
//! Geometry: wheels and rails placed in their side frames ([`placement`]), the strip-wise gap of a
//! wheel against one or several rails in any wheelset pose, with yaw ([`gap`]), the contact points
//! as separate regions ([`contact_point`]), the rigid wheelset contact geometry — roll, height,
//! rolling radius difference, contact angles — ([`wheelset_geometry`]) and the equivalent conicity
//! of EN 15302 ([`conicity`]).
//!
//! Mechanics: the coarse-to-fine patch search of one wheel against several rails ([`search`]),
//! exact and tabulated Hertz ([`hertz`], [`elliptic`]), the Kik–Piotrowski strip model
//! ([`kik_piotrowski`]), Kalker's creep coefficients ([`kalker`]), FASTSIM ([`fastsim`]) and the
//! wheel evaluation that joins them with normal damping and creepages from the kinematics
//! ([`wheel_contact`]).
//!
//! Frames: track x along the running direction, y to the left, z up; each side has a side frame
//! with u = lateral distance outwards from the centre line, so the right side is the mirror image
//! of the left (see [`placement`]).

pub mod conicity;
pub mod contact_point;
pub mod elliptic;
pub mod error;
pub mod fastsim;
pub mod gap;
pub mod hertz;
pub mod kalker;
pub mod kik_piotrowski;
pub mod material;
pub mod placement;
pub mod search;
pub mod side;
pub mod strip_kernel;
pub mod wheel_contact;
pub mod wheelset_geometry;

pub use conicity::{DeltaR, equivalent_conicity, harmonic_conicity};
pub use contact_point::ContactPoint;
pub use elliptic::{CompleteElliptic, complete_elliptic};
pub use error::ContactError;
pub use fastsim::{
    CreepForce, Creepages, FastsimGrid, Flexibilities, GridLayout, PressureStrip, TractionBound,
    fastsim, fastsim_strips,
};
pub use gap::{StripGaps, WheelsetPose, strip_gaps};
pub use hertz::{HertzPatch, HertzTable, hertz_curvatures, hertz_exact, hertz_mn};
pub use kalker::{KalkerCoefficients, kalker_coefficients};
pub use material::Material;
pub use placement::{PlacedRail, PlacedWheel};
pub use side::{ParseSideError, Side};
pub use wheel_contact::{
    ContactModel, ContactWorkspace, NormalModel, PatchForce, WheelContact, WheelsetMotion,
    evaluate_wheel, evaluate_wheel_completing,
};
pub use wheelset_geometry::{GeometrySolution, TrackSetup, WheelsetGeometry, Workspace};
