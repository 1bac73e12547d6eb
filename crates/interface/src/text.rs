//! How numbers read in messages (solver errors, the FMI layer's log lines).

/// A number as messages show it: Rust's shortest round-trip digits (`{}`) from 1e-9 to below
/// 1e15, scientific notation beyond (`{}` writes 1e300 out as 301 digits).
#[derive(Debug, Clone, Copy)]
pub struct Number(pub f64);

impl std::fmt::Display for Number {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let a = self.0.abs();
        if a == 0.0 || !a.is_finite() || (1e-9..1e15).contains(&a) {
            write!(f, "{}", self.0)
        } else {
            write!(f, "{:e}", self.0)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Number;

    #[test]
    fn ordinary_magnitudes_as_rust_writes_them_others_in_scientific_notation() {
        let shown = |x: f64| Number(x).to_string();
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(0.00125), "0.00125");
        assert_eq!(shown(0.00002), "0.00002");
        assert_eq!(shown(-3.5e6), "-3500000");
        assert_eq!(shown(1e10), "10000000000");
        assert_eq!(shown(1e300), "1e300");
        assert_eq!(shown(2.5e-12), "2.5e-12");
        assert_eq!(shown(f64::MAX), "1.7976931348623157e308");
        assert_eq!(shown(f64::INFINITY), "inf");
    }
}
