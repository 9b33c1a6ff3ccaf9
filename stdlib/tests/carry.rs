//! NAMO's move, builtin by builtin, in a room split by a wall whose doorway a block plugs: a
//! spot drawn near the block, certified clear of every body and of the route it opens; the drive
//! and carry as one motion whose length counts both; and drives that fall back to the grid
//! when RRT-Connect's budget runs out.

use atamp_geometry::{pose2, Mobility, Pose2, Region2, Shape2};
use atamp_stdlib::{call, Context, Region, Scene, SceneRobot, Settings, Value};
use nalgebra::Point2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

fn object(name: &str) -> Value {
    Value::Object(name.to_string())
}

/// A 10 × 6 room with a wall at x = 5 whose 1.2 m doorway the block `plug` closes, a block
/// `aside` in the west half, a target beyond the wall and a disk robot at (1, 3).
fn room() -> Result<Scene> {
    room_with_plug(pose2(5.0, 3.0, 0.0))
}

/// The same room with the plug at `plug`.
fn room_with_plug(plug: Pose2) -> Result<Scene> {
    let mut scene = Scene::default();
    let w = &mut scene.planar;
    w.add("wall-low", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 1.2, 0.0), Mobility::Fixed)?;
    w.add("wall-high", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 4.8, 0.0), Mobility::Fixed)?;
    w.add("plug", "block", Shape2::rectangle(0.6, 1.2), plug, Mobility::Movable)?;
    w.add("aside", "block", Shape2::rectangle(0.6, 0.6), pose2(3.0, 3.0, 0.0), Mobility::Movable)?;
    w.add("goal", "target", Shape2::Disk { radius: 0.2 }, pose2(8.0, 1.0, 0.0), Mobility::Movable)?;
    w.add("robot", "robot", Shape2::Disk { radius: 0.3 }, pose2(1.0, 3.0, 0.0), Mobility::Movable)?;
    scene.robots.push(SceneRobot { name: "robot".to_string(), arm: None, holding: None });
    scene.classes = ["block", "target", "robot", "wall"].map(String::from).to_vec();
    scene.supertypes.insert("block".to_string(), vec!["movable".to_string()]);
    scene.settings = Settings {
        area: Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(10.0, 6.0) },
        ..Settings::default()
    };
    Ok(scene)
}

fn run(scene: &Scene, seed: u64, name: &str, arguments: &[Value]) -> Result<Value> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    Ok(call(name, &mut Context { scene, rng: &mut rng, motion: None }, arguments, &[])?)
}

const HOME: (f64, f64) = (1.0, 3.0);

fn leaves_visit(scene: &Scene, spot: Pose2) -> Result<Value> {
    let home = Value::Pose2(pose2(HOME.0, HOME.1, 0.0));
    run(
        scene,
        0,
        "std/leaves-visit",
        &[object("plug"), Value::Pose2(spot), object("robot"), object("goal"), home],
    )
}

fn rect(min: (f64, f64), max: (f64, f64)) -> Value {
    Value::Region(Region::Planar(Region2::Rect {
        min: Point2::new(min.0, min.1),
        max: Point2::new(max.0, max.1),
    }))
}

/// Anywhere in the room.
fn floor() -> Value {
    rect((0.0, 0.0), (10.0, 6.0))
}

#[test]
fn a_spot_near_the_block_is_within_its_radius_and_region_and_keeps_its_yaw() -> Result {
    let scene = room()?;
    // The west half only: the plug stands on its edge.
    let west = rect((0.0, 0.0), (5.0, 6.0));
    for seed in 0..200 {
        let Value::Pose2(p) =
            run(&scene, seed, "std/near-pose", &[object("plug"), Value::Real(1.5), west.clone()])?
        else {
            return Err("near-pose gave no pose".into());
        };
        assert!((p.translation.vector - nalgebra::Vector2::new(5.0, 3.0)).norm() <= 1.5 + 1e-12, "{p:?}");
        assert!(p.translation.x <= 5.0, "{p:?}");
        assert_eq!(p.rotation, pose2(5.0, 3.0, 0.0).rotation);
    }
    assert!(run(&scene, 0, "std/near-pose", &[object("plug"), Value::Real(-1.0), west]).is_err());
    Ok(())
}

#[test]
fn a_certified_spot_is_clear_of_every_body_and_opens_the_route() -> Result {
    let scene = room()?;
    let mut certified = 0;
    for seed in 0..60 {
        let Value::Pose2(spot) =
            run(&scene, seed, "std/near-pose", &[object("plug"), Value::Real(1.5), floor()])?
        else {
            return Err("near-pose gave no pose".into());
        };
        if leaves_visit(&scene, spot)? != Value::Bool(true) {
            continue;
        }
        certified += 1;
        assert_eq!(
            run(&scene, 0, "std/collision-free", &[object("plug"), Value::Pose2(spot)])?,
            Value::Bool(true)
        );
        // With the plug there, the robot gets to the goal and home again.
        let after = room_with_plug(spot)?;
        let home = Value::Pose2(pose2(HOME.0, HOME.1, 0.0));
        let visit = run(&after, 0, "std/base-visit", &[object("robot"), object("goal"), home])?;
        assert!(matches!(visit, Value::Motion(_)), "the plug at {spot:?} still blocks the way");
    }
    assert!(certified >= 5, "only {certified} of 60 spots certified");
    // In the doorway's mouth on the far side: clear of every body, but on the route.
    let in_the_way = pose2(5.8, 3.0, 0.0);
    assert_eq!(
        run(&scene, 0, "std/collision-free", &[object("plug"), Value::Pose2(in_the_way)])?,
        Value::Bool(true)
    );
    assert_eq!(leaves_visit(&scene, in_the_way)?, Value::Bool(false));
    // On the wall: not free.
    assert_eq!(leaves_visit(&scene, pose2(5.0, 1.0, 0.0))?, Value::Bool(false));
    Ok(())
}

#[test]
fn a_carry_is_one_motion_whose_length_counts_the_drive_and_the_carry() -> Result {
    let scene = room()?;
    let spot = pose2(3.0, 4.0, 0.0);
    let Value::Motion(motion) =
        run(&scene, 0, "std/base-carry", &[object("robot"), object("aside"), Value::Pose2(spot)])?
    else {
        return Err("no carry".into());
    };
    let (path, motion_length) = (&motion.path, motion.length);
    assert_eq!(path.first().map(|q| (q[0], q[1])), Some(HOME));
    let segment = |w: &[Vec<f64>]| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
    let total: f64 = path.windows(2).map(segment).sum();
    assert!((motion_length - total).abs() < 1e-9);
    // The motion ends with the carry, a straight push or pull: robot and block keep the offset
    // they had where the robot took hold of it, at (3, 3).
    let end = path.last().ok_or("an empty path")?;
    let hold = path.iter().position(|q| {
        (q[0] - 3.0 - (end[0] - 3.0)).abs() < 1e-9 && (q[1] - 3.0 - (end[1] - 4.0)).abs() < 1e-9
    });
    let hold = hold.ok_or("no waypoint holds the block where it was")?;
    let carry: f64 = path[hold..].windows(2).map(segment).sum();
    assert!((carry - 1.0).abs() < 1e-9, "a free straight carry of 1 m: {carry}");
    // The drive before it is at least the way from home to beside the block.
    assert!(motion_length - carry >= 2.0 - 0.3 - 0.3 - 0.1, "{motion_length}");
    // Beyond the plugged doorway: no route for the carry, no motion.
    let beyond = pose2(6.5, 1.0, 0.0);
    assert_eq!(
        run(&scene, 0, "std/base-carry", &[object("robot"), object("aside"), Value::Pose2(beyond)])?,
        Value::Nothing
    );
    Ok(())
}

#[test]
fn a_drive_whose_sampling_budget_runs_out_follows_a_grid_route() -> Result {
    // No plug: the doorway is open, but the straight drive to the goal crosses the wall.
    let mut scene = room_with_plug(pose2(8.0, 5.0, 0.0))?;
    scene.settings.planner.max_iterations = 1;
    let Value::Motion(to) = run(&scene, 0, "std/base-to", &[object("robot"), object("goal")])? else {
        return Err("one RRT iteration cannot find the doorway: the grid must".into());
    };
    let end = to.path.last().ok_or("an empty path")?;
    assert!((end[0] - 8.0).hypot(end[1] - 1.0) < 1.0, "{end:?}");
    assert!(to.path.len() > 2, "a straight drive would cross the wall");
    // The plug in the doorway closes every route: then the drive fails, exactly.
    assert_eq!(run(&room()?, 0, "std/base-to", &[object("robot"), object("goal")])?, Value::Nothing);
    Ok(())
}

#[test]
fn the_obstruction_query_names_the_blocks_of_the_route_crossing_fewest() -> Result {
    let scene = room()?;
    let home = Value::Pose2(pose2(HOME.0, HOME.1, 0.0));
    let visit = |obstacle: &str| {
        run(
            &scene,
            0,
            "std/obstructs-visit",
            &[object("robot"), object("goal"), home.clone(), object(obstacle)],
        )
    };
    // The straight way to the doorway crosses `aside` too, but a route around it crosses only
    // the plug.
    assert_eq!(visit("plug")?, Value::Bool(true));
    assert_eq!(visit("aside")?, Value::Bool(false));
    Ok(())
}
