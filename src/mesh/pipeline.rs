//! The one initialization pipeline (docs/model.md secs. 2-5), used by the
//! co-simulation slave and the commands alike:
//!
//! 1. geometry: `GearPair::new`, once;
//! 2. load table: `gear::mesh_model` of that pair (load distribution, k_m,
//!    m_e, pitch Hertz pressure; damping fields zero);
//! 3. EHL pass: for the EHL damping models, one transient tooth pass at
//!    (abs(nominalSpeed), abs(start value of T1), the lubricant at
//!    oilTemperature) for the pinion-driven contact history, and one for
//!    the gear-driven history unless the pair is its own exchange
//!    (docs/damping.md, "Four quadrants");
//! 4. EHL fill: their D_n, F_sn, F_rn fill the table and the reverse table
//!    (`damping::fill_tables`).
//!
//! `initialize` runs all four; the stages are public for commands that stop
//! earlier or want snapshots of the pass (`gearpair profiles`). With the
//! constant damping model the EHL is skipped and the damping fields stay zero.
//!
//! `initialize_mapped` is the co-simulation's variant: for the EHL models
//! stage 3 is the operating map (`operating_map`, one pass per map node over
//! the declared range, which always includes the start values), and the
//! table of stage 4 is the map interpolated at the start values.

use super::damping::{self, DampingError, PassOptions, ToothPass};
use super::mixed::AsperityContact;
use super::operating_map::{MapOptions, MapRange, OperatingMap, OperatingPoint};
use crate::gear::{self, GearPair};
use crate::lubricant::{Lubricant, LubricantError, LubricantModel, table};
use crate::model::error::ModelError;
use crate::model::mesh_model::MeshModel;
use crate::model::mesh_table::MeshTable;
use crate::model::params::{DampingModel, ModelParameters};
use std::borrow::Cow;

/// The initialized model.
#[derive(Clone, Debug)]
pub struct Initialized {
    /// The gear pair of the parameters (stage 1).
    pub gears: GearPair,
    /// The mesh model; its table carries the EHL damping fields (stages 2, 4).
    pub mesh: MeshModel,
    /// The tooth pass that filled the table (stage 3; `None` for the constant
    /// damping model).
    pub pass: Option<ToothPass>,
    /// The gear-driven pass that filled the reverse table (`None` for the
    /// constant damping model and for a pair that is its own exchange, whose
    /// reverse table comes from `pass` read backwards).
    pub reverse_pass: Option<ToothPass>,
}

/// Runs the whole pipeline for `params`.
pub fn initialize(params: &ModelParameters) -> Result<Initialized, ModelError> {
    let params = &prepare(params)?;
    let gears = GearPair::new(params)?;
    let mut mesh = gear::mesh_model(&gears, params)?;
    let (pass, reverse_pass) = if params.damping_model == DampingModel::ConstantZeta {
        (None, None)
    } else {
        let pass = ehl_pass(&gears, params, &mesh.table, &[])?;
        let reverse_pass = ehl_reverse_pass(&gears, params, &mesh.table)?;
        let reverse = damping::fill_tables(
            &mut mesh.table,
            &gears,
            &pass,
            reverse_pass.as_ref().unwrap_or(&pass),
        );
        mesh.reverse_table = Some(reverse);
        (Some(pass), reverse_pass)
    };
    Ok(Initialized {
        gears,
        mesh,
        pass,
        reverse_pass,
    })
}

/// The first step of every entry point: the parameters checked as a whole
/// (`ModelParameters::validate`: every range, before anything is built) and
/// the viscosity table read once (`lubricant::table::with_table`, relative
/// to the working directory; the co-simulation slave reads it before, with
/// the FMU's resources folder, and the parameters then carry it).
pub fn prepare(params: &ModelParameters) -> Result<Cow<'_, ModelParameters>, ModelError> {
    params.validate()?;
    let (params, _notes) = table::with_table(params, None).map_err(LubricantError::from)?;
    Ok(params)
}

/// The pass options of `params` (EHL grid nodes, the asperity contact of
/// rough flanks; the defaults otherwise).
pub fn pass_options(params: &ModelParameters) -> PassOptions {
    PassOptions {
        ehl: PassOptions::ehl_options(params.ehl_nodes),
        asperity: AsperityContact::from_params(&params.surface),
        ..PassOptions::default()
    }
}

/// Stage 3: the transient tooth pass of `gears` at the operating point of
/// `params` (the magnitudes of nominalSpeed and T1), with the loads of
/// `table` (the load table of stage 2) and film snapshots at the positions
/// `snapshot_at` \[m along the LOA\].
pub fn ehl_pass(
    gears: &GearPair,
    params: &ModelParameters,
    table: &MeshTable,
    snapshot_at: &[f64],
) -> Result<ToothPass, ModelError> {
    require_start_torque(params)?;
    let lubricant = Lubricant::from_params(params)?;
    let pass = damping::tooth_pass(
        gears,
        table,
        &lubricant,
        params.nominal_speed.abs(),
        gears.normal_load(params.nominal_torque.abs()),
        &pass_options(params),
        snapshot_at,
    )?;
    Ok(pass)
}

/// Stage 3, the gear-driven contact history (docs/damping.md, "Four
/// quadrants"): `damping::reversed_tooth_pass` at the operating point of
/// `params` on the drive flanks' loads of `table`, or `None` when the pair
/// is its own exchange (`damping::is_own_exchange`: the pinion-driven pass
/// read backwards is the same).
pub fn ehl_reverse_pass(
    gears: &GearPair,
    params: &ModelParameters,
    table: &MeshTable,
) -> Result<Option<ToothPass>, ModelError> {
    require_start_torque(params)?;
    let torque = params.nominal_torque.abs();
    let reversed = crate::gear::load_distribution::build_reversed_mesh_table(
        gears,
        params,
        torque,
        params.mesh_samples,
    )?;
    if damping::is_own_exchange(gears, table, &reversed) {
        return Ok(None);
    }
    let lubricant = Lubricant::from_params(params)?;
    let pass = damping::reversed_tooth_pass(
        gears,
        &reversed,
        &lubricant,
        params.nominal_speed,
        gears.normal_load(torque),
        &pass_options(params),
    )?;
    Ok(Some(pass))
}

/// The EHL models build their tables at the start value of T1, which must
/// be nonzero (the pair loads and the pitch Hertz pressure scale with it).
fn require_start_torque(params: &ModelParameters) -> Result<(), ModelError> {
    if params.nominal_torque.abs() > 0.0 {
        return Ok(());
    }
    Err(DampingError::Parameter {
        field: "T1",
        value: params.nominal_torque,
        reason: "the EHL damping models (dampingModel 1, 2) build their tables at the start \
                 value of T1 [N m], which must be nonzero (or use dampingModel 0)"
            .into(),
    }
    .into())
}

/// Speed range of the map derived from the start point: speedMin and
/// speedMax left at 0 are these multiples of abs(nominalSpeed)
/// (docs/fmu.md, "Operating map"). A run-up from a quarter of the start
/// speed to twice it stays inside the map; for the example pair (2000 rpm)
/// it is the former fixed range 500-4000 rpm.
pub const DERIVED_SPEED_FACTORS: (f64, f64) = (0.25, 2.0);
/// Torque range derived from the start point: torqueMin and torqueMax left
/// at 0 are these multiples of abs(T1) (the example's 300 N m: 45-450 N m,
/// the former fixed range was 50-450 N m).
pub const DERIVED_TORQUE_FACTORS: (f64, f64) = (0.15, 1.5);
/// Oil temperature range derived from the start point: oilTemperatureMin
/// and oilTemperatureMax left at 0 are oilTemperature -/+ this \[K\]
/// (the example's 50 degC: 25-75 degC, the ATF data of LK2011 Table 2),
/// clipped to the lubricant data (`LubricantModel::data_temperature_range`).
pub const DERIVED_TEMPERATURE_SPAN: f64 = 25.0;
/// The speed range when there is no start speed to derive it from
/// (nominalSpeed = 0, a start from standstill) and speedMin/speedMax are
/// left at 0: the example's 500-4000 rpm. A pair that runs elsewhere should
/// set speedMin and speedMax (docs/fmu.md).
pub const STANDSTILL_SPEED_RANGE: (f64, f64) = (500.0 * RPM, 4000.0 * RPM);
/// rpm -> rad/s.
const RPM: f64 = std::f64::consts::PI / 30.0;

/// One bound of the map range: the user's value when set (> 0), else the
/// rule's (0 = derived).
fn bound(set: f64, derived: f64) -> f64 {
    if set > 0.0 { set } else { derived }
}

/// A range from two bounds of which either may be derived: a derived bound
/// that would cross the user's other bound takes its value (the user's
/// bounds win).
fn bounds((set_lo, set_hi): (f64, f64), (lo, hi): (f64, f64)) -> (f64, f64) {
    let (mut a, mut b) = (bound(set_lo, lo), bound(set_hi, hi));
    if a > b {
        if set_lo > 0.0 && set_hi <= 0.0 {
            b = a;
        } else if set_hi > 0.0 && set_lo <= 0.0 {
            a = b;
        }
    }
    (a, b)
}

/// The map range of `params` (docs/fmu.md, "Operating map"):
///
/// - each of speedMin .. oilTemperatureMax the user set (> 0) is taken as
///   it is; one left at 0 is derived from the start point: speed
///   `DERIVED_SPEED_FACTORS` x abs(nominalSpeed) (`STANDSTILL_SPEED_RANGE`
///   when nominalSpeed = 0), torque `DERIVED_TORQUE_FACTORS` x abs(T1),
///   oil temperature oilTemperature -/+ `DERIVED_TEMPERATURE_SPAN`;
/// - the temperatures are clipped to the lubricant data
///   (`LubricantModel::data_temperature_range`: the ATF's 25-75 degC, or a
///   measured table's range); an oilTemperature outside the data is an
///   error that names it and the data's range;
/// - then the range is widened to include the start values (nominalSpeed
///   when > 0, abs(T1), oilTemperature). `OperatingMap::build` collapses an
///   axis narrower than `operating_map::COLLAPSE_TOLERANCE` to one node.
pub fn map_range(params: &ModelParameters) -> Result<MapRange, ModelError> {
    let m = &params.map;
    let w = params.nominal_speed.abs();
    let t = params.nominal_torque.abs();
    let th = params.oil_temperature;
    let speed_rule = if w > 0.0 {
        (DERIVED_SPEED_FACTORS.0 * w, DERIVED_SPEED_FACTORS.1 * w)
    } else {
        STANDSTILL_SPEED_RANGE
    };
    let torque_rule = (DERIVED_TORQUE_FACTORS.0 * t, DERIVED_TORQUE_FACTORS.1 * t);
    let temperature_rule = (th - DERIVED_TEMPERATURE_SPAN, th + DERIVED_TEMPERATURE_SPAN);
    let mut temperatures = bounds(
        (m.oil_temperature_min, m.oil_temperature_max),
        temperature_rule,
    );
    if let Some((lo, hi)) = LubricantModel::from_params(params)?.data_temperature_range() {
        if !(th >= lo && th <= hi) {
            return Err(DampingError::Parameter {
                field: "oilTemperature",
                value: th,
                reason: format!(
                    "oilTemperature = {th} K ({:.2} degC) is outside the lubricant data, \
                     {lo} .. {hi} K ({:.2} .. {:.2} degC): set oilTemperature inside it, \
                     or give eta0, rho0, alpha1 and alpha2 (valid at any temperature), \
                     or a viscosity table that covers it (viscosityModel 3)",
                    th - CELSIUS,
                    lo - CELSIUS,
                    hi - CELSIUS
                ),
            }
            .into());
        }
        temperatures = (temperatures.0.clamp(lo, hi), temperatures.1.clamp(lo, hi));
    }
    let declared = MapRange {
        speed: bounds((m.speed_min, m.speed_max), speed_rule),
        torque: bounds((m.torque_min, m.torque_max), torque_rule),
        oil_temperature: temperatures,
    };
    let speed = if w > 0.0 { w } else { declared.speed.0 };
    Ok(declared.including(speed, params.nominal_torque, th))
}

/// 0 degC \[K\].
const CELSIUS: f64 = 273.15;

/// The start operating point of `params` (nominalSpeed, T1, oilTemperature).
pub fn start_point(params: &ModelParameters) -> OperatingPoint {
    OperatingPoint {
        speed: params.nominal_speed,
        torque: params.nominal_torque,
        oil_temperature: params.oil_temperature,
    }
}

/// Builds the operating map of `params` over `map_range(params)` with the
/// pass options of `params` (deterministic: bit-identical for any thread
/// count, so a restored FMU state rebuilds the same map).
pub fn build_map(params: &ModelParameters) -> Result<OperatingMap, ModelError> {
    let params = &prepare(params)?;
    require_start_torque(params)?;
    let options = MapOptions {
        pass: pass_options(params),
        ..MapOptions::default()
    };
    Ok(OperatingMap::build(params, &map_range(params)?, &options)?)
}

/// Whether `params` take the EHL damping from the operating map (the EHL
/// damping models; the constant-zeta model has no film).
pub fn uses_map(params: &ModelParameters) -> bool {
    params.damping_model != DampingModel::ConstantZeta
}

/// The co-simulation's pipeline (module docs): the mesh model with its table
/// at the start values and, for the EHL models, the operating map.
pub fn initialize_mapped(
    params: &ModelParameters,
) -> Result<(MeshModel, Option<OperatingMap>), ModelError> {
    let params = &prepare(params)?;
    let gears = GearPair::new(params)?;
    let mut mesh = gear::mesh_model(&gears, params)?;
    if !uses_map(params) {
        return Ok((mesh, None));
    }
    let map = build_map(params)?;
    let (table, reverse, _) = map.tables_at(&start_point(params));
    mesh.table = table;
    mesh.reverse_table = Some(reverse);
    Ok((mesh, Some(map)))
}
