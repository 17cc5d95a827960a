//! The discretised spectrum every sample is built from: N spatial frequencies over the band, equally
//! spaced (bins of width Δf, for long samples with many terms) or logarithmically spaced (bins of
//! equal ratio, for the few terms a PDEM point set can carry exactly, see
//! [`crate::RandomFunctionField::on_lattice`]), and the amplitude of each component at each.

use crate::band::WavelengthBand;
use crate::component::TrackComponent;
use crate::error::IrregularityError;
use crate::spectrum::Spectrum;

/// The most frequencies per component.
pub const MAX_TERMS: usize = 100_000;

/// How the frequencies are spread over the band.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Spacing {
    /// f_k = f_min + (k − ½)Δf, Δf = (f_max − f_min)/N, amplitude √(S(f_k)Δf): the midpoint rule
    /// of ∫ S df. A sample repeats itself after 1/Δf.
    Uniform,
    /// Bins [f_min r^k, f_min r^(k+1)], r = (f_max/f_min)^(1/N), the frequency at the bin's
    /// geometric centre and the amplitude √(∫_bin S df) (the bin's exact variance, by Simpson's
    /// rule in ln f): the same resolution per octave everywhere, and incommensurate frequencies,
    /// so a sample never repeats.
    Logarithmic,
}

/// Frequencies f_k, k = 1…N, of a [`Spacing`] over the band, and amplitudes a_k with a_k² the
/// variance the k-th term stands for.
#[derive(Debug, Clone, PartialEq)]
pub struct SpectralModel {
    spectrum: Spectrum,
    band: WavelengthBand,
    spacing: Spacing,
    frequencies: Vec<f64>,
    /// Width of each term's bin (1/m).
    widths: Vec<f64>,
    amplitudes: [Vec<f64>; 4],
}

/// Simpson intervals in ln f per logarithmic bin: the spectra are smooth power laws, so this
/// integrates a bin to round-off.
const BIN_INTERVALS: usize = 32;

impl SpectralModel {
    /// `terms` frequencies per component over `band`.
    pub fn new(
        spectrum: Spectrum,
        band: WavelengthBand,
        terms: usize,
    ) -> Result<Self, IrregularityError> {
        Self::check_terms(terms)?;
        spectrum.check_band(&band)?;
        let df = (band.f_max() - band.f_min()) / terms as f64;
        let frequencies: Vec<f64> = (0..terms)
            .map(|k| band.f_min() + (k as f64 + 0.5) * df)
            .collect();
        let amplitudes = TrackComponent::ALL.map(|c| {
            frequencies
                .iter()
                .map(|&f| (spectrum.psd(c, f) * df).sqrt())
                .collect()
        });
        Ok(Self {
            spectrum,
            band,
            spacing: Spacing::Uniform,
            frequencies,
            widths: vec![df; terms],
            amplitudes,
        })
    }

    /// `terms` logarithmically spaced frequencies over `band` ([`Spacing::Logarithmic`]).
    pub fn logarithmic(
        spectrum: Spectrum,
        band: WavelengthBand,
        terms: usize,
    ) -> Result<Self, IrregularityError> {
        Self::check_terms(terms)?;
        spectrum.check_band(&band)?;
        let (lo, hi) = (band.f_min().ln(), band.f_max().ln());
        let step = (hi - lo) / terms as f64;
        let edge = |k: usize| {
            if k == terms {
                band.f_max()
            } else {
                (lo + k as f64 * step).exp()
            }
        };
        let frequencies: Vec<f64> = (0..terms)
            .map(|k| (lo + (k as f64 + 0.5) * step).exp())
            .collect();
        let widths: Vec<f64> = (0..terms).map(|k| edge(k + 1) - edge(k)).collect();
        let amplitudes = TrackComponent::ALL.map(|c| {
            (0..terms)
                .map(|k| {
                    // ∫ S df = ∫ S(e^u) e^u du over the bin, Simpson in u = ln f.
                    let h = step / BIN_INTERVALS as f64;
                    let u0 = lo + k as f64 * step;
                    let g = |i: usize| {
                        let f = (u0 + i as f64 * h).exp();
                        spectrum.psd(c, f) * f
                    };
                    let inner: f64 = (1..BIN_INTERVALS)
                        .map(|i| if i % 2 == 1 { 4.0 * g(i) } else { 2.0 * g(i) })
                        .sum();
                    let variance = h / 3.0 * (g(0) + inner + g(BIN_INTERVALS));
                    variance.max(0.0).sqrt()
                })
                .collect()
        });
        Ok(Self {
            spectrum,
            band,
            spacing: Spacing::Logarithmic,
            frequencies,
            widths,
            amplitudes,
        })
    }

    fn check_terms(terms: usize) -> Result<(), IrregularityError> {
        if !(1..=MAX_TERMS).contains(&terms) {
            return Err(IrregularityError::Input(format!(
                "{terms} spectral terms: expected 1 to {MAX_TERMS}"
            )));
        }
        Ok(())
    }

    /// The number of terms that keeps a sample of `length` m from repeating itself: Δf ≤ 1/length
    /// (at least 64).
    pub fn terms_for_length(band: &WavelengthBand, length: f64) -> usize {
        let n = ((band.f_max() - band.f_min()) * length).ceil();
        if n.is_finite() && n > 64.0 {
            (n as usize).min(MAX_TERMS)
        } else {
            64
        }
    }

    /// The spectrum.
    pub fn spectrum(&self) -> &Spectrum {
        &self.spectrum
    }

    /// The band.
    pub fn band(&self) -> &WavelengthBand {
        &self.band
    }

    /// Spatial frequencies f_k (1/m).
    pub fn frequencies(&self) -> &[f64] {
        &self.frequencies
    }

    /// How the frequencies are spread.
    pub fn spacing(&self) -> Spacing {
        self.spacing
    }

    /// Width of each term's bin (1/m): Δf for every term when uniform.
    pub fn bin_widths(&self) -> &[f64] {
        &self.widths
    }

    /// Number of terms N per component.
    pub fn terms(&self) -> usize {
        self.frequencies.len()
    }

    /// a_k of `component` (m): √(S(f_k)Δf) when uniform, √(∫_bin S df) when logarithmic.
    pub fn amplitudes(&self, component: TrackComponent) -> &[f64] {
        &self.amplitudes[component.index()]
    }

    /// The variance the discrete model has, Σ a_k² (m²).
    pub fn discrete_variance(&self, component: TrackComponent) -> f64 {
        self.amplitudes(component).iter().map(|a| a * a).sum()
    }
}

impl SpectralModel {
    /// Refuses a grid too coarse for the band: at least two points per shortest wavelength.
    pub fn check_grid(
        &self,
        grid: &crate::mileage_grid::MileageGrid,
    ) -> Result<(), IrregularityError> {
        if grid.step() > 0.5 * self.band.min_m() {
            return Err(IrregularityError::Input(format!(
                "step {} m: expected at most half the shortest wavelength, {} m",
                grid.step(),
                0.5 * self.band.min_m()
            )));
        }
        Ok(())
    }
}
