//! The IR's shapes as solids: planar ones for bodies on the floor, spatial ones for bodies in
//! space, and the footprint a spatial solid leaves on the floor, which base motions avoid.

use atamp_compiler::ir::ShapeSpec;
use atamp_geometry::{pose2, pose3, Pose3, Shape2, Shape3};
use nalgebra::{Point2, Point3, Vector3};

use crate::error::TampError;

/// A shape of the IR as a planar solid.
pub fn planar_shape(shape: &ShapeSpec) -> Result<Shape2, TampError> {
    let unsupported = |what: &str| {
        TampError::model(
            format!("a body placed by a `pose2` is planar and cannot have a {what} shape"),
            "give planar bodies `(disk R)`, `(box W H)`, `(capsule R L)`, `(hull …)` or `(compound …)` \
             shapes, or declare `(:state (pose ?b - body) - pose3)` to plan in space",
        )
    };
    Ok(match shape {
        ShapeSpec::Disk(radius) => Shape2::Disk { radius: *radius },
        ShapeSpec::Box(sizes) if sizes.len() == 2 => Shape2::rectangle(sizes[0], sizes[1]),
        ShapeSpec::Box(_) => return Err(unsupported("three-dimensional box")),
        ShapeSpec::Capsule(radius, length) => Shape2::Capsule { half_length: length / 2.0, radius: *radius },
        ShapeSpec::Hull(points) => Shape2::ConvexHull {
            points: points
                .iter()
                .map(|p| Point2::new(p.first().copied().unwrap_or(0.0), p.get(1).copied().unwrap_or(0.0)))
                .collect(),
        },
        ShapeSpec::Compound(parts) => Shape2::Compound {
            parts: parts
                .iter()
                .map(|(at, part)| {
                    let c = |i: usize| at.get(i).copied().unwrap_or(0.0);
                    Ok((pose2(c(0), c(1), c(2)), planar_shape(part)?))
                })
                .collect::<Result<_, TampError>>()?,
        },
        ShapeSpec::Cylinder(..) => return Err(unsupported("cylinder")),
        ShapeSpec::Link(..) => return Err(unsupported("robot link")),
    })
}

/// A shape of the IR as a spatial solid: a disk is a sphere, a cylinder and a capsule stand
/// along z, a compound's parts are placed by `(pose3 …)` (a part at a `(pose2 X Y YAW)` lies at
/// height 0, turned by YAW).
pub fn spatial_shape(shape: &ShapeSpec) -> Result<Shape3, TampError> {
    let unsupported = |what: &str| {
        TampError::model(
            format!("a body placed by a `pose3` is spatial and cannot have a {what} shape"),
            "give spatial bodies `(box X Y Z)`, `(cylinder R H)`, `(capsule R H)`, `(disk R)` (a sphere), \
             `(hull (X Y Z) …)` or `(compound …)` shapes",
        )
    };
    Ok(match shape {
        ShapeSpec::Disk(radius) => Shape3::Sphere { radius: *radius },
        ShapeSpec::Box(sizes) if sizes.len() == 3 => Shape3::cuboid(sizes[0], sizes[1], sizes[2]),
        ShapeSpec::Box(_) => return Err(unsupported("flat (two-sided) box")),
        ShapeSpec::Cylinder(radius, height) => {
            Shape3::Cylinder { half_height: height / 2.0, radius: *radius }
        }
        ShapeSpec::Capsule(radius, height) => Shape3::Capsule { half_length: height / 2.0, radius: *radius },
        ShapeSpec::Hull(points) if points.iter().all(|p| p.len() == 3) => {
            Shape3::ConvexHull { points: points.iter().map(|p| Point3::new(p[0], p[1], p[2])).collect() }
        }
        ShapeSpec::Hull(_) => return Err(unsupported("hull of planar points")),
        ShapeSpec::Compound(parts) => Shape3::Compound {
            parts: parts
                .iter()
                .map(|(at, part)| {
                    let c = |i: usize| at.get(i).copied().unwrap_or(0.0);
                    let place = match at.len() {
                        3 => pose3(c(0), c(1), 0.0, 0.0, 0.0, c(2)),
                        _ => pose3(c(0), c(1), c(2), c(3), c(4), c(5)),
                    };
                    Ok((place, spatial_shape(part)?))
                })
                .collect::<Result<_, TampError>>()?,
        },
        ShapeSpec::Link(..) => return Err(unsupported("robot link")),
    })
}

/// The region of the floor an upright solid covers, in its frame: a box standing upright is its
/// rectangle, a sphere, cylinder or capsule its disk, a hull the hull of its points; a part
/// tilted out of upright covers the disk of its bounding ball.
pub fn footprint(shape: &Shape3) -> Shape2 {
    footprint_at(&Pose3::identity(), shape)
}

fn footprint_at(at: &Pose3, shape: &Shape3) -> Shape2 {
    let (roll, pitch, yaw) = at.rotation.euler_angles();
    let upright = roll.abs() < 1e-9 && pitch.abs() < 1e-9;
    let place = pose2(at.translation.x, at.translation.y, yaw);
    let placed = |part: Shape2| {
        if place == pose2(0.0, 0.0, 0.0) {
            part
        } else {
            Shape2::Compound { parts: vec![(place, part)] }
        }
    };
    match shape {
        Shape3::Compound { parts } => Shape2::Compound {
            parts: parts
                .iter()
                .map(|(pose, part)| (pose2(0.0, 0.0, 0.0), footprint_at(&(at * pose), part)))
                .collect(),
        },
        Shape3::Sphere { radius } => placed(Shape2::Disk { radius: *radius }),
        Shape3::Box { half_extents } if upright => placed(Shape2::Box { half_extents: half_extents.xy() }),
        Shape3::Cylinder { radius, .. } | Shape3::Capsule { radius, .. } if upright => {
            placed(Shape2::Disk { radius: *radius })
        }
        Shape3::ConvexHull { points } if upright => {
            placed(Shape2::ConvexHull { points: points.iter().map(|p| Point2::new(p.x, p.y)).collect() })
        }
        tilted => placed(Shape2::Disk { radius: bounding_radius(tilted) }),
    }
}

/// The radius of a ball about the frame's origin that holds the solid.
fn bounding_radius(shape: &Shape3) -> f64 {
    match shape {
        Shape3::Sphere { radius } => *radius,
        Shape3::Box { half_extents } => half_extents.norm(),
        Shape3::Cylinder { half_height, radius } => Vector3::new(*radius, 0.0, *half_height).norm(),
        Shape3::Capsule { half_length, radius } => half_length + radius,
        Shape3::ConvexHull { points } => points.iter().map(|p| p.coords.norm()).fold(0.0, f64::max),
        Shape3::Compound { parts } => parts
            .iter()
            .map(|(pose, part)| pose.translation.vector.norm() + bounding_radius(part))
            .fold(0.0, f64::max),
    }
}
