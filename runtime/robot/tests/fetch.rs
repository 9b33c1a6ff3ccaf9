//! The shipped Fetch description against the published numbers it was written from
//! (`shared/assets/fetch/joints.tsv`), and its forward kinematics against the published sanity
//! point and hand-computed poses.

use std::path::{Path, PathBuf};

use atamp_robot::{load_urdf, Chain, JointKind, PackageMap, RobotModel};
use nalgebra::Vector3;

fn repository() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn fetch() -> Result<RobotModel, Box<dyn std::error::Error>> {
    Ok(load_urdf(&repository().join("domains/fetch/fetch.urdf"), &PackageMap::default())?)
}

fn numbers(field: &str) -> Vec<f64> {
    field.split_whitespace().filter_map(|w| w.parse().ok()).collect()
}

fn close(a: f64, b: f64, tolerance: f64) -> bool {
    (a - b).abs() <= tolerance
}

#[test]
fn every_joint_matches_the_published_table() -> Result<(), Box<dyn std::error::Error>> {
    let table = repository().join("../shared/assets/fetch/joints.tsv");
    let table = std::fs::read_to_string(&table).map_err(|e| format!("{}: {e}", table.display()))?;
    let robot = fetch()?;
    let mut rows = 0;
    for line in table.lines().skip(1) {
        let f: Vec<&str> = line.split('\t').collect();
        let index = robot.joint(f[0]).ok_or(format!("no joint {}", f[0]))?;
        let joint = &robot.joints[index];
        let kind = match f[1] {
            "fixed" => JointKind::Fixed,
            "revolute" => JointKind::Revolute,
            "continuous" => JointKind::Continuous,
            "prismatic" => JointKind::Prismatic,
            other => return Err(format!("unexpected type {other}").into()),
        };
        assert_eq!(joint.kind, kind, "{}", f[0]);
        assert_eq!(robot.links[joint.parent].name, f[2], "{}", f[0]);
        assert_eq!(robot.links[joint.child].name, f[3], "{}", f[0]);
        let xyz = numbers(f[4]);
        let t = joint.origin.translation.vector;
        assert!((0..3).all(|i| close(t[i], xyz[i], 1e-12)), "{}: {t:?} vs {xyz:?}", f[0]);
        let rpy = numbers(f[5]);
        let (roll, pitch, yaw) = joint.origin.rotation.euler_angles();
        let expected = nalgebra::UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]);
        assert!(joint.origin.rotation.angle_to(&expected) < 1e-9, "{}: {roll} {pitch} {yaw}", f[0]);
        let axis = numbers(f[6]);
        if kind != JointKind::Fixed {
            let expected = Vector3::new(axis[0], axis[1], axis[2]);
            assert!((joint.axis.into_inner() - expected).norm() < 1e-12, "{}", f[0]);
        }
        match (f[7].parse::<f64>(), f[8].parse::<f64>()) {
            (Ok(lower), Ok(upper)) => assert_eq!(joint.limits, Some((lower, upper)), "{}", f[0]),
            _ => assert_eq!(joint.limits, None, "{}", f[0]),
        }
        rows += 1;
    }
    assert_eq!(rows, robot.joints.len());
    assert_eq!(rows, 25);
    Ok(())
}

#[test]
fn gripper_sits_at_the_published_sanity_point_with_all_joints_zero() -> Result<(), Box<dyn std::error::Error>>
{
    let robot = fetch()?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    assert_eq!(
        chain.joint_names(&robot),
        [
            "torso_lift_joint",
            "shoulder_pan_joint",
            "shoulder_lift_joint",
            "upperarm_roll_joint",
            "elbow_flex_joint",
            "forearm_roll_joint",
            "wrist_flex_joint",
            "wrist_roll_joint"
        ]
    );
    let tip = chain.tip_pose(&robot, &[0.0; 8])?;
    let p = tip.translation.vector;
    assert!(close(p.x, 1.128, 1e-3) && close(p.y, 0.0, 1e-9) && close(p.z, 0.786, 1e-3), "{p:?}");
    assert!(tip.rotation.angle() < 1e-9);
    // The whole tree agrees with the chain.
    let poses = robot.link_poses(&vec![0.0; robot.joints.len()])?;
    assert!((poses[robot.link("gripper_link")?].translation.vector - p).norm() < 1e-12);
    Ok(())
}

#[test]
fn forward_kinematics_matches_hand_computed_poses() -> Result<(), Box<dyn std::error::Error>> {
    let robot = fetch()?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    // The shoulder pan axis stands at x = -0.086875 + 0.119525 = 0.03265; everything after it
    // reaches 1.09545 further along x at zero. Panning a quarter turn left swings that onto +y;
    // lifting the torso 0.3 m raises it.
    let q = [0.3, std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    let p = chain.tip_pose(&robot, &q)?.translation.vector;
    assert!((p - Vector3::new(0.03265, 1.09545, 1.08601)).norm() < 1e-5, "{p:?}");
    // Lifting the shoulder by +θ about y tips the arm down: the shoulder-lift axis is at
    // (0.14965, 0, 0.78601), the tip 0.97845 beyond it.
    let theta = 0.5_f64;
    let q = [0.0, 0.0, theta, 0.0, 0.0, 0.0, 0.0, 0.0];
    let p = chain.tip_pose(&robot, &q)?.translation.vector;
    let expected = Vector3::new(0.14965 + 0.97845 * theta.cos(), 0.0, 0.78601 - 0.97845 * theta.sin());
    assert!((p - expected).norm() < 1e-5, "{p:?} vs {expected:?}");
    // Rolling the upper arm does nothing to a straight arm's tip position.
    let q = [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0];
    assert!(
        (chain.tip_pose(&robot, &q)?.translation.vector - Vector3::new(1.1281, 0.0, 0.78601)).norm() < 1e-4
    );
    Ok(())
}

#[test]
fn link_shapes_follow_the_links() -> Result<(), Box<dyn std::error::Error>> {
    let robot = fetch()?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    let shapes = atamp_robot::LinkShapes::of_chain(&robot, &chain)?;
    // Torso, shoulder pan … wrist roll, gripper: one primitive each; and what hangs off them,
    // which the chain moves too: the head on the torso, the bellows, the fingers on the gripper.
    let mut names: Vec<&str> = shapes.shapes.iter().map(|(l, ..)| robot.links[*l].name.as_str()).collect();
    names.sort_unstable();
    let expected = [
        "bellows_link",
        "elbow_flex_link",
        "forearm_roll_link",
        "gripper_link",
        "head_pan_link",
        "head_tilt_link",
        "l_gripper_finger_link",
        "r_gripper_finger_link",
        "shoulder_lift_link",
        "shoulder_pan_link",
        "torso_lift_link",
        "upperarm_roll_link",
        "wrist_flex_link",
        "wrist_roll_link",
    ];
    assert_eq!(names, expected);
    let placed = shapes.placed(&robot, &chain, &atamp_geometry::Pose3::identity(), &[0.0; 8])?;
    let at = |name: &str| -> Result<Vector3<f64>, Box<dyn std::error::Error>> {
        let link = robot.link(name)?;
        let index = shapes.shapes.iter().position(|(l, _, _)| *l == link).ok_or("no such shape")?;
        Ok(placed[index].translation.vector)
    };
    let centre = at("gripper_link")?;
    assert!((centre - Vector3::new(1.1281 - 0.093, 0.0, 0.78601)).norm() < 1e-4, "{centre:?}");
    // A finger rides on the gripper, closed (its joint at 0): 15.4 mm and its box's 8.6 mm to
    // the side of the gripper frame.
    let finger = at("l_gripper_finger_link")?;
    assert!(
        (finger - Vector3::new(1.1281 + 0.001, -0.015425 + 0.008575, 0.78601)).norm() < 1e-4,
        "{finger:?}"
    );
    // The torso is prismatic (weight 1); the shoulder pan reaches at least to the gripper frame.
    assert_eq!(shapes.reach[0], 1.0);
    assert!(shapes.reach[1] >= 1.09545, "{:?}", shapes.reach);
    assert!(shapes.reach.windows(2).skip(1).all(|w| w[0] >= w[1]), "{:?}", shapes.reach);
    Ok(())
}

#[test]
fn self_collision_catches_the_arm_in_the_base_and_skips_pairs_that_touch_by_construction(
) -> Result<(), Box<dyn std::error::Error>> {
    use rand::SeedableRng;
    let robot = fetch()?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    let self_collision = atamp_robot::SelfCollision::new(&robot, &chain)?;
    let contact = |q: &[f64]| -> Result<Option<(String, String)>, Box<dyn std::error::Error>> {
        let found = self_collision.first_contact(&robot, &chain, q)?;
        Ok(found.map(|(a, b)| (robot.links[a].name.clone(), robot.links[b].name.clone())))
    };
    assert_eq!(self_collision.pair_count(), 141);
    // The URDF's own pose, arm straight ahead: nothing touches.
    assert_eq!(contact(&[0.0; 8])?, None);
    // The shoulder lifted all the way down folds the elbow into the base.
    assert_eq!(
        contact(&[0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 0.0, 0.0])?,
        Some(("base_link".into(), "elbow_flex_link".into()))
    );
    // The elbow bent back brings the forearm into the torso.
    let folded = contact(&[0.0, 0.0, 1.5, 0.0, 2.2, 0.0, 0.0, 0.0])?;
    assert_eq!(folded.as_ref().map(|(a, _)| a.as_str()), Some("torso_lift_link"), "{folded:?}");
    // Most random configurations are free: the shoulder's links, which overlap the torso's box
    // whenever the shoulder pans, are not checked against it.
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
    let limits = chain.limits(&robot);
    let mut free = 0;
    for _ in 0..400 {
        free += usize::from(contact(&atamp_robot::ik::random_configuration(&limits, &mut rng))?.is_none());
    }
    assert!((200..380).contains(&free), "{free} of 400 random configurations are free");
    Ok(())
}
