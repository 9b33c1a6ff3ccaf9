//! Each builtin on small scenes whose answers are known: a room split by a wall whose doorway a
//! box plugs, and a shelf with items before a Fetch robot.

use std::path::Path;

use atamp_geometry::{pose2, pose3, Mobility, Pose3, Region2, Region3, Shape2, Shape3};
use atamp_robot::{load_urdf, Chain, PackageMap};
use atamp_stdlib::scene::Arm;
use atamp_stdlib::{call, Context, MotionKind, Region, Scene, SceneRobot, Settings, Value};
use nalgebra::{Point2, Point3};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

fn object(name: &str) -> Value {
    Value::Object(name.to_string())
}

/// A 10 × 6 room with a wall at x = 5 whose 1.2 m doorway the box `plug` closes; a box `aside`
/// in the west half; a disk robot at (1, 3).
fn room() -> Result<Scene> {
    let mut scene = Scene::default();
    let w = &mut scene.planar;
    w.add("wall-low", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 1.2, 0.0), Mobility::Fixed)?;
    w.add("wall-high", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 4.8, 0.0), Mobility::Fixed)?;
    w.add("plug", "block", Shape2::rectangle(0.6, 1.2), pose2(5.0, 3.0, 0.0), Mobility::Movable)?;
    w.add("aside", "block", Shape2::rectangle(0.6, 0.6), pose2(3.0, 3.0, 0.0), Mobility::Movable)?;
    w.add("goal", "target", Shape2::Disk { radius: 0.2 }, pose2(8.0, 3.0, 0.0), Mobility::Movable)?;
    w.add("robot", "robot", Shape2::Disk { radius: 0.3 }, pose2(1.0, 3.0, 0.0), Mobility::Movable)?;
    scene.regions.insert(
        "west-room".to_string(),
        Region::Planar(Region2::Rect { min: Point2::new(0.0, 0.0), max: Point2::new(5.0, 6.0) }),
    );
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

#[test]
fn distances_between_bodies_and_poses() -> Result {
    let scene = room()?;
    assert_eq!(run(&scene, 0, "std/distance", &[object("robot"), object("goal")])?, Value::Real(7.0));
    let d = run(&scene, 0, "std/distance", &[object("robot"), Value::Pose2(pose2(4.0, 7.0, 1.0))])?;
    assert_eq!(d, Value::Real(5.0));
    assert!(run(&scene, 0, "std/distance", &[object("robot")]).is_err());
    assert!(run(&scene, 0, "std/distance", &[object("robot"), object("nobody")]).is_err());
    Ok(())
}

#[test]
fn collision_free_placements() -> Result {
    let scene = room()?;
    let at = |x, y| Value::Pose2(pose2(x, y, 0.0));
    assert_eq!(run(&scene, 0, "std/collision-free", &[object("aside"), at(2.0, 1.0)])?, Value::Bool(true));
    assert_eq!(run(&scene, 0, "std/collision-free", &[object("aside"), at(5.0, 1.0)])?, Value::Bool(false));
    // Its own current place does not count against it.
    assert_eq!(run(&scene, 0, "std/collision-free", &[object("aside"), at(3.1, 3.0)])?, Value::Bool(true));
    Ok(())
}

#[test]
fn the_plug_blocks_the_route_and_the_box_aside_does_not() -> Result {
    let scene = room()?;
    let blocks = |obstacle: &str| {
        run(&scene, 0, "std/blocks-route", &[object("robot"), object("goal"), object(obstacle)])
    };
    assert_eq!(blocks("plug")?, Value::Bool(true));
    assert_eq!(blocks("aside")?, Value::Bool(false));
    // From a pose beyond the wall nothing blocks.
    let from_east = [Value::Pose2(pose2(7.0, 1.0, 0.0)), object("goal"), object("plug")];
    assert_eq!(run(&scene, 0, "std/blocks-route", &from_east)?, Value::Bool(false));
    Ok(())
}

/// The goal beyond the plugged doorway costs the plug; the plug and the box aside cost nothing;
/// the robot itself counts 0, and moving the plug opens the way (a new world, a new answer).
#[test]
fn crossings_count_the_bodies_a_route_must_pass() -> Result {
    let mut scene = room()?;
    let crossings = |scene: &Scene, of: &str| run(scene, 0, "std/crossings", &[object(of), object("robot")]);
    assert_eq!(crossings(&scene, "goal")?, Value::Real(1.0));
    assert_eq!(crossings(&scene, "plug")?, Value::Real(0.0));
    assert_eq!(crossings(&scene, "aside")?, Value::Real(0.0));
    assert_eq!(crossings(&scene, "robot")?, Value::Real(0.0));
    let plug = scene.planar.find("plug").ok_or("no plug")?;
    scene.planar.set_pose(plug, pose2(8.0, 5.0, 0.0))?;
    assert_eq!(crossings(&scene, "goal")?, Value::Real(0.0));
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let coarse = [("resolution".to_string(), Value::Real(0.001))];
    let context = &mut Context { scene: &scene, rng: &mut rng, motion: None };
    assert!(call("std/crossings", context, &[object("goal"), object("robot")], &coarse).is_err());
    Ok(())
}

#[test]
fn counts_between_select_by_type_and_class() -> Result {
    let scene = room()?;
    let count = |kind: &str, options: &[(String, Value)]| -> Result<Value> {
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let arguments = [object("robot"), object("goal"), Value::Type(kind.to_string())];
        Ok(call(
            "std/count-between",
            &mut Context { scene: &scene, rng: &mut rng, motion: None },
            &arguments,
            options,
        )?)
    };
    assert_eq!(count("block", &[])?, Value::Real(2.0));
    assert_eq!(count("movable", &[])?, Value::Real(2.0));
    assert_eq!(count("target", &[])?, Value::Real(0.0));
    // A clearance widens the segment to the corridor a disk robot sweeps: never fewer bodies,
    // and a negative one is refused.
    let wide = [("clearance".to_string(), Value::Real(50.0))];
    let Value::Real(widened) = count("block", &wide)? else { return Err("not a number".into()) };
    assert!(widened >= 2.0, "{widened}");
    assert!(count("block", &[("clearance".to_string(), Value::Real(-1.0))]).is_err());
    let ignore = [("ignore".to_string(), Value::Word("same-class".to_string()))];
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let arguments = [object("aside"), object("goal"), Value::Type("block".to_string())];
    let same = call(
        "std/count-between",
        &mut Context { scene: &scene, rng: &mut rng, motion: None },
        &arguments,
        &ignore,
    )?;
    assert_eq!(same, Value::Real(0.0), "the plug is a block, as `aside` is");
    Ok(())
}

#[test]
fn base_motions_and_their_length() -> Result {
    let mut scene = room()?;
    let east = Value::Pose2(pose2(2.0, 1.0, 1.0));
    let Value::Motion(motion) = run(&scene, 1, "std/base-path", &[object("robot"), east.clone()])? else {
        return Err("no base path".into());
    };
    assert_eq!(motion.kind, MotionKind::Base);
    assert!(motion.length >= (1.0_f64 + 4.0).sqrt());
    assert_eq!(run(&scene, 1, "std/base-path", &[object("robot"), east])?, Value::Motion(motion.clone()));
    // Beyond the plugged doorway there is no path.
    let beyond = Value::Pose2(pose2(8.0, 1.0, 0.0));
    scene.settings.planner.max_iterations = 1500;
    assert_eq!(run(&scene, 1, "std/base-path", &[object("robot"), beyond])?, Value::Nothing);
    let Value::Motion(trip) = run(&scene, 2, "std/base-round-trip", &[object("robot"), object("aside")])?
    else {
        return Err("no round trip".into());
    };
    assert_eq!(trip.path.first(), trip.path.last());
    // The length is the distance driven, there and back.
    let driven: f64 = trip
        .path
        .windows(2)
        .map(|w| ((w[1][0] - w[0][0]).powi(2) + (w[1][1] - w[0][1]).powi(2)).sqrt())
        .sum();
    assert!((trip.length - driven).abs() < 1e-9);
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let length = call(
        "std/path-length",
        &mut Context { scene: &scene, rng: &mut rng, motion: Some(&trip) },
        &[],
        &[],
    )?;
    assert_eq!(length, Value::Real(trip.length));
    assert!(run(&scene, 0, "std/path-length", &[]).is_err());
    Ok(())
}

#[test]
fn drives_beside_a_target_and_on() -> Result {
    let mut scene = room()?;
    // A failing plan runs out its budget: keep it small.
    scene.settings.planner.max_iterations = 1500;
    let end = |motion: &Value| match motion {
        Value::Motion(m) => m.path.last().cloned().ok_or("an empty path"),
        _ => Err("no motion"),
    };
    // To just clear of `aside` at (3, 3), facing it: the robot's side first.
    let to = run(&scene, 0, "std/base-to", &[object("robot"), object("aside")])?;
    let q = end(&to)?;
    let clearance = ((q[0] - 3.0).powi(2) + (q[1] - 3.0).powi(2)).sqrt();
    assert!(clearance > 0.3 && clearance < 1.0 && q[0] < 3.0, "{q:?}");
    // On to a pose: the visit ends there.
    let visit = run(
        &scene,
        0,
        "std/base-visit",
        &[object("robot"), object("aside"), Value::Pose2(pose2(1.0, 1.0, 0.0))],
    )?;
    let q = end(&visit)?;
    assert!((q[0] - 1.0).abs() < 1e-9 && (q[1] - 1.0).abs() < 1e-9);
    // Drives are functions of the world: any seed, the same answer.
    assert_eq!(run(&scene, 9, "std/base-to", &[object("robot"), object("aside")])?, to);
    // Beyond the plugged doorway the goal cannot be reached.
    assert_eq!(run(&scene, 0, "std/base-to", &[object("robot"), object("goal")])?, Value::Nothing);
    Ok(())
}

#[test]
fn obstructions_name_the_bodies_in_the_way() -> Result {
    let scene = room()?;
    let home = Value::Pose2(pose2(1.0, 3.0, 0.0));
    let visit = |obstacle: &str| {
        run(
            &scene,
            0,
            "std/obstructs-visit",
            &[object("robot"), object("goal"), home.clone(), object(obstacle)],
        )
    };
    // The straight visit through the doorway crosses the plug and the box before it, but the
    // route crossing the fewest blocks goes round the box.
    assert_eq!(visit("plug")?, Value::Bool(true));
    assert_eq!(visit("aside")?, Value::Bool(false));
    assert_eq!(visit("goal")?, Value::Bool(false), "the target is not in its own way");
    let reach = |target: &str, obstacle: &str| {
        run(&scene, 0, "std/obstructs-reach", &[object("robot"), object(target), object(obstacle)])
    };
    assert_eq!(reach("goal", "plug")?, Value::Bool(true));
    assert_eq!(reach("aside", "plug")?, Value::Bool(false));
    Ok(())
}

#[test]
fn a_free_spot_can_keep_another_pose_free() -> Result {
    let scene = room()?;
    let spot = Value::Pose2(pose2(2.0, 1.0, 0.0));
    let leaves = |other: (f64, f64)| {
        run(
            &scene,
            0,
            "std/leaves-free",
            &[object("aside"), spot.clone(), object("robot"), Value::Pose2(pose2(other.0, other.1, 0.0))],
        )
    };
    assert_eq!(leaves((2.0, 2.5))?, Value::Bool(true));
    assert_eq!(leaves((2.0, 1.5))?, Value::Bool(false), "the robot at (2, 1.5) would overlap the box");
    // Not free at all: on the wall.
    let on_wall = Value::Pose2(pose2(5.0, 1.0, 0.0));
    let free = run(
        &scene,
        0,
        "std/leaves-free",
        &[object("aside"), on_wall, object("robot"), Value::Pose2(pose2(1.0, 1.0, 0.0))],
    )?;
    assert_eq!(free, Value::Bool(false));
    Ok(())
}

#[test]
fn regions_samplers_and_containment() -> Result {
    let scene = room()?;
    let Value::Region(around) = run(&scene, 0, "std/around", &[object("goal"), Value::Real(1.5)])? else {
        return Err("no region".into());
    };
    assert_eq!(around, Region::Planar(Region2::Disk { center: Point2::new(8.0, 3.0), radius: 1.5 }));
    let floor = run(&scene, 0, "std/room-floor", &[object("west-room")])?;
    for seed in 0..20 {
        let Value::Pose2(p) = run(&scene, seed, "std/uniform-pose", std::slice::from_ref(&floor))? else {
            return Err("no pose".into());
        };
        assert!(
            p.translation.x >= 0.0
                && p.translation.x <= 5.0
                && p.translation.y >= 0.0
                && p.translation.y <= 6.0
        );
        assert_eq!(run(&scene, seed, "std/uniform-pose", std::slice::from_ref(&floor))?, Value::Pose2(p));
    }
    assert_eq!(run(&scene, 0, "std/inside", &[object("aside"), floor.clone()])?, Value::Bool(true));
    assert_eq!(run(&scene, 0, "std/inside", &[object("goal"), floor])?, Value::Bool(false));
    // A room footprint that is a body gives its bounds.
    let mut with_body = room()?;
    with_body.planar.add(
        "hall",
        "room",
        Shape2::rectangle(2.0, 4.0),
        pose2(1.0, 2.0, 0.0),
        Mobility::Fixed,
    )?;
    let hall = run(&with_body, 0, "std/room-floor", &[object("hall")])?;
    assert_eq!(
        hall,
        Value::Region(Region::Planar(Region2::Rect {
            min: Point2::new(0.0, 0.0),
            max: Point2::new(2.0, 4.0)
        }))
    );
    Ok(())
}

#[test]
fn features_of_bodies() -> Result {
    let scene = room()?;
    assert_eq!(
        run(&scene, 0, "std/one-hot-type", &[object("plug")])?,
        Value::Vector(vec![1.0, 0.0, 0.0, 0.0])
    );
    assert_eq!(
        run(&scene, 0, "std/one-hot-kind", &[object("robot")])?,
        Value::Vector(vec![0.0, 0.0, 1.0, 0.0])
    );
    assert_eq!(run(&scene, 0, "std/pose", &[object("goal")])?, Value::Vector(vec![8.0, 3.0, 0.0]));
    assert_eq!(run(&scene, 0, "std/position", &[object("goal")])?, Value::Vector(vec![8.0, 3.0]));
    Ok(())
}

/// A square turned by a quarter turn, or by a hair across the ±180° seam, gets the same
/// heading columns with `:symmetry 4`; without it only the full turn does.
#[test]
fn headings_respect_the_shape_s_symmetry() -> Result {
    let heading_at = |yaw: f64, options: &[(String, Value)]| -> Result<Vec<f64>> {
        let mut scene = room()?;
        let id = scene.planar.find("aside").ok_or("no aside")?;
        scene.planar.set_pose(id, pose2(3.0, 3.0, yaw))?;
        let mut rng = ChaCha8Rng::seed_from_u64(0);
        let context = &mut Context { scene: &scene, rng: &mut rng, motion: None };
        match call("std/heading", context, &[object("aside")], options)? {
            Value::Vector(columns) => Ok(columns),
            other => Err(format!("not a vector: {other:?}").into()),
        }
    };
    let four = [("symmetry".to_string(), Value::Real(4.0))];
    let near = |a: &[f64], b: &[f64]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-9);
    let q = std::f64::consts::FRAC_PI_2;
    assert!(near(&heading_at(0.1, &four)?, &heading_at(0.1 + q, &four)?));
    assert!(near(&heading_at(3.14, &four)?, &heading_at(3.14 - 4.0 * q, &four)?));
    assert!(!near(&heading_at(0.1, &[])?, &heading_at(0.1 + q, &[])?));
    assert!(near(&heading_at(0.0, &[])?, &[1.0, 0.0]));
    let half = [("symmetry".to_string(), Value::Real(2.5))];
    assert!(heading_at(0.0, &half).is_err(), "a fractional symmetry is refused");
    Ok(())
}

/// Fetch at the origin facing +x; a table top at 0.7 m before it with a cup, and straight ahead
/// a second cup that a wall of boxes shuts in on three sides, open towards the robot.
fn kitchen() -> Result<Scene> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let model = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let chain = Chain::new(&model, "base_link", "gripper_link")?;
    let gripper_link = model.link("gripper_link")?;
    let gripper = Shape3::Compound { parts: model.links[gripper_link].collisions.clone() };
    let mut scene = Scene::default();
    scene.planar.add(
        "fetch",
        "robot",
        Shape2::Disk { radius: 0.3 },
        pose2(0.0, 0.0, 0.0),
        Mobility::Movable,
    )?;
    let s = &mut scene.spatial;
    s.add(
        "table",
        "furniture",
        Shape3::cuboid(0.6, 1.2, 0.04),
        pose3(0.9, 0.0, 0.68, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    s.add(
        "cup",
        "item",
        Shape3::Cylinder { half_height: 0.06, radius: 0.035 },
        pose3(0.75, 0.3, 0.76, 0.0, 0.0, 0.0),
        Mobility::Movable,
    )?;
    s.add(
        "boxed",
        "item",
        Shape3::Cylinder { half_height: 0.06, radius: 0.035 },
        pose3(0.9, 0.0, 0.76, 0.0, 0.0, 0.0),
        Mobility::Movable,
    )?;
    // A U of walls around `boxed`, open towards -x (the robot), and a blocker in the opening.
    s.add(
        "back",
        "furniture",
        Shape3::cuboid(0.02, 0.3, 0.2),
        pose3(1.0, 0.0, 0.8, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    s.add(
        "left",
        "furniture",
        Shape3::cuboid(0.3, 0.02, 0.2),
        pose3(0.87, 0.1, 0.8, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    s.add(
        "right",
        "furniture",
        Shape3::cuboid(0.3, 0.02, 0.2),
        pose3(0.87, -0.1, 0.8, 0.0, 0.0, 0.0),
        Mobility::Fixed,
    )?;
    s.add(
        "blocker",
        "item",
        Shape3::cuboid(0.04, 0.1, 0.12),
        pose3(0.78, 0.0, 0.76, 0.0, 0.0, 0.0),
        Mobility::Movable,
    )?;
    s.add(
        "bystander",
        "item",
        Shape3::cuboid(0.04, 0.04, 0.1),
        pose3(0.75, 0.5, 0.75, 0.0, 0.0, 0.0),
        Mobility::Movable,
    )?;
    let conf = vec![0.2, -1.3, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0];
    scene.robots.push(SceneRobot {
        name: "fetch".to_string(),
        arm: Some(Arm { model, chain, mount: Pose3::identity(), conf, gripper }),
        holding: None,
    });
    Ok(scene)
}

#[test]
fn grasp_obstruction_by_shape_casts() -> Result {
    let scene = kitchen()?;
    let blocks = |item: &str, obstacle: &str| {
        run(&scene, 0, "std/blocks-grasp", &[object("fetch"), object(item), object(obstacle)])
    };
    assert_eq!(blocks("boxed", "blocker")?, Value::Bool(true));
    assert_eq!(blocks("cup", "blocker")?, Value::Bool(false));
    assert_eq!(blocks("cup", "bystander")?, Value::Bool(false));
    let shelf =
        Region::Spatial(Region3::Box { min: Point3::new(0.6, -0.6, 0.7), max: Point3::new(1.2, 0.6, 1.0) });
    assert_eq!(
        run(&scene, 0, "std/inside", &[object("cup"), Value::Region(shelf.clone())])?,
        Value::Bool(true)
    );
    assert_eq!(run(&scene, 0, "std/inside", &[object("table"), Value::Region(shelf)])?, Value::Bool(false));
    Ok(())
}

#[test]
fn inverse_kinematics_and_arm_motions_reach_the_target() -> Result {
    let scene = kitchen()?;
    let arm = scene.robots[0].arm.as_ref().ok_or("arm")?;
    let target = pose3(0.7, 0.2, 0.95, 0.0, 0.0, 0.3);
    let Value::Conf(q) = run(&scene, 4, "std/ik-conf", &[object("fetch"), Value::Pose3(target)])? else {
        return Err("no IK solution".into());
    };
    let tip = arm.chain.tip_pose(&arm.model, &q)?;
    assert!((tip.translation.vector - target.translation.vector).norm() < 1e-3);
    assert_eq!(run(&scene, 4, "std/ik-conf", &[object("fetch"), Value::Pose3(target)])?, Value::Conf(q));
    let Value::Motion(motion) = run(&scene, 5, "std/arm-reach", &[object("fetch"), object("cup")])? else {
        return Err("no arm motion".into());
    };
    assert_eq!(motion.kind, MotionKind::Arm);
    assert_eq!(motion.path.first(), Some(&arm.conf));
    let end = arm.chain.tip_pose(&arm.model, motion.path.last().ok_or("empty")?)?;
    assert!((end.translation.vector - nalgebra::Vector3::new(0.75, 0.3, 0.76)).norm() < 1e-3);
    // Far out of reach: nothing.
    let far = Value::Pose3(pose3(3.0, 0.0, 0.8, 0.0, 0.0, 0.0));
    assert_eq!(run(&scene, 0, "std/ik-conf", &[object("fetch"), far])?, Value::Nothing);
    // A robot without an arm cannot reach.
    assert!(run(&room()?, 0, "std/ik-conf", &[object("robot"), Value::Pose3(target)]).is_err());
    Ok(())
}
