//! Covering spheres: a shape replaced by balls whose union contains it, the approximation
//! sphere-based planners and checkers use (and the one a peer without mesh or cylinder queries
//! can check exactly the same way).

use atamp_geometry::{Pose3, Shape3};
use nalgebra::{Point3, Vector3};

/// A ball: centre and radius, in the frame the shape was given in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sphere {
    /// The centre.
    pub center: Point3<f64>,
    /// The radius (m).
    pub radius: f64,
}

/// Balls whose union contains `shape` placed at `pose`. A box is cut into near-cubic cells no
/// larger than its smallest side, each covered by its circumscribed ball; a cylinder or capsule
/// into slices along its axis no longer than its radius, each covered likewise. Compounds cover
/// each part; hulls are covered by their bounding boxes' balls.
pub fn covering_spheres(shape: &Shape3, pose: &Pose3) -> Vec<Sphere> {
    let mut spheres = Vec::new();
    cover(shape, pose, &mut spheres);
    spheres
}

fn cover_box(half: &Vector3<f64>, pose: &Pose3, out: &mut Vec<Sphere>) {
    let side = 2.0 * half.min();
    let counts: Vec<usize> = (0..3).map(|i| ((2.0 * half[i] / side).ceil() as usize).max(1)).collect();
    let cell = Vector3::new(half.x / counts[0] as f64, half.y / counts[1] as f64, half.z / counts[2] as f64);
    for i in 0..counts[0] {
        for j in 0..counts[1] {
            for k in 0..counts[2] {
                let local = Point3::new(
                    -half.x + (2 * i + 1) as f64 * cell.x,
                    -half.y + (2 * j + 1) as f64 * cell.y,
                    -half.z + (2 * k + 1) as f64 * cell.z,
                );
                out.push(Sphere { center: pose * local, radius: cell.norm() });
            }
        }
    }
}

fn cover_along_z(half_length: f64, radius: f64, pose: &Pose3, out: &mut Vec<Sphere>) {
    let slices = ((2.0 * half_length / radius).ceil() as usize).max(1);
    let half_slice = half_length / slices as f64;
    for s in 0..slices {
        let z = -half_length + (2 * s + 1) as f64 * half_slice;
        out.push(Sphere {
            center: pose * Point3::new(0.0, 0.0, z),
            radius: (radius * radius + half_slice * half_slice).sqrt(),
        });
    }
}

fn cover(shape: &Shape3, pose: &Pose3, out: &mut Vec<Sphere>) {
    match shape {
        Shape3::Sphere { radius } => out.push(Sphere { center: pose * Point3::origin(), radius: *radius }),
        Shape3::Box { half_extents } => cover_box(half_extents, pose, out),
        Shape3::Cylinder { half_height, radius } => cover_along_z(*half_height, *radius, pose, out),
        // A capsule is its cylinder plus two end balls.
        Shape3::Capsule { half_length, radius } => {
            if *half_length > 0.0 {
                cover_along_z(*half_length, *radius, pose, out);
            }
            for z in [-half_length, *half_length] {
                out.push(Sphere { center: pose * Point3::new(0.0, 0.0, z), radius: *radius });
            }
        }
        Shape3::ConvexHull { points } => {
            let (mut lo, mut hi) = (Vector3::repeat(f64::INFINITY), Vector3::repeat(f64::NEG_INFINITY));
            for p in points {
                lo = lo.inf(&p.coords);
                hi = hi.sup(&p.coords);
            }
            if lo.x <= hi.x {
                let centre =
                    Pose3::translation((lo.x + hi.x) / 2.0, (lo.y + hi.y) / 2.0, (lo.z + hi.z) / 2.0);
                cover_box(&((hi - lo) / 2.0), &(pose * centre), out);
            }
        }
        Shape3::Compound { parts } => {
            for (part_pose, part) in parts {
                cover(part, &(pose * part_pose), out);
            }
        }
    }
}
