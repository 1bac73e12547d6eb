//! The live instances of this library: what an `fmi2Component` or `fmi3Instance` handed to
//! the importer stands for. A handle is an opaque token, never a pointer the FMU dereferences:
//! every call looks it up here, under a lock, before it touches any memory, so NULL, freed,
//! forged (a buffer with a copy of an instance's bytes), foreign (another FMU's, another copy of
//! this library's) and wild handles are refused without a read of what they point at, and an
//! FMI 2.0 instance given to an fmi3 function (or the reverse) is refused too.
//!
//! Each handle is new: a counter that never repeats, in the low 40 bits, above a start that
//! depends on where this copy of the library was loaded, and the model tag's upper 24 bits above
//! it (as the FMU-state handles of [`super::instance`]). A stale handle stays invalid after its
//! instance was freed, also when the allocator gives the same memory to the next instance
//! (with plain pointers that stale pointer drove the new instance), and the handles of sibling
//! FMUs do not collide with this library's.
//!
//! This is the one piece of process-wide mutable state of the FMI layer, and it holds no model
//! state: a map from handle to the instance's address and kind, behind a `Mutex` (FMI lets
//! instances live on different threads; calls on one instance are never concurrent, so the
//! lock is held only for the lookup, not for the call). An empty map owns no heap memory, so
//! unloading the library after the last `fmi2FreeInstance` leaves nothing behind. The lookup
//! costs a lock and a B-tree search (measured in `benches/fmi_overhead.rs`).

use std::collections::BTreeMap;
use std::ffi::c_void;
use std::sync::{Mutex, MutexGuard};

/// What a handle stands for: an instance of which standard, of which model (its tag,
/// [`super::FmuModel::tag`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Kind {
    /// 2 for an FMI 2.0 instance (`fmi2Instantiate`), 3 for an FMI 3.0 one.
    pub standard: u8,
    /// The model's tag.
    pub tag: u64,
}

struct Entry {
    kind: Kind,
    address: usize,
}

struct Registry {
    issued: u64,
    live: BTreeMap<usize, Entry>,
}

static REGISTRY: Mutex<Registry> = Mutex::new(Registry {
    issued: 0,
    live: BTreeMap::new(),
});

/// Bits of a handle that count instances (the others carry the model tag).
const COUNTER_BITS: u32 = 40;

fn registry() -> MutexGuard<'static, Registry> {
    // A panic never happens while the lock is held; should one, the map is still consistent.
    REGISTRY.lock().unwrap_or_else(|e| e.into_inner())
}

/// Where this copy of the library counts from: a hash of its load address (two copies of one
/// FMU loaded at once count in different ranges).
fn start() -> u64 {
    let at = &REGISTRY as *const Mutex<Registry> as usize as u64;
    (at >> 4).wrapping_mul(0x9e37_79b9_7f4a_7c15) >> (64 - COUNTER_BITS)
}

/// Registers a new instance at `address` and returns its handle (never NULL, never issued
/// before).
pub fn register(kind: Kind, address: *mut c_void) -> *mut c_void {
    let mut r = registry();
    let counter_mask = (1u64 << COUNTER_BITS) - 1;
    let tag_bits = kind.tag >> COUNTER_BITS << COUNTER_BITS;
    loop {
        r.issued += 1;
        let n = start().wrapping_add(r.issued) & counter_mask;
        let handle = (tag_bits | n) as usize;
        if n != 0 && !r.live.contains_key(&handle) {
            let entry = Entry {
                kind,
                address: address as usize,
            };
            r.live.insert(handle, entry);
            return handle as *mut c_void;
        }
    }
}

/// The address of the live instance of `kind` behind `handle`, if it is one.
pub fn lookup(handle: *const c_void, kind: Kind) -> Option<*mut c_void> {
    let r = registry();
    r.live
        .get(&(handle as usize))
        .filter(|e| e.kind == kind)
        .map(|e| e.address as *mut c_void)
}

/// Unregisters the live instance of `kind` behind `handle` and returns its address (to be
/// freed by the caller); `None` if `handle` is not one.
pub fn remove(handle: *const c_void, kind: Kind) -> Option<*mut c_void> {
    let mut r = registry();
    let key = handle as usize;
    r.live.get(&key).filter(|e| e.kind == kind)?;
    let entry = r.live.remove(&key)?;
    if r.live.is_empty() {
        // Drops the emptied tree's root node: no heap memory is kept.
        r.live = BTreeMap::new();
    }
    Some(entry.address as *mut c_void)
}

#[cfg(test)]
mod tests {
    use super::*;

    const A: Kind = Kind {
        standard: 2,
        tag: 0xabcd_ef01_2345_6789,
    };
    const B: Kind = Kind {
        standard: 3,
        tag: 0xabcd_ef01_2345_6789,
    };

    #[test]
    fn handles_are_new_and_only_their_kind_finds_them() {
        let mut x = 0u8;
        let p = &mut x as *mut u8 as *mut c_void;
        let h1 = register(A, p);
        assert_eq!(lookup(h1, A), Some(p));
        assert_eq!(lookup(h1, B), None, "another standard's instance");
        assert_eq!(remove(h1, B), None);
        assert_eq!(remove(h1, A), Some(p));
        assert_eq!(lookup(h1, A), None, "freed");
        assert_eq!(remove(h1, A), None, "freed twice");
        let h2 = register(A, p);
        assert_ne!(
            h1, h2,
            "a handle is never issued twice, even for the same address"
        );
        assert_eq!(
            lookup(h1, A),
            None,
            "the stale handle does not reach the new instance"
        );
        assert_eq!(lookup(p, A), None, "the address itself is no handle");
        assert_eq!(lookup(std::ptr::null(), A), None);
        assert_eq!(remove(h2, A), Some(p));
    }
}
