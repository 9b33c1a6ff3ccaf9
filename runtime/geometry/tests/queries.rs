//! Analytic cases of the pairwise queries and the world's queries: distances between disks,
//! boxes and spheres, shape casts with known times of impact, the broad phase against brute force.

use atamp_geometry::{
    pose2, pose3, Dimension, Mobility, Planar, Probe, Shape2, Shape3, Spatial, World2, World3,
};
use nalgebra::{Point2, Vector2, Vector3};

fn close(a: f64, b: f64) -> bool {
    (a - b).abs() < 1e-6
}

#[test]
fn disk_to_box_distance_is_the_gap_between_them() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    let wall =
        world.add("wall", "fixed", Shape2::rectangle(2.0, 2.0), pose2(5.0, 0.0, 0.0), Mobility::Fixed)?;
    let disk = Probe::<Planar>::new(&Shape2::Disk { radius: 1.0 })?;
    // Centre to the box's left face is 4, less the radius.
    assert!(close(world.distance_to(&disk, &pose2(0.0, 0.0, 0.0), wall)?, 3.0));
    // Diagonal to the corner (4, 1): from (0, 5), the nearest point is the corner.
    let expected = (16.0_f64 + 16.0).sqrt() - 1.0;
    assert!(close(world.distance_to(&disk, &pose2(0.0, 5.0, 0.0), wall)?, expected));
    // Overlap gives zero.
    assert!(close(world.distance_to(&disk, &pose2(4.5, 0.0, 0.0), wall)?, 0.0));
    Ok(())
}

#[test]
fn a_rotated_box_reaches_farther() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    let post =
        world.add("post", "fixed", Shape2::Disk { radius: 0.5 }, pose2(3.0, 0.0, 0.0), Mobility::Fixed)?;
    let bar = Probe::<Planar>::new(&Shape2::rectangle(2.0, 0.2))?;
    // Along x the bar reaches x = 1; turned a quarter it reaches only x = 0.1.
    assert!(close(world.distance_to(&bar, &pose2(0.0, 0.0, 0.0), post)?, 1.5));
    assert!(close(world.distance_to(&bar, &pose2(0.0, 0.0, std::f64::consts::FRAC_PI_2), post)?, 2.4));
    Ok(())
}

#[test]
fn sphere_to_box_and_cylinder_axis() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World3::new();
    let shelf = world.add(
        "shelf",
        "fixed",
        Shape3::cuboid(1.0, 1.0, 1.0),
        pose3(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    let ball = Probe::<Spatial>::new(&Shape3::Sphere { radius: 0.25 })?;
    assert!(close(world.distance_to(&ball, &pose3(0.0, 0.0, 2.0, 0.0, 0.0, 0.0), shelf)?, 1.25));
    // A tall thin cylinder stands along z: it reaches z = 1.5 from its centre at 0.
    let pole = Probe::<Spatial>::new(&Shape3::Cylinder { half_height: 1.5, radius: 0.05 })?;
    let pole_pose = pose3(0.0, 0.0, 2.0, 0.0, 0.0, 0.0);
    assert!(close(world.distance_to(&pole, &pole_pose, shelf)?, 0.0));
    assert!(close(world.distance_to(&pole, &pose3(2.0, 0.0, 0.0, 0.0, 0.0, 0.0), shelf)?, 1.45));
    assert!(Spatial::contains_point(pole.collider(), &pole_pose, &Vector3::new(0.0, 0.0, 3.4)));
    assert!(!Spatial::contains_point(pole.collider(), &pole_pose, &Vector3::new(0.0, 0.2, 2.0)));
    Ok(())
}

#[test]
fn shape_casts_stop_at_the_known_time_of_impact() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    world.add("near", "box", Shape2::rectangle(1.0, 1.0), pose2(3.5, 0.0, 0.0), Mobility::Movable)?;
    world.add("far", "box", Shape2::rectangle(1.0, 1.0), pose2(6.5, 0.0, 0.0), Mobility::Movable)?;
    world.add("aside", "box", Shape2::rectangle(1.0, 1.0), pose2(3.5, 3.0, 0.0), Mobility::Movable)?;
    let disk = Probe::<Planar>::new(&Shape2::Disk { radius: 0.5 })?;
    // The disk's front is at 0.5 and the near box's face at 3: at speed 2 it touches at t = 1.25.
    let hit = world.cast(&disk, &pose2(0.0, 0.0, 0.0), &Vector2::new(2.0, 0.0), 10.0, |_, _| true)?;
    let (body, time) = hit.ok_or("no hit")?;
    assert_eq!(world.body(body)?.name, "near");
    assert!(close(time, 1.25));
    // Ignoring the near box, the far one is hit when the front reaches 6: t = 2.75.
    let near = world.find("near").ok_or("near")?;
    let hit = world.cast(&disk, &pose2(0.0, 0.0, 0.0), &Vector2::new(2.0, 0.0), 10.0, |id, _| id != near)?;
    assert!(close(hit.ok_or("no hit")?.1, 2.75));
    // Too short a cast hits nothing.
    assert_eq!(world.cast(&disk, &pose2(0.0, 0.0, 0.0), &Vector2::new(2.0, 0.0), 1.0, |_, _| true)?, None);

    let mut space = World3::new();
    space.add(
        "table",
        "fixed",
        Shape3::cuboid(2.0, 2.0, 0.1),
        pose3(0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    let ball = Probe::<Spatial>::new(&Shape3::Sphere { radius: 0.1 })?;
    // Falling from z = 1 at 0.5 m/s: the ball's bottom meets the top face (z = 0.05) at t = 1.7.
    let hit = space.cast(
        &ball,
        &pose3(0.0, 0.0, 1.0, 0.0, 0.0, 0.0),
        &Vector3::new(0.0, 0.0, -0.5),
        5.0,
        |_, _| true,
    )?;
    assert!(close(hit.ok_or("no hit")?.1, 1.7));
    Ok(())
}

#[test]
fn broad_phase_finds_what_brute_force_finds() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    for i in 0..8 {
        for j in 0..8 {
            let shape =
                if (i + j) % 2 == 0 { Shape2::Disk { radius: 0.3 } } else { Shape2::rectangle(0.5, 0.7) };
            let yaw = 0.3 * (i * j) as f64;
            world.add(
                &format!("b{i}_{j}"),
                "box",
                shape,
                pose2(i as f64, j as f64, yaw),
                Mobility::Movable,
            )?;
        }
    }
    let probe = Probe::<Planar>::new(&Shape2::Capsule { half_length: 0.8, radius: 0.2 })?;
    for k in 0..50 {
        let pose = pose2(0.17 * k as f64 % 7.0, 0.29 * k as f64 % 7.0, 0.4 * k as f64);
        let fast = world.collisions(&probe, &pose, |_, _| true)?;
        let mut brute = Vec::new();
        for (id, body) in world.bodies() {
            if Planar::intersects(probe.collider(), &pose, body.probe.collider(), &body.pose)? {
                brute.push(id);
            }
        }
        assert_eq!(fast, brute, "at {pose:?}");
    }
    Ok(())
}

#[test]
fn hulls_and_compounds_collide_where_their_parts_are() -> Result<(), Box<dyn std::error::Error>> {
    let triangle = Shape2::ConvexHull {
        points: vec![Point2::new(0.0, 0.0), Point2::new(2.0, 0.0), Point2::new(0.0, 2.0)],
    };
    let ell = Shape2::Compound {
        parts: vec![
            (pose2(0.0, 0.0, 0.0), Shape2::rectangle(2.0, 0.2)),
            (pose2(-0.9, 0.9, 0.0), Shape2::rectangle(0.2, 2.0)),
        ],
    };
    let mut world = World2::new();
    world.add("triangle", "fixed", triangle, pose2(0.0, 0.0, 0.0), Mobility::Fixed)?;
    world.add("ell", "fixed", ell, pose2(10.0, 0.0, 0.0), Mobility::Fixed)?;
    let dot = Probe::<Planar>::new(&Shape2::Disk { radius: 0.05 })?;
    assert!(!world.is_free(&dot, &pose2(0.5, 0.5, 0.0), |_, _| true)?);
    assert!(world.is_free(&dot, &pose2(1.5, 1.5, 0.0), |_, _| true)?); // beyond the hypotenuse
    assert!(!world.is_free(&dot, &pose2(9.1, 1.5, 0.0), |_, _| true)?); // in the vertical bar
    assert!(world.is_free(&dot, &pose2(10.5, 1.0, 0.0), |_, _| true)?); // in the ell's crook
                                                                        // Degenerate shapes are errors, not panics.
    assert!(Probe::<Planar>::new(&Shape2::Disk { radius: -1.0 }).is_err());
    let line = Shape2::ConvexHull {
        points: vec![Point2::new(0.0, 0.0), Point2::new(1.0, 0.0), Point2::new(2.0, 0.0)],
    };
    assert!(Probe::<Planar>::new(&line).is_err());
    Ok(())
}
