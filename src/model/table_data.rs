//! A measured viscosity table as data (FMU `viscosityTable`, viscosityModel
//! 3): its isotherms, each a temperature with rising pressures and ln(eta).
//!
//! The file is read once per initialization (`lubricant::table::load`) and
//! the parsed data live in the parameters (`ViscosityParams::table`), so an
//! FMU state carries them: a restore never reads the file again, and a file
//! edited or deleted after the initialization does not change a restored
//! instance. Data from any source (the parser, a restored FMU state) pass
//! [`TableData::validate`] before they are used.
//!
//! **Physical ranges** of the values (each with its reason):
//! temperatures in `range::OIL_TEMPERATURE` (173.15-673.15 K),
//! gauge pressures in [`TABLE_PRESSURE`], viscosities in
//! [`TABLE_VISCOSITY`]. A viscosity that falls with pressure along an
//! isotherm is allowed (water below ~30 degC does so up to ~0.1 GPa) but
//! reported as a warning ([`TableData::falling_viscosity`]): for a
//! lubricating oil it is a sign of a wrong column or unit.

use super::error::{MIN_POINTS_PER_ISOTHERM, TableProblem};
use super::range::{OIL_TEMPERATURE, RealRange, range};
use serde::{Deserialize, Serialize};

/// Gauge pressures of a table \[Pa\].
pub const TABLE_PRESSURE: RealRange = range(
    0.0,
    1.0e10,
    "gauge pressure up to 10 GPa, beyond any EHL contact (1-4 GPa)",
);

/// Viscosities of a table \[Pa s\].
pub const TABLE_VISCOSITY: RealRange = range(
    1.0e-5,
    1.0e12,
    "from gases (1e-5 Pa s) to the glass transition of a lubricant under pressure (1e12 Pa s)",
);

/// One isotherm: the temperature \[K\], strictly rising pressures \[Pa\]
/// and ln(eta / (1 Pa s)) at each.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct IsothermData {
    pub temperature: f64,
    pub pressure: Vec<f64>,
    pub ln_viscosity: Vec<f64>,
}

/// A parsed table: where it was read from (for messages) and its
/// isotherms, sorted by temperature.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TableData {
    /// The file the data were read from (resolved path).
    pub source: String,
    pub isotherms: Vec<IsothermData>,
}

impl TableData {
    /// The checks every table meets (module docs): at least one isotherm,
    /// temperatures strictly rising and in range, per isotherm at least
    /// `MIN_POINTS_PER_ISOTHERM` points with strictly rising pressures in
    /// range and finite ln(eta) in range.
    pub fn validate(&self) -> Result<(), TableProblem> {
        if self.isotherms.is_empty() {
            return Err(TableProblem::TooFewPoints {
                temperature: f64::NAN,
                count: 0,
            });
        }
        let mut previous = f64::NEG_INFINITY;
        for iso in &self.isotherms {
            let t = iso.temperature;
            if !OIL_TEMPERATURE.contains(t) {
                return Err(TableProblem::OutOfRange {
                    column: "temperature_K",
                    value: t,
                    allowed: OIL_TEMPERATURE.allowed("temperature", Some("K")),
                });
            }
            if !(t > previous) {
                return Err(TableProblem::Stored(format!(
                    "isotherm temperatures not strictly rising at {t} K"
                )));
            }
            previous = t;
            let n = iso.pressure.len();
            if n != iso.ln_viscosity.len() {
                return Err(TableProblem::Stored(format!(
                    "{n} pressures but {} viscosities at {t} K",
                    iso.ln_viscosity.len()
                )));
            }
            if n < MIN_POINTS_PER_ISOTHERM {
                return Err(TableProblem::TooFewPoints {
                    temperature: t,
                    count: n,
                });
            }
            let mut last = f64::NEG_INFINITY;
            for (&p, &ln_eta) in iso.pressure.iter().zip(&iso.ln_viscosity) {
                if !TABLE_PRESSURE.contains(p) {
                    return Err(TableProblem::OutOfRange {
                        column: "pressure_Pa",
                        value: p,
                        allowed: TABLE_PRESSURE.allowed("pressure", Some("Pa")),
                    });
                }
                if !(p > last) {
                    return Err(TableProblem::Stored(format!(
                        "pressures not strictly rising at {t} K, {p} Pa"
                    )));
                }
                last = p;
                let eta = ln_eta.exp();
                if !(ln_eta.is_finite() && TABLE_VISCOSITY.contains(eta)) {
                    return Err(TableProblem::OutOfRange {
                        column: "viscosity_Pa_s",
                        value: eta,
                        allowed: TABLE_VISCOSITY.allowed("viscosity", Some("Pa.s")),
                    });
                }
            }
        }
        Ok(())
    }

    /// The first place where the viscosity falls with pressure (module
    /// docs): (temperature \[K\], the lower and the higher pressure \[Pa\],
    /// the viscosities there \[Pa s\]).
    pub fn falling_viscosity(&self) -> Option<(f64, f64, f64, f64, f64)> {
        self.isotherms.iter().find_map(|iso| {
            iso.pressure
                .windows(2)
                .zip(iso.ln_viscosity.windows(2))
                .find(|(_, y)| y[1] < y[0])
                .map(|(x, y)| (iso.temperature, x[0], x[1], y[0].exp(), y[1].exp()))
        })
    }

    /// Points of the table (for messages and sizes).
    pub fn points(&self) -> usize {
        self.isotherms.iter().map(|i| i.pressure.len()).sum()
    }
}
