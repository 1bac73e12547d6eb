//! The byte form of a small model's FMU state, shared by the drivetrain FMUs (propeller,
//! motor, shaft): an 8-byte magic naming the model, a format version, the payload length, the payload
//! (JSON with exactly round-tripping floats) and a CRC-64 checksum of all preceding bytes —
//! the layout of [`crate::framing::frame`], which the gear's snapshots use too.

use crate::framing::{frame, unframe};
use serde::de::DeserializeOwned;
use serde::Serialize;

/// The byte form of `value`.
pub fn to_bytes<T: Serialize>(magic: &[u8; 8], version: u32, value: &T) -> Vec<u8> {
    frame(
        magic,
        version,
        &serde_json::to_vec(value).unwrap_or_default(),
    )
}

/// Parses [`to_bytes`], checking magic, version, length and checksum.
pub fn from_bytes<T: DeserializeOwned>(
    magic: &[u8; 8],
    version: u32,
    bytes: &[u8],
) -> Result<T, String> {
    let payload = unframe(magic, version, bytes).map_err(|e| e.to_string())?;
    serde_json::from_slice(payload).map_err(|e| format!("serialized state is inconsistent: {e}"))
}

/// The snapshot half of an [`FmuModel`](crate::fmi::FmuModel) impl for a model whose whole
/// state is itself as plain serde data (`type Snapshot = Self`): `plain_state_snapshots!(MAGIC,
/// FORMAT_VERSION);` inside the impl writes `snapshot`, `restore`, `from_snapshot` and the
/// byte form, and checks a parsed state's parameters against the model's table, as for values
/// set through the FMI functions.
#[macro_export]
macro_rules! plain_state_snapshots {
    ($magic:expr, $version:expr) => {
        fn snapshot(&self) -> Self {
            self.clone()
        }

        fn restore(&mut self, snapshot: &Self) -> Result<(), String> {
            *self = snapshot.clone();
            Ok(())
        }

        fn from_snapshot(snapshot: &Self) -> Result<Self, String> {
            Ok(snapshot.clone())
        }

        fn snapshot_to_bytes(snapshot: &Self) -> Vec<u8> {
            $crate::fmi::plain_state::to_bytes($magic, $version, snapshot)
        }

        fn snapshot_from_bytes(bytes: &[u8]) -> Result<Self, String> {
            let snap: Self = $crate::fmi::plain_state::from_bytes($magic, $version, bytes)?;
            $crate::fmi::variables::check_all(
                <Self as $crate::fmi::FmuModel>::variables(),
                <Self as $crate::fmi::FmuModel>::params(&snap),
            )
            .map_err(|e| e.to_string())?;
            Ok(snap)
        }
    };
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_corruption() {
        let value = (1.5f64, vec![0.1f64, -2e-300], 7u32);
        let bytes = to_bytes(b"TESTSTAT", 3, &value);
        let back: (f64, Vec<f64>, u32) = from_bytes(b"TESTSTAT", 3, &bytes).unwrap();
        assert_eq!(back, value);
        assert!(from_bytes::<(f64, Vec<f64>, u32)>(b"OTHERMOD", 3, &bytes).is_err());
        assert!(from_bytes::<(f64, Vec<f64>, u32)>(b"TESTSTAT", 4, &bytes).is_err());
        let mut bad = bytes.clone();
        bad[20] ^= 1; // the first payload byte
        let e = from_bytes::<(f64, Vec<f64>, u32)>(b"TESTSTAT", 3, &bad).unwrap_err();
        assert!(e.contains("checksum"), "{e}");
        let e = from_bytes::<(f64, Vec<f64>, u32)>(b"TESTSTAT", 3, &bytes[..bytes.len() - 1])
            .unwrap_err();
        assert!(e.contains("truncated"), "{e}");
    }
}
