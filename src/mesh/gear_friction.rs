//! Published empirical friction and loss formulas for spur gears, the
//! independent estimates `gearpair efficiency` and the tests set beside the
//! model's own friction (docs/efficiency.md, "Against published formulas").
//! Each is a plausibility band with its own validity, not a reference the
//! model must equal.
//!
//! - **ISO/TR 14179-2** (Niemann's gear loss factor, Ohlendorf; the mean
//!   friction coefficient of Schlenk), [`gear_loss_factor`] and
//!   [`iso_mean_friction`]: P_loss = mu_mz H_V P_in.
//! - **Xu, Kahraman, Anderson and Maddock 2007** (J. Mech. Des. 129:58-68),
//!   [`xu_kahraman_friction`]: a regression of their thermal mixed-EHL
//!   model's friction, fitted for a 75W90 gear oil.
//! - **Benedict and Kelley 1961** (ASLE Trans. 4:59-70), [`benedict_kelley_friction`]:
//!   a fit to disk-machine tests with mineral oils.
//! - **Blok's flash temperature** (Blok 1937), [`flash_temperature`]: the
//!   temperature rise of the flanks in the contact from the friction heat,
//!   the size of the thermal effect the isothermal model leaves out.
//!
//! Inputs are SI; each function converts to the units its source is fitted
//! in.

/// 1 GPa \[Pa\].
const GIGAPASCAL: f64 = 1.0e9;
/// 1 mPa s \[Pa s\] (= 1 cP).
const MILLIPASCAL_SECOND: f64 = 1.0e-3;
/// 1 um \[m\].
const MICROMETRE: f64 = 1.0e-6;
/// 1 mm \[m\].
const MILLIMETRE: f64 = 1.0e-3;
/// Metres per inch.
const INCH: f64 = 0.0254;
/// Newtons per pound-force.
const POUND_FORCE: f64 = 4.448_221_615_260_5;

/// Niemann's gear loss factor H_V of ISO/TR 14179-2 (after Ohlendorf) [-]:
///
/// ```text
/// H_V = pi (u + 1) / (z1 u cos(beta_b)) (1 - eps_alpha + eps_1^2 + eps_2^2)
/// ```
///
/// u = z2/z1, beta_b the base helix angle (0 for spur gears), eps_alpha the
/// transverse contact ratio, eps_1, eps_2 the addendum contact ratios of
/// pinion and gear (recess and approach path over the base pitch). The
/// power lost in the mesh is mu_mz H_V P_in for a constant friction
/// coefficient mu_mz along the path (H_V is the mean over the path of the
/// sliding speed times the load, over the pitch-line speed times the
/// tangential force). Example pair (50/50, eps_alpha 1.7547, eps_1 = eps_2
/// = 0.8773): H_V = 0.0986 (docs/validation.md, "Mixed lubrication").
pub fn gear_loss_factor(
    z1: f64,
    z2: f64,
    base_helix_angle: f64,
    contact_ratio: f64,
    addendum_ratio1: f64,
    addendum_ratio2: f64,
) -> f64 {
    let u = z2 / z1;
    std::f64::consts::PI * (u + 1.0) / (z1 * u * base_helix_angle.cos())
        * (1.0 - contact_ratio
            + addendum_ratio1 * addendum_ratio1
            + addendum_ratio2 * addendum_ratio2)
}

/// The inputs of Schlenk's mean friction coefficient (ISO/TR 14179-2), SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IsoFrictionInputs {
    /// Transverse tangential force on the base circle per unit face width,
    /// F_bt/b \[N/m\] (T1/(r_b1 b) for spur gears).
    pub load_per_width: f64,
    /// Sum of the tangential speeds at the pitch point, v_sum,C = 2 v_t
    /// sin(alpha_wt) \[m/s\] (u1 + u2 there).
    pub sum_speed: f64,
    /// Reduced radius of curvature at the pitch point, rho_C \[m\].
    pub reduced_radius: f64,
    /// Dynamic viscosity of the oil at the oil temperature \[Pa s\].
    pub viscosity: f64,
    /// Mean arithmetic roughness of the flanks, Ra = (Ra1 + Ra2)/2 \[m\].
    pub mean_roughness: f64,
    /// Lubricant factor X_L [-]: 1.0 mineral oil (the other values of the
    /// technical report, 0.8 polyalphaolefin, 0.7 non-water-soluble and 0.6
    /// water-soluble polyglycol, are recollections, not checked).
    pub lubricant_factor: f64,
}

/// Schlenk's mean friction coefficient of the mesh, as in ISO/TR 14179-2
/// (checked in source: the FEUP gear code GEARpie, `CONTACT.py`):
///
/// ```text
/// mu_mz = 0.048 ((F_bt/b) / (v_sum,C rho_C))^0.2 eta_oil^-0.05 Ra^0.25 X_L
/// ```
///
/// with F_bt/b in N/mm, v_sum,C in m/s, rho_C in mm, eta_oil in mPa s and
/// Ra in um. Fitted to FZG gear-loss measurements of ground case-carburised
/// gears with mineral oils in mixed to full-film lubrication; Ra = 0 gives
/// 0 (the formula is not meant for polished flanks).
pub fn iso_mean_friction(i: &IsoFrictionInputs) -> f64 {
    let load = i.load_per_width * MILLIMETRE; // N/mm
    let rho = i.reduced_radius / MILLIMETRE; // mm
    let eta = i.viscosity / MILLIPASCAL_SECOND; // mPa s
    let ra = i.mean_roughness / MICROMETRE; // um
    0.048
        * (load / (i.sum_speed * rho)).powf(0.2)
        * eta.powf(-0.05)
        * ra.powf(0.25)
        * i.lubricant_factor
}

/// The coefficients b1..b9 of the friction regression of Xu, Kahraman,
/// Anderson and Maddock 2007 (as quoted in the issue that asked for this
/// check; their paper was not available to the project).
pub const XU_KAHRAMAN_COEFFICIENTS: [f64; 9] = [
    -8.916465, 1.03303, 1.036077, -0.354068, 2.812084, -0.100601, 0.752755, -0.390958, 0.620305,
];

/// The friction coefficient of the regression of Xu, Kahraman et al. 2007:
///
/// ```text
/// mu = exp(f) Ph^b2 |SR|^b3 Ve^b6 nu0^b7 R^b8
/// f = b1 + b4 |SR| Ph log10(nu0) + b5 exp(-|SR| Ph log10(nu0)) + b9 exp(S)
/// ```
///
/// Ph the Hertz pressure in GPa, SR = (u1 - u2)/u_r the slide-to-roll
/// ratio, Ve the entrainment speed in m/s (taken as u_r = (u1 + u2)/2, the
/// crate's definition), nu0 the oil's dynamic viscosity in mPa s, R the
/// reduced radius in m, S the composite RMS roughness in um (the paper's
/// roughness measure taken as sqrt(Rq1^2 + Rq2^2); not checked). Fitted to
/// their own thermal mixed-EHL predictions for a 75W90 gear oil; 0 at
/// pure rolling (SR = 0). Check value (docs/validation.md): SR 0.3,
/// Ph 1.5 GPa, nu0 10.6 mPa s, S 0.1 um, Ve 10 m/s, R 0.01 m: mu = 0.0165.
pub fn xu_kahraman_friction(
    hertz_pressure: f64,
    slide_to_roll: f64,
    entrainment_speed: f64,
    viscosity: f64,
    reduced_radius: f64,
    roughness: f64,
) -> f64 {
    let b = XU_KAHRAMAN_COEFFICIENTS;
    let ph = hertz_pressure / GIGAPASCAL;
    let sr = slide_to_roll.abs();
    let nu0 = viscosity / MILLIPASCAL_SECOND;
    let s = roughness / MICROMETRE;
    let group = sr * ph * nu0.log10();
    let f = b[0] + b[3] * group + b[4] * (-group).exp() + b[8] * s.exp();
    f.exp()
        * ph.powf(b[1])
        * sr.powf(b[2])
        * entrainment_speed.powf(b[5])
        * nu0.powf(b[6])
        * reduced_radius.powf(b[7])
}

/// The friction coefficient of Benedict and Kelley 1961, in the form
/// quoted by Anderson and Loewenthal (NASA technical reports on spur-gear
/// efficiency, 1980s; not checked against the original):
///
/// ```text
/// mu = 0.0127 C_R log10( 3.17e8 w / (eta0 V_s V_t^2) ),   C_R = 50/(50 - S)
/// ```
///
/// w the load per unit face width in lb/in, eta0 the oil's viscosity in cP,
/// V_s = abs(u1 - u2) the sliding and V_t = u1 + u2 the sum speed in in/s,
/// S the mean roughness in microinches (`mean_roughness`, SI). From
/// disk-machine tests with mineral oils; it diverges where the sliding
/// speed vanishes (the pitch point) and is meant away from it. Returns 0
/// for V_s = 0.
pub fn benedict_kelley_friction(
    load_per_width: f64,
    sliding_speed: f64,
    sum_speed: f64,
    viscosity: f64,
    mean_roughness: f64,
) -> f64 {
    let vs = sliding_speed.abs() / INCH;
    if !(vs > 0.0) {
        return 0.0;
    }
    let vt = sum_speed / INCH;
    let w = load_per_width * INCH / POUND_FORCE;
    let eta = viscosity / MILLIPASCAL_SECOND;
    let microinch = mean_roughness / (INCH * 1.0e-6);
    let c_r = 50.0 / (50.0 - microinch);
    0.0127 * c_r * (3.17e8 * w / (eta * vs * vt * vt)).log10()
}

/// Thermal effusivity sqrt(k rho c) of gear steel \[W s^0.5/(m^2 K)\]:
/// k = 46 W/(m K), rho = 7850 kg/m^3, c = 470 J/(kg K) (typical of
/// case-hardening steels; 16MnCr5 data sheets give k 40-46 W/(m K)).
pub const STEEL_EFFUSIVITY: f64 = 13_028.0;

/// Blok's flash temperature of a line contact \[K\] (Blok, Proc. General
/// Discussion on Lubrication, IMechE 1937; the form of the gear-scuffing
/// literature, e.g. ISO/TR 13989-1's basis), for two bodies of the same
/// effusivity `effusivity` sqrt(k rho c) at high Peclet number:
///
/// ```text
/// dT_fl = 1.11 mu w |sqrt(u1) - sqrt(u2)| / (effusivity sqrt(b))
/// ```
///
/// mu the local friction coefficient, w the load per unit length \[N/m\],
/// b the Hertz half-width \[m\], u1, u2 the surface speeds \[m/s\]; the
/// factor 1.11 is that of a semi-elliptical (Hertz) heat source. The
/// maximum flank temperature rise over the bulk temperature.
pub fn flash_temperature(
    friction: f64,
    load_per_length: f64,
    half_width: f64,
    speeds: (f64, f64),
    effusivity: f64,
) -> f64 {
    if !(half_width > 0.0) {
        return 0.0;
    }
    let (u1, u2) = speeds;
    1.11 * friction * load_per_length * (u1.abs().sqrt() - u2.abs().sqrt()).abs()
        / (effusivity * half_width.sqrt())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// docs/validation.md "Mixed lubrication": H_V = 0.0986 for the example
    /// pair (4 digits).
    #[test]
    fn loss_factor_of_the_example() {
        let hv = gear_loss_factor(50.0, 50.0, 0.0, 1.7547, 0.8773, 0.8773);
        assert!((hv - 0.0986).abs() < 5e-5, "H_V = {hv}");
    }

    /// docs/validation.md "Mixed lubrication": mu = 0.0165 (3 digits).
    #[test]
    fn xu_kahraman_check_value() {
        let mu = xu_kahraman_friction(1.5e9, 0.3, 10.0, 10.6e-3, 0.01, 0.1e-6);
        assert!((mu - 0.0165).abs() < 5e-5, "mu = {mu}");
    }
}
