//! The responses of a study: named responses (the seed's Fig. 6 forces per rail, the safety
//! indices after their standard's filter) or any channel of the run, extracted from a sample's
//! channels at the channel pitch.
//!
//! Filters (DESIGN.md §2.6): Y/Q and the unloading ratio through a 20 Hz low-pass
//! ([`crate::butterworth`]: a second-order Butterworth, −3 dB at 20 Hz, run forwards and
//! backwards, so without phase lag and at half amplitude at 20 Hz; 20 Hz at the running speed is
//! 20/V cycles per metre of mileage), the axle lateral force through a 2 m sliding mean. With
//! `[responses] lowpass_hz`, the unfiltered force responses (unit N: the per-rail wheel forces,
//! their sums and any force channel) also go through the zero-phase Gaussian low-pass of
//! [`crate::gaussian_filter`] (see [`Response::lowpass_applies`]). The ride responses
//! `carbody_y_sperling` / `carbody_z_sperling` are the Sperling index of the carbody lateral /
//! vertical acceleration over a sliding 5 s window ([`crate::sperling`]).

use stochrail_contact::Side;
use stochrail_dynamics::{Channel, ChannelRecorder};

use crate::butterworth::low_pass;
use crate::error::StudyError;
use crate::gaussian_filter::GaussianFilter;
use crate::sperling::{SPERLING_WINDOW_S, SperlingDirection, sliding_sperling};

/// How a response comes from the channels.
#[derive(Debug, Clone, PartialEq)]
pub enum Extraction {
    /// One channel as it is.
    Channel(String),
    /// The sum of channels (the force on a rail body made of several named rails).
    Sum(Vec<String>),
    /// The larger of two wheels' values, low-pass filtered at `hz`.
    MaxLowPass(Vec<String>, f64),
    /// A channel averaged over a sliding window of `metres`.
    SlidingMean(String, f64),
    /// The Sperling index of an acceleration channel over a sliding window of `seconds`.
    Sperling(String, SperlingDirection, f64),
}

/// A response of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct Response {
    /// Name (file names: `stats_<name>.csv`).
    pub name: String,
    /// SI unit.
    pub unit: String,
    /// What it is.
    pub description: String,
    /// How it is computed.
    pub extraction: Extraction,
    /// The raw channels behind it (their maxima are reported beside the filtered index).
    pub raw: Vec<String>,
    /// Cut-off (Hz) of the Gaussian low-pass applied after the extraction (`[responses]
    /// lowpass_hz`, set by [`Response::with_lowpass`] where it applies), `None` for none.
    pub lowpass_hz: Option<f64>,
}

/// Cut-off of the Y/Q and unloading filters (Hz).
pub const INDEX_LOW_PASS_HZ: f64 = 20.0;
/// Window of the axle lateral force's sliding mean (m).
pub const AXLE_FORCE_WINDOW_M: f64 = 2.0;

fn find<'a>(channels: &'a [Channel], name: &str) -> Option<&'a Channel> {
    channels.iter().find(|c| c.name == name)
}

/// Resolves `name` against the run's `channels`: a named response first, else a channel.
pub fn resolve(name: &str, channels: &[Channel]) -> Result<Response, StudyError> {
    let ws = name
        .strip_prefix("ws")
        .and_then(|r| r.split_once('_'))
        .and_then(|(i, rest)| i.parse::<usize>().ok().map(|i| (i, rest)));
    if let Some((i, rest)) = ws {
        let ch = |s: &str| format!("ws{i}_{s}");
        let response =
            |unit: &str, description: String, extraction: Extraction, raw: Vec<String>| Response {
                name: name.to_string(),
                unit: unit.to_string(),
                description,
                extraction,
                raw,
                lowpass_hz: None,
            };
        match rest {
            "yq" => {
                let raw = vec![ch("left_yq"), ch("right_yq")];
                if raw.iter().all(|c| find(channels, c).is_some()) {
                    return Ok(response(
                        "1",
                        format!(
                            "derailment quotient Y/Q of wheelset {i}, larger wheel, 20 Hz low-pass"
                        ),
                        Extraction::MaxLowPass(raw.clone(), INDEX_LOW_PASS_HZ),
                        raw,
                    ));
                }
            }
            "unloading" => {
                let raw = vec![ch("left_unloading"), ch("right_unloading")];
                if raw.iter().all(|c| find(channels, c).is_some()) {
                    return Ok(response(
                        "1",
                        format!(
                            "wheel unloading ratio ΔQ/Q of wheelset {i}, larger wheel, 20 Hz low-pass"
                        ),
                        Extraction::MaxLowPass(raw.clone(), INDEX_LOW_PASS_HZ),
                        raw,
                    ));
                }
            }
            "axle_lateral_force" => {
                let raw = ch("axle_lateral_force");
                if find(channels, &raw).is_some() {
                    return Ok(response(
                        "N",
                        format!(
                            "wheelset {i} lateral force H = Y_left + Y_right, 2 m sliding mean"
                        ),
                        Extraction::SlidingMean(raw.clone(), AXLE_FORCE_WINDOW_M),
                        vec![raw],
                    ));
                }
            }
            "q_switch_wing" => {
                let parts: Vec<String> = ["straight_switch", "closure", "straight_wing"]
                    .iter()
                    .map(|r| ch(&format!("right_q_{r}")))
                    .filter(|c| find(channels, c).is_some())
                    .collect();
                if !parts.is_empty() {
                    return Ok(response(
                        "N",
                        format!(
                            "vertical force of wheelset {i}'s right wheel on the straight switch rail + closure + straight wing rail"
                        ),
                        Extraction::Sum(parts.clone()),
                        parts,
                    ));
                }
            }
            _ => {
                if let Some(rail) = rest.strip_prefix("q_") {
                    for side in Side::BOTH {
                        let c = ch(&format!("{side}_q_{rail}"));
                        if find(channels, &c).is_some() {
                            return Ok(response(
                                "N",
                                format!(
                                    "vertical force of wheelset {i}'s {side} wheel on the {rail} rail"
                                ),
                                Extraction::Channel(c.clone()),
                                vec![c],
                            ));
                        }
                    }
                }
            }
        }
    }
    let ride = match name {
        "carbody_y_sperling" => Some(("carbody_y_acc", SperlingDirection::Lateral)),
        "carbody_z_sperling" => Some(("carbody_z_acc", SperlingDirection::Vertical)),
        _ => None,
    };
    if let Some((channel, direction)) = ride
        && find(channels, channel).is_some()
    {
        return Ok(Response {
            name: name.to_string(),
            unit: "1".to_string(),
            description: sperling_description(direction, SPERLING_WINDOW_S),
            extraction: Extraction::Sperling(channel.to_string(), direction, SPERLING_WINDOW_S),
            raw: vec![channel.to_string()],
            lowpass_hz: None,
        });
    }
    if let Some(c) = find(channels, name) {
        return Ok(Response {
            name: name.to_string(),
            unit: c.unit.to_string(),
            description: c.description.clone(),
            extraction: Extraction::Channel(name.to_string()),
            raw: vec![name.to_string()],
            lowpass_hz: None,
        });
    }
    Err(StudyError::UnknownResponse {
        name: name.to_string(),
    })
}

/// The names a run offers: the named responses that resolve, then every channel.
pub fn available(channels: &[Channel]) -> Vec<(String, String, String)> {
    let mut out = Vec::new();
    for i in 1..=4 {
        let mut names = vec![
            format!("ws{i}_yq"),
            format!("ws{i}_unloading"),
            format!("ws{i}_axle_lateral_force"),
            format!("ws{i}_q_switch_wing"),
        ];
        for c in channels {
            for side in Side::BOTH {
                if let Some(rail) = c.name.strip_prefix(&format!("ws{i}_{side}_q_")) {
                    names.push(format!("ws{i}_q_{rail}"));
                }
            }
        }
        for n in names {
            if let Ok(r) = resolve(&n, channels)
                && !out.iter().any(|(m, _, _)| *m == n)
            {
                out.push((n, r.unit, r.description));
            }
        }
    }
    for n in ["carbody_y_sperling", "carbody_z_sperling"] {
        if let Ok(r) = resolve(n, channels) {
            out.push((n.to_string(), r.unit, r.description));
        }
    }
    for c in channels {
        if !out.iter().any(|(m, _, _)| *m == c.name) {
            out.push((c.name.clone(), c.unit.to_string(), c.description.clone()));
        }
    }
    out
}

/// The description of a Sperling index response over a `window_s` window.
fn sperling_description(direction: SperlingDirection, window_s: f64) -> String {
    let word = match direction {
        SperlingDirection::Lateral => "lateral",
        SperlingDirection::Vertical => "vertical",
    };
    format!(
        "Sperling ride index Wz of the carbody {word} acceleration (GB/T 5599-2019), sliding {window_s} s window, 0.5-40 Hz"
    )
}

impl Response {
    /// Whether `[responses] lowpass_hz` applies to this response: a force (unit N) not already
    /// filtered by its standard, i.e. one channel or a sum of channels as they are — the per-rail
    /// wheel forces `ws<i>_q_<rail>`, `ws<i>_q_switch_wing` and force channels such as
    /// `ws<i>_left_q` or `ws<i>_right_y_force`. Not Y/Q and the unloading ratio (dimensionless,
    /// through their 20 Hz Butterworth), not the axle lateral force (its 2 m sliding mean), not
    /// displacements, angles or other units.
    pub fn lowpass_applies(&self) -> bool {
        self.unit == "N" && matches!(self.extraction, Extraction::Channel(_) | Extraction::Sum(_))
    }

    /// The response with the Gaussian low-pass at `hz` where it applies (unchanged otherwise, or
    /// for `None`); the description says so.
    pub fn with_lowpass(mut self, hz: Option<f64>) -> Self {
        if let Some(hz) = hz
            && self.lowpass_applies()
        {
            self.lowpass_hz = Some(hz);
            self.description.push_str(&format!(
                ", Gaussian low-pass {hz} Hz (ISO 16610-21, zero phase)"
            ));
        }
        self
    }

    /// The response with its Sperling window set to `seconds` (`[responses] sperling_window_s`)
    /// if it is a Sperling index (unchanged otherwise, or for `None`); the description says so.
    pub fn with_sperling_window(mut self, seconds: Option<f64>) -> Self {
        if let Some(seconds) = seconds
            && let Extraction::Sperling(_, direction, window) = &mut self.extraction
        {
            *window = seconds;
            self.description = sperling_description(*direction, seconds);
        }
        self
    }

    /// The response along the run's samples, at speed `speed` (m/s) and pitch `pitch` (m).
    pub fn extract(
        &self,
        recorder: &ChannelRecorder,
        speed: f64,
        pitch: f64,
    ) -> Result<Vec<f64>, StudyError> {
        let values = self.extract_unfiltered(recorder, speed, pitch)?;
        let Some(hz) = self.lowpass_hz else {
            return Ok(values);
        };
        // The channel samples are pitch/V apart in time.
        let cutoff = hz * pitch / speed;
        match GaussianFilter::new(cutoff) {
            Some(filter) => Ok(filter.apply(&values)),
            None => Err(StudyError::LowpassAboveNyquist {
                response: self.name.clone(),
                hz,
                nyquist: speed / (2.0 * pitch),
                speed,
                pitch,
            }),
        }
    }

    /// The response before the `lowpass_hz` filter.
    fn extract_unfiltered(
        &self,
        recorder: &ChannelRecorder,
        speed: f64,
        pitch: f64,
    ) -> Result<Vec<f64>, StudyError> {
        let column = |name: &str| -> Result<Vec<f64>, StudyError> {
            recorder
                .column(name)
                .ok_or_else(|| StudyError::MissingChannel {
                    response: self.name.clone(),
                    channel: name.to_string(),
                })
        };
        Ok(match &self.extraction {
            Extraction::Channel(c) => column(c)?,
            Extraction::Sum(parts) => {
                let mut out = vec![0.0; recorder.samples()];
                for p in parts {
                    for (o, v) in out.iter_mut().zip(column(p)?) {
                        *o += v;
                    }
                }
                out
            }
            Extraction::MaxLowPass(parts, hz) => {
                let mut out = vec![f64::NEG_INFINITY; recorder.samples()];
                for p in parts {
                    let filtered = low_pass(&column(p)?, *hz * pitch / speed);
                    for (o, v) in out.iter_mut().zip(filtered) {
                        *o = o.max(v);
                    }
                }
                out
            }
            Extraction::SlidingMean(c, metres) => {
                sliding_mean(&column(c)?, ((metres / pitch).round() as usize).max(1))
            }
            // The channel samples are pitch/V apart in time.
            Extraction::Sperling(c, direction, seconds) => {
                sliding_sperling(&column(c)?, pitch / speed, *seconds, *direction)
            }
        })
    }

    /// The raw (unfiltered) maximum of the channels behind the response.
    pub fn raw_max(&self, recorder: &ChannelRecorder) -> f64 {
        self.raw
            .iter()
            .filter_map(|c| recorder.column(c))
            .flat_map(|v| v.into_iter())
            .filter(|v| v.is_finite())
            .fold(f64::NEG_INFINITY, f64::max)
    }
}

/// Centred sliding mean over `window` samples (shorter at the ends).
pub fn sliding_mean(x: &[f64], window: usize) -> Vec<f64> {
    let n = x.len();
    let mut prefix = Vec::with_capacity(n + 1);
    prefix.push(0.0);
    for v in x {
        let v = if v.is_finite() { *v } else { 0.0 };
        prefix.push(prefix[prefix.len() - 1] + v);
    }
    let half = window / 2;
    (0..n)
        .map(|k| {
            let a = k.saturating_sub(half);
            let b = (k + half + 1).min(n);
            (prefix[b] - prefix[a]) / (b - a) as f64
        })
        .collect()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    fn channel(name: &str, unit: &'static str) -> Channel {
        Channel {
            name: name.into(),
            unit,
            description: name.into(),
        }
    }

    fn channels() -> Vec<Channel> {
        let mut out = vec![channel("ws1_y", "m"), channel("ws1_yaw", "rad")];
        for side in Side::BOTH {
            for (c, unit) in [
                ("q", "N"),
                ("y_force", "N"),
                ("yq", "1"),
                ("unloading", "1"),
                ("q_straight_stock", "N"),
                ("q_straight_switch", "N"),
                ("q_closure", "N"),
            ] {
                out.push(channel(&format!("ws1_{side}_{c}"), unit));
            }
        }
        out.push(channel("ws1_axle_lateral_force", "N"));
        out
    }

    #[test]
    fn sperling_window_sets_the_window_of_the_sperling_indices_only() {
        let mut channels = channels();
        channels.push(channel("carbody_z_acc", "m/s^2"));
        let index = resolve("carbody_z_sperling", &channels).unwrap();
        let longer = index.clone().with_sperling_window(Some(10.0));
        assert_eq!(
            longer.extraction,
            Extraction::Sperling("carbody_z_acc".into(), SperlingDirection::Vertical, 10.0)
        );
        assert!(
            longer.description.contains("sliding 10 s window"),
            "{}",
            longer.description
        );
        assert_eq!(index.clone().with_sperling_window(None), index);
        let force = resolve("ws1_left_q", &channels).unwrap();
        assert_eq!(force.clone().with_sperling_window(Some(10.0)), force);
    }

    #[test]
    fn the_sperling_responses_resolve_where_the_carbody_accelerations_are() {
        let mut channels = channels();
        assert!(resolve("carbody_z_sperling", &channels).is_err());
        channels.push(channel("carbody_y_acc", "m/s^2"));
        channels.push(channel("carbody_z_acc", "m/s^2"));
        for (name, raw, direction) in [
            (
                "carbody_y_sperling",
                "carbody_y_acc",
                SperlingDirection::Lateral,
            ),
            (
                "carbody_z_sperling",
                "carbody_z_acc",
                SperlingDirection::Vertical,
            ),
        ] {
            let r = resolve(name, &channels).unwrap();
            assert_eq!(r.unit, "1");
            assert_eq!(
                r.extraction,
                Extraction::Sperling(raw.into(), direction, SPERLING_WINDOW_S)
            );
            assert!(r.clone().with_lowpass(Some(100.0)).lowpass_hz.is_none());
            let listed = available(&channels);
            assert!(
                listed.iter().any(|(n, u, _)| n == name && u == "1"),
                "{name}"
            );
            assert!(listed.iter().any(|(n, _, _)| n == raw), "{raw}");
        }
        // Along a record: a 2 Hz, 0.5 m/s² vertical sinusoid at 100 km/h, 1 cm pitch, 8 s
        // (222 m): every row gets the closed form of its 5 s window (2 Hz is a line of 5 s).
        let (speed, pitch) = (100.0 / 3.6, 0.01);
        let n = (8.0 * speed / pitch) as usize;
        let mut recorder =
            ChannelRecorder::new(channels.clone(), 0.0, (n - 1) as f64 * pitch, pitch);
        for k in 0..n {
            let t = k as f64 * pitch / speed;
            let values: Vec<f64> = channels
                .iter()
                .map(|c| {
                    if c.name == "carbody_z_acc" {
                        0.5 * (2.0 * std::f64::consts::PI * 2.0 * t).sin()
                    } else {
                        0.0
                    }
                })
                .collect();
            recorder.offer(k as f64 * pitch, t, &values);
        }
        let wz = resolve("carbody_z_sperling", &channels)
            .unwrap()
            .extract(&recorder, speed, pitch)
            .unwrap();
        assert_eq!(wz.len(), recorder.samples());
        let exact = SperlingDirection::Vertical.line_index(0.5, 2.0);
        // The 5 s window is 13889 samples of 0.36 ms (5.00004 s), so 2 Hz sits 1e-4 of a line
        // off its line: the leakage moves the index by far under the 1 % allowed.
        assert!(
            wz.iter().all(|w| (w / exact - 1.0).abs() < 0.01),
            "{exact} {:?}",
            &wz[..3]
        );
    }

    #[test]
    fn lowpass_applies_to_the_unfiltered_forces_only() {
        let channels = channels();
        for (name, applies) in [
            ("ws1_q_straight_stock", true),
            ("ws1_q_switch_wing", true),
            ("ws1_left_q", true),
            ("ws1_right_y_force", true),
            ("ws1_left_q_closure", true),
            ("ws1_yq", false),
            ("ws1_unloading", false),
            ("ws1_axle_lateral_force", false),
            ("ws1_left_yq", false),
            ("ws1_y", false),
            ("ws1_yaw", false),
        ] {
            let r = resolve(name, &channels).unwrap();
            assert_eq!(r.lowpass_applies(), applies, "{name}");
            let filtered = r.clone().with_lowpass(Some(500.0));
            assert_eq!(filtered.lowpass_hz.is_some(), applies, "{name}");
            assert_eq!(filtered.description != r.description, applies, "{name}");
            assert_eq!(r.clone().with_lowpass(None), r, "{name}");
        }
    }

    #[test]
    fn extraction_filters_the_forces_at_the_sampling_of_the_channels() {
        let channels = channels();
        let (speed, pitch, n) = (100.0, 0.01, 400);
        let mut recorder =
            ChannelRecorder::new(channels.clone(), 0.0, (n - 1) as f64 * pitch, pitch);
        // A rail out of contact (exactly 0 N) from sample 150 to 250, loaded with a fast
        // oscillation elsewhere; every other channel a ramp.
        let q = |k: usize| {
            if (150..250).contains(&k) {
                0.0
            } else {
                6e4 + 3e4 * (1.3 * k as f64).sin()
            }
        };
        for k in 0..n {
            let values: Vec<f64> = channels
                .iter()
                .map(|c| {
                    if c.name == "ws1_left_q_straight_stock" {
                        q(k)
                    } else {
                        k as f64 * 1e-3
                    }
                })
                .collect();
            recorder.offer(k as f64 * pitch, k as f64 * pitch / speed, &values);
        }
        assert_eq!(recorder.samples(), n);
        let hz = 1000.0;
        let force = resolve("ws1_q_straight_stock", &channels)
            .unwrap()
            .with_lowpass(Some(hz));
        let raw = recorder.column("ws1_left_q_straight_stock").unwrap();
        let filtered = force.extract(&recorder, speed, pitch).unwrap();
        let filter = GaussianFilter::new(hz * pitch / speed).unwrap();
        assert_eq!(filtered, filter.apply(&raw));
        assert_ne!(filtered, raw);
        let h = filter.half_width();
        assert!(filtered.iter().all(|v| *v >= 0.0));
        assert!(filtered[150 + h..250 - h].iter().all(|v| *v == 0.0));
        // The raw maximum stays the channel's.
        assert_eq!(
            force.raw_max(&recorder),
            raw.iter().fold(f64::NEG_INFINITY, |a, b| a.max(*b))
        );
        // Y/Q is untouched by the setting.
        let yq = resolve("ws1_yq", &channels).unwrap();
        assert_eq!(
            yq.clone()
                .with_lowpass(Some(hz))
                .extract(&recorder, speed, pitch)
                .unwrap(),
            yq.extract(&recorder, speed, pitch).unwrap()
        );
        // A cut-off above the Nyquist frequency of this sampling (5 kHz) is an error.
        let err = force
            .clone()
            .with_lowpass(Some(6000.0))
            .extract(&recorder, speed, pitch)
            .unwrap_err()
            .to_string();
        assert!(err.contains("[responses] lowpass_hz = 6000"), "{err}");
    }
}
