//! The memo's keys: equal exactly when the question is, whatever moved (a planar body, a
//! spatial body, a joint of an arm) or changed (an argument, a setting); and the seed a key
//! gives is pinned, so it is the same on every machine and Rust version.

use std::path::Path;

use atamp_geometry::{pose2, pose3, BodyId, Mobility, Pose3, Shape2, Shape3};
use atamp_robot::{load_urdf, Chain, PackageMap};
use atamp_stdlib::builtins::key::call_key;
use atamp_stdlib::scene::Arm;
use atamp_stdlib::{CallKey, Scene, SceneRobot, Value};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

/// Fetch at the origin with its arm, a box on the floor and a cup on a table.
fn scene() -> Result<Scene> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let model = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let chain = Chain::new(&model, "base_link", "gripper_link")?;
    let gripper = Shape3::Compound { parts: model.links[model.link("gripper_link")?].collisions.clone() };
    let mut scene = Scene::default();
    let p = &mut scene.planar;
    p.add("fetch", "robot", Shape2::Disk { radius: 0.3 }, pose2(0.0, 0.0, 0.0), Mobility::Movable)?;
    p.add("box", "block", Shape2::rectangle(0.4, 0.4), pose2(2.0, 1.0, 0.0), Mobility::Movable)?;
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
    let conf = vec![0.2, -1.3, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0];
    scene.robots.push(SceneRobot {
        name: "fetch".to_string(),
        arm: Some(Arm { model, chain, mount: Pose3::identity(), conf, gripper }),
        holding: None,
    });
    Ok(scene)
}

fn object(name: &str) -> Value {
    Value::Object(name.to_string())
}

fn key(scene: &Scene) -> CallKey {
    call_key(scene, "std/base-to", &[object("fetch"), object("box")])
}

fn body(scene: &Scene, name: &str) -> Result<BodyId> {
    Ok(scene.spatial.find(name).or(scene.planar.find(name)).ok_or("no such body")?)
}

#[test]
fn the_same_question_in_the_same_world_has_one_key() -> Result {
    let (a, b) = (scene()?, scene()?);
    assert_eq!(key(&a), key(&b));
    assert_eq!(key(&a).seed(), key(&b).seed());
    Ok(())
}

#[test]
fn a_planar_body_that_moves_changes_the_key() -> Result {
    let mut moved = scene()?;
    let id = body(&moved, "box")?;
    moved.planar.set_pose(id, pose2(2.0, 1.0 + 1e-12, 0.0))?;
    assert_ne!(key(&scene()?), key(&moved));
    let mut turned = scene()?;
    turned.planar.set_pose(id, pose2(2.0, 1.0, 1e-9))?;
    assert_ne!(key(&scene()?), key(&turned));
    Ok(())
}

#[test]
fn a_spatial_body_that_moves_changes_the_key() -> Result {
    let mut moved = scene()?;
    let id = body(&moved, "cup")?;
    moved.spatial.set_pose(id, pose3(0.75, 0.3, 0.76 + 1e-9, 0.0, 0.0, 0.0))?;
    assert_ne!(key(&scene()?), key(&moved));
    let mut tilted = scene()?;
    tilted.spatial.set_pose(id, pose3(0.75, 0.3, 0.76, 1e-9, 0.0, 0.0))?;
    assert_ne!(key(&scene()?), key(&tilted));
    Ok(())
}

#[test]
fn a_joint_that_moves_changes_the_key() -> Result {
    let mut moved = scene()?;
    let arm = moved.robots[0].arm.as_mut().ok_or("no arm")?;
    arm.conf[3] += 1e-9;
    assert_ne!(key(&scene()?), key(&moved));
    Ok(())
}

#[test]
fn arguments_and_settings_are_in_the_key() -> Result {
    let scene = scene()?;
    let base = key(&scene);
    assert_ne!(base, call_key(&scene, "std/base-visit", &[object("fetch"), object("box")]));
    assert_ne!(base, call_key(&scene, "std/base-to", &[object("fetch"), object("cup")]));
    assert_ne!(base, call_key(&scene, "std/base-to", &[object("fetch")]));
    let (at, nearly) = (pose2(1.0, 2.0, 0.5), pose2(1.0, 2.0, 0.5 + 1e-12));
    assert_ne!(
        call_key(&scene, "std/base-path", &[object("fetch"), Value::Pose2(at)]),
        call_key(&scene, "std/base-path", &[object("fetch"), Value::Pose2(nearly)])
    );
    // A word and an object of the same name are different arguments.
    assert_ne!(
        call_key(&scene, "std/x", &[Value::Word("box".to_string())]),
        call_key(&scene, "std/x", &[object("box")])
    );
    assert_ne!(
        call_key(&scene, "std/x", &[Value::Conf(vec![0.1, 0.2])]),
        call_key(&scene, "std/x", &[Value::Conf(vec![0.1, 0.2 + 1e-12])])
    );
    let mut finer = Scene::default();
    finer.settings.resolution /= 2.0;
    assert_ne!(key(&Scene::default()), key(&finer));
    Ok(())
}

#[test]
fn the_seed_of_a_fixed_question_is_pinned() {
    // An empty scene with default settings: if this changes, every memoised drive's plan does.
    let scene = Scene::default();
    let key = call_key(&scene, "std/base-to", &[object("robot"), object("box")]);
    assert_eq!(key.seed(), atamp_keys::stable_hash(key.as_bytes()));
    assert_eq!(key.seed(), 4_900_477_472_479_936_235);
}

#[test]
fn a_key_without_a_bodys_pose_ignores_only_where_that_body_is() -> Result {
    let base = scene()?;
    let unposed = |scene: &Scene| {
        atamp_stdlib::builtins::key::call_key_unposed(scene, "route", &[object("box")], Some("fetch"))
    };
    let mut moved_robot = scene()?;
    let fetch = body(&moved_robot, "fetch")?;
    moved_robot.planar.set_pose(fetch, pose2(1.0, 0.5, 0.3))?;
    assert_eq!(unposed(&base), unposed(&moved_robot), "the robot's pose is left out");
    assert_ne!(key(&base), key(&moved_robot), "the full key keeps it");
    let mut moved_box = scene()?;
    let the_box = body(&moved_box, "box")?;
    moved_box.planar.set_pose(the_box, pose2(2.0, 1.5, 0.0))?;
    assert_ne!(unposed(&base), unposed(&moved_box), "every other body's pose is in");
    // Leaving a pose out is not the same question as keeping it.
    assert_ne!(unposed(&base), call_key(&base, "route", &[object("box")]));
    Ok(())
}
