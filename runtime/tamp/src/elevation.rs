//! Furniture seen from the room, for the SVG of a spatial domain: one elevation per fixed solid
//! (a cabinet from its open front, a table from where the robot stands), with the items over its
//! footprint where they ended, in their classes' colours, the moved ones outlined in orange.
//! Each solid is drawn as its parts' bounding boxes projected on the view's plane: exact for
//! upright boxes and cylinders seen from the side.

use std::fmt::Write;

use atamp_compiler::ir::ObjectId;
use atamp_geometry::{pose3, Dimension, Pose3, Probe, Shape3, Spatial};
use nalgebra::Point3;

use crate::model::Model;
use crate::state::ContinuousState;

/// Pixels per metre of an elevation.
const SCALE: f64 = 150.0;
/// Pixels around and between elevations.
const GAP: f64 = 30.0;
/// The colours of the movable classes, in the order the domain declares its types (the paper's
/// mugs blue, bottles red, bowls green in the cabinet).
const PALETTE: [&str; 6] = ["#3b6fd8", "#d8443b", "#3ba55c", "#c58a1b", "#8a4fc5", "#2aa6a6"];

/// A box in the world: its two corners.
type Bounds = (Point3<f64>, Point3<f64>);

/// Types named after a colour, drawn in it (the Fetch demonstration's `red`, `blue`, `green`).
const NAMED: [(&str, &str); 6] = [
    ("red", "#d8443b"),
    ("blue", "#3b6fd8"),
    ("green", "#3ba55c"),
    ("yellow", "#e0c020"),
    ("orange", "#c58a1b"),
    ("purple", "#8a4fc5"),
];

/// The fill colour of `object`'s class: the colour its type is named after, else its type's
/// place among the types of movable bodies.
pub fn class_colour(model: &Model, object: ObjectId) -> &'static str {
    let type_of = |o: usize| model.scene.objects[o].type_;
    let name = model.type_name(type_of(object.0 as usize));
    if let Some((_, colour)) = NAMED.iter().find(|(n, _)| *n == name) {
        return colour;
    }
    let mut movable_types: Vec<_> =
        (0..model.scene.objects.len()).filter(|o| model.movable[*o]).map(type_of).collect();
    movable_types.sort();
    movable_types.dedup();
    let own = type_of(object.0 as usize);
    movable_types.iter().position(|t| *t == own).map_or("#9a9a9a", |i| PALETTE[i % PALETTE.len()])
}

/// Elevations drawn: the SVG and the room they take.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Elevations {
    /// The SVG elements.
    pub svg: String,
    /// Their width, gaps included (px).
    pub width: f64,
    /// Their height below `top`, gaps included (px); 0 for a planar domain.
    pub height: f64,
}

/// The elevations of `after`'s furniture, side by side from `top` down, items moved since
/// `before` outlined. Nothing for a planar domain.
pub fn elevations(model: &Model, before: &ContinuousState, after: &ContinuousState, top: f64) -> Elevations {
    let mut svg = String::new();
    if !model.spatial {
        return Elevations::default();
    }
    let (min, max) = model.workspace;
    let centre = ((min.x + max.x) / 2.0, (min.y + max.y) / 2.0);
    let placed = |state: &ContinuousState, o: usize| {
        let solid = model.solids[o].as_ref()?;
        let v = state.get(model.pose, &[ObjectId(o as u32)])?;
        let c = |i: usize| v.get(i).copied().unwrap_or(0.0);
        Some(parts_bounds(solid, &pose3(c(0), c(1), c(2), c(3), c(4), c(5))))
    };
    let mut left = GAP;
    let mut tallest: f64 = 0.0;
    for furniture in
        (0..model.scene.objects.len()).filter(|o| !model.movable[*o] && !model.is_robot(ObjectId(*o as u32)))
    {
        let Some(parts) = placed(after, furniture) else { continue };
        let whole = merged(&parts);
        // Seen from the room's middle, along the axis it lies farther along.
        let (dx, dy) = ((whole.0.x + whole.1.x) / 2.0 - centre.0, (whole.0.y + whole.1.y) / 2.0 - centre.1);
        let (axis, flip) = if dx.abs() >= dy.abs() { (1, dx > 0.0) } else { (0, dy < 0.0) };
        // Horizontal: the other floor axis, as a viewer facing the furniture sees it.
        let across = |p: &Point3<f64>| if flip { -p[axis] } else { p[axis] };
        let (lo, hi) = ((across(&whole.0)).min(across(&whole.1)), (across(&whole.0)).max(across(&whole.1)));
        // The items whose centre stands over the furniture's footprint, where they ended.
        let over: Vec<(usize, Bounds)> = (0..model.scene.objects.len())
            .filter(|o| model.movable[*o])
            .filter_map(|o| placed(after, o).map(|b| (o, merged(&b))))
            .filter(|(_, b)| {
                let (cx, cy) = ((b.0.x + b.1.x) / 2.0, (b.0.y + b.1.y) / 2.0);
                cx >= whole.0.x && cx <= whole.1.x && cy >= whole.0.y && cy <= whole.1.y
            })
            .collect();
        let top_z = over.iter().map(|(_, b)| b.1.z).fold(whole.1.z, f64::max).max(0.0);
        let (width, height) = ((hi - lo) * SCALE, top_z * SCALE);
        let x = |v: f64| left + (v - lo) * SCALE;
        let z = |v: f64| top + height - v * SCALE;
        let rect = |svg: &mut String, b: &Bounds, style: &str| {
            let (a, c) = (across(&b.0), across(&b.1));
            let _ = writeln!(
                svg,
                r#"<rect x="{:.1}" y="{:.1}" width="{:.1}" height="{:.1}" {style}/>"#,
                x(a.min(c)),
                z(b.1.z),
                (a - c).abs() * SCALE,
                (b.1.z - b.0.z) * SCALE
            );
        };
        for part in &parts {
            rect(&mut svg, part, r##"fill="#d9d2c3" stroke="#6b5f4a" stroke-width="1""##);
        }
        for (item, bounds) in over {
            let moved = placed(before, item).map(|b| merged(&b)) != Some(bounds);
            let stroke = if moved {
                r##"stroke="#e07b00" stroke-width="2.5""##
            } else {
                r##"stroke="#222222" stroke-width="1""##
            };
            let style = format!(r#"fill="{}" {stroke}"#, class_colour(model, ObjectId(item as u32)));
            rect(&mut svg, &bounds, &style);
            let _ = writeln!(
                svg,
                r##"<text x="{:.1}" y="{:.1}" text-anchor="middle" font-size="9" fill="#111111">{}</text>"##,
                x((across(&bounds.0) + across(&bounds.1)) / 2.0),
                z(bounds.1.z) - 3.0,
                model.name(ObjectId(item as u32))
            );
        }
        let _ = writeln!(
            svg,
            r##"<text x="{:.1}" y="{:.1}" fill="#111111">{} from the room</text>"##,
            left,
            top + height + 14.0,
            model.name(ObjectId(furniture as u32))
        );
        left += width + GAP;
        tallest = tallest.max(height + 20.0);
    }
    Elevations { svg, width: left, height: if tallest > 0.0 { tallest + GAP } else { 0.0 } }
}

/// Each part's bounding box in the world, a compound's parts one by one. An upright solid of
/// revolution (cylinder, capsule, sphere) is the same at any yaw, so its box is taken unturned:
/// a turned one's box would be wider than the solid.
fn parts_bounds(shape: &Shape3, pose: &Pose3) -> Vec<Bounds> {
    let (roll, pitch, _) = pose.rotation.euler_angles();
    let upright = roll.abs() < 1e-9 && pitch.abs() < 1e-9;
    let round = matches!(shape, Shape3::Cylinder { .. } | Shape3::Capsule { .. } | Shape3::Sphere { .. });
    let pose =
        &if upright && round { Pose3::from_parts(pose.translation, Default::default()) } else { *pose };
    match shape {
        Shape3::Compound { parts } => {
            parts.iter().flat_map(|(at, part)| parts_bounds(part, &(pose * at))).collect()
        }
        solid => match Probe::<Spatial>::new(solid) {
            Ok(probe) => {
                let (lo, hi) = Spatial::bounds_corners(&probe.bounds(pose));
                vec![(Point3::from(lo), Point3::from(hi))]
            }
            Err(_) => Vec::new(),
        },
    }
}

/// The box holding every box of `parts`.
fn merged(parts: &[Bounds]) -> Bounds {
    let mut lo = Point3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
    let mut hi = Point3::new(f64::NEG_INFINITY, f64::NEG_INFINITY, f64::NEG_INFINITY);
    for (a, b) in parts {
        lo = lo.inf(a);
        hi = hi.sup(b);
    }
    (lo, hi)
}
