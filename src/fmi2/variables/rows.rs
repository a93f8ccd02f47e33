//! The rows of the variable table that are not parameters: the inputs, the
//! calculated parameters and the outputs (the parameters are the core's
//! specification, `model::param_spec`). Append new rows at the end of their
//! group.

use super::{Access, Variable};
use crate::model::param_spec::unit::{DEG, M, MM, MPA, NONE, PA, RAD, UM};
use crate::model::param_spec::{OIL_TEMPERATURE, Range};

macro_rules! input {
    ($name:literal, $field:ident, $desc:literal) => {
        input!($name, $field, Some("N.m"), NONE, $desc)
    };
    ($name:literal, $field:ident, $unit:expr, $display:expr, $desc:literal) => {
        Variable {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            range: None,
            access: Access::InputReal {
                get: |i| i.$field,
                set: |i, v| {
                    i.$field = v;
                    Ok(())
                },
                field: |i| &mut i.$field,
            },
        }
    };
}

macro_rules! calculated {
    ($name:literal, $($field:ident).+, $unit:expr, $display:expr, $desc:literal) => {
        Variable {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            range: None,
            access: Access::CalculatedReal(|c| c.$($field).+),
        }
    };
}

macro_rules! output {
    ($name:literal, $field:ident, $unit:expr, $display:expr, $desc:literal) => {
        Variable {
            name: $name,
            description: $desc,
            unit: $unit,
            display_unit: $display,
            range: None,
            access: Access::OutputReal(|o| o.$field),
        }
    };
}

macro_rules! output_integer {
    ($name:literal, $field:ident, $desc:literal) => {
        Variable {
            name: $name,
            description: $desc,
            unit: None,
            display_unit: None,
            range: None,
            access: Access::OutputInteger(|o| o.$field),
        }
    };
}

/// The inputs (value references 0 and 1).
pub static INPUTS: &[Variable] = &[
    input!(
        "T1",
        t1,
        "Torque applied to the pinion (driving). Its value at initialization is the nominal torque at which the mesh tables are built"
    ),
    input!(
        "T2",
        t2,
        "Torque applied to the gear (load); the start value T1 z2/z1 balances T1. With loadMode 1 the shaft's torque at the start (psi_0 = T2 / shaftStiffness), not applied afterwards"
    ),
    input!(
        "referenceSpeed",
        reference_speed,
        Some("rad/s"),
        Some("rpm"),
        "Reference speed of the speed-held drive (driveMode 1); start = nominalSpeed's start value: set it with nominalSpeed"
    ),
    input!(
        "flangeAngle",
        flange_angle,
        RAD,
        DEG,
        "Absolute angle since the start of the flange at the far end of the gear's shaft (loadMode 1), e.g. the next stage's phi1"
    ),
    input!(
        "flangeSpeed",
        flange_speed,
        Some("rad/s"),
        Some("rpm"),
        "Speed of the flange at the far end of the gear's shaft (loadMode 1), e.g. the next stage's omega1"
    ),
    Variable {
        name: "oilTemperature",
        description: "Oil temperature, 173.15 K (-100 degC) to 673.15 K (400 degC). Its value at initialization selects the lubricant data (ATF table, LK2011 Table 2) the tables are built with; during the run the EHL damping follows it through the operating map (oilTemperatureMin..oilTemperatureMax)",
        unit: Some("K"),
        display_unit: Some("degC"),
        range: Some(Range::Real(OIL_TEMPERATURE)),
        access: Access::InputReal {
            get: |i| i.oil_temperature,
            set: |i, v| {
                i.oil_temperature = OIL_TEMPERATURE.check(v, "oilTemperature", Some("K"))?;
                Ok(())
            },
            field: |i| &mut i.oil_temperature,
        },
    },
];

/// The calculated parameters, known after initialization.
pub static CALCULATED: &[Variable] = &[
    calculated!(
        "contactRatio",
        contact_ratio,
        NONE,
        NONE,
        "Transverse contact ratio"
    ),
    calculated!("basePitch", base_pitch, M, MM, "Base pitch"),
    calculated!(
        "backlash",
        backlash,
        M,
        UM,
        "Backlash 2b along the line of action"
    ),
    calculated!(
        "pitchHertzPressure",
        pitch_hertz_pressure,
        PA,
        MPA,
        "Hertzian pressure at the pitch point at the nominal torque, single-pair zone"
    ),
    calculated!(
        "meanMeshStiffness",
        mean_mesh_stiffness,
        Some("N/m"),
        Some("N/um"),
        "Mean mesh stiffness k_m over one mesh cycle"
    ),
    calculated!(
        "equivalentMass",
        equivalent_mass,
        Some("kg"),
        NONE,
        "Equivalent mass m_e of the pair along the line of action"
    ),
    calculated!(
        "naturalFrequency",
        natural_frequency,
        Some("Hz"),
        NONE,
        "Natural frequency sqrt(k_m/m_e)/(2 pi)"
    ),
    calculated!(
        "zetaMean",
        zeta_mean,
        NONE,
        NONE,
        "Mean damping ratio over one mesh cycle at the start values (nominalSpeed, T1, oilTemperature), zetaAdditional included"
    ),
    calculated!(
        "zetaMax",
        zeta_max,
        NONE,
        NONE,
        "Largest damping ratio over one mesh cycle at the nominal operating point"
    ),
    calculated!(
        "zetaMin",
        zeta_min,
        NONE,
        NONE,
        "Smallest damping ratio over one mesh cycle at the nominal operating point"
    ),
    calculated!(
        "inertia1",
        inertia1,
        Some("kg.m2"),
        NONE,
        "Polar inertia of the pinion in use: J1 if set (> 0), else calculated from the geometry (steel disk from the bore to the standard pitch circle m z1, face width)"
    ),
    calculated!(
        "inertia2",
        inertia2,
        Some("kg.m2"),
        NONE,
        "Polar inertia of the gear in use: J2 if set (> 0), else calculated from the geometry (steel disk from the bore to the standard pitch circle m z2, face width)"
    ),
    calculated!(
        "driveStiffness",
        drive_stiffness,
        Some("N.m/rad"),
        NONE,
        "Spring k_d of the speed-held drive, J_eff (2 pi driveFrequency)^2"
    ),
    calculated!(
        "driveDamping",
        drive_damping,
        Some("N.m.s/rad"),
        NONE,
        "Damper c_d of the speed-held drive, 2 driveDampingRatio J_eff 2 pi driveFrequency"
    ),
    calculated!(
        "tipDiameter1",
        geometry.tip_diameter1,
        M,
        MM,
        "Tip diameter of the pinion in use: outsideDiameter1 if set, else derived from the basic rack, d1 + 2 m (addendumCoefficient + profileShift1) + 2 k m (tip shortening k m <= 0 keeping the bottom clearance, tipAlteration)"
    ),
    calculated!(
        "tipDiameter2",
        geometry.tip_diameter2,
        M,
        MM,
        "Tip diameter of the gear in use: outsideDiameter2 if set, else derived from the basic rack, d2 + 2 m (addendumCoefficient + profileShift2) + 2 k m (tip shortening k m <= 0 keeping the bottom clearance, tipAlteration)"
    ),
    calculated!(
        "rootDiameterInUse1",
        geometry.root_diameter1,
        M,
        MM,
        "Root diameter of the pinion in use: rootDiameter1 if set, else d1 - 2 m (dedendumCoefficient - profileShift1)"
    ),
    calculated!(
        "rootDiameterInUse2",
        geometry.root_diameter2,
        M,
        MM,
        "Root diameter of the gear in use: rootDiameter2 if set, else d2 - 2 m (dedendumCoefficient - profileShift2)"
    ),
    calculated!(
        "toothThicknessInUse1",
        geometry.tooth_thickness1,
        M,
        MM,
        "Circular tooth thickness of the pinion at the reference circle in use: toothThickness1 if set, else m (pi/2 + 2 profileShift1 tan(alpha)) - toothThicknessAllowance1"
    ),
    calculated!(
        "toothThicknessInUse2",
        geometry.tooth_thickness2,
        M,
        MM,
        "Circular tooth thickness of the gear at the reference circle in use: toothThickness2 if set, else m (pi/2 + 2 profileShift2 tan(alpha)) - toothThicknessAllowance2"
    ),
    calculated!(
        "centerDistanceInUse",
        geometry.center_distance,
        M,
        MM,
        "Centre distance in use: centerDistance if set, else the zero-backlash centre distance of the profile shifts, m (z1 + z2)/2 cos(alpha)/cos(alpha_w) with inv(alpha_w) = inv(alpha) + 2 tan(alpha) (x1 + x2)/(z1 + z2)"
    ),
    calculated!(
        "workingPressureAngle",
        geometry.working_pressure_angle,
        RAD,
        DEG,
        "Working pressure angle alpha_w at the centre distance in use, cos(alpha_w) = (r_b1 + r_b2)/a"
    ),
    calculated!(
        "tipAlteration",
        geometry.tip_alteration,
        M,
        MM,
        "Tip alteration k m of the derived tips: a - m (z1 + z2)/2 - (x1 + x2) m when negative (the tip shortening that keeps the basic rack's bottom clearance), else 0"
    ),
    calculated!(
        "referenceDiameter1",
        geometry.reference_diameter1,
        M,
        MM,
        "Reference diameter of the pinion, z1 m"
    ),
    calculated!(
        "referenceDiameter2",
        geometry.reference_diameter2,
        M,
        MM,
        "Reference diameter of the gear, z2 m"
    ),
    calculated!(
        "baseDiameter1",
        geometry.base_diameter1,
        M,
        MM,
        "Base diameter of the pinion, z1 m cos(alpha)"
    ),
    calculated!(
        "baseDiameter2",
        geometry.base_diameter2,
        M,
        MM,
        "Base diameter of the gear, z2 m cos(alpha)"
    ),
    calculated!(
        "tipThickness1",
        geometry.tip_thickness1,
        M,
        MM,
        "Tooth thickness of the pinion at its tip circle (a warning below 0.2 module)"
    ),
    calculated!(
        "tipThickness2",
        geometry.tip_thickness2,
        M,
        MM,
        "Tooth thickness of the gear at its tip circle (a warning below 0.2 module)"
    ),
    calculated!(
        "formDiameter1",
        geometry.form_diameter1,
        M,
        MM,
        "Form diameter of the pinion: where the involute generated by the rack cutter (toolTipRadius1) starts"
    ),
    calculated!(
        "formDiameter2",
        geometry.form_diameter2,
        M,
        MM,
        "Form diameter of the gear: where the involute generated by the rack cutter (toolTipRadius2) starts"
    ),
    calculated!(
        "spanTeeth1",
        geometry.span_teeth1,
        NONE,
        NONE,
        "Number of teeth k of the span measurement of the pinion (ISO 21771: anvils touching at the diameter d1 + 2 x1 m)"
    ),
    calculated!(
        "spanTeeth2",
        geometry.span_teeth2,
        NONE,
        NONE,
        "Number of teeth k of the span measurement of the gear (ISO 21771: anvils touching at the diameter d2 + 2 x2 m)"
    ),
    calculated!(
        "spanMeasurement1",
        geometry.span_measurement1,
        M,
        MM,
        "Span measurement (base tangent length) W_k of the pinion over spanTeeth1 teeth, with the tooth thickness in use: (k - 1) pi m cos(alpha) + d_b1 (s1/d1 + inv(alpha))"
    ),
    calculated!(
        "spanMeasurement2",
        geometry.span_measurement2,
        M,
        MM,
        "Span measurement (base tangent length) W_k of the gear over spanTeeth2 teeth, with the tooth thickness in use: (k - 1) pi m cos(alpha) + d_b2 (s2/d2 + inv(alpha))"
    ),
    calculated!(
        "stableCommunicationStep",
        stable_communication_step,
        Some("s"),
        Some("ms"),
        "Largest communication step at which the explicit coupling of the gear's shaft (loadMode 1: flangeAngle, flangeSpeed in, loadTorque out) stays stable, 2 shaftDamping / shaftStiffness (a far-end inertia of at least 0.1 of this pair's at the gear and a shaft damping ratio up to 0.1; docs/drivetrain.md)"
    ),
];

/// The outputs.
pub static OUTPUTS: &[Variable] = &[
    output!(
        "omega1",
        omega1,
        Some("rad/s"),
        Some("rpm"),
        "Absolute speed of the pinion"
    ),
    output!(
        "omega2",
        omega2,
        Some("rad/s"),
        Some("rpm"),
        "Absolute speed of the gear"
    ),
    output!(
        "theta1",
        theta1,
        RAD,
        DEG,
        "Alternating rotation of the pinion"
    ),
    output!(
        "theta2",
        theta2,
        RAD,
        DEG,
        "Alternating rotation of the gear"
    ),
    output!(
        "dte",
        dte,
        M,
        UM,
        "Dynamic transmission error r1 theta1 - r2 theta2 along the line of action, with the backlash offset: b + ste + meshDeflection in drive-side contact (loadedTransmissionError removes b)"
    ),
    output!(
        "meshDeflection",
        mesh_deflection,
        M,
        UM,
        "Mesh deflection delta of LK2011 eq. (2)"
    ),
    output!(
        "meshForce",
        mesh_force,
        Some("N"),
        NONE,
        "Dynamic mesh force along the line of action (spring + damper)"
    ),
    output!(
        "meshStiffness",
        mesh_stiffness,
        Some("N/m"),
        Some("N/um"),
        "Mesh stiffness k(t)"
    ),
    output!(
        "ste",
        ste,
        M,
        UM,
        "Unloaded geometric static transmission error e(t) of the profiles along the line of action (tip and root relief, pitch and profile errors; 0 for unmodified teeth); the loaded error is loadedTransmissionError"
    ),
    output!(
        "meshDamping",
        mesh_damping,
        Some("N.s/m"),
        NONE,
        "Mesh damping, the sum of D_n(t) over the pairs in contact (EHL models: from the operating map at the current operating point), plus the zetaAdditional dashpot as its eq. (14) equivalent"
    ),
    output!(
        "zeta",
        zeta,
        NONE,
        NONE,
        "Damping ratio of LK2011 eq. (14) at the current operating point, plus zetaAdditional"
    ),
    output!(
        "rollAngle",
        roll_angle,
        RAD,
        DEG,
        "Pinion roll angle of the current mesh position"
    ),
    output_integer!(
        "toothPairs",
        tooth_pairs,
        "Number of tooth pairs in contact"
    ),
    output_integer!(
        "contactState",
        contact_state,
        "Contact state: 1 drive side, 0 separated, -1 back side"
    ),
    output!(
        "frictionForce",
        friction_force,
        Some("N"),
        NONE,
        "Sum of the friction forces of the pairs in contact"
    ),
    output!(
        "meshPowerLoss",
        mesh_power_loss,
        Some("W"),
        NONE,
        "Power dissipated in the mesh"
    ),
    output!(
        "centralFilm",
        central_film,
        M,
        UM,
        "Central film thickness of the most loaded pair"
    ),
    output!(
        "maxEffectiveViscosity",
        max_effective_viscosity,
        Some("Pa.s"),
        NONE,
        "Largest effective viscosity over the pairs in contact"
    ),
    output!(
        "phi1",
        phi1,
        RAD,
        NONE,
        "Absolute rotation angle of the pinion since the start (0 at the start)"
    ),
    output!(
        "phi2",
        phi2,
        RAD,
        NONE,
        "Absolute rotation angle of the gear since the start (0 at the start)"
    ),
    output!(
        "angularAcceleration1",
        angular_acceleration1,
        Some("rad/s2"),
        NONE,
        "Angular acceleration of the pinion"
    ),
    output!(
        "angularAcceleration2",
        angular_acceleration2,
        Some("rad/s2"),
        NONE,
        "Angular acceleration of the gear"
    ),
    output!(
        "driveTorque",
        drive_torque,
        Some("N.m"),
        NONE,
        "Torque applied to the pinion: T1 (driveMode 0), or T1 plus the speed-held drive's spring-damper torque (driveMode 1)"
    ),
    output!(
        "loadTorque",
        load_torque,
        Some("N.m"),
        NONE,
        "Load torque on the gear: T2 (loadMode 0), or the shaft torque (loadMode 1), the next stage's T1"
    ),
    output!(
        "peakMeshForce",
        peak_mesh_force,
        Some("N"),
        NONE,
        "Largest |meshForce| since the start, over every internal step (compare with the tooth-strength limit of the overload log)"
    ),
    output_integer!(
        "overload",
        overload,
        "1 while the last step was overloaded (mesh force or input torque beyond the tooth strength: pitch Hertz pressure 2.5 GPa), else 0; information, not an error"
    ),
    output_integer!(
        "overloadCount",
        overload_count,
        "Number of overload episodes (runs of overloaded steps) since the start"
    ),
    output!(
        "driveWork",
        drive_work,
        Some("J"),
        NONE,
        "Work of driveTorque on the pinion since the start (its change over a window / the window = the exact mean input power)"
    ),
    output!(
        "loadWork",
        load_work,
        Some("J"),
        NONE,
        "Work of loadTorque on the gear since the start (the exact mean output power over a window, as driveWork)"
    ),
    output!(
        "meshLossEnergy",
        mesh_loss_energy,
        Some("J"),
        NONE,
        "Energy dissipated in the mesh since the start, the integral of meshPowerLoss"
    ),
    output!(
        "filmParameter",
        film_parameter,
        NONE,
        NONE,
        "Film parameter lambda = central film / composite roughness sqrt(roughness1^2 + roughness2^2) at the most loaded contact (1000 for smooth flanks and while the teeth are apart)"
    ),
    output!(
        "asperityLoadShare",
        asperity_load_share,
        NONE,
        NONE,
        "Share of the mesh normal force carried by asperity contact (Greenwood-Tripp load sharing; 0 for smooth flanks)"
    ),
    output!(
        "frictionCoefficient",
        friction_coefficient,
        NONE,
        NONE,
        "Mesh friction force / mesh normal force: sum over the pairs of abs(F_sn) (film and boundary friction) over the sum of their normal loads"
    ),
    output!(
        "loadedTransmissionError",
        loaded_transmission_error,
        M,
        UM,
        "Loaded transmission error along the line of action, dte - b: 0 where the drive flanks of rigid, unmodified teeth touch; positive when the gear lags the pinion (the mesh deflection plus ste in drive-side contact); in back-side contact the backlash 2b less the deflection, negative"
    ),
];
