//! Table-driven e^x and ln x for the friction law's right-hand-side path: libm's values to a few
//! ulp, in fewer instructions than libm's general routines (no float-to-integer conversions, no
//! special cases inside the tabulated range). Outside it both fall back to libm.

/// 1.5·2⁵²: added to a u ∈ [0, 2⁵¹) it leaves round(u) in the low bits of the sum's mantissa,
/// and subtracted again it gives round(u) as an f64, exactly.
const ROUND_SHIFT: f64 = 6_755_399_441_055_744.0;

/// e^x on a bounded interval as e^{x_m}·e^d: e^{x_m} tabulated (libm) at the nodes
/// x_m = lo + m/32, m the nearest node, e^d (|d| ≤ 1/64) by its Taylor series to d⁶ (truncation
/// below 5e-17 relative, 0.2 ulp: the result is libm's to a few ulp). Outside the interval, or when it
/// would need more than [`ExpTable::MAX_CELLS`] cells (then the table is empty), libm is called.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct ExpTable {
    lo: f64,
    /// Number of cells n of width 1/32 covered (n + 1 nodes), as f64 for the range check.
    cells: f64,
    nodes: Vec<f64>,
}

impl ExpTable {
    const CELLS_PER_UNIT: f64 = 32.0;
    const MAX_CELLS: f64 = 32768.0;

    /// The table on [lo, hi] (dimensionless, lo ≤ hi).
    pub(super) fn new(lo: f64, hi: f64) -> Self {
        let cells = ((hi - lo) * Self::CELLS_PER_UNIT).ceil() + 1.0;
        if !(cells.is_finite() && cells <= Self::MAX_CELLS) {
            return Self {
                lo,
                cells: 0.0,
                nodes: Vec::new(),
            };
        }
        let h = 1.0 / Self::CELLS_PER_UNIT;
        let nodes = (0..=cells as usize)
            .map(|m| libm::exp(lo + m as f64 * h))
            .collect();
        Self { lo, cells, nodes }
    }

    /// e^x (dimensionless).
    #[inline]
    pub(super) fn eval(&self, x: f64) -> f64 {
        let u = (x - self.lo) * Self::CELLS_PER_UNIT;
        if !(u >= 0.0 && u < self.cells) {
            return libm::exp(x);
        }
        let shifted = u + ROUND_SHIFT;
        let m = (shifted.to_bits() & 0xFFFF_FFFF) as usize;
        let node = shifted - ROUND_SHIFT;
        let d = x - (self.lo + node / Self::CELLS_PER_UNIT);
        let (d2, d4) = (d * d, (d * d) * (d * d));
        // 1 + d + d²/2 + ... + d⁶/720, grouped for a short dependency chain.
        let p = ((1.0 + d) + d2 * (0.5 + d * (1.0 / 6.0)))
            + d4 * ((1.0 / 24.0 + d * (1.0 / 120.0)) + d2 * (1.0 / 720.0));
        self.nodes[m] * p
    }
}

/// ln x of a positive normal x as k ln 2 + ln c_i + ln(1 + r): x = 2^k·z with z ∈ [1, 2), c_i the
/// centre of z's 1/256-wide cell, 1/c_i and ln c_i = −ln(1/c_i) tabulated (libm), r = z/c_i − 1
/// (|r| < 1/512) and ln(1 + r) by its series to r⁵ (truncation below 4e-17). The absolute error is
/// a few 1e-16 (from rounding r), which in the friction law's ln μ, a sum of terms of order one, is
/// libm's to a few ulp. Zero, subnormal, negative and non-finite x go to libm.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct LnTable {
    /// (1/c_i, ln c_i) for the 256 cells of [1, 2).
    cells: Vec<(f64, f64)>,
}

impl LnTable {
    const BITS: u32 = 8;

    pub(super) fn new() -> Self {
        let n = 1usize << Self::BITS;
        let cells = (0..n)
            .map(|i| {
                let inv_c = 1.0 / (1.0 + (i as f64 + 0.5) / n as f64);
                (inv_c, -libm::log(inv_c))
            })
            .collect();
        Self { cells }
    }

    /// ln x (dimensionless).
    #[inline]
    pub(super) fn eval(&self, x: f64) -> f64 {
        // ln 2 split as in fdlibm: LN2_HI has 32 trailing zero bits, so k·LN2_HI is exact.
        const LN2_HI: f64 = 6.931_471_803_691_238e-1;
        const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
        let bits = x.to_bits();
        let exponent = (bits >> 52) as i64;
        // Positive normal numbers only: exponent field 1..=2046, sign bit clear.
        if !(1..=2046).contains(&exponent) {
            return libm::log(x);
        }
        let k = (exponent - 1023) as f64;
        let (inv_c, ln_c) =
            self.cells[((bits >> (52 - Self::BITS)) & ((1 << Self::BITS) - 1)) as usize];
        let z = f64::from_bits((bits & 0x000F_FFFF_FFFF_FFFF) | 0x3FF0_0000_0000_0000);
        let r = z * inv_c - 1.0;
        let r2 = r * r;
        // r − r²/2 + r³/3 − r⁴/4 + r⁵/5, the terms beyond r grouped for a short chain.
        let tail = r2 * ((-0.5 + r * (1.0 / 3.0)) + r2 * (-0.25 + r * 0.2));
        (k * LN2_HI + ln_c) + (r + (k * LN2_LO + tail))
    }
}
