//! The queries TAMP asks when a motion fails: which bodies a swept shape hits, how many bodies lie
//! between two points, whether an obstacle blocks every route; and placements and regions.

use atamp_geometry::placement::sample_free_placement;
use atamp_geometry::route::{route_exists, RouteQuery};
use atamp_geometry::sweep::{count_between, swept_collisions};
use atamp_geometry::{pose2, Mobility, Planar, Probe, Region2, Region3, Shape2, Shape3, Spatial, World2};
use nalgebra::{Point2, Point3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A room 10 × 6 split by a wall at x = 5 with a 1.2 m gap at y ∈ [2.4, 3.6], plugged by a box.
fn room() -> Result<World2, Box<dyn std::error::Error>> {
    let mut world = World2::new();
    world.add("wall-low", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 1.2, 0.0), Mobility::Fixed)?;
    world.add("wall-high", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 4.8, 0.0), Mobility::Fixed)?;
    world.add("plug", "box", Shape2::rectangle(0.6, 0.6), pose2(5.0, 3.0, 0.0), Mobility::Movable)?;
    world.add("left-box", "box", Shape2::rectangle(0.6, 0.6), pose2(2.0, 3.0, 0.0), Mobility::Movable)?;
    world.add("goal", "target", Shape2::Disk { radius: 0.2 }, pose2(8.0, 3.0, 0.0), Mobility::Movable)?;
    world.add("start", "target", Shape2::Disk { radius: 0.2 }, pose2(0.5, 3.0, 0.0), Mobility::Movable)?;
    Ok(world)
}

#[test]
fn a_straight_sweep_reports_the_boxes_it_passes_through() -> Result<(), Box<dyn std::error::Error>> {
    let world = room()?;
    let robot = Probe::<Planar>::new(&Shape2::Disk { radius: 0.3 })?;
    let poses: Vec<_> = (0..=100).map(|i| pose2(1.2 + 5.8 * i as f64 / 100.0, 3.0, 0.0)).collect();
    let hits = swept_collisions(&world, &robot, &poses, |_, body| body.is_movable())?;
    let names: Vec<&str> =
        hits.iter().map(|id| world.body(*id).map(|b| b.name.as_str())).collect::<Result<_, _>>()?;
    // In id order: the plug was added before the left box. The walls are fixed and skipped.
    assert_eq!(names, ["plug", "left-box"]);
    let everything = swept_collisions(&world, &robot, &poses, |_, _| true)?;
    assert_eq!(everything.len(), 2, "the disk passes through the gap, touching no wall");
    Ok(())
}

#[test]
fn count_between_counts_movable_bodies_on_the_segment() -> Result<(), Box<dyn std::error::Error>> {
    let world = room()?;
    let start = world.find("start").ok_or("start")?;
    let goal = world.find("goal").ok_or("goal")?;
    // The left box and the plug lie on y = 3; the walls are fixed and the ends are excluded.
    assert_eq!(count_between(&world, start, goal, 0.0, |_, _| true)?, 2);
    assert_eq!(count_between(&world, start, goal, 0.0, |_, body| body.name != "plug")?, 1);
    // From the start to a point above the boxes' line, the segment passes the plug's nearest
    // corner (4.7, 3.3) at 0.42 m: a clearance of 0.4 misses the plug and 0.6 counts it.
    let mut world = world;
    let above = world.add(
        "above",
        "target",
        Shape2::Disk { radius: 0.1 },
        pose2(9.5, 4.55, 0.0),
        Mobility::Movable,
    )?;
    let counted =
        |world: &World2, clearance| count_between(world, start, above, clearance, |_, b| b.name == "plug");
    assert_eq!(counted(&world, 0.0)?, 0);
    assert_eq!(counted(&world, 0.4)?, 0);
    assert_eq!(counted(&world, 0.6)?, 1);
    Ok(())
}

#[test]
fn the_plug_blocks_every_route_and_the_left_box_none() -> Result<(), Box<dyn std::error::Error>> {
    let world = room()?;
    let robot = Probe::<Planar>::new(&Shape2::Disk { radius: 0.3 })?;
    let area = Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(10.0, 6.0) };
    let query = RouteQuery {
        probe: &robot,
        yaw: 0.0,
        from: Point2::new(1.0, 1.0),
        to: Point2::new(8.0, 1.0),
        area: &area,
        resolution: 0.1,
    };
    let plug = world.find("plug").ok_or("plug")?;
    let left = world.find("left-box").ok_or("left-box")?;
    let targets = |name: &str| name == "goal" || name == "start";
    assert!(!route_exists(&world, &query, |_, b| !targets(&b.name))?);
    assert!(route_exists(&world, &query, |id, b| id != plug && !targets(&b.name))?);
    assert!(!route_exists(&world, &query, |id, b| id != left && !targets(&b.name))?);
    // A robot wider than the gap gets through nowhere.
    let wide = Probe::<Planar>::new(&Shape2::Disk { radius: 0.7 })?;
    let wide_query = RouteQuery { probe: &wide, ..query.clone() };
    assert!(!route_exists(&world, &wide_query, |id, b| id != plug && !targets(&b.name))?);
    Ok(())
}

#[test]
fn regions_sample_inside_themselves_and_deterministically() -> Result<(), Box<dyn std::error::Error>> {
    let disk = Region2::Disk { center: Point2::new(1.0, -1.0), radius: 2.0 };
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let points: Vec<_> = (0..2000).map(|_| disk.sample_point(&mut rng)).collect::<Result<_, _>>()?;
    assert!(points.iter().all(|p| disk.contains_point(p)));
    // Uniform in area: a quarter of the points fall within half the radius.
    let inner = points.iter().filter(|p| (*p - Point2::new(1.0, -1.0)).norm() < 1.0).count();
    assert!((400..600).contains(&inner), "{inner}");
    let again: Vec<_> = {
        let mut rng = ChaCha8Rng::seed_from_u64(7);
        (0..2000).map(|_| disk.sample_point(&mut rng)).collect::<Result<_, _>>()?
    };
    assert_eq!(points, again);
    let shelf = Region3::Box { min: Point3::new(0.0, 0.0, 0.5), max: Point3::new(0.4, 0.8, 0.9) };
    for _ in 0..100 {
        let p = shelf.sample_pose(&mut rng)?;
        assert!(shelf.contains_point(&Point3::from(p.translation.vector)));
    }
    assert!(Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(0.0, 1.0) }
        .sample_point(&mut rng)
        .is_err());
    Ok(())
}

#[test]
fn containment_of_shapes_in_regions() -> Result<(), Box<dyn std::error::Error>> {
    let square = Probe::<Planar>::new(&Shape2::rectangle(1.0, 1.0))?;
    let rect = Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(2.0, 2.0) };
    assert!(rect.contains_shape(&square, &pose2(1.0, 1.0, 0.0)));
    // Turned 45°, its half-diagonal 0.707 still fits around (1, 1) but not around (0.6, 1).
    assert!(rect.contains_shape(&square, &pose2(1.0, 1.0, 0.785)));
    assert!(!rect.contains_shape(&square, &pose2(0.6, 1.0, 0.785)));
    let disk = Region2::Disk { center: Point2::new(0.0, 0.0), radius: 1.0 };
    assert!(disk.contains_shape(&square, &pose2(0.0, 0.0, 0.0)));
    assert!(!disk.contains_shape(&square, &pose2(0.5, 0.0, 0.0)));
    let cup = Probe::<Spatial>::new(&Shape3::Cylinder { half_height: 0.05, radius: 0.03 })?;
    let shelf = Region3::Box { min: Point3::new(0.0, 0.0, 0.0), max: Point3::new(0.4, 0.4, 0.3) };
    assert!(shelf.contains_shape(&cup, &atamp_geometry::pose3(0.2, 0.2, 0.1, 0.0, 0.0, 0.0)));
    assert!(!shelf.contains_shape(&cup, &atamp_geometry::pose3(0.2, 0.2, 0.27, 0.0, 0.0, 0.0)));
    Ok(())
}

#[test]
fn free_placements_avoid_every_body() -> Result<(), Box<dyn std::error::Error>> {
    let world = room()?;
    let item = Probe::<Planar>::new(&Shape2::rectangle(0.8, 0.8))?;
    let area = Region2::Rect { min: Point2::new(4.0, 0.0), max: Point2::new(6.0, 6.0) };
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for _ in 0..20 {
        let pose = sample_free_placement(&world, &item, &mut rng, 500, |r| area.sample_pose(r), |_, _| true)?
            .ok_or("no placement")?;
        assert!(world.is_free(&item, &pose, |_, _| true)?);
    }
    // No placement of a 3 m box fits between the walls' ends around x = 5 within a 0.1 m strip.
    let huge = Probe::<Planar>::new(&Shape2::rectangle(3.0, 3.0))?;
    let strip = Region2::Rect { min: Point2::new(4.95, 0.0), max: Point2::new(5.05, 6.0) };
    assert_eq!(
        sample_free_placement(&world, &huge, &mut rng, 50, |r| strip.sample_pose(r), |_, _| true)?,
        None
    );
    Ok(())
}
