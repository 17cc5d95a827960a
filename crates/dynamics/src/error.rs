//! Errors of a coupled run.

use stochrail_contact::ContactError;
use stochrail_vehicle::VehicleError;

/// What can stop a run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// The integration diverged: the time, mileage and offending quantity.
    #[error(
        "run diverged at t = {time:.5} s, mileage {mileage:.3} m: {quantity} = {value:e} ({reason})"
    )]
    Diverged {
        /// Simulated time (s).
        time: f64,
        /// Mileage of wheelset 1 (m).
        mileage: f64,
        /// The quantity, e.g. `ws2 lateral displacement`.
        quantity: String,
        /// Its value.
        value: f64,
        /// Why it counts as divergence.
        reason: String,
    },
    /// A setting is out of range.
    #[error("{0}")]
    Input(String),
    /// The contact layer refused something.
    #[error(transparent)]
    Contact(#[from] ContactError),
    /// The track model could not be built or reduced (the track crate's message).
    #[error("{0}")]
    Track(String),
    /// The vehicle description is unusable.
    #[error(transparent)]
    Vehicle(#[from] VehicleError),
}
