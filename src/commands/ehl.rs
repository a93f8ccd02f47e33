//! `gearpair ehl` (docs/fmu.md "The single-contact EHL command"): one
//! steady line contact with the lubricant of the parameters (the viscosity
//! law, its constants and the Eyring stress, at oilTemperature).

use super::Report;
use crate::ehl::{ContactConditions, DEFAULT_NODES, EhlOptions, solve_steady};
use crate::lubricant::Lubricant;
use crate::model::error::ModelError;
use crate::model::params::ModelParameters;
use serde::Serialize;

/// The contact, SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EhlConditions {
    /// Load per unit length \[N/m\].
    pub load: f64,
    /// Reduced radius of curvature \[m\].
    pub radius: f64,
    /// Entrainment speed (u1 + u2)/2 \[m/s\].
    pub rolling_speed: f64,
    /// Sliding speed u1 - u2 \[m/s\].
    pub sliding_speed: f64,
    /// Grid nodes of the solve.
    pub nodes: usize,
    /// Contact modulus E' \[Pa\]; `None`: E/(1 - nu^2) of the parameters'
    /// material (two gears of the same steel).
    pub e_prime: Option<f64>,
}

impl Default for EhlConditions {
    fn default() -> Self {
        EhlConditions {
            load: 0.0,
            radius: 0.0,
            rolling_speed: 0.0,
            sliding_speed: 0.0,
            nodes: DEFAULT_NODES,
            e_prime: None,
        }
    }
}

/// The JSON object of docs/fmu.md, field order as there.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct EhlReport {
    pub central_film: f64,
    pub min_film: f64,
    pub max_pressure: f64,
    pub hertz_pressure: f64,
    pub damping_per_length: f64,
    pub iterations: usize,
    pub residual: f64,
    pub converged: bool,
}

/// Solves the contact with the lubricant of `params` (a lubricant outside
/// its data, or an invalid contact, is the error).
pub fn run_ehl(params: &ModelParameters, c: &EhlConditions) -> Result<EhlReport, ModelError> {
    // E' = 2/((1-nu^2)/E + (1-nu^2)/E) = E/(1-nu^2) for two gears of the same steel.
    let nu = params.poisson_ratio;
    let e_prime = c.e_prime.unwrap_or(params.youngs_modulus / (1.0 - nu * nu));
    let lub = Lubricant::from_params(params)?;
    let conditions = ContactConditions::from_rolling_sliding(
        c.load,
        c.radius,
        c.rolling_speed,
        c.sliding_speed,
        e_prime,
    );
    let options = EhlOptions {
        nodes: c.nodes,
        ..Default::default()
    };
    let s = solve_steady(&lub, &conditions, &options)?;
    Ok(EhlReport {
        central_film: s.central_film,
        min_film: s.min_film,
        max_pressure: s.max_pressure,
        hertz_pressure: s.hertz_pressure,
        damping_per_length: s.damping_per_length,
        iterations: s.iterations,
        residual: s.residual,
        converged: s.converged,
    })
}

impl Report for EhlReport {
    fn text(&self) -> String {
        format!(
            "central film        {:.4} um\n\
             minimum film        {:.4} um\n\
             maximum pressure    {:.4} GPa\n\
             Hertz pressure      {:.4} GPa\n\
             damping per length  {:.4e} N s/m per m\n\
             iterations          {} (residual {:.2e}{})\n",
            self.central_film * 1e6,
            self.min_film * 1e6,
            self.max_pressure * 1e-9,
            self.hertz_pressure * 1e-9,
            self.damping_per_length,
            self.iterations,
            self.residual,
            if self.converged {
                ""
            } else {
                ", NOT converged"
            }
        )
    }
}
