//! Values with display units as users write them: `0.2um`, `2500rpm`, `20deg` read to the
//! nearest double of the value they mean (a power-of-ten unit shifts the decimal exponent of the
//! text, `0.2um` is exactly `2e-7`; rpm and degrees go through π in double-double arithmetic),
//! and a rejected value answered in the variable's display unit, with the unit the user probably
//! meant (`pinion.Ra = 1.6: out of range, allowed [0.01, 50] um (the value is in m); did you mean
//! 1.6um?`).

use crate::simulation::variables::Variable;
use crate::variables::{Access, Bounds, DisplayUnit, VarType};

/// π − `std::f64::consts::PI`: the low part of π in double-double arithmetic.
const PI_LO: f64 = 1.2246467991473532e-16;

/// The power of ten `k` of a display unit whose factor is exactly the double nearest 10^k
/// (mm, um, MPa, kW, ...) and whose offset is 0.
fn power_of_ten(d: &DisplayUnit) -> Option<i32> {
    if d.offset != 0.0 {
        return None;
    }
    exponent_of(d.factor)
}

/// The `k` of a factor that is exactly the double nearest 10^k.
fn exponent_of(factor: f64) -> Option<i32> {
    if factor.is_nan() || factor <= 0.0 {
        return None;
    }
    let k = factor.log10().round() as i32;
    (format!("1e{k}").parse::<f64>() == Ok(factor)).then_some(k)
}

/// The SI value `v` in a display unit of factor `factor` (display = factor × SI, offset 0): for
/// a power-of-ten factor the decimal exponent of v's shortest representation is shifted, so that
/// the display value is the double nearest the decimal number the SI value reads as (4e-7 m is
/// 0.4 um, not v × 1e6 = 0.39999999999999997); otherwise v × factor.
pub fn to_display(v: f64, factor: f64) -> f64 {
    if let Some(k) = exponent_of(factor).filter(|_| v.is_finite()) {
        let text = format!("{v:e}");
        if let Some((mantissa, e)) = text.split_once('e') {
            if let Ok(e) = e.parse::<i64>() {
                if let Ok(x) = format!("{mantissa}e{}", e + i64::from(k)).parse() {
                    return x;
                }
            }
        }
    }
    v * factor
}

/// The whole number `c` of a display unit whose factor is the double nearest c/π (rpm: 30,
/// deg: 180) and whose offset is 0.
fn over_pi(d: &DisplayUnit) -> Option<f64> {
    let c = (d.factor * std::f64::consts::PI).round();
    (d.offset == 0.0 && c >= 1.0 && c / std::f64::consts::PI == d.factor).then_some(c)
}

/// x·π/c with one rounding at the end (to within a few units in the last place of the
/// double-double intermediate): the products and the quotient are carried with their exact
/// errors (fused multiply-add).
fn times_pi_over(x: f64, c: f64) -> f64 {
    let p = x * std::f64::consts::PI;
    let lo = x.mul_add(std::f64::consts::PI, -p) + x * PI_LO;
    let q = p / c;
    let r = (-q).mul_add(c, p);
    q + (r + lo) / c
}

/// The SI value of the decimal number `num` (as written, e.g. `0.2`, `-1.5e3`) in the display
/// unit `d`, rounded once to the nearest double where the unit allows it.
pub fn to_si(num: &str, d: &DisplayUnit) -> Result<f64, std::num::ParseFloatError> {
    let x: f64 = num.parse()?;
    if !x.is_finite() {
        return Ok((x - d.offset) / d.factor);
    }
    if let Some(k) = power_of_ten(d) {
        let (mantissa, exp) = match num.find(['e', 'E']) {
            Some(i) => (&num[..i], num[i + 1..].parse::<i64>().ok()),
            None => (num, Some(0)),
        };
        if let Some(e) = exp {
            return format!("{mantissa}e{}", e - i64::from(k)).parse();
        }
    }
    if let Some(c) = over_pi(d) {
        return Ok(times_pi_over(x, c));
    }
    Ok((x - d.offset) / d.factor)
}

/// A number as shown in a message: rounded to 12 significant digits (so that 5e-5 m shows as
/// 50 um, not 50.00000000000001), plain from 0.001 to below a million, else with an exponent.
pub fn shown(v: f64) -> String {
    if !v.is_finite() {
        return v.to_string();
    }
    let r: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    if r == 0.0 || (1e-3..1e6).contains(&r.abs()) {
        format!("{r}")
    } else {
        format!("{r:e}")
    }
}

/// The display unit a variable's values are best shown in: its preferred display unit, else
/// its SI unit (factor 1).
pub fn preferred(var: &Variable) -> DisplayUnit {
    var.display_unit
        .and_then(|name| {
            var.unit
                .display_units()
                .iter()
                .find(|d| d.name == name)
                .copied()
        })
        .unwrap_or(DisplayUnit {
            name: var.unit.name(),
            factor: 1.0,
            offset: 0.0,
        })
}

/// `bounds` in the display unit `d`, e.g. "[0.01, 50] um" (no unit for a dimensionless one).
pub fn describe_in(bounds: &Bounds, d: &DisplayUnit) -> String {
    let at = |v: f64| shown(v * d.factor + d.offset);
    let unit = if d.name == "1" {
        String::new()
    } else {
        format!(" {}", d.name)
    };
    format!("{}{unit}", bounds.describe_with(at))
}

/// The units a variable's values can be written in: its SI unit first, then its display units.
fn units_of(var: &Variable) -> Vec<DisplayUnit> {
    std::iter::once(DisplayUnit {
        name: var.unit.name(),
        factor: 1.0,
        offset: 0.0,
    })
    .chain(var.unit.display_units().iter().copied())
    .collect()
}

/// The message for `text` (the value as the user wrote it: number and unit, `unit` the unit
/// written, none for SI) rejected for `var` because it is out of range: the range in the
/// variable's display unit, what the value is in SI, and the values in other units that would
/// be in range ("did you mean 1.6um?"). Integer and boolean variables, and other reasons, keep
/// the variable layer's message `fallback`.
pub fn range_message(
    var: &Variable,
    num: &str,
    unit: Option<&str>,
    value: f64,
    fallback: String,
) -> String {
    let Access::Param { bounds, .. } = var.access else {
        return fallback;
    };
    if var.ty != VarType::Real || !value.is_finite() || bounds.contains(value) {
        return fallback;
    }
    let d = preferred(var);
    let si = var.unit.name();
    let written = match unit {
        Some(u) => format!("{num}{u}"),
        None => num.to_string(),
    };
    let what = match unit {
        None if si == "1" => String::new(),
        None => format!(" (the value is in {si})"),
        Some(_) => format!(" ({written} = {} {si})", shown(value)),
    };
    let mut meant: Vec<String> = units_of(var)
        .iter()
        .filter(|u| Some(u.name) != unit && !(unit.is_none() && u.name == si))
        .filter(|u| to_si(num, u).is_ok_and(|v| bounds.contains(v)))
        .map(|u| {
            if u.name == si {
                format!("{num} (in {si})")
            } else {
                format!("{num}{}", u.name)
            }
        })
        .collect();
    meant.truncate(2);
    let hint = if meant.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", meant.join(" or "))
    };
    format!(
        "{} = {written}: out of range, allowed {}{what}{hint}",
        var.name,
        describe_in(&bounds, &d)
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn display_values_are_the_decimal_numbers_the_si_values_read_as() {
        assert_eq!(to_display(4e-7, 1e6), 0.4);
        assert_ne!(4e-7 * 1e6, 0.4, "the naive product is one ulp off");
        assert_eq!(to_display(2e-7, 1e6), 0.2);
        assert_eq!(to_display(0.0123, 1e3), 12.3);
        assert_eq!(to_display(1.5, 1.0), 1.5);
        let rpm = 30.0 / std::f64::consts::PI;
        assert_eq!(to_display(261.8, rpm), 261.8 * rpm);
        for v in [1.7250000000000001e-7, 3e-6, 1e-10, -2.5e-5] {
            let d = to_display(v, 1e6);
            assert!((d / (v * 1e6) - 1.0).abs() < 4e-16, "{v}: {d}");
        }
    }

    use super::*;
    use crate::simulation::variables::by_name;

    fn unit(name: &str) -> DisplayUnit {
        crate::variables::Unit::ALL
            .iter()
            .flat_map(|u| u.display_units())
            .find(|d| d.name == name)
            .copied()
            .unwrap()
    }

    /// Each (number, unit, exact SI value) converts to the double the exact value's text parses
    /// to, bit for bit.
    fn assert_nearest_doubles(cases: &[(&str, &str, &str)]) {
        for &(num, u, exact) in cases {
            let want: f64 = exact.parse().unwrap();
            let got = to_si(num, &unit(u)).unwrap();
            assert_eq!(
                got.to_bits(),
                want.to_bits(),
                "{num}{u}: {got:e} ≠ {want:e}"
            );
        }
    }

    /// Power-of-ten units give exactly the double of the decimal value, as parsing the shifted
    /// decimal text does (`0.2um` is `2e-7`, where 0.2 / 1e6 is 2.0000000000000002e-7).
    #[test]
    fn power_of_ten_units_give_the_nearest_double() {
        let cases = [
            ("0.2", "um", "2e-7"),
            ("0.8", "um", "8e-7"),
            ("1.6", "um", "1.6e-6"),
            ("0.1", "um", "1e-7"),
            ("3", "um", "3e-6"),
            ("-1.5e3", "um", "-1.5e-3"),
            ("123.456", "mm", "0.123456"),
            ("0.3", "mm", "3e-4"),
            ("2.5E-2", "mm", "2.5e-5"),
            ("206", "GPa", "206e9"),
            ("0.07", "mPa.s", "7e-5"),
            ("0.3", "kW", "300"),
            ("350", "N/um", "350e6"),
        ];
        assert_nearest_doubles(&cases);
        assert_ne!(0.2 / 1e6, 2e-7, "the case the decimal shift is there for");
    }

    /// rpm and degrees: x·π/c against the value to 40 digits (rounded by the parser to the
    /// nearest double), among them values where both x·PI/30 and x/(30/PI) are an ulp off
    /// (1000rpm, 13.7deg).
    #[test]
    fn pi_units_convert_to_the_nearest_double() {
        let cases = [
            ("2500", "rpm", "261.79938779914943653855361527329190701643"),
            ("3000", "rpm", "314.15926535897932384626433832795028841971"),
            ("1000", "rpm", "104.71975511965977461542144610931676280657"),
            ("7", "rpm", "0.7330382858376184223079501227652173396460"),
            ("20", "deg", "0.3490658503988659153847381536977225426885"),
            ("45", "deg", "0.7853981633974483096156608458198757210492"),
            ("1", "deg", "0.0174532925199432957692369076848861271344"),
            ("13.7", "deg", "0.2391101075232231520385456352829399417416"),
        ];
        assert_nearest_doubles(&cases);
    }

    #[test]
    fn a_value_out_of_range_is_answered_in_the_display_unit_with_a_hint() {
        let (_, ra) = by_name("pinion.Ra").unwrap();
        let m = range_message(ra, "1.6", None, 1.6, String::new());
        assert_eq!(
            m,
            "pinion.Ra = 1.6: out of range, allowed [0.01, 50] um (the value is in m); did you \
             mean 1.6um?"
        );
        let m = range_message(ra, "1.6", Some("mm"), 1.6e-3, String::new());
        assert_eq!(
            m,
            "pinion.Ra = 1.6mm: out of range, allowed [0.01, 50] um (1.6mm = 0.0016 m); did you \
             mean 1.6um?"
        );
        // Nothing to suggest for a negative roughness.
        let m = range_message(ra, "-1", None, -1.0, String::new());
        assert_eq!(
            m,
            "pinion.Ra = -1: out of range, allowed [0.01, 50] um (the value is in m)"
        );
        // A value in range, or of an integer variable, keeps the variable layer's message.
        let m = range_message(ra, "1e-6", None, 1e-6, "kept".into());
        assert_eq!(m, "kept");
        let (_, teeth) = by_name("pinion.teeth").unwrap();
        assert_eq!(range_message(teeth, "3", None, 3.0, "kept".into()), "kept");
    }

    #[test]
    fn shown_numbers_drop_the_round_off_of_the_unit_factor() {
        assert_eq!(shown(5e-5 * 1e6), "50");
        assert_eq!(shown(0.01 * 1e3), "10");
        assert_eq!(shown(1e13), "1e13");
        assert_eq!(shown(1e4), "10000");
        assert_eq!(shown(0.0), "0");
        assert_eq!(shown(0.25), "0.25");
        assert_eq!(shown(-2e-7), "-2e-7");
    }
}
