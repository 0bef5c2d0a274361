//! `documentation/index.html` of an FMU: its variables, units and defaults, as a page that any
//! browser shows. It is written from the model description, the one source of both.

use std::fmt::Write;

use anyhow::{Context, Result};
use fmi_schema::fmi2::ModelDescription;

/// Escapes text for HTML.
fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The page of the FMU that `md` describes.
pub fn html(md: &ModelDescription) -> Result<String> {
    let text = |a: &Option<String>| a.clone().unwrap_or_default();
    let step: f64 = md
        .default_experiment
        .as_ref()
        .and_then(|e| e.step_size.as_ref())
        .context("no default step size")?
        .parse()?;
    let mut h = String::new();
    // Writing into a String cannot fail; the results are ignored on purpose.
    let _ = writeln!(
        h,
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{0}</title>\
         <style>body{{font-family:sans-serif}}td,th{{padding:2px 8px;text-align:left}}</style>\
         </head><body>\n<h1>{0}</h1>\n<p>{1}</p>\n<p>FMI 2.0 co-simulation, version {2}, \
         GUID {3}; default step {4} s.</p>",
        escape(&md.model_name),
        escape(&text(&md.description)),
        escape(&text(&md.version)),
        escape(&md.guid),
        step
    );
    let _ = writeln!(
        h,
        "<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th>\
         <th>unit</th><th>start</th><th>description</th></tr>"
    );
    for v in &md.model_variables.variables {
        let t = v
            .type_element()
            .with_context(|| format!("variable {}", v.name))?;
        let attr = |a: Option<&str>| a.unwrap_or("").to_string();
        let cells = [
            attr(v.causality.as_ref().map(|c| c.text())),
            attr(v.variability.as_ref().map(|c| c.text())),
            t.base_type().as_str().to_string(),
            attr(t.unit()),
            attr(t.start()),
            text(&v.description),
        ];
        let _ = write!(h, "<tr><td><code>{}</code></td>", escape(&v.name));
        for c in cells {
            let _ = write!(h, "<td>{}</td>", escape(&c));
        }
        let _ = writeln!(h, "</tr>");
    }
    let _ = writeln!(h, "</table>\n</body></html>");
    Ok(h)
}
