//! A top view of planned tasks as SVG: the room and its walls, every body where it started
//! (outlined) and where it ended (filled), the moved ones marked, and the robot's path; in a
//! spatial domain, items in their classes' colours and the furniture seen from the room below.

use std::fmt::Write;

use atamp_compiler::ir::ObjectId;
use atamp_geometry::Shape2;

use crate::elevation::{class_colour, elevations, Elevations};
use crate::model::Model;
use crate::plan::TampPlan;
use crate::shapes::footprint;
use crate::state::ContinuousState;

/// Pixels per metre.
const SCALE: f64 = 100.0;
/// Pixels around the room.
const MARGIN: f64 = 30.0;

/// The SVG of `plans`, carried out one after the other from the first one's start: one task
/// drawn as its change of state; several as a strip, one panel a task, each the scene after it
/// (moved bodies marked with where the task found them) and the path the robot drove in it.
pub fn render(model: &Model, plans: &[TampPlan]) -> String {
    let Some(first) = plans.first() else {
        let nothing = ContinuousState::default();
        return render_states(model, &nothing, &nothing, &[], "no plans");
    };
    if plans.len() == 1 {
        return render_states(
            model,
            &first.start,
            &first.end,
            &base_paths(first),
            &format!("{}: cost {:.2}", first.task, first.cost),
        );
    }
    let panels: Vec<Drawing> = plans
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let caption = format!("after task {}, {}: cost {:.2}", i + 1, p.task, p.cost);
            top_view(model, &p.start, &p.end, &base_paths(p), &caption)
        })
        .collect();
    strip(&panels)
}

/// The paths a plan's base motions drive.
fn base_paths(plan: &TampPlan) -> Vec<&[Vec<f64>]> {
    plan.steps
        .iter()
        .filter_map(|s| s.motion.as_ref().filter(|m| m.kind.is_base()).map(|m| m.path.as_slice()))
        .collect()
}

/// Drawings side by side in one SVG, each kept whole as a nested `<svg>`.
fn strip(panels: &[Drawing]) -> String {
    const GAP: f64 = 12.0;
    let width: f64 = panels.iter().map(|p| p.width).sum::<f64>() + GAP * (panels.len() as f64 - 1.0);
    let height = panels.iter().map(|p| p.height).fold(0.0, f64::max);
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}">"#
    );
    let mut x = 0.0;
    for panel in panels {
        // Each panel's own root element, moved along: `<svg x=… ` nests a document as it is.
        let _ = write!(svg, "{}", panel.svg.replacen("<svg ", &format!("<svg x=\"{x:.0}\" "), 1));
        x += panel.width + GAP;
    }
    svg.push_str("</svg>\n");
    svg
}

/// The SVG of a change of state: bodies where they ended, the moved ones marked with where they
/// were, the robot where it started, and the `paths` it drove.
pub fn render_states(
    model: &Model,
    before: &ContinuousState,
    after: &ContinuousState,
    paths: &[&[Vec<f64>]],
    caption: &str,
) -> String {
    top_view(model, before, after, paths, caption).svg
}

/// A drawing and the room it takes.
struct Drawing {
    svg: String,
    width: f64,
    height: f64,
}

/// [`render_states`]'s drawing, with its size.
fn top_view(
    model: &Model,
    before: &ContinuousState,
    after: &ContinuousState,
    paths: &[&[Vec<f64>]],
    caption: &str,
) -> Drawing {
    let (min, max) = model.workspace;
    let (width, room_height) =
        ((max.x - min.x) * SCALE + 2.0 * MARGIN, (max.y - min.y) * SCALE + 2.0 * MARGIN + 24.0);
    // A spatial domain's furniture is drawn below the room, seen from it.
    let Elevations { svg: front, height: below, .. } = elevations(model, before, after, room_height + 16.0);
    let height = if below > 0.0 { room_height + 16.0 + below } else { room_height };
    let x = |v: f64| MARGIN + (v - min.x) * SCALE;
    let y = |v: f64| MARGIN + (max.y - v) * SCALE;
    let mut svg = String::new();
    let _ = writeln!(
        svg,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif" font-size="11">"#
    );
    let _ = writeln!(svg, r##"<rect width="100%" height="100%" fill="#ffffff"/>"##);
    let _ = writeln!(
        svg,
        r##"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" fill="#f7f5ef" stroke="#333333" stroke-width="6"/>"##,
        x(min.x),
        y(max.y),
        (max.x - min.x) * SCALE,
        (max.y - min.y) * SCALE
    );
    let robot = model.robot();
    // From above: where a body stands on the floor, and the floor it covers (a spatial
    // body's footprint).
    let pose_of = |state: &ContinuousState, o: ObjectId| {
        state.get(model.pose, &[o]).map(|v| model.floor_of(v).to_vec())
    };
    let outlines: Vec<Option<Shape2>> = (0..model.scene.objects.len())
        .map(|o| model.shapes[o].clone().or_else(|| model.solids[o].as_ref().map(footprint)))
        .collect();
    let bodies: Vec<ObjectId> = (0..model.scene.objects.len() as u32)
        .map(ObjectId)
        .filter(|o| *o != robot && outlines[o.0 as usize].is_some())
        .collect();
    for o in &bodies {
        if let (Some(shape), Some(p)) = (&outlines[o.0 as usize], pose_of(before, *o)) {
            let moved = pose_of(after, *o).is_some_and(|q| q != p);
            if moved {
                shape_svg(
                    &mut svg,
                    shape,
                    &p,
                    &x,
                    &y,
                    r##"fill="none" stroke="#e07b00" stroke-width="1.5" stroke-dasharray="4 3""##,
                );
            }
        }
    }
    let mut path = String::new();
    for q in paths.iter().flat_map(|p| p.iter()) {
        let _ = write!(path, "{:.1},{:.1} ", x(q[0]), y(q[1]));
    }
    if !path.is_empty() {
        let _ = writeln!(
            svg,
            r##"<polyline points="{}" fill="none" stroke="#1f5fbf" stroke-width="2" stroke-linejoin="round" opacity="0.8"/>"##,
            path.trim_end()
        );
    }
    for o in &bodies {
        if let (Some(shape), Some(p)) = (&outlines[o.0 as usize], pose_of(after, *o)) {
            let moved = pose_of(before, *o).is_some_and(|q| q != p);
            let style = match (moved, model.spatial && model.movable[o.0 as usize]) {
                // Items in space in their classes' colours, the moved ones outlined.
                (true, true) => {
                    format!(r##"fill="{}" stroke="#e07b00" stroke-width="2.5""##, class_colour(model, *o))
                }
                (false, true) => {
                    format!(r##"fill="{}" stroke="#222222" stroke-width="1""##, class_colour(model, *o))
                }
                (true, false) => r##"fill="#f0a040" stroke="#a05000" stroke-width="1.5""##.to_string(),
                (false, false) => r##"fill="#9a9a9a" stroke="#555555" stroke-width="1""##.to_string(),
            };
            shape_svg(&mut svg, shape, &p, &x, &y, &style);
            let _ = writeln!(
                svg,
                r##"<text x="{:.1}" y="{:.1}" text-anchor="middle" dominant-baseline="central" fill="#111111">{}</text>"##,
                x(p[0]),
                y(p[1]),
                model.name(*o)
            );
        }
    }
    if let (Some(shape), Some(p)) = (&model.shapes[robot.0 as usize], pose_of(before, robot)) {
        shape_svg(
            &mut svg,
            shape,
            &p,
            &x,
            &y,
            r##"fill="#1f5fbf" fill-opacity="0.35" stroke="#1f5fbf" stroke-width="1.5""##,
        );
    }
    let _ = writeln!(
        svg,
        r##"<text x="{MARGIN:.0}" y="{:.1}" fill="#111111">{caption} (orange: moved, dashed: where it was)</text>"##,
        room_height - 8.0
    );
    svg.push_str(&front);
    svg.push_str("</svg>\n");
    Drawing { svg, width, height }
}

/// A planar shape at a pose, as an SVG element.
fn shape_svg(
    svg: &mut String,
    shape: &Shape2,
    pose: &[f64],
    x: &impl Fn(f64) -> f64,
    y: &impl Fn(f64) -> f64,
    style: &str,
) {
    let (px, py, yaw) = (pose[0], pose[1], pose.get(2).copied().unwrap_or(0.0));
    match shape {
        Shape2::Disk { radius } => {
            let _ = writeln!(
                svg,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" {style}/>"#,
                x(px),
                y(py),
                radius * SCALE
            );
        }
        Shape2::Box { half_extents } => {
            let (c, s) = (yaw.cos(), yaw.sin());
            let corners: Vec<String> = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]
                .iter()
                .map(|(i, j)| {
                    let (dx, dy) = (i * half_extents.x, j * half_extents.y);
                    format!("{:.1},{:.1}", x(px + c * dx - s * dy), y(py + s * dx + c * dy))
                })
                .collect();
            let _ = writeln!(svg, r#"<polygon points="{}" {style}/>"#, corners.join(" "));
        }
        Shape2::Compound { parts } => {
            // Each part at its pose in the body's frame, composed with the body's.
            let (c, s) = (yaw.cos(), yaw.sin());
            for (at, part) in parts {
                let (ax, ay) = (at.translation.x, at.translation.y);
                let placed = [px + c * ax - s * ay, py + s * ax + c * ay, yaw + atamp_geometry::yaw_of(at)];
                shape_svg(svg, part, &placed, x, y, style);
            }
        }
        other => {
            // Other shapes are drawn as their bounding circle.
            let radius = match other {
                Shape2::Capsule { half_length, radius } => half_length + radius,
                Shape2::ConvexHull { points } => points.iter().map(|p| p.coords.norm()).fold(0.0, f64::max),
                _ => 0.5,
            };
            let _ = writeln!(
                svg,
                r#"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" {style}/>"#,
                x(px),
                y(py),
                radius * SCALE
            );
        }
    }
}
