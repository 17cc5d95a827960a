//! # stochrail-track — the turnout and, later, the flexible track
//!
//! * [`turnout_file`]: the turnout description (TOML): rail bodies per side, their named stretches
//!   and key sections.
//! * [`rail_line`]: one rail body: key sections, interpolation along the track (PCHIP by default,
//!   the seed's Bézier blending as an option), the stations tabulated for the hot path.
//! * [`turnout`]: the turnout ready for the contact search: rails present at (side, x).
//! * [`interpolation`]: PCHIP and Bézier weights.
//! * [`builtin`]: the embedded 07(009) No.18 turnout.
//!
//! * [`structure`]: the flexible track: Timoshenko rails, baseplates, pads, links; its modes.

pub mod builtin;
pub mod error;
pub mod interpolation;
pub mod rail_line;
pub mod structure;
pub mod turnout;
pub mod turnout_file;

pub use builtin::BUILT_IN_TURNOUTS;
pub use error::TrackError;
pub use rail_line::{RailLine, SectionInterpolation};
pub use turnout::{DEFAULT_STATION_STEP, Transition, Turnout, TurnoutSettings, TurnoutSource};
