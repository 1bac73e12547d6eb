//! The byte framing of every saved state of this crate (the gear's snapshots, the FMU states,
//! the drivetrain FMUs' states): an 8-byte magic naming the kind of state, a format version, the
//! payload length, the payload, and a checksum. Neither physics nor FMI: both use it.
//!
//! The checksum is CRC-64/XZ ([`checksum`], from the `crc` crate): a standard code that detects
//! every burst error up to 64 bits, for corruption detection only (not a cryptographic
//! guarantee). [`fnv1a`] stays as the identity hash of a GUID (bound into FMU states and
//! instance tags), where no error-detection property is asked for.

const HEADER: usize = 8 + 4 + 8;

/// Why bytes are not a valid frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FrameError {
    /// Shorter or longer than its header says, or than any frame.
    Truncated,
    /// Another kind of state (the magic differs).
    BadMagic,
    /// Written by another format version.
    Version {
        /// Version in the bytes.
        found: u32,
        /// Version this reader reads.
        expected: u32,
    },
    /// The checksum does not match: the bytes were altered.
    Checksum,
}

impl std::fmt::Display for FrameError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            FrameError::Truncated => write!(f, "serialized state is truncated"),
            FrameError::BadMagic => write!(f, "bytes are not a serialized state of this model"),
            FrameError::Version { found, expected } => write!(
                f,
                "serialized state has format version {found}, this FMU reads version {expected}"
            ),
            FrameError::Checksum => write!(f, "serialized state is corrupted (checksum mismatch)"),
        }
    }
}

impl std::error::Error for FrameError {}

/// Frames a payload as plain bytes: an 8-byte magic naming the model, the format version (u32),
/// the payload length (u64), the payload, and the [`checksum`] of all preceding bytes
/// (little-endian). Shared by the gear's snapshots and the drivetrain FMUs' states.
pub fn frame(magic: &[u8; 8], version: u32, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(HEADER + payload.len() + 8);
    out.extend_from_slice(magic);
    out.extend_from_slice(&version.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    let sum = checksum(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

/// Checks a [`frame`] (magic, version, exact length, checksum) and returns its payload.
pub fn unframe<'a>(magic: &[u8; 8], version: u32, bytes: &'a [u8]) -> Result<&'a [u8], FrameError> {
    let word = |range: std::ops::Range<usize>| -> Result<u64, FrameError> {
        let mut b = [0u8; 8];
        let src = bytes.get(range).ok_or(FrameError::Truncated)?;
        b[..src.len()].copy_from_slice(src);
        Ok(u64::from_le_bytes(b))
    };
    if bytes.len() < HEADER + 8 {
        return Err(FrameError::Truncated);
    }
    if &bytes[..8] != magic {
        return Err(FrameError::BadMagic);
    }
    let found = word(8..12)? as u32;
    if found != version {
        return Err(FrameError::Version {
            found,
            expected: version,
        });
    }
    let len = word(12..20)?;
    let end = (HEADER as u64)
        .checked_add(len)
        .ok_or(FrameError::Truncated)?;
    if end.checked_add(8) != Some(bytes.len() as u64) {
        return Err(FrameError::Truncated);
    }
    let end = end as usize;
    if checksum(&bytes[..end]) != word(end..end + 8)? {
        return Err(FrameError::Checksum);
    }
    Ok(&bytes[HEADER..end])
}

/// The frame checksum: CRC-64/XZ of `bytes`.
pub fn checksum(bytes: &[u8]) -> u64 {
    const CRC64: crc::Crc<u64> = crc::Crc::<u64>::new(&crc::CRC_64_XZ);
    CRC64.checksum(bytes)
}

/// FNV-1a 64-bit hash (the identity hash of a GUID).
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The published check value of CRC-64/XZ (the CRC of "123456789").
    #[test]
    fn checksum_is_crc64_xz() {
        assert_eq!(checksum(b"123456789"), 0x995d_c9bb_df19_39fa);
    }

    #[test]
    fn a_flipped_bit_anywhere_is_caught() {
        let framed = frame(b"TESTTEST", 7, b"payload bytes");
        assert_eq!(unframe(b"TESTTEST", 7, &framed), Ok(&b"payload bytes"[..]));
        for i in 0..framed.len() * 8 {
            let mut bad = framed.clone();
            bad[i / 8] ^= 1 << (i % 8);
            assert!(unframe(b"TESTTEST", 7, &bad).is_err(), "bit {i}");
        }
    }
}
