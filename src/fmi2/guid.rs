//! The GUID: a deterministic hash of the interface in the variable table.
//!
//! It hashes, for every row in order, the value reference, name, type,
//! causality, variability, initial and unit, plus the model identifier and
//! the FMI version. So it changes whenever the interface a host relies on
//! changes (a renamed, retyped, re-numbered or re-united variable), and not
//! when only a description or a default changes. The hash is 128-bit FNV-1a
//! (Fowler, Noll, Vo; parameters from the FNV reference, IETF draft
//! draft-eastlake-fnv), printed in the 8-4-4-4-12 form of a UUID.

use super::MODEL_IDENTIFIER;
use super::variables::{VARIABLES, value_reference};

/// FNV-1a 128-bit offset basis (draft-eastlake-fnv sec. 5).
const FNV128_OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
/// FNV-1a 128-bit prime 2^88 + 2^8 + 0x3b (draft-eastlake-fnv sec. 5).
const FNV128_PRIME: u128 = 0x0000000001000000000000000000013B;

/// 128-bit FNV-1a of a byte string.
pub fn fnv1a_128(bytes: &[u8]) -> u128 {
    let mut h = FNV128_OFFSET;
    for &b in bytes {
        h ^= u128::from(b);
        h = h.wrapping_mul(FNV128_PRIME);
    }
    h
}

/// The text the GUID is a hash of, one line per variable.
pub fn interface_signature() -> String {
    let mut s = format!("fmi 2.0 co-simulation {MODEL_IDENTIFIER}\n");
    for (i, v) in VARIABLES.iter().enumerate() {
        s.push_str(&format!(
            "{} {} {} {} {} {} {}\n",
            value_reference(i),
            v.name,
            v.var_type().xml_name(),
            v.causality().xml_name(),
            v.variability().xml_name(),
            v.initial().map_or("-", |x| x.xml_name()),
            v.unit.unwrap_or("-"),
        ));
    }
    s
}

/// The GUID, e.g. "{3f2a...-...}".
pub fn guid() -> String {
    let h = fnv1a_128(interface_signature().as_bytes());
    let hex = format!("{h:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &hex[0..8],
        &hex[8..12],
        &hex[12..16],
        &hex[16..20],
        &hex[20..32]
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FNV-1a 128 of the empty string is the offset basis; of "a" the
    /// published test vector d228cb696f1a8caf78912b704e4a8964
    /// (draft-eastlake-fnv, test vectors).
    #[test]
    fn fnv_test_vectors() {
        assert_eq!(fnv1a_128(b""), FNV128_OFFSET);
        assert_eq!(fnv1a_128(b"a"), 0xd228cb696f1a8caf78912b704e4a8964);
    }

    /// A renamed variable or a changed unit changes the hash the GUID is.
    #[test]
    fn interface_changes_change_the_hash() {
        let sig = interface_signature();
        let base = fnv1a_128(sig.as_bytes());
        assert_ne!(base, fnv1a_128(sig.replacen(" T1 ", " T1x ", 1).as_bytes()));
        assert_ne!(
            base,
            fnv1a_128(sig.replacen(" N.m\n", " N\n", 1).as_bytes())
        );
        assert!(guid().contains(&format!("{base:032x}")[0..8]));
    }

    #[test]
    fn guid_has_uuid_shape_and_is_stable() {
        let g = guid();
        assert_eq!(g.len(), 38);
        assert!(g.starts_with('{') && g.ends_with('}'));
        assert_eq!(g, guid());
    }
}
