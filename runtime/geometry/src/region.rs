//! Regions of the plane and of space, with uniform sampling in them and containment of bodies.

use nalgebra::{Point2, Point3, Vector2, Vector3};
use rand::RngExt;

use crate::dimension::{Dimension, Planar, Spatial};
use crate::error::GeometryError;
use crate::pose::{pose2, Pose2, Pose3};
use crate::world::Probe;

/// A region of the plane.
#[derive(Clone, Debug, PartialEq)]
pub enum Region2 {
    /// The axis-aligned rectangle between two corners.
    Rect {
        /// The lower-left corner.
        min: Point2<f64>,
        /// The upper-right corner.
        max: Point2<f64>,
    },
    /// The disk of `radius` around `center`.
    Disk {
        /// The centre.
        center: Point2<f64>,
        /// The radius (m).
        radius: f64,
    },
    /// The points of any of its parts. Parts should not overlap: sampling weighs each by its
    /// area, so a point in two is drawn twice as often.
    Union(Vec<Region2>),
}

/// A region of space.
#[derive(Clone, Debug, PartialEq)]
pub enum Region3 {
    /// The axis-aligned box between two corners.
    Box {
        /// The corner of smallest coordinates.
        min: Point3<f64>,
        /// The corner of largest coordinates.
        max: Point3<f64>,
    },
    /// The points of any of its parts (a cabinet's compartments). Parts should not overlap:
    /// sampling weighs each by its volume, so a point in two is drawn twice as often.
    Union(Vec<Region3>),
}

impl Region2 {
    /// The region's area (m²).
    pub fn area(&self) -> f64 {
        match self {
            // Each side clamped on its own: swapped corners on both axes hold no point, though
            // the product of their two negative sides is positive.
            Region2::Rect { min, max } => (max.x - min.x).max(0.0) * (max.y - min.y).max(0.0),
            Region2::Disk { radius, .. } => std::f64::consts::PI * radius * radius,
            Region2::Union(parts) => parts.iter().map(Region2::area).sum(),
        }
    }

    /// The smallest axis-aligned rectangle holding the region; none for an empty union.
    pub fn bounding_rect(&self) -> Option<(Point2<f64>, Point2<f64>)> {
        match self {
            Region2::Rect { min, max } => Some((*min, *max)),
            Region2::Disk { center, radius } => {
                Some((center - Vector2::new(*radius, *radius), center + Vector2::new(*radius, *radius)))
            }
            Region2::Union(parts) => {
                parts.iter().filter_map(Region2::bounding_rect).reduce(|(a, b), (c, d)| {
                    (Point2::new(a.x.min(c.x), a.y.min(c.y)), Point2::new(b.x.max(d.x), b.y.max(d.y)))
                })
            }
        }
    }

    /// Whether the point lies in the region (its boundary included).
    pub fn contains_point(&self, p: &Point2<f64>) -> bool {
        match self {
            Region2::Rect { min, max } => p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y,
            Region2::Disk { center, radius } => (p - center).norm() <= *radius,
            Region2::Union(parts) => parts.iter().any(|part| part.contains_point(p)),
        }
    }

    /// A point drawn uniformly from the region.
    pub fn sample_point(&self, rng: &mut impl rand::Rng) -> Result<Point2<f64>, GeometryError> {
        if self.area() <= 0.0 {
            return Err(GeometryError::EmptyRegion);
        }
        Ok(match self {
            Region2::Rect { min, max } => {
                Point2::new(rng.random_range(min.x..=max.x), rng.random_range(min.y..=max.y))
            }
            // The square root of a uniform radius fraction makes the density uniform in area.
            Region2::Disk { center, radius } => {
                let r = radius * rng.random_range(0.0..=1.0_f64).sqrt();
                let angle = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
                center + Vector2::new(r * angle.cos(), r * angle.sin())
            }
            Region2::Union(parts) => pick(parts, Region2::area, rng)?.sample_point(rng)?,
        })
    }

    /// A pose whose position is uniform in the region and whose yaw is uniform in [-π, π).
    pub fn sample_pose(&self, rng: &mut impl rand::Rng) -> Result<Pose2, GeometryError> {
        let p = self.sample_point(rng)?;
        Ok(pose2(p.x, p.y, rng.random_range(-std::f64::consts::PI..std::f64::consts::PI)))
    }

    /// Whether a shape at `pose` lies entirely in the region. Exact for rectangles (the bounds
    /// of a convex polygon touch its vertices); for disks it tests the shape's bounding circle,
    /// so a shape that fits only when hugging the rim may be judged outside.
    pub fn contains_shape(&self, probe: &Probe<Planar>, pose: &Pose2) -> bool {
        match self {
            Region2::Rect { min, max } => {
                let (lo, hi) = Planar::bounds_corners(&probe.bounds(pose));
                lo.x >= min.x && lo.y >= min.y && hi.x <= max.x && hi.y <= max.y
            }
            Region2::Disk { center, radius } => {
                let (c, r) = Planar::bounding_sphere(probe.collider(), pose);
                (c - center.coords).norm() + r <= *radius
            }
            Region2::Union(parts) => parts.iter().any(|part| part.contains_shape(probe, pose)),
        }
    }
}

impl Region3 {
    /// The region's volume (m³).
    pub fn volume(&self) -> f64 {
        match self {
            Region3::Box { min, max } => {
                let size: Vector3<f64> = max - min;
                size.x.max(0.0) * size.y.max(0.0) * size.z.max(0.0)
            }
            Region3::Union(parts) => parts.iter().map(Region3::volume).sum(),
        }
    }

    /// Whether the point lies in the region (its boundary included).
    pub fn contains_point(&self, p: &Point3<f64>) -> bool {
        match self {
            Region3::Box { min, max } => (0..3).all(|i| p[i] >= min[i] && p[i] <= max[i]),
            Region3::Union(parts) => parts.iter().any(|part| part.contains_point(p)),
        }
    }

    /// A point drawn uniformly from the region.
    pub fn sample_point(&self, rng: &mut impl rand::Rng) -> Result<Point3<f64>, GeometryError> {
        if self.volume() <= 0.0 {
            return Err(GeometryError::EmptyRegion);
        }
        Ok(match self {
            Region3::Box { min, max } => Point3::new(
                rng.random_range(min.x..=max.x),
                rng.random_range(min.y..=max.y),
                rng.random_range(min.z..=max.z),
            ),
            Region3::Union(parts) => pick(parts, Region3::volume, rng)?.sample_point(rng)?,
        })
    }

    /// A pose whose position is uniform in the region, upright, with yaw uniform in [-π, π):
    /// the placements of items on shelves and tables.
    pub fn sample_pose(&self, rng: &mut impl rand::Rng) -> Result<Pose3, GeometryError> {
        let p = self.sample_point(rng)?;
        let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        Ok(crate::pose::pose3(p.x, p.y, p.z, 0.0, 0.0, yaw))
    }

    /// Whether a shape at `pose` lies entirely in the region (its bounds do).
    pub fn contains_shape(&self, probe: &Probe<Spatial>, pose: &Pose3) -> bool {
        match self {
            Region3::Box { min, max } => {
                let (lo, hi) = Spatial::bounds_corners(&probe.bounds(pose));
                (0..3).all(|i| lo[i] >= min[i] && hi[i] <= max[i])
            }
            Region3::Union(parts) => parts.iter().any(|part| part.contains_shape(probe, pose)),
        }
    }

    /// An upright pose of a body resting on a floor of the region, `gap` above it: a box's floor
    /// is its bottom face, a union's one of its parts' floors, chosen by area. `radius` bounds
    /// the body's reach from its vertical axis and `depth` how far its lowest point lies below
    /// its origin; the position is uniform over the floor shrunk by `radius`, so that the body
    /// stands wholly over it whatever its yaw, and the yaw is uniform in [-π, π).
    pub fn sample_resting(
        &self,
        radius: f64,
        depth: f64,
        gap: f64,
        rng: &mut impl rand::Rng,
    ) -> Result<Pose3, GeometryError> {
        let floors = self.floors(radius);
        let (min, max, z) =
            pick(&floors, |(min, max, _)| (max - min).x.max(0.0) * (max - min).y.max(0.0), rng)?;
        let yaw = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let (x, y) = (rng.random_range(min.x..=max.x), rng.random_range(min.y..=max.y));
        Ok(crate::pose::pose3(x, y, z + depth + gap, 0.0, 0.0, yaw))
    }

    /// Each floor (its corners and height), shrunk by `radius` on every side.
    fn floors(&self, radius: f64) -> Vec<(Point2<f64>, Point2<f64>, f64)> {
        match self {
            Region3::Box { min, max } => {
                let inset = Vector2::new(radius, radius);
                vec![(min.xy() + inset, max.xy() - inset, min.z)]
            }
            Region3::Union(parts) => parts.iter().flat_map(|part| part.floors(radius)).collect(),
        }
    }
}

/// One of `parts`, drawn with probability proportional to its `size`; an error when none has
/// any.
fn pick<'p, T>(
    parts: &'p [T],
    size: impl Fn(&T) -> f64,
    rng: &mut impl rand::Rng,
) -> Result<&'p T, GeometryError> {
    let sizes: Vec<f64> = parts.iter().map(|part| size(part).max(0.0)).collect();
    let total: f64 = sizes.iter().sum();
    if total <= 0.0 {
        return Err(GeometryError::EmptyRegion);
    }
    let mut draw = rng.random_range(0.0..total);
    for (part, size) in parts.iter().zip(&sizes) {
        if draw < *size {
            return Ok(part);
        }
        draw -= size;
    }
    parts
        .iter()
        .zip(&sizes)
        .rev()
        .find(|(_, size)| **size > 0.0)
        .map(|(part, _)| part)
        .ok_or(GeometryError::EmptyRegion)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn swapped_corners_hold_no_point_and_sampling_them_is_an_error_not_a_panic() {
        let swapped = Region2::Rect { min: Point2::new(4.6, 4.6), max: Point2::new(0.4, 0.4) };
        assert_eq!(swapped.area(), 0.0);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
        assert!(matches!(swapped.sample_point(&mut rng), Err(GeometryError::EmptyRegion)));
        let flat = Region3::Box { min: Point3::new(1.0, 1.0, 1.0), max: Point3::new(0.0, 0.0, 2.0) };
        assert_eq!(flat.volume(), 0.0);
        assert!(matches!(
            Region3::Union(vec![flat.clone()]).sample_point(&mut rng),
            Err(GeometryError::EmptyRegion)
        ));
        assert!(matches!(flat.sample_resting(0.0, 0.0, 0.0, &mut rng), Err(GeometryError::EmptyRegion)));
    }

    #[test]
    fn a_union_samples_each_part_by_its_size_and_rests_bodies_on_its_floors() {
        let lower = Region3::Box { min: Point3::new(0.0, 0.0, 0.4), max: Point3::new(1.0, 1.0, 0.7) };
        let upper = Region3::Box { min: Point3::new(0.0, 0.0, 0.8), max: Point3::new(1.0, 2.0, 1.1) };
        let both = Region3::Union(vec![lower.clone(), upper.clone()]);
        assert!((both.volume() - 0.9).abs() < 1e-12);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let mut in_upper = 0;
        for _ in 0..3000 {
            let p = both.sample_point(&mut rng).unwrap_or_else(|e| panic!("{e}"));
            assert!(both.contains_point(&p));
            in_upper += usize::from(upper.contains_point(&p));
        }
        // The upper part holds two thirds of the volume.
        assert!((1900..2100).contains(&in_upper), "{in_upper}");
        for _ in 0..200 {
            let pose = both.sample_resting(0.1, 0.05, 0.001, &mut rng).unwrap_or_else(|e| panic!("{e}"));
            let t = pose.translation.vector;
            let on = |z: f64| (t.z - (z + 0.051)).abs() < 1e-12;
            assert!(on(0.4) || on(0.8), "{t:?}");
            assert!((0.1..=0.9).contains(&t.x) && t.y >= 0.1, "{t:?}");
            assert!(t.y <= if on(0.4) { 0.9 } else { 1.9 }, "{t:?}");
            let (roll, pitch, _) = pose.rotation.euler_angles();
            assert!(roll.abs() < 1e-12 && pitch.abs() < 1e-12);
        }
    }
}
