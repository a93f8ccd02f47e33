//! THE envelope of every serialized gearpair state: one header, one
//! checksum, one reader, around a serde body.
//!
//! Two things are serialized in it, told apart by their kind: an FMU state
//! (`fmi2DeSerializeFMUstate`, kind [`Kind::FmuState`], keyed by the hash of
//! the interface GUID) and a bare co-simulation slave (`Slave::to_bytes`,
//! kind [`Kind::Slave`], key 0).
//!
//! Layout, version [`LAYOUT_VERSION`] (little-endian):
//!
//! | offset | bytes | field |
//! |---|---|---|
//! | 0 | 8 | magic `b"GEARPAIR"` |
//! | 8 | 4 | u32 layout version |
//! | 12 | 4 | u32 kind (1 FMU state, 2 slave) |
//! | 16 | 8 | u64 key (FMU state: the low 64 bits of the FNV-1a 128 of the GUID) |
//! | 24 | 8 | u64 total length of the buffer, checksum included |
//! | 32 | L | body: postcard encoding of the serde body type |
//! | 32 + L | 8 | u64 checksum: FNV-1a 64 of every preceding byte |
//!
//! The body is the postcard wire format (postcard 1.x, a stable, documented
//! serde format: varint integers, f64 as their 8 little-endian bytes, so
//! every real round-trips bit-exactly; no field names). Its field order is
//! the field order of the serde body types; a change of those types bumps
//! [`LAYOUT_VERSION`].
//!
//! A buffer from another program (magic), of another layout (version), of
//! another kind or interface (kind, key), cut short or padded (length) or
//! altered (checksum), or whose body does not decode to exactly the body
//! type, is rejected with a message naming the reason; nothing is read past
//! its end.

use crate::model::error::ModelError;
use serde::Serialize;
use serde::de::DeserializeOwned;

pub const MAGIC: &[u8; 8] = b"GEARPAIR";

/// Version of the layout (3: one envelope with a postcard body replaced
/// the nested JSON-and-hand-written layouts of versions 1 and 2; 4: the
/// speed-held drive: `ModelParameters::drive`, the input referenceSpeed and
/// the drive twist in the dynamic state; 5: the parameters gained
/// toolTipRadius1/2 and boreCondition; 6: the viscosity law and its
/// constants; 7: the gear's shaft (loadMode, flange inputs, shaft twist and
/// load work in the state), the overload record and J1 = J2 = 0 for
/// inertias from the geometry); 8: the operating map (its range,
/// dampingLoad and zetaAdditional in the parameters, the input
/// oilTemperature, the tracked operating point and the calculated
/// parameters in the slave's record); 9: the basic rack (profile shifts,
/// rack coefficients, tooth thickness allowances) in the parameters, the
/// geometry in use in the calculated parameters, and which inputs the host
/// has set in the FMU state); 10: mixed lubrication (the surface and
/// Eyring-stress-law parameters, the asperity load of each table slot);
/// 11: the data of a viscosity table in the parameters and the rate limit
/// of the excursion lines in the slave's record; 12: the four quadrants
/// (the mesh model's reverse table and back-flank phase, the tracked
/// point's speed signed by the direction of rotation); 13: the calculated
/// parameter stableCommunicationStep in the slave's record and the inputs'
/// first time derivatives in the FMU state.
pub const LAYOUT_VERSION: u32 = 13;

/// Header bytes before the body.
pub const HEADER_LEN: usize = 32;
const CHECKSUM_LEN: usize = 8;
/// Offset of the total-length field.
const LENGTH_AT: usize = 24;

/// What a buffer holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u32)]
pub enum Kind {
    /// An FMU state of the FMI layer (instance state plus slave).
    FmuState = 1,
    /// A bare `cosim::Slave`.
    Slave = 2,
}

/// FNV-1a 64-bit hash (Fowler, Noll, Vo; offset basis and prime of the
/// published 64-bit parameters).
pub fn fnv1a64(data: &[u8]) -> u64 {
    const OFFSET_BASIS: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    data.iter()
        .fold(OFFSET_BASIS, |h, &b| (h ^ u64::from(b)).wrapping_mul(PRIME))
}

fn rejected(why: impl std::fmt::Display) -> ModelError {
    ModelError::state(why.to_string())
}

/// Serializes `body` of `kind` under `key` into a new buffer.
pub fn seal<T: Serialize + ?Sized>(kind: Kind, key: u64, body: &T) -> Result<Vec<u8>, ModelError> {
    let mut b = Vec::with_capacity(4096);
    b.extend_from_slice(MAGIC);
    b.extend_from_slice(&LAYOUT_VERSION.to_le_bytes());
    b.extend_from_slice(&(kind as u32).to_le_bytes());
    b.extend_from_slice(&key.to_le_bytes());
    b.extend_from_slice(&0u64.to_le_bytes()); // total length, patched below
    let mut b = postcard::to_extend(body, b)
        .map_err(|e| ModelError::state(format!("cannot serialize the state: {e}")))?;
    let total = (b.len() + CHECKSUM_LEN) as u64;
    b[LENGTH_AT..HEADER_LEN].copy_from_slice(&total.to_le_bytes());
    let checksum = fnv1a64(&b);
    b.extend_from_slice(&checksum.to_le_bytes());
    Ok(b)
}

/// The u32 / u64 at `at` of a buffer known to hold the header.
fn u32_at(bytes: &[u8], at: usize) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&bytes[at..at + 4]);
    u32::from_le_bytes(a)
}

fn u64_at(bytes: &[u8], at: usize) -> u64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&bytes[at..at + 8]);
    u64::from_le_bytes(a)
}

/// Checks the envelope of `bytes` (kind `kind`, key `key`) and decodes its
/// body, which must fill the body exactly.
pub fn open<T: DeserializeOwned>(kind: Kind, key: u64, bytes: &[u8]) -> Result<T, ModelError> {
    if bytes.len() < HEADER_LEN + CHECKSUM_LEN {
        return Err(rejected(format!(
            "{} bytes is shorter than the {}-byte header and checksum",
            bytes.len(),
            HEADER_LEN + CHECKSUM_LEN
        )));
    }
    if &bytes[..MAGIC.len()] != MAGIC {
        return Err(rejected("not a gearpair state (wrong magic bytes)"));
    }
    let version = u32_at(bytes, 8);
    if version != LAYOUT_VERSION {
        return Err(rejected(format!(
            "layout version {version} is not supported (this FMU reads version {LAYOUT_VERSION})"
        )));
    }
    let found = u32_at(bytes, 12);
    if found != kind as u32 {
        return Err(rejected(format!(
            "the buffer holds kind {found}, {kind:?} (kind {}) was expected",
            kind as u32
        )));
    }
    let k = u64_at(bytes, 16);
    if k != key {
        return Err(rejected(format!(
            "the state belongs to another interface (key {k:016x}, this FMU {key:016x})"
        )));
    }
    let total = u64_at(bytes, LENGTH_AT);
    if total != bytes.len() as u64 {
        return Err(rejected(format!(
            "the buffer has {} bytes, its header says {total} (truncated or padded)",
            bytes.len()
        )));
    }
    let body_end = bytes.len() - CHECKSUM_LEN;
    if u64_at(bytes, body_end) != fnv1a64(&bytes[..body_end]) {
        return Err(rejected("checksum mismatch (corrupt buffer)"));
    }
    let (body, rest) = postcard::take_from_bytes(&bytes[HEADER_LEN..body_end])
        .map_err(|e| rejected(format!("the body does not decode: {e}")))?;
    if !rest.is_empty() {
        return Err(rejected(format!(
            "{} unexpected bytes after the body",
            rest.len()
        )));
    }
    Ok(body)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[derive(Debug, PartialEq, serde::Serialize, serde::Deserialize)]
    struct Body {
        x: f64,
        n: Option<u32>,
        v: Vec<f64>,
    }

    fn body() -> Body {
        Body {
            x: std::f64::consts::PI,
            n: Some(7),
            v: vec![-0.0, f64::MIN_POSITIVE, 1.0e300],
        }
    }

    #[test]
    fn round_trip_is_bit_exact() {
        let b = seal(Kind::Slave, 42, &body()).unwrap();
        let r: Body = open(Kind::Slave, 42, &b).unwrap();
        assert_eq!(r, body());
        assert_eq!(r.v[0].to_bits(), (-0.0f64).to_bits());
    }

    /// FNV-1a 64 of "a" is 0xaf63dc4c8601ec8c (the published test vector).
    #[test]
    fn fnv_test_vector() {
        assert_eq!(fnv1a64(b""), 0xcbf2_9ce4_8422_2325);
        assert_eq!(fnv1a64(b"a"), 0xaf63_dc4c_8601_ec8c);
    }

    #[test]
    fn every_truncation_flip_kind_and_key_is_rejected() {
        let b = seal(Kind::FmuState, 1, &body()).unwrap();
        for n in 0..b.len() {
            assert!(
                open::<Body>(Kind::FmuState, 1, &b[..n]).is_err(),
                "cut to {n}"
            );
        }
        for i in 0..b.len() {
            let mut c = b.clone();
            c[i] ^= 0x5a;
            assert!(open::<Body>(Kind::FmuState, 1, &c).is_err(), "byte {i}");
        }
        let e = open::<Body>(Kind::Slave, 1, &b).unwrap_err();
        assert!(e.to_string().contains("kind"), "{e}");
        let e = open::<Body>(Kind::FmuState, 2, &b).unwrap_err();
        assert!(e.to_string().contains("interface"), "{e}");
        let mut v = b.clone();
        v[8] = 99;
        assert!(
            open::<Body>(Kind::FmuState, 1, &v)
                .unwrap_err()
                .to_string()
                .contains("version")
        );
    }
}
