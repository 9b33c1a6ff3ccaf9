//! Obstruction queries: which bodies a shape sweeps through along a path, and how many bodies lie
//! between two points. They explain why a motion failed (NAMO's blocking boxes, a cabinet's
//! blocking items) without knowing any domain.

use crate::dimension::Dimension;
use crate::error::GeometryError;
use crate::world::{Body, BodyId, Probe, World};

/// The bodies that `keep` accepts and that `probe` overlaps at any of `poses`, in id order, each
/// once. The caller discretises the path finely enough that no body slips between two poses (the
/// motion crate steps so that no point of the robot moves more than its checking resolution).
pub fn swept_collisions<D: Dimension>(
    world: &World<D>,
    probe: &Probe<D>,
    poses: &[D::Pose],
    keep: impl Fn(BodyId, &Body<D>) -> bool,
) -> Result<Vec<BodyId>, GeometryError> {
    let mut hits: Vec<BodyId> = Vec::new();
    for pose in poses {
        for id in world.collisions(probe, pose, |id, body| !hits.contains(&id) && keep(id, body))? {
            hits.push(id);
        }
    }
    hits.sort_unstable();
    Ok(hits)
}

/// The movable bodies other than `a` and `b` that `keep` accepts and that come closer than
/// `clearance` to the segment between the two bodies' reference points (with `clearance` 0,
/// those the segment touches). A clearance of the robot's radius counts the bodies a disk robot
/// would sweep driving straight from one to the other.
pub fn count_between<D: Dimension>(
    world: &World<D>,
    a: BodyId,
    b: BodyId,
    clearance: f64,
    keep: impl Fn(BodyId, &Body<D>) -> bool,
) -> Result<usize, GeometryError> {
    let from = D::translation(&world.body(a)?.pose);
    let to = D::translation(&world.body(b)?.pose);
    let wanted = |id: BodyId, body: &Body<D>| id != a && id != b && body.is_movable() && keep(id, body);
    let between = match clearance > 0.0 {
        true => world.within(&Probe::segment(&from, &to), &D::identity(), clearance, wanted)?,
        false => world.bodies_on_segment(&from, &to, wanted)?,
    };
    Ok(between.len())
}
