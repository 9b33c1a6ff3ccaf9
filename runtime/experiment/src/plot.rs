//! The plot of an evaluation as SVG, after the paper's figure 4 (right): each planner's average
//! cost at each position of the task sequence, with its 95% confidence band, on shared axes.

use std::fmt::Write;

use crate::summary::Summary;

const WIDTH: f64 = 640.0;
const HEIGHT: f64 = 400.0;
const LEFT: f64 = 64.0;
const RIGHT: f64 = 150.0;
const TOP: f64 = 36.0;
const BOTTOM: f64 = 48.0;
/// One colour per planner, in the summary's order (colour-blind-safe, from Okabe & Ito).
const COLOURS: [&str; 4] = ["#d55e00", "#0072b2", "#e69f00", "#009e73"];

/// The SVG plot of `summary`'s cost by position, titled `title`.
pub fn plot_by_position(summary: &Summary, title: &str) -> String {
    let length = summary.planners.iter().map(|p| p.by_position.len()).max().unwrap_or(0).max(1);
    let top = summary
        .planners
        .iter()
        .flat_map(|p| p.by_position.iter().map(|i| i.high))
        .filter(|v| v.is_finite())
        .fold(1.0_f64, f64::max);
    let y_max = nice_ceiling(top);
    let (plot_w, plot_h) = (WIDTH - LEFT - RIGHT, HEIGHT - TOP - BOTTOM);
    let x = |position: usize| LEFT + plot_w * (position as f64 / (length.max(2) - 1) as f64);
    let y = |value: f64| TOP + plot_h * (1.0 - value.clamp(0.0, y_max) / y_max);

    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{WIDTH}" height="{HEIGHT}" viewBox="0 0 {WIDTH} {HEIGHT}" font-family="sans-serif" font-size="12">"#
    );
    let _ = writeln!(svg, r#"<rect width="{WIDTH}" height="{HEIGHT}" fill="white"/>"#);
    let _ = writeln!(
        svg,
        r#"<text x="{}" y="20" font-size="14" text-anchor="middle">{}</text>"#,
        LEFT + plot_w / 2.0,
        escape(title)
    );
    // Axes, grid lines and ticks.
    for k in 0..=5 {
        let value = y_max * k as f64 / 5.0;
        let at = y(value);
        let _ = writeln!(
            svg,
            "<line x1=\"{LEFT}\" y1=\"{at:.1}\" x2=\"{:.1}\" y2=\"{at:.1}\" stroke=\"#ddd\"/>\n<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">{}</text>",
            LEFT + plot_w,
            LEFT - 6.0,
            at + 4.0,
            format_tick(value)
        );
    }
    let step = (length / 10).max(1);
    for position in (0..length).filter(|p| p % step == 0 || p + 1 == length) {
        let _ = writeln!(
            svg,
            "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">{}</text>",
            x(position),
            TOP + plot_h + 16.0,
            position + 1
        );
    }
    let _ = writeln!(
        svg,
        "<rect x=\"{LEFT}\" y=\"{TOP}\" width=\"{plot_w:.1}\" height=\"{plot_h:.1}\" fill=\"none\" stroke=\"#444\"/>"
    );
    let _ = writeln!(
        svg,
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">task in the sequence</text>",
        LEFT + plot_w / 2.0,
        HEIGHT - 10.0
    );
    let _ = writeln!(
        svg,
        "<text transform=\"translate(16 {:.1}) rotate(-90)\" text-anchor=\"middle\">average cost of the task</text>",
        TOP + plot_h / 2.0
    );
    // Bands first, lines over them, then the legend.
    for (planner, colour) in summary.planners.iter().zip(COLOURS.iter().cycle()) {
        let points: Vec<(usize, &crate::summary::Interval)> =
            planner.by_position.iter().enumerate().filter(|(_, i)| i.mean.is_finite()).collect();
        if points.is_empty() {
            continue;
        }
        let upper = points.iter().map(|(p, i)| format!("{:.1},{:.1}", x(*p), y(i.high)));
        let lower = points.iter().rev().map(|(p, i)| format!("{:.1},{:.1}", x(*p), y(i.low)));
        let band: Vec<String> = upper.chain(lower).collect();
        let _ = writeln!(
            svg,
            r#"<polygon points="{}" fill="{colour}" fill-opacity="0.15" stroke="none"/>"#,
            band.join(" ")
        );
        let line: Vec<String> =
            points.iter().map(|(p, i)| format!("{:.1},{:.1}", x(*p), y(i.mean))).collect();
        let _ = writeln!(
            svg,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2"/>"#,
            line.join(" ")
        );
    }
    for (k, (planner, colour)) in summary.planners.iter().zip(COLOURS.iter().cycle()).enumerate() {
        let at = TOP + 12.0 + 20.0 * k as f64;
        let left = LEFT + plot_w + 14.0;
        let _ = writeln!(
            svg,
            "<line x1=\"{left:.1}\" y1=\"{at:.1}\" x2=\"{:.1}\" y2=\"{at:.1}\" stroke=\"{colour}\" stroke-width=\"3\"/>\n<text x=\"{:.1}\" y=\"{:.1}\">{}</text>",
            left + 20.0,
            left + 26.0,
            at + 4.0,
            escape(&planner.planner)
        );
    }
    svg.push_str("</svg>\n");
    svg
}

/// The least of 1, 2, 2.5 or 5 times a power of ten at or above `value`.
fn nice_ceiling(value: f64) -> f64 {
    let power = 10f64.powf(value.log10().floor());
    [1.0, 2.0, 2.5, 5.0, 10.0].iter().map(|m| m * power).find(|v| *v >= value).unwrap_or(10.0 * power)
}

fn format_tick(value: f64) -> String {
    if value.fract().abs() < 1e-9 {
        format!("{value:.0}")
    } else {
        format!("{value:.1}")
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ceilings_are_round() {
        assert_eq!(nice_ceiling(41.3), 50.0);
        assert_eq!(nice_ceiling(180.0), 200.0);
        assert_eq!(nice_ceiling(1.0), 1.0);
        assert_eq!(nice_ceiling(2.2), 2.5);
    }
}
