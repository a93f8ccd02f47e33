//! The live handles this library gave out: instances and FMU states.
//!
//! The only process-wide object of the FMU, and it holds no model state:
//! just the addresses of live `Instance`s and `Snapshot`s, so that a
//! pointer the library did not give out (or already freed: a double
//! fmi2FreeInstance, a stale fmi2FMUstate) is answered with fmi2Error
//! instead of undefined behaviour. Each instance is still used by one
//! thread at a time (FMI 2.0.4 sec. 2.1.4); the lock is held only for the
//! lookup, never during a computation.

use std::collections::BTreeMap;
use std::sync::Mutex;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Handle {
    Instance,
    /// An FMU state and the instance that made it (freed with it).
    State {
        owner: usize,
    },
}

static LIVE: Mutex<BTreeMap<usize, Handle>> = Mutex::new(BTreeMap::new());

fn live() -> std::sync::MutexGuard<'static, BTreeMap<usize, Handle>> {
    // A panic while the lock was held cannot leave the map inconsistent
    // (every operation is a single insert / remove), so poisoning is ignored.
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

pub fn insert(address: usize, handle: Handle) {
    live().insert(address, handle);
}

pub fn get(address: usize) -> Option<Handle> {
    live().get(&address).copied()
}

pub fn remove(address: usize) -> Option<Handle> {
    live().remove(&address)
}

/// Removes and returns the FMU states owned by `owner`.
pub fn remove_states_of(owner: usize) -> Vec<usize> {
    let mut map = live();
    let states: Vec<usize> = map
        .iter()
        .filter(|(_, h)| **h == Handle::State { owner })
        .map(|(a, _)| *a)
        .collect();
    for a in &states {
        map.remove(a);
    }
    states
}
