//! The variable table as Markdown (committed as `variables.md` beside each model, and in docs/fmu.md) and HTML (the
//! FMU's `documentation/index.html`), from the same table as the model description.

use super::model_description::{causality, format_value, start_value, variability};
use super::FmuModel;
use crate::fmi::variables::Access;

/// Header and rows: vr, name, type, causality, variability, unit (display unit), start,
/// allowed range, description.
pub fn rows<M: FmuModel>() -> (Vec<&'static str>, Vec<Vec<String>>) {
    let header = vec![
        "vr",
        "name",
        "type",
        "causality",
        "variability",
        "unit",
        "start",
        "range",
        "description",
    ];
    let rows = M::variables()
        .iter()
        .enumerate()
        .map(|(vr, v)| {
            let unit = match (v.unit.name(), v.display_unit) {
                ("1", _) => String::new(),
                (u, Some(d)) => format!("{u} ({d})"),
                (u, None) => u.to_string(),
            };
            let range = match v.access {
                Access::Param { bounds, .. } if v.ty != crate::fmi::variables::VarType::Boolean => {
                    let (lo, hi) = (format_value(v, bounds.min), format_value(v, bounds.max));
                    let open = |o: bool, a: char, b: char| if o { a } else { b };
                    format!(
                        "{}{lo}, {hi}{}",
                        open(bounds.min_open, '(', '['),
                        open(bounds.max_open, ')', ']')
                    )
                }
                _ => String::new(),
            };
            vec![
                vr.to_string(),
                v.name.to_string(),
                super::instance::type_name(v.ty).to_string(),
                causality(v).to_string(),
                variability(v).to_string(),
                unit,
                start_value::<M>(v).unwrap_or_default(),
                range,
                v.description.to_string(),
            ]
        })
        .collect();
    (header, rows)
}

/// The Markdown table (committed as `variables.md` beside the model, e.g. `src/stepper/`).
pub fn variables_markdown<M: FmuModel>() -> String {
    let (header, rows) = rows::<M>();
    let esc = |s: &str| s.replace('|', "\\|");
    let mut md = format!(
        "# Variables of the {} FMU\n\nGenerated from the FMU's variable table (the file `variables.rs` or the \
         folder `variables/` in the model's folder); value reference = vr. Values in SI units; start values are the defaults.\n\n",
        M::info().model_identifier
    );
    md += &format!("| {} |\n", header.join(" | "));
    md += &format!("|{}\n", "---|".repeat(header.len()));
    for r in rows {
        let cells: Vec<String> = r.iter().map(|c| esc(c)).collect();
        md += &format!("| {} |\n", cells.join(" | "));
    }
    md
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// `documentation/index.html`: the description, the model's user guide (drive modes,
/// connections, communication step, ...), and the variable table.
pub fn index_html<M: FmuModel>() -> String {
    let info = M::info();
    let (header, rows) = rows::<M>();
    let mut h = format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{id}</title></head><body>\n\
         <h1>{name} ({id})</h1>\n<p>{desc}</p>\n<p>FMI 2.0 Co-Simulation, version {version}. \
         Values in SI units.</p>\n",
        id = html_escape(info.model_identifier),
        name = html_escape(info.model_name),
        desc = html_escape(info.description),
        version = super::model_description::VERSION,
    );
    for (heading, paragraphs) in info.user_guide {
        h += &format!("<h2>{}</h2>\n", html_escape(heading));
        for p in paragraphs.iter() {
            h += &format!("<p>{}</p>\n", html_escape(p));
        }
    }
    h += "<h2>Variables</h2>\n<table border=\"1\">\n<tr>";
    for c in header {
        h += &format!("<th>{c}</th>");
    }
    h += "</tr>\n";
    for r in rows {
        h += "<tr>";
        for c in r {
            h += &format!("<td>{}</td>", html_escape(&c));
        }
        h += "</tr>\n";
    }
    h += "</table>\n</body></html>\n";
    h
}
