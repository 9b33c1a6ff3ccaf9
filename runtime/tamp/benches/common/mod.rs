//! What the TAMP benches share: how they print a spread of figures.

/// `median UNIT (min – max UNIT, n decisions)` of `values`, or `none`.
pub fn median(values: &mut [f64], unit: &str) -> String {
    if values.is_empty() {
        return "none".to_string();
    }
    values.sort_by(f64::total_cmp);
    format!(
        "{:.1} {unit} ({:.1} – {:.1} {unit}, {} decisions)",
        values[values.len() / 2],
        values[0],
        values[values.len() - 1],
        values.len()
    )
}
