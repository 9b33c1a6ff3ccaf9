//! Collision-free placements: rejection sampling of poses until one puts a shape where it
//! overlaps no body.

use crate::dimension::Dimension;
use crate::error::GeometryError;
use crate::world::{Body, BodyId, Probe, World};

/// Draws up to `attempts` poses from `sample` and returns the first at which `probe` overlaps no
/// body that `keep` accepts; `None` when every attempt collides. Rejection sampling keeps the
/// accepted pose distributed as `sample` is, restricted to free space.
pub fn sample_free_placement<D: Dimension, R: rand::Rng>(
    world: &World<D>,
    probe: &Probe<D>,
    rng: &mut R,
    attempts: usize,
    mut sample: impl FnMut(&mut R) -> Result<D::Pose, GeometryError>,
    keep: impl Fn(BodyId, &Body<D>) -> bool,
) -> Result<Option<D::Pose>, GeometryError> {
    for _ in 0..attempts {
        let pose = sample(rng)?;
        if world.is_free(probe, &pose, &keep)? {
            return Ok(Some(pose));
        }
    }
    Ok(None)
}
