//! The serialized FMU state: the instance's part (FMI state, experiment
//! times) plus the slave's record, in the one envelope of
//! `model::envelope` (kind `FmuState`, keyed by the GUID hash, so a state
//! of another interface is refused).
//!
//! Body (serde derives, postcard; field order = wire order), see
//! [`FmuStateBody`]: state code (`ModelState::code`), startTime, stopTime
//! (optional), last successful time, the parameters and the inputs (stored
//! once: the slave is rebuilt with them), the slave's record
//! (`cosim::SlaveRecord`: mesh model, time, dynamic state, warning flags)
//! when the model exists, and which inputs the host has set
//! (`instance::SetByHost`: T2 follows T1 z2/z1 until set), and the inputs'
//! first time derivatives (fmi2SetRealInputDerivatives).

use super::guid::{fnv1a_128, guid};
use super::instance::{SetByHost, Snapshot};
use super::state::ModelState;
use crate::cosim::{Slave, SlaveRecord};
use crate::model::envelope::{self, Kind};
use crate::model::error::report;
use crate::model::io::Inputs;
use crate::model::params::ModelParameters;
use serde::{Deserialize, Serialize};
use std::borrow::Cow;

/// The key of the envelope: the low 64 bits of the FNV-1a 128 of the GUID
/// (truncation intended).
pub fn guid_hash() -> u64 {
    fnv1a_128(guid().as_bytes()) as u64
}

/// The body of a serialized FMU state.
#[derive(Serialize, Deserialize)]
pub struct FmuStateBody<'a> {
    pub state: u8,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub last_successful_time: f64,
    /// The instance's parameters, which are also the slave's.
    pub params: Cow<'a, ModelParameters>,
    pub inputs: Inputs,
    pub slave: Option<SlaveRecord<'a>>,
    /// Which inputs the host has set (T2 follows T1 until set, ...).
    pub set_by_host: SetByHost,
    /// The inputs' first time derivatives (fmi2SetRealInputDerivatives;
    /// zero: the inputs are held).
    pub input_rates: Inputs,
}

pub fn serialize(s: &Snapshot) -> Result<Vec<u8>, String> {
    if let Some(slave) = &s.slave
        && (slave.params() != &s.params || slave.inputs() != s.inputs)
    {
        // The instance keeps its parameters and inputs equal to the slave's
        // (instance::ensure_slave, commit); anything else is a bug.
        return Err(
            "internal error: the model's parameters or inputs differ from the instance's".into(),
        );
    }
    let body = FmuStateBody {
        state: s.state.code(),
        start_time: s.start_time,
        stop_time: s.stop_time,
        last_successful_time: s.last_successful_time,
        params: Cow::Borrowed(&s.params),
        inputs: s.inputs,
        slave: s.slave.as_ref().map(Slave::record),
        set_by_host: s.set_by_host,
        input_rates: s.input_rates,
    };
    envelope::seal(Kind::FmuState, guid_hash(), &body).map_err(|e| report(&e))
}

/// Decodes a state; `reuse` is the instance's current model, whose
/// operating map is shared when the parameters are equal (`Slave::restore`).
pub fn deserialize(bytes: &[u8], reuse: Option<&Slave>) -> Result<Snapshot, String> {
    let body: FmuStateBody =
        envelope::open(Kind::FmuState, guid_hash(), bytes).map_err(|e| report(&e))?;
    let state = ModelState::from_code(body.state)
        .ok_or_else(|| format!("unknown state code {} in the FMU state", body.state))?;
    let params = body.params.into_owned();
    // Every parameter inside its range before anything is built from them
    // (a state edited outside the FMU meets the checks of fmi2SetReal).
    params
        .validate()
        .map_err(|e| format!("FMU state rejected: parameters: {}", report(&e)))?;
    let slave = match body.slave {
        Some(record) => {
            let mut slave = Slave::restore(params.clone(), body.inputs, record, reuse)
                .map_err(|e| format!("the model state cannot be restored: {}", report(&e)))?;
            slave
                .set_input_rates(body.input_rates)
                .map_err(|e| format!("FMU state rejected: {}", report(&e)))?;
            Some(slave)
        }
        None => None,
    };
    Ok(Snapshot {
        state,
        params,
        inputs: body.inputs,
        start_time: body.start_time,
        stop_time: body.stop_time,
        last_successful_time: body.last_successful_time,
        slave,
        input_rates: body.input_rates,
        set_by_host: body.set_by_host,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_before_initialization() {
        let mut s = Snapshot::initial();
        s.params.module = 4.0e-3;
        s.inputs.t1 = 123.25;
        s.stop_time = Some(0.5);
        let b = serialize(&s).unwrap();
        let r = deserialize(&b, None).unwrap();
        assert_eq!(r.params, s.params);
        assert_eq!(r.inputs, s.inputs);
        assert_eq!(r.stop_time, Some(0.5));
        assert_eq!(r.state, ModelState::Instantiated);
    }

    #[test]
    fn every_truncation_and_every_flipped_byte_is_rejected() {
        let b = serialize(&Snapshot::initial()).unwrap();
        for n in 0..b.len() {
            assert!(deserialize(&b[..n], None).is_err(), "truncated to {n}");
        }
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x5a;
            assert!(deserialize(&c, None).is_err(), "byte {i} flipped");
        }
        assert!(deserialize(b"GEARPAIR", None).is_err());
        assert!(deserialize(&[0u8; 64], None).is_err());
    }
}
