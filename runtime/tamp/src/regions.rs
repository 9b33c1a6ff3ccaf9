//! The IR's regions as regions of the plane or of space: a `rect` is the floor's, a `box`
//! space's, and a union joins parts of one world. Regions computed by calls are the
//! interpreter's; these are what literals and unions of them give.

use atamp_compiler::ir::RegionSpec;
use atamp_geometry::{Region2, Region3};
use atamp_stdlib::Region;
use nalgebra::{Point2, Point3};

use crate::error::TampError;

/// A literal region, or a union of literal ones; `None` where a part is computed by a call.
pub fn literal_region(spec: &RegionSpec) -> Option<Result<Region, TampError>> {
    match spec {
        RegionSpec::Rect([x0, y0, x1, y1]) => {
            Some(Ok(Region::Planar(Region2::Rect { min: Point2::new(*x0, *y0), max: Point2::new(*x1, *y1) })))
        }
        RegionSpec::Box([x0, y0, z0, x1, y1, z1]) => Some(Ok(Region::Spatial(Region3::Box {
            min: Point3::new(*x0, *y0, *z0),
            max: Point3::new(*x1, *y1, *z1),
        }))),
        RegionSpec::Union(parts) => {
            let parts: Option<Result<Vec<Region>, TampError>> = parts.iter().map(literal_region).collect();
            Some(parts?.and_then(union))
        }
        RegionSpec::Call(_) => None,
    }
}

/// The union of regions of one world.
pub fn union(parts: Vec<Region>) -> Result<Region, TampError> {
    let mut planar = Vec::new();
    let mut spatial = Vec::new();
    for part in parts {
        match part {
            Region::Planar(region) => planar.push(region),
            Region::Spatial(region) => spatial.push(region),
        }
    }
    match (planar.is_empty(), spatial.is_empty()) {
        (false, true) => Ok(Region::Planar(Region2::Union(planar))),
        (true, false) => Ok(Region::Spatial(Region3::Union(spatial))),
        _ => Err(TampError::model(
            "a `(union …)` joins regions of the floor and of space",
            "make every part a `rect` (the floor) or every part a `box` (space)",
        )),
    }
}
