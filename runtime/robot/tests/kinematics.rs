//! URDF reading without ROS (package and relative paths), chains of a small arm whose forward
//! kinematics is computed by hand, and inverse-kinematics round trips within joint limits.

use std::path::Path;

use atamp_robot::ik::random_configuration;
use atamp_robot::{load_urdf, parse_urdf, solve_ik, Chain, IkOptions, IkTarget, PackageMap, RobotError};
use nalgebra::Vector3;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// A planar two-link arm (links of 1 m and 0.5 m turning about z) with a mesh on each link.
const TWO_LINK: &str = r#"<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <link name="upper">
    <collision><geometry><mesh filename="package://arm_description/meshes/upper.stl"/></geometry></collision>
    <collision><origin xyz="0.5 0 0" rpy="0 1.5707963 0"/><geometry><cylinder radius="0.05" length="1"/></geometry></collision>
  </link>
  <link name="fore">
    <collision><geometry><mesh filename="meshes/fore.stl"/></geometry></collision>
  </link>
  <link name="hand"/>
  <joint name="shoulder" type="revolute">
    <parent link="base"/><child link="upper"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit lower="-2.0" upper="2.0" effort="1" velocity="1"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="upper"/><child link="fore"/>
    <origin xyz="1 0 0" rpy="0 0 0"/><axis xyz="0 0 1"/>
    <limit effort="1" velocity="1"/>
  </joint>
  <joint name="wrist" type="fixed">
    <parent link="fore"/><child link="hand"/>
    <origin xyz="0.5 0 0" rpy="0 0 0"/>
  </joint>
</robot>
"#;

fn two_link() -> Result<atamp_robot::RobotModel, RobotError> {
    let packages = PackageMap::default().with("arm_description", "/opt/robots/arm");
    parse_urdf(TWO_LINK, Path::new("/data/urdf"), &packages)
}

#[test]
fn mesh_paths_resolve_without_ros() -> Result<(), Box<dyn std::error::Error>> {
    let robot = two_link()?;
    let upper = &robot.links[robot.link("upper")?];
    assert_eq!(upper.meshes[0].file, Path::new("/opt/robots/arm/meshes/upper.stl"));
    assert_eq!(upper.collisions.len(), 1);
    let fore = &robot.links[robot.link("fore")?];
    assert_eq!(fore.meshes[0].file, Path::new("/data/urdf/meshes/fore.stl"));
    let unknown = parse_urdf(TWO_LINK, Path::new("."), &PackageMap::default());
    assert!(
        matches!(unknown, Err(RobotError::UnknownPackage { ref package, .. }) if package == "arm_description")
    );
    assert!(matches!(
        load_urdf(Path::new("/nonexistent/robot.urdf"), &PackageMap::default()),
        Err(RobotError::Read { .. })
    ));
    Ok(())
}

#[test]
fn two_link_forward_kinematics_by_hand() -> Result<(), Box<dyn std::error::Error>> {
    let robot = two_link()?;
    let chain = Chain::new(&robot, "base", "hand")?;
    assert_eq!(chain.joint_names(&robot), ["shoulder", "elbow"]);
    assert_eq!(chain.limits(&robot), [Some((-2.0, 2.0)), None]);
    let tip = |q: [f64; 2]| chain.tip_pose(&robot, &q).map(|p| p.translation.vector);
    // Straight: (1.5, 0); shoulder a quarter turn: (0, 1.5); elbow a quarter back: (0.5, 1).
    assert!((tip([0.0, 0.0])? - Vector3::new(1.5, 0.0, 0.2)).norm() < 1e-12);
    let half_pi = std::f64::consts::FRAC_PI_2;
    assert!((tip([half_pi, 0.0])? - Vector3::new(0.0, 1.5, 0.2)).norm() < 1e-12);
    assert!((tip([half_pi, -half_pi])? - Vector3::new(0.5, 1.0, 0.2)).norm() < 1e-12);
    // The tip's orientation is the sum of the angles.
    assert!((chain.tip_pose(&robot, &[0.3, 0.4])?.rotation.angle() - 0.7).abs() < 1e-12);
    assert!(matches!(
        chain.tip_pose(&robot, &[0.0]),
        Err(RobotError::WrongDimension { expected: 2, got: 1 })
    ));
    assert!(matches!(Chain::new(&robot, "hand", "base"), Err(RobotError::NotAChain { .. })));
    Ok(())
}

#[test]
fn two_link_inverse_kinematics_reaches_and_respects_limits() -> Result<(), Box<dyn std::error::Error>> {
    let robot = two_link()?;
    let chain = Chain::new(&robot, "base", "hand")?;
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    let target = IkTarget { position: Vector3::new(0.5, 1.0, 0.2), orientation: None };
    let q = solve_ik(&robot, &chain, &target, &[0.0, 0.0], &IkOptions::default(), &mut rng)?
        .ok_or("no solution")?;
    assert!((chain.tip_pose(&robot, &q)?.translation.vector - target.position).norm() < 1e-4);
    assert!((-2.0..=2.0).contains(&q[0]));
    // Out of reach: no solution rather than a wrong one.
    let far = IkTarget { position: Vector3::new(3.0, 0.0, 0.2), orientation: None };
    assert_eq!(solve_ik(&robot, &chain, &far, &[0.0, 0.0], &IkOptions::default(), &mut rng)?, None);
    // Behind the arm needs the shoulder past its ±2 rad limit with a straight elbow.
    let behind = IkTarget { position: Vector3::new(-1.5, 0.0, 0.2), orientation: None };
    assert_eq!(solve_ik(&robot, &chain, &behind, &[0.0, 0.0], &IkOptions::default(), &mut rng)?, None);
    Ok(())
}

#[test]
fn fetch_inverse_kinematics_round_trips() -> Result<(), Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let robot = load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?;
    let chain = Chain::new(&robot, "base_link", "gripper_link")?;
    let limits = chain.limits(&robot);
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let mut solved = 0;
    for _ in 0..20 {
        let q_true = random_configuration(&limits, &mut rng);
        let target_pose = chain.tip_pose(&robot, &q_true)?;
        let target = IkTarget::pose(&target_pose);
        let Some(q) = solve_ik(&robot, &chain, &target, &[0.0; 8], &IkOptions::default(), &mut rng)? else {
            continue;
        };
        let reached = chain.tip_pose(&robot, &q)?;
        assert!((reached.translation.vector - target_pose.translation.vector).norm() < 1e-4);
        assert!(reached.rotation.angle_to(&target_pose.rotation) < 1e-3);
        for (value, limit) in q.iter().zip(&limits) {
            match limit {
                Some((lower, upper)) => assert!(value >= lower && value <= upper),
                None => assert!(value.abs() <= std::f64::consts::PI + 1e-12),
            }
        }
        solved += 1;
    }
    assert!(solved >= 19, "solved {solved} of 20");
    // The same seed gives the same solution.
    let target = IkTarget::pose(&chain.tip_pose(&robot, &[0.1, 0.5, 0.3, 0.2, 1.0, -0.4, 0.6, 0.0])?);
    let first = solve_ik(
        &robot,
        &chain,
        &target,
        &[0.0; 8],
        &IkOptions::default(),
        &mut ChaCha8Rng::seed_from_u64(9),
    )?;
    let again = solve_ik(
        &robot,
        &chain,
        &target,
        &[0.0; 8],
        &IkOptions::default(),
        &mut ChaCha8Rng::seed_from_u64(9),
    )?;
    assert_eq!(first, again);
    assert!(first.is_some());
    Ok(())
}

#[test]
fn covering_spheres_contain_their_shapes() -> Result<(), Box<dyn std::error::Error>> {
    use atamp_geometry::{pose3, Shape3};
    let pose = pose3(0.3, -0.2, 1.0, 0.4, -0.7, 1.1);
    let shapes = [
        Shape3::cuboid(0.3, 0.1, 0.05),
        Shape3::Cylinder { half_height: 0.2, radius: 0.05 },
        Shape3::Capsule { half_length: 0.1, radius: 0.04 },
        Shape3::Sphere { radius: 0.1 },
    ];
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for shape in &shapes {
        let spheres = atamp_robot::covering_spheres(shape, &pose);
        let probe = atamp_geometry::Probe::<atamp_geometry::Spatial>::new(shape)?;
        // Points of the shape's bounds that lie in the shape must lie in some sphere.
        let (lo, hi) =
            <atamp_geometry::Spatial as atamp_geometry::Dimension>::bounds_corners(&probe.bounds(&pose));
        let mut inside = 0;
        for _ in 0..20_000 {
            use rand::RngExt;
            let p = Vector3::new(
                rng.random_range(lo.x..hi.x),
                rng.random_range(lo.y..hi.y),
                rng.random_range(lo.z..hi.z),
            );
            if <atamp_geometry::Spatial as atamp_geometry::Dimension>::contains_point(
                probe.collider(),
                &pose,
                &p,
            ) {
                inside += 1;
                assert!(
                    spheres.iter().any(|s| (s.center.coords - p).norm() <= s.radius + 1e-9),
                    "{shape:?} at {p:?}"
                );
            }
        }
        assert!(inside > 100, "{shape:?}: {inside}");
    }
    Ok(())
}
