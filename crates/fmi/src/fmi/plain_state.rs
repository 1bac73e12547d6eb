//! The byte form of a small model's FMU state, shared by the drivetrain FMUs (propeller,
//! motor, shaft): an 8-byte magic naming the model, a format version, the payload length, the payload
//! (JSON with exactly round-tripping floats) and a CRC-64 checksum of all preceding bytes —
//! the layout of [`crate::framing::frame`], which the gear's snapshots use too.

use crate::fmi::variables::ValueError;
use crate::framing::{frame, unframe, FrameError};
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
) -> Result<T, PlainStateError> {
    let payload = unframe(magic, version, bytes)?;
    serde_json::from_slice(payload).map_err(PlainStateError::Json)
}

/// Why the byte form of a small model's state is refused.
#[derive(Debug, thiserror::Error)]
pub enum PlainStateError {
    /// Wrong magic or version, truncated, or a checksum mismatch.
    #[error(transparent)]
    Frame(#[from] FrameError),
    /// The checked payload is not the model's JSON.
    #[error("serialized state is inconsistent: {0}")]
    Json(#[source] serde_json::Error),
    /// A parameter value of the state its variable refuses.
    #[error(transparent)]
    Parameter(#[from] ValueError),
}

/// The snapshot half of an [`FmuModel`](crate::fmi::FmuModel) impl for a model whose whole
/// state is itself as plain serde data (`type Snapshot = Self`): `plain_state_snapshots!(MAGIC,
/// FORMAT_VERSION);` inside the impl writes `snapshot`, `restore`, `from_snapshot` and the
/// byte form, and checks a parsed state's parameters against the model's table, as for values
/// set through the FMI functions. The model's [`FmuModel::Error`](crate::fmi::FmuModel::Error)
/// takes a [`PlainStateError`] (`From`).
#[macro_export]
macro_rules! plain_state_snapshots {
    ($magic:expr, $version:expr) => {
        fn snapshot(&self) -> Self {
            self.clone()
        }

        fn restore(&mut self, snapshot: &Self) -> Result<(), Self::Error> {
            *self = snapshot.clone();
            Ok(())
        }

        fn from_snapshot(snapshot: &Self) -> Result<Self, Self::Error> {
            Ok(snapshot.clone())
        }

        fn snapshot_to_bytes(snapshot: &Self) -> Vec<u8> {
            $crate::fmi::plain_state::to_bytes($magic, $version, snapshot)
        }

        fn snapshot_from_bytes(bytes: &[u8]) -> Result<Self, Self::Error> {
            use $crate::fmi::plain_state::PlainStateError;
            let snap: Self = $crate::fmi::plain_state::from_bytes($magic, $version, bytes)?;
            $crate::fmi::variables::check_all(
                <Self as $crate::fmi::FmuModel>::variables(),
                <Self as $crate::fmi::FmuModel>::params(&snap),
            )
            .map_err(PlainStateError::Parameter)?;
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
        assert!(
            matches!(e, PlainStateError::Frame(FrameError::Checksum)),
            "{e:?}"
        );
        assert!(e.to_string().contains("checksum"), "{e}");
        let e = from_bytes::<(f64, Vec<f64>, u32)>(b"TESTSTAT", 3, &bytes[..bytes.len() - 1])
            .unwrap_err();
        assert!(
            matches!(e, PlainStateError::Frame(FrameError::Truncated)),
            "{e:?}"
        );
        assert!(e.to_string().contains("truncated"), "{e}");
        let other = to_bytes(b"TESTSTAT", 3, &"not a tuple");
        let e = from_bytes::<(f64, Vec<f64>, u32)>(b"TESTSTAT", 3, &other).unwrap_err();
        assert!(matches!(e, PlainStateError::Json(_)), "{e:?}");
        assert!(
            e.to_string()
                .starts_with("serialized state is inconsistent: "),
            "{e}"
        );
    }
}
