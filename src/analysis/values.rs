//! Parameter values by the FMU's variable names: `name=value` overrides with an optional display
//! unit (`pinion.Ra=0.8um`, `operating.speed=2500rpm`), and linked names (`pinion.Ra,gear.Ra`)
//! that a sweep sets together; unknown names get the nearest settable name as a suggestion, and
//! values out of range the unit they probably needed ([`super::units`]).

use super::units;
use crate::params::Params;
use crate::simulation::variables::{by_name, set_by_name, variables, Variable};
use crate::variables::{Access, ValueError, VarType};

/// Why a parameter given by name and value text (an override, a linked list of names, an entry
/// of a parameter file) is refused; the message names the variable, the text and what is
/// allowed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AssignmentError {
    /// The name is a variable the model computes (an output, a local).
    #[error("{name} is an output and cannot be set{}", did_you_mean(.name))]
    NotSettable {
        /// The name given.
        name: String,
    },
    /// No variable has this name (the message suggests the nearest settable names).
    #[error("{name}: no such variable{}", did_you_mean(.name))]
    Unknown {
        /// The name given.
        name: String,
    },
    /// The value text is not a number (or, for a Boolean, true/false).
    #[error("{name}: cannot read {text:?} as {expected}")]
    Unreadable {
        /// The variable.
        name: &'static str,
        /// The text given.
        text: String,
        /// What was expected: "a number" or "a number or true/false".
        expected: &'static str,
    },
    /// The unit after the number is not one of the variable's.
    #[error("{name}: unknown unit {unit:?}, allowed {}", .allowed.join(", "))]
    UnknownUnit {
        /// The variable.
        name: &'static str,
        /// The unit given.
        unit: String,
        /// Its SI unit and display units.
        allowed: Vec<&'static str>,
    },
    /// The value is refused by its variable; `message` tells it in the unit the user wrote,
    /// with the unit they probably meant ([`units::range_message`]).
    #[error("{message}")]
    Refused {
        /// The variable's own refusal (name, value in SI, allowed range).
        #[source]
        error: ValueError,
        /// The message as the user reads it.
        message: String,
    },
    /// An override without `=`.
    #[error("{assignment:?}: expected name=value")]
    NotAnAssignment {
        /// The text given.
        assignment: String,
    },
    /// Linked names of different units (one value is set to all of them).
    #[error(
        "cannot link {first} ({first_unit}) with {name} ({unit}): linked parameters take one \
         value and must share a unit"
    )]
    UnitMismatch {
        /// The first name of the list.
        first: &'static str,
        /// Its unit.
        first_unit: &'static str,
        /// The name of another unit.
        name: &'static str,
        /// Its unit.
        unit: &'static str,
    },
    /// A name given twice in a list of linked names.
    #[error("{name} is listed twice in {list:?}")]
    ListedTwice {
        /// The name.
        name: String,
        /// The list as given.
        list: String,
    },
    /// A parameter file's entry that is no number, Boolean or string.
    #[error(
        "{file}: {key}: expected a number, a boolean or a string with a unit, found \
         {found}{}",
        did_you_mean(.key)
    )]
    FileEntry {
        /// The file (or table) the entry is in.
        file: String,
        /// The entry's dotted name.
        key: String,
        /// The value found, as JSON.
        found: String,
    },
    /// A parameter file that is not a table.
    #[error("{file}: expected a table of variable names")]
    NotATable {
        /// The file (or table).
        file: String,
    },
    /// An entry of a parameter file refused.
    #[error("{file}: {error}")]
    InFile {
        /// The file (or table) the entry is in.
        file: String,
        /// Why the entry is refused.
        #[source]
        error: Box<AssignmentError>,
    },
}

/// Looks up a settable parameter or input by name; an unknown name is answered with the nearest
/// settable names ("did you mean").
pub fn parameter(name: &str) -> Result<&'static Variable, AssignmentError> {
    let name = name.to_string();
    match by_name(&name) {
        Some((_, v)) if matches!(v.access, Access::Param { .. }) => Ok(v),
        Some(_) => Err(AssignmentError::NotSettable { name }),
        None => Err(AssignmentError::Unknown { name }),
    }
}

/// "; did you mean a or b?" with the settable names nearest to `name`, or nothing.
pub fn did_you_mean(name: &str) -> String {
    hint(suggestions(name, true))
}

/// "; did you mean a or b?" with the names of any kind (outputs too) nearest to `name`.
pub fn did_you_mean_any(name: &str) -> String {
    hint(suggestions(name, false))
}

fn hint(near: Vec<&'static str>) -> String {
    if near.is_empty() {
        String::new()
    } else {
        format!("; did you mean {}?", near.join(" or "))
    }
}

/// A name without case, dots and underscores (`drive_torque` and `drive.torque` are alike).
fn normalized(name: &str) -> String {
    name.chars()
        .filter(|c| c.is_alphanumeric())
        .flat_map(char::to_lowercase)
        .collect()
}

/// Edit distance (insertions, deletions, substitutions), ignoring ASCII case.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.to_ascii_lowercase().chars().collect();
    let b: Vec<char> = b.to_ascii_lowercase().chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.iter().enumerate() {
        let mut diag = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let next = (diag + usize::from(ca != cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            diag = row[j + 1];
            row[j + 1] = next;
        }
    }
    row[b.len()]
}

/// The settable names (every name unless `settable_only`) nearest to `name`, at most three, in
/// this order: those equal to it or to one of its dotted tails but for case, dots and
/// underscores (`operating.drive_torque` → `drive.torque`), those it is the stem of
/// (`pinion.support_stiffness` → `..._x`, `_y`, `_z`), those within an edit distance of a third
/// of its length; else those that end with the same last component (`Ra` → `pinion.Ra`,
/// `gear.Ra`). Never `name` itself.
fn suggestions(name: &str, settable_only: bool) -> Vec<&'static str> {
    let settable = || {
        variables().iter().filter(move |v| {
            (!settable_only || matches!(v.access, Access::Param { .. })) && v.name != name
        })
    };
    let tails: Vec<String> = name
        .match_indices('.')
        .map(|(i, _)| normalized(&name[i + 1..]))
        .chain([normalized(name)])
        .collect();
    let mut names: Vec<&'static str> = settable()
        .filter(|v| tails.contains(&normalized(v.name)))
        .map(|v| v.name)
        .collect();
    let stem = format!("{name}_");
    names.extend(
        settable()
            .filter(|v| v.name.starts_with(&stem))
            .map(|v| v.name),
    );
    let limit = (name.chars().count() / 3).max(2);
    let mut near: Vec<(usize, &'static str)> = settable()
        .map(|v| (edit_distance(name, v.name), v.name))
        .filter(|&(d, _)| d <= limit)
        .collect();
    near.sort();
    names.extend(near.into_iter().map(|(_, n)| n));
    if names.is_empty() {
        let last = name.rsplit('.').next().unwrap_or(name);
        names = settable()
            .filter(|v| v.name.rsplit('.').next() == Some(last))
            .map(|v| v.name)
            .collect();
    }
    let mut unique = Vec::new();
    for n in names {
        if !unique.contains(&n) {
            unique.push(n);
        }
    }
    unique.truncate(3);
    unique
}

/// A value as written: the number's text and the unit's (empty for none), the micro sign
/// (U+00B5) and the Greek mu (U+03BC) read as the display units' "u".
fn split_value(text: &str) -> (&str, String) {
    let text = text.trim();
    let split = text
        .find(|c: char| c.is_alphabetic() && c != 'e' && c != 'E')
        .unwrap_or(text.len());
    let (num, unit) = (text[..split].trim(), text[split..].trim());
    (num, unit.replace(['µ', 'μ'], "u"))
}

/// Parses a value for `var`: a number in SI units, or a number followed by one of the variable's
/// display units (e.g. "0.8um" or "0.8µm", "2500rpm", "20deg"); a boolean also reads `true` and
/// `false`.
pub fn parse_value(var: &Variable, text: &str) -> Result<f64, AssignmentError> {
    let text = text.trim();
    if var.ty == VarType::Boolean {
        match text.to_ascii_lowercase().as_str() {
            "true" => return Ok(1.0),
            "false" => return Ok(0.0),
            _ => {}
        }
    }
    let (num, unit) = split_value(text);
    let unreadable = || AssignmentError::Unreadable {
        name: var.name,
        text: text.to_string(),
        expected: if var.ty == VarType::Boolean {
            "a number or true/false"
        } else {
            "a number"
        },
    };
    let x: f64 = num.parse().map_err(|_| unreadable())?;
    if unit.is_empty() || unit == var.unit.name() {
        return Ok(x);
    }
    let units = var.unit.display_units();
    let d = units
        .iter()
        .find(|d| d.name == unit)
        .ok_or_else(|| AssignmentError::UnknownUnit {
            name: var.name,
            unit: unit.clone(),
            allowed: std::iter::once(var.unit.name())
                .chain(units.iter().map(|d| d.name))
                .collect(),
        })?;
    units::to_si(num, d).map_err(|_| unreadable())
}

/// Sets `var` to the value written as `text`; a value out of range is answered in the
/// variable's display unit, with the unit the user probably meant
/// ([`units::range_message`]).
pub fn set_text(params: &mut Params, var: &Variable, text: &str) -> Result<(), AssignmentError> {
    let v = parse_value(var, text)?;
    set_by_name(params, var.name, v).map_err(|error| {
        let (num, unit) = split_value(text);
        let unit = (!unit.is_empty() && unit != var.unit.name()).then_some(unit.as_str());
        let message = units::range_message(var, num, unit, v, error.to_string());
        AssignmentError::Refused { error, message }
    })
}

/// Applies one `name=value` override, reporting the variable, value and allowed range on error.
pub fn apply_assignment(params: &mut Params, assignment: &str) -> Result<(), AssignmentError> {
    let (name, value) =
        assignment
            .split_once('=')
            .ok_or_else(|| AssignmentError::NotAnAssignment {
                assignment: assignment.to_string(),
            })?;
    let var = parameter(name.trim())?;
    set_text(params, var, value)
}

/// Parses a comma-separated list of linked parameter names: all must be settable, distinct and
/// in the same unit (one value is set to all of them).
pub fn linked_names(list: &str) -> Result<Vec<String>, AssignmentError> {
    let names: Vec<String> = list.split(',').map(|s| s.trim().to_string()).collect();
    let first = parameter(&names[0])?;
    for (i, n) in names.iter().enumerate() {
        let var = parameter(n)?;
        if var.unit != first.unit {
            return Err(AssignmentError::UnitMismatch {
                first: first.name,
                first_unit: first.unit.name(),
                name: var.name,
                unit: var.unit.name(),
            });
        }
        if names[..i].contains(n) {
            return Err(AssignmentError::ListedTwice {
                name: n.clone(),
                list: list.to_string(),
            });
        }
    }
    Ok(names)
}

/// Applies the values of a parameter file: a TOML or JSON table whose keys are the FMU's variable
/// names, written dotted (`"pinion.Ra" = "0.8um"`) or as nested tables (`[pinion] Ra = 0.8e-6`),
/// values numbers (SI), booleans, or strings with a display unit. `source` names the file in
/// errors.
pub fn apply_file(
    params: &mut Params,
    table: &serde_json::Value,
    source: &str,
) -> Result<(), AssignmentError> {
    fn walk(
        params: &mut Params,
        prefix: &str,
        value: &serde_json::Value,
        source: &str,
    ) -> Result<(), AssignmentError> {
        use serde_json::Value;
        let text = match value {
            Value::Object(map) => {
                for (key, v) in map {
                    let name = if prefix.is_empty() {
                        key.clone()
                    } else {
                        format!("{prefix}.{key}")
                    };
                    walk(params, &name, v, source)?;
                }
                return Ok(());
            }
            Value::Bool(b) => b.to_string(),
            Value::Number(n) => n.to_string(),
            Value::String(s) => s.clone(),
            other => {
                return Err(AssignmentError::FileEntry {
                    file: source.to_string(),
                    key: prefix.to_string(),
                    found: other.to_string(),
                })
            }
        };
        let in_file = |e| AssignmentError::InFile {
            file: source.to_string(),
            error: Box::new(e),
        };
        let var = parameter(prefix).map_err(in_file)?;
        set_text(params, var, &text).map_err(in_file)
    }
    if !table.is_object() {
        return Err(AssignmentError::NotATable {
            file: source.to_string(),
        });
    }
    walk(params, "", table, source)
}

/// Sets every linked parameter to `value` (SI); a value out of range is answered as by
/// [`set_text`].
pub fn set_linked(
    params: &mut Params,
    names: &[String],
    value: f64,
) -> Result<(), AssignmentError> {
    for n in names {
        set_by_name(params, n, value).map_err(|error| {
            let message = match by_name(n) {
                Some((_, var)) => {
                    let num = beveloid_fmi::fmi::model_description::format_real(value);
                    units::range_message(var, &num, None, value, error.to_string())
                }
                None => error.to_string(),
            };
            AssignmentError::Refused { error, message }
        })?;
    }
    Ok(())
}

/// The display unit preferred for a variable and its factor from SI, or the SI unit.
pub fn display_unit(var: &Variable) -> (String, f64) {
    match var.display_unit.and_then(|name| {
        var.unit
            .display_units()
            .iter()
            .find(|d| d.name == name)
            .copied()
    }) {
        Some(d) if d.name == "um" => ("µm".into(), d.factor),
        Some(d) => (d.name.into(), d.factor),
        None => (var.unit.name().into(), 1.0),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overrides_accept_display_units_and_report_ranges() {
        let mut p = Params::default();
        apply_assignment(&mut p, "pinion.Ra=0.8um").unwrap();
        assert!((p.pinion.ra - 0.8e-6).abs() < 1e-18);
        apply_assignment(&mut p, "operating.speed=3000rpm").unwrap();
        assert!((p.operating.speed - 100.0 * std::f64::consts::PI).abs() < 1e-9);
        apply_assignment(&mut p, "mesh.backlash0=1e-4").unwrap();
        assert_eq!(p.mesh.backlash0, 1e-4);
        let e = apply_assignment(&mut p, "pinion.Ra=-1").unwrap_err();
        let AssignmentError::Refused { error, .. } = &e else {
            panic!("not a refused value: {e:?}");
        };
        assert_eq!((error.name.as_str(), error.value), ("pinion.Ra", -1.0));
        let e = e.to_string();
        assert!(
            e.contains("pinion.Ra") && e.contains("-1") && e.contains("[0.01, 50] um"),
            "{e}"
        );
        let e = apply_assignment(&mut p, "pinion.Ra=1furlong").unwrap_err();
        assert!(
            matches!(&e, AssignmentError::UnknownUnit { name: "pinion.Ra", unit, .. } if unit == "furlong"),
            "{e:?}"
        );
        let e = apply_assignment(&mut p, "nope=1").unwrap_err();
        assert_eq!(
            e,
            AssignmentError::Unknown {
                name: "nope".into()
            }
        );
        assert!(e.to_string().contains("nope"));
        let e = apply_assignment(&mut p, "pinion.Ra").unwrap_err();
        assert_eq!(e.to_string(), "\"pinion.Ra\": expected name=value");
        assert!(linked_names("pinion.Ra,gear.Ra").is_ok());
        assert!(linked_names("pinion.Ra,mesh.dte").is_err());
    }

    #[test]
    fn micro_sign_booleans_and_suggestions() {
        let mut p = Params::default();
        apply_assignment(&mut p, "pinion.Ra=0.5µm").unwrap();
        assert!((p.pinion.ra - 0.5e-6).abs() < 1e-18);
        apply_assignment(&mut p, "gear.Ra=0.7 μm").unwrap();
        assert!((p.gear.ra - 0.7e-6).abs() < 1e-18);
        apply_assignment(&mut p, "model.friction=false").unwrap();
        assert!(!p.model.friction);
        apply_assignment(&mut p, "model.friction=TRUE").unwrap();
        assert!(p.model.friction);
        assert!(apply_assignment(&mut p, "mesh.backlash0=true").is_err());
        let e = apply_assignment(&mut p, "pinion.ra=1e-6").unwrap_err();
        assert!(e.to_string().contains("did you mean pinion.Ra"), "{e}");
        let e = linked_names("pinion.Ra,operating.speed").unwrap_err();
        assert!(
            matches!(
                e,
                AssignmentError::UnitMismatch {
                    first: "pinion.Ra",
                    first_unit: "m",
                    name: "operating.speed",
                    unit: "rad/s"
                }
            ),
            "{e:?}"
        );
        assert!(e.to_string().contains("unit"), "{e}");
        let e = linked_names("pinion.Ra,pinion.Ra").unwrap_err();
        assert!(matches!(&e, AssignmentError::ListedTwice { name, .. } if name == "pinion.Ra"));
    }

    /// A parameter file that names a few variables of one gear changes those and nothing else:
    /// the gear keeps its own teeth, helix and cone (a loader that deserialized `[gear]` into a
    /// parameter struct with defaults once gave it the pinion's, silently).
    #[test]
    fn a_partial_gear_table_changes_only_what_it_names() {
        let table = serde_json::json!({"gear": {"mass": 77.6, "Ra": 2e-7}});
        let mut p = Params::default();
        apply_file(&mut p, &table, "test").unwrap();
        let d = Params::default();
        assert_eq!(p.gear.mass, 77.6);
        assert_eq!(p.gear.ra, 2e-7);
        assert_eq!(
            (p.gear.teeth, p.gear.helix_angle, p.gear.cone_angle),
            (d.gear.teeth, d.gear.helix_angle, d.gear.cone_angle)
        );
        assert_ne!(p.gear.teeth, p.pinion.teeth);
        assert_eq!(p.pinion, d.pinion);
    }
}
