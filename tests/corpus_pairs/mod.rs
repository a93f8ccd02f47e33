//! The corpus of real gear pairs of the EHL damping (docs/corpus.md), shared
//! by `tests/corpus.rs` (default suite) and `examples/corpus.rs` (the
//! table of docs/corpus.md). Each pair as a user enters it through the
//! FMU's parameters: by z, m, alpha and the profile shifts (the diameters,
//! thicknesses and the centre distance derived by ISO 21771 from the basic
//! rack, docs/model.md sec. 4) or by the explicit dimensions of its source,
//! with `dampingModel = 2` and the map range left at its defaults (derived
//! from the start point, docs/fmu.md "Operating map").

use gearpair::gear::GearPair;
use gearpair::model::params::{DampingModel, ModelParameters, Relief, ReliefShape};

/// rpm -> rad/s.
pub const RPM: f64 = std::f64::consts::PI / 30.0;
/// 0 degC \[K\].
pub const CELSIUS: f64 = 273.15;

/// One pair of the corpus.
pub struct CorpusPair {
    pub name: &'static str,
    /// Where the data come from and what the pair stands for.
    pub source: &'static str,
    pub params: ModelParameters,
}

/// A pair by z, m, alpha = 20 deg, b and the profile shifts on the ISO 53
/// profile A basic rack (addendum 1, dedendum 1.25 module; the start value
/// 1.667 is the LK2011 example's deep root), with bores of half the
/// reference diameter (solid gear bodies of shaft-mounted gears;
/// the example's 50 mm bore does not fit small pinions), the start point
/// (rpm, N m, degC) and the EHL damping.
fn by_shift(
    (z1, z2): (i32, i32),
    module: f64,
    face_width: f64,
    (x1, x2): (f64, f64),
    (rpm, torque, oil_c): (f64, f64, f64),
) -> ModelParameters {
    ModelParameters {
        z1,
        z2,
        module,
        pressure_angle: 20.0_f64.to_radians(),
        face_width,
        dedendum_coefficient: 1.25,
        profile_shift1: x1,
        profile_shift2: x2,
        bore_diameter1: 0.5 * module * f64::from(z1),
        bore_diameter2: 0.5 * module * f64::from(z2),
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        oil_temperature: oil_c + CELSIUS,
        damping_model: DampingModel::EhlFull,
        ..ModelParameters::default()
    }
}

/// `p` with linear or parabolic tip relief `amount` \[m\] on the pinion
/// (from the HPSTC, where the pinion tip's double-contact zone starts) or
/// on the gear (from the LPSTC).
fn with_tip_relief(
    p: ModelParameters,
    amount: f64,
    on_gear: bool,
    shape: ReliefShape,
) -> ModelParameters {
    let g = GearPair::new(&p).expect("the pair's geometry");
    let mut out = p;
    if on_gear {
        out.tip_relief2 = Relief {
            amount,
            start_roll_angle: g.gear_roll_angle(g.lpstc),
            shape,
        };
    } else {
        out.tip_relief1 = Relief {
            amount,
            start_roll_angle: g.pinion_roll_angle(g.hpstc),
            shape,
        };
    }
    out
}

/// The corpus (docs/corpus.md).
pub fn pairs() -> Vec<CorpusPair> {
    let example = ModelParameters {
        damping_model: DampingModel::EhlFull,
        ..ModelParameters::default()
    };
    // The two stages of examples/two_stage_gearbox/OspSystemStructure.xml,
    // with its explicit dimensions (tips m (z + 2), roots m (z - 2.5)).
    let stage = |(z1, z2): (i32, i32), a: f64, (rpm, torque): (f64, f64)| ModelParameters {
        z1,
        z2,
        module: 3.0e-3,
        center_distance: a,
        outside_diameter1: 3.0e-3 * f64::from(z1 + 2),
        outside_diameter2: 3.0e-3 * f64::from(z2 + 2),
        root_diameter1: 3.0e-3 * (f64::from(z1) - 2.5),
        root_diameter2: 3.0e-3 * (f64::from(z2) - 2.5),
        nominal_speed: rpm * RPM,
        nominal_torque: torque,
        damping_model: DampingModel::EhlFull,
        ..ModelParameters::default()
    };
    // FZG type C (ISO 14635-1): z 16/24, m 4.5, b 14 mm, x 0.1817/0.1715,
    // tips 82.46/118.36 mm (the standard's dimensions), pinion at 2170 rpm
    // (the test speed for oils), load stage 9 (302 N m on the pinion); the
    // oil at 70 degC, inside the ATF data (the test's 90 degC is not).
    let fzg = ModelParameters {
        outside_diameter1: 82.46e-3,
        outside_diameter2: 118.36e-3,
        ..by_shift(
            (16, 24),
            4.5e-3,
            14.0e-3,
            (0.1817, 0.1715),
            (2170.0, 302.0, 70.0),
        )
    };
    // NASA Glenn's spur-gear fatigue test gears: 28/28, 8 diametral pitch
    // (m = 3.175 mm), 20 deg, b = 6.35 mm, a = 88.9 mm, 10 000 rpm; with
    // their linear tip relief of 13 um on both gears over the
    // double-contact zones.
    let nasa = with_tip_relief(
        with_tip_relief(
            by_shift(
                (28, 28),
                3.175e-3,
                6.35e-3,
                (0.0, 0.0),
                (10_000.0, 70.0, 60.0),
            ),
            13e-6,
            false,
            ReliefShape::Linear,
        ),
        13e-6,
        true,
        ReliefShape::Linear,
    );
    vec![
        CorpusPair {
            name: "LK2011 example",
            source: "Li and Kahraman 2011: 50/50, m 3, b 20 mm; 2000 rpm, 300 N m, 50 degC",
            params: example.clone(),
        },
        CorpusPair {
            name: "two-stage, stage 1",
            source: "examples/two_stage_gearbox.py: 25/50, m 3; 2000 rpm, 300 N m, 50 degC",
            params: stage((25, 50), 0.1125, (2000.0, 300.0)),
        },
        CorpusPair {
            name: "two-stage, stage 2",
            source: "examples/two_stage_gearbox.py: 30/60, m 3; 1000 rpm, 600 N m, 50 degC",
            params: stage((30, 60), 0.135, (1000.0, 600.0)),
        },
        CorpusPair {
            name: "23/47 shifted",
            source: "23/47, m 4, b 25 mm, x 0.3/-0.1; 1500 rpm, 150 N m, 50 degC",
            params: ModelParameters {
                bore_diameter1: 50.0e-3,
                bore_diameter2: 50.0e-3,
                ..by_shift(
                    (23, 47),
                    4.0e-3,
                    25.0e-3,
                    (0.3, -0.1),
                    (1500.0, 150.0, 50.0),
                )
            },
        },
        CorpusPair {
            name: "example, 10 um gear tip relief",
            source: "the example with 10 um linear tip relief on the gear from the LPSTC",
            params: with_tip_relief(example.clone(), 10e-6, true, ReliefShape::Linear),
        },
        CorpusPair {
            name: "example, 20 um pinion tip relief",
            source: "the example with 20 um parabolic tip relief on the pinion from the HPSTC",
            params: with_tip_relief(example.clone(), 20e-6, false, ReliefShape::Parabolic),
        },
        CorpusPair {
            name: "fine pitch m 1",
            source: "32/96, m 1, b 10 mm (instrument and small servo gearing); 3000 rpm, 8 N m, 60 degC",
            params: by_shift((32, 96), 1.0e-3, 10.0e-3, (0.0, 0.0), (3000.0, 8.0, 60.0)),
        },
        CorpusPair {
            name: "high ratio 1:5",
            source: "18/90, m 2.5, b 25 mm, x 0.3/0; 3000 rpm, 60 N m, 60 degC",
            params: by_shift((18, 90), 2.5e-3, 25.0e-3, (0.3, 0.0), (3000.0, 60.0, 60.0)),
        },
        CorpusPair {
            name: "heavy industrial m 8",
            source: "23/71, m 8, b 100 mm, x 0.2/0; 400 rpm, 6000 N m, 60 degC",
            params: by_shift(
                (23, 71),
                8.0e-3,
                100.0e-3,
                (0.2, 0.0),
                (400.0, 6000.0, 60.0),
            ),
        },
        CorpusPair {
            name: "FZG type C",
            source: "ISO 14635-1 test gear: 16/24, m 4.5, b 14 mm, x 0.1817/0.1715; 2170 rpm, 302 N m (load stage 9), 70 degC",
            params: fzg,
        },
        CorpusPair {
            name: "NASA test gear, relieved",
            source: "NASA Glenn fatigue test gear: 28/28, m 3.175, b 6.35 mm, 13 um tip relief on both; 10 000 rpm, 70 N m, 60 degC",
            params: nasa,
        },
    ]
}
