//! The pinion drive: torque-driven, or held near a reference speed by a
//! torsional spring-damper (docs/model.md sec. 3, the equations of motion
//! it adds a torque to).
//!
//! # Modes
//!
//! - `DriveMode::Torque` (0): the pinion torque is the input T1. This is the
//!   mode for co-simulation, where a motor model and a load model set the
//!   speeds through T1 and T2.
//! - `DriveMode::SpeedHeld` (1): for stand-alone runs and sweeps. The pinion
//!   torque is
//!
//!   T_p = T1 + k_d psi + c_d (w_ref - W)                                 (D1)
//!
//!   psi' = w_ref - W,  psi(t_0) = 0                                      (D2)
//!
//!   with w_ref the input `referenceSpeed` [rad/s], T1 acting as a
//!   feed-forward torque [N m], and W the rigid-body speed of the pair
//!   reduced to the pinion,
//!
//!   W = (J1 w1 + J2 (r1/r2) w2) / J_eff,  J_eff = J1 + J2 (r1/r2)^2.    (D3)
//!
//!   (D1, D2) are a torsional spring k_d [N m/rad] and damper c_d
//!   [N m s/rad] between the pair and a reference rotating at w_ref, i.e. a
//!   PI speed controller (k_d the integral gain, c_d the proportional one),
//!   so the mean speed error is zero in steady state whatever the load and
//!   the mesh losses.
//!
//! # Why the rigid-body speed W and not w1
//!
//! Multiplying eq. (10a) by 1/r1 and eq. (10b) by 1/r2 and adding removes
//! the mesh spring and the LOA damper: J_eff W' = T_p - T2 r1/r2 + (loss
//! torques of the tractions) (eq. D4). W is the rigid-body mode of the
//! pair, and the mesh force does not act on it. A drive on W therefore
//! neither damps nor stiffens the mesh mode whose damping the model is about
//! (a damper on w1 of the same c_d would add a LOA damping of order
//! c_d/(4 r1^2), for the example pair zeta ~ 4e-3, as much as the EHL film
//! itself). The pinion speed differs from W only by the mesh vibration,
//! w1 - W = J2 (r1/r2)^2 v / (r1 J_eff) (v the LOA relative velocity), whose
//! cycle mean is 0: the drive holds the cycle-mean pinion speed at w_ref.
//!
//! # Choosing k_d and c_d
//!
//! With (D4) the drive and the rigid pair form one mass-spring-damper:
//! natural frequency f_d = sqrt(k_d / J_eff) / (2 pi), damping ratio
//! zeta_d = c_d / (2 sqrt(k_d J_eff)). The parameters are f_d
//! (`driveFrequency`) and zeta_d (`driveDampingRatio`), and
//!
//!   k_d = J_eff (2 pi f_d)^2,  c_d = 2 zeta_d J_eff (2 pi f_d),          (D5)
//!
//! so that the same values give the same speed-hold dynamics for every gear
//! pair. Choose f_d
//! - well below the mesh frequency z1 w1/(2 pi) and the mesh natural
//!   frequency (kHz for steel gears), so that the drive torque is quasi-static
//!   for the mesh mode and does not follow the traction torque ripple at the
//!   mesh frequency: `DEFAULT_DRIVE_FREQUENCY` = 20 Hz is 1/83 of the
//!   example pair's mesh frequency at 2000 rpm (1667 Hz) and 1/200 of its
//!   natural frequency;
//! - high enough that the speed settles quickly after a start or a change of
//!   w_ref: the time constant 1/(zeta_d 2 pi f_d) is 11 ms at the defaults,
//!   so a 1 s run is at its reference after 5 % of it.
//!
//! zeta_d = 1/sqrt(2) (`DEFAULT_DRIVE_DAMPING_RATIO`, the second-order
//! Butterworth response: the fastest settling with 4.3 % overshoot on a step
//! of w_ref).

use crate::model::error::ParamError;
pub use crate::model::params::{
    DEFAULT_DRIVE_DAMPING_RATIO, DEFAULT_DRIVE_FREQUENCY, DriveMode, DriveParameters,
};
use std::f64::consts::PI;

/// The drive with its constants (D5) for one pair.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    pub mode: DriveMode,
    /// k_d [N m/rad].
    pub stiffness: f64,
    /// c_d [N m s/rad].
    pub damping: f64,
    /// J1 / J_eff and J2 (r1/r2) / J_eff: the weights of (D3) [-].
    weight1: f64,
    weight2: f64,
}

impl Drive {
    /// (D5) for the pair of inertias J1, J2 [kg m^2] and base radii r1, r2
    /// \[m\]. Errors name the parameter (f_d > 0 and finite, zeta_d >= 0 and
    /// finite).
    pub fn new(
        p: &DriveParameters,
        j1: f64,
        j2: f64,
        r1: f64,
        r2: f64,
    ) -> Result<Drive, ParamError> {
        if !(p.frequency > 0.0 && p.frequency.is_finite()) {
            return Err(ParamError {
                field: "driveFrequency",
                value: p.frequency,
                allowed: "a finite number > 0 Hz".into(),
            });
        }
        if !(p.damping_ratio >= 0.0 && p.damping_ratio.is_finite()) {
            return Err(ParamError {
                field: "driveDampingRatio",
                value: p.damping_ratio,
                allowed: "a finite number >= 0".into(),
            });
        }
        let ratio = r1 / r2;
        let j_eff = j1 + j2 * ratio * ratio;
        let omega = 2.0 * PI * p.frequency;
        Ok(Drive {
            mode: p.mode,
            stiffness: j_eff * omega * omega,
            damping: 2.0 * p.damping_ratio * j_eff * omega,
            weight1: j1 / j_eff,
            weight2: j2 * ratio / j_eff,
        })
    }

    /// The rigid-body speed W of (D3) [rad/s].
    #[inline(always)]
    pub fn rigid_body_speed(&self, w1: f64, w2: f64) -> f64 {
        self.weight1 * w1 + self.weight2 * w2
    }

    /// The time derivative of T_p (D1) \[N m/s\] at the same arguments, with
    /// the rates of the inputs T1 and w_ref and the angular accelerations
    /// of both gears: T1' + k_d (w_ref - W) + c_d (w_ref' - W'). Torque
    /// mode: T1'.
    #[allow(clippy::too_many_arguments)] // the arguments of `torque` and their rates, named
    pub fn torque_rate(
        &self,
        t1_rate: f64,
        reference_speed: f64,
        reference_rate: f64,
        w1: f64,
        w2: f64,
        w1_dot: f64,
        w2_dot: f64,
    ) -> f64 {
        match self.mode {
            DriveMode::Torque => t1_rate,
            DriveMode::SpeedHeld => {
                t1_rate
                    + self.stiffness * (reference_speed - self.rigid_body_speed(w1, w2))
                    + self.damping * (reference_rate - self.rigid_body_speed(w1_dot, w2_dot))
            }
        }
    }

    /// The pinion torque T_p (D1) [N m] and the twist rate psi' (D2)
    /// [rad/s] for the feed-forward torque T1 [N m], the reference speed
    /// w_ref \[rad/s\], the twist psi \[rad\] and the speeds w1, w2 \[rad/s\].
    /// Torque mode: (T1, 0).
    #[inline(always)]
    pub fn torque(
        &self,
        t1: f64,
        reference_speed: f64,
        twist: f64,
        w1: f64,
        w2: f64,
    ) -> (f64, f64) {
        match self.mode {
            DriveMode::Torque => (t1, 0.0),
            DriveMode::SpeedHeld => {
                let error = reference_speed - self.rigid_body_speed(w1, w2);
                (t1 + self.stiffness * twist + self.damping * error, error)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// (D5) inverted: sqrt(k_d/J_eff)/(2 pi) = f_d and c_d/(2 sqrt(k_d
    /// J_eff)) = zeta_d, to round-off (1e-12 relative).
    #[test]
    fn constants_give_the_requested_frequency_and_damping_ratio() {
        let (j1, j2, r1, r2) = (7.66e-3, 0.123, 0.035, 0.07);
        let p = DriveParameters {
            mode: DriveMode::SpeedHeld,
            frequency: 15.0,
            damping_ratio: 0.4,
        };
        let d = Drive::new(&p, j1, j2, r1, r2).unwrap();
        let j_eff = j1 + j2 * (r1 / r2).powi(2);
        let f = (d.stiffness / j_eff).sqrt() / (2.0 * PI);
        let z = d.damping / (2.0 * (d.stiffness * j_eff).sqrt());
        assert!((f - 15.0).abs() < 1e-12 * 15.0, "{f}");
        assert!((z - 0.4).abs() < 1e-12, "{z}");
        // A rigid rotation w2 = w1 r1/r2 has W = w1 (D3).
        let w = d.rigid_body_speed(100.0, 100.0 * r1 / r2);
        assert!((w - 100.0).abs() < 1e-12 * 100.0, "{w}");
    }

    #[test]
    fn bad_parameters_are_named() {
        let mut p = DriveParameters {
            frequency: 0.0,
            ..Default::default()
        };
        assert!(Drive::new(&p, 1.0, 1.0, 1.0, 1.0).unwrap_err().field == "driveFrequency");
        p.frequency = 10.0;
        p.damping_ratio = -1.0;
        assert!(Drive::new(&p, 1.0, 1.0, 1.0, 1.0).unwrap_err().field == "driveDampingRatio");
    }

    #[test]
    fn torque_mode_passes_t1_through() {
        let d = Drive::new(&DriveParameters::default(), 1.0, 1.0, 1.0, 1.0).unwrap();
        assert_eq!(d.torque(42.0, 100.0, 3.0, 0.0, 0.0), (42.0, 0.0));
    }
}
