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
}

impl Region2 {
    /// The region's area (m²).
    pub fn area(&self) -> f64 {
        match self {
            // Each side clamped on its own: swapped corners on both axes hold no point, though
            // the product of their two negative sides is positive.
            Region2::Rect { min, max } => (max.x - min.x).max(0.0) * (max.y - min.y).max(0.0),
            Region2::Disk { radius, .. } => std::f64::consts::PI * radius * radius,
        }
    }

    /// Whether the point lies in the region (its boundary included).
    pub fn contains_point(&self, p: &Point2<f64>) -> bool {
        match self {
            Region2::Rect { min, max } => p.x >= min.x && p.x <= max.x && p.y >= min.y && p.y <= max.y,
            Region2::Disk { center, radius } => (p - center).norm() <= *radius,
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
        }
    }

    /// Whether the point lies in the region (its boundary included).
    pub fn contains_point(&self, p: &Point3<f64>) -> bool {
        match self {
            Region3::Box { min, max } => (0..3).all(|i| p[i] >= min[i] && p[i] <= max[i]),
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
        }
    }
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
    }
}
