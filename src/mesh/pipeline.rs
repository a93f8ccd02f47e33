//! The one initialization pipeline (docs/model.md secs. 2-5), used by the
//! co-simulation slave and the commands alike:
//!
//! 1. geometry: `GearPair::new`, once;
//! 2. load table: `gear::mesh_model` of that pair (load distribution, k_m,
//!    m_e, pitch Hertz pressure; damping fields zero);
//! 3. EHL pass: for the EHL damping models, one transient tooth pass at
//!    (nominalSpeed, start value of T1, the lubricant at oilTemperature);
//! 4. EHL fill: its D_n, F_sn, F_rn fill the table (`damping::fill_table`).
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
}

/// Runs the whole pipeline for `params`.
pub fn initialize(params: &ModelParameters) -> Result<Initialized, ModelError> {
    let params = &prepare(params)?;
    let gears = GearPair::new(params)?;
    let mut mesh = gear::mesh_model(&gears, params)?;
    let pass = if params.damping_model == DampingModel::ConstantZeta {
        None
    } else {
        let pass = ehl_pass(&gears, params, &mesh.table, &[])?;
        damping::fill_table(&mut mesh.table, &gears, &pass);
        Some(pass)
    };
    Ok(Initialized { gears, mesh, pass })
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
/// `params`, with the loads of `table` (the load table of stage 2) and film
/// snapshots at the positions `snapshot_at` \[m along the LOA\].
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
        params.nominal_speed,
        gears.normal_load(params.nominal_torque.abs()),
        &pass_options(params),
        snapshot_at,
    )?;
    Ok(pass)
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

/// The declared map range of `params` (speedMin .. oilTemperatureMax),
/// with the temperatures limited to those of a measured viscosity table
/// (`viscosityModel` 3), then widened to include the start values:
/// nominalSpeed (when > 0: a start from standstill uses the map's lowest
/// speed, `MapTracker`), the start value of T1 (its magnitude) and
/// oilTemperature.
pub fn map_range(params: &ModelParameters) -> Result<MapRange, ModelError> {
    let m = &params.map;
    let mut temperatures = (m.oil_temperature_min, m.oil_temperature_max);
    if let Some((lo, hi)) = LubricantModel::from_params(params)?.temperature_range() {
        temperatures = (temperatures.0.clamp(lo, hi), temperatures.1.clamp(lo, hi));
    }
    let declared = MapRange {
        speed: (m.speed_min, m.speed_max),
        torque: (m.torque_min, m.torque_max),
        oil_temperature: temperatures,
    };
    let speed = if params.nominal_speed.abs() > 0.0 {
        params.nominal_speed.abs()
    } else {
        m.speed_min
    };
    Ok(declared.including(speed, params.nominal_torque, params.oil_temperature))
}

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
    mesh.table = map.table_at(&start_point(params)).0;
    Ok((mesh, Some(map)))
}
