//! A sequence drawn as a strip of states, as the paper's figure 5 (left) draws one trial: one
//! row per planner, one column per state (the start, then the end of each task), each the
//! furniture seen from the room with the items on it in their classes' colours, those the task
//! moved outlined in orange.

use std::fmt::Write;

use crate::elevation::elevations;
use crate::model::Model;
use crate::state::ContinuousState;

/// How much a state's elevations are scaled down in the strip.
const SHRINK: f64 = 0.6;
/// Pixels left of the first column, for the rows' names.
const LABEL_WIDTH: f64 = 110.0;
/// Pixels above each row, for the columns' captions.
const CAPTION_HEIGHT: f64 = 30.0;

/// One row of the strip: a planner's name and its states, the start first.
pub struct StripRow<'a> {
    /// The planner.
    pub name: &'a str,
    /// The start, then the state after each task.
    pub states: &'a [ContinuousState],
}

/// The SVG of `rows`, each state's column captioned with `captions` (the task that ended there;
/// the start's first). Nothing drawn for a planar domain but the captions.
pub fn strip(model: &Model, rows: &[StripRow<'_>], captions: &[String]) -> String {
    // Every cell is as wide and as tall as the largest, so the columns line up.
    let cells: Vec<Vec<_>> = rows
        .iter()
        .map(|row| {
            (0..row.states.len())
                .map(|k| elevations(model, &row.states[k.saturating_sub(1)], &row.states[k], 0.0))
                .collect()
        })
        .collect();
    let cell_width = cells.iter().flatten().map(|e| e.width).fold(0.0, f64::max) * SHRINK;
    let cell_height = cells.iter().flatten().map(|e| e.height).fold(0.0, f64::max) * SHRINK;
    let columns = rows.iter().map(|row| row.states.len()).max().unwrap_or(0);
    let row_height = cell_height + CAPTION_HEIGHT;
    let width = LABEL_WIDTH + columns as f64 * cell_width;
    let height = rows.len() as f64 * row_height + 10.0;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(svg, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
    for (r, (row, cells)) in rows.iter().zip(&cells).enumerate() {
        let top = r as f64 * row_height;
        let _ = writeln!(
            svg,
            r##"<text x="8" y="{:.1}" font-weight="bold" fill="#111111">{}</text>"##,
            top + CAPTION_HEIGHT + cell_height / 2.0,
            row.name
        );
        for (k, cell) in cells.iter().enumerate() {
            let left = LABEL_WIDTH + k as f64 * cell_width;
            let caption = captions.get(k).map_or("", String::as_str);
            let _ = writeln!(
                svg,
                r##"<text x="{:.1}" y="{:.1}" fill="#111111">{}</text>"##,
                left + 8.0,
                top + CAPTION_HEIGHT - 8.0,
                escape(caption)
            );
            let _ = writeln!(
                svg,
                r#"<g transform="translate({left:.1} {:.1}) scale({SHRINK})">"#,
                top + CAPTION_HEIGHT
            );
            svg.push_str(&cell.svg);
            svg.push_str("</g>\n");
        }
    }
    svg.push_str("</svg>\n");
    svg
}

/// `text` safe inside an SVG element.
fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}
