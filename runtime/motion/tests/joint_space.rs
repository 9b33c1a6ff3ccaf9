//! RRT-Connect in joint space: the Fetch arm reaching into a shelf, re-checked at fine
//! resolution and edge by edge; the edge-checking bound on link motion; continuous joints that
//! wrap.

use std::path::Path;

use atamp_motion::scenes::{shelf_reach, ArmSetup};
use atamp_motion::space::{stepped_edge_is_valid, ConfigurationSpace};
use atamp_motion::{discretise, path_length, plan, PlannerOptions};
use atamp_robot::{load_urdf, Chain, PackageMap, RobotModel};

fn fetch() -> Result<RobotModel, Box<dyn std::error::Error>> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    Ok(load_urdf(&root.join("domains/fetch/fetch.urdf"), &PackageMap::default())?)
}

/// Fetch's seven arm joints, shoulder pan to wrist roll, on its torso at its lowest, the arm
/// swung out to the right with the elbow bent, clear of the shelf.
fn fetch_arm(robot: &RobotModel) -> Result<ArmSetup<'_>, Box<dyn std::error::Error>> {
    let mount = Chain::new(robot, "base_link", "torso_lift_link")?.tip_pose(robot, &[0.0])?;
    Ok(ArmSetup {
        robot,
        base_link: "torso_lift_link",
        tip_link: "gripper_link",
        mount,
        start: vec![-1.3, 0.0, 0.0, 1.6, 0.0, 1.0, 0.0],
    })
}

#[test]
fn the_arm_reaches_into_the_shelf_without_touching_it() -> Result<(), Box<dyn std::error::Error>> {
    let (scene, problem) = shelf_reach(&fetch_arm(&fetch()?)?)?;
    let space = problem.space(scene.resolution)?;
    let fine = problem.space(scene.resolution / 10.0)?;
    assert!(space.is_valid(&scene.start)? && space.is_valid(&scene.goal)?);
    for seed in 0..3 {
        let options = PlannerOptions { seed, step_size: scene.step_size, ..PlannerOptions::default() };
        let outcome = plan(&space, &scene.start, &scene.goal, &options)?;
        let solution = outcome.solution().ok_or(format!("seed {seed}: {outcome:?}"))?;
        for q in discretise(&fine, &solution.path) {
            assert!(fine.is_valid(&q)?, "seed {seed}: {q:?}");
            for (value, limit) in q.iter().zip(space.limits()) {
                match limit {
                    Some((lower, upper)) => assert!(value >= lower && value <= upper),
                    None => assert!(value.abs() <= std::f64::consts::PI),
                }
            }
        }
        assert!(solution.length <= solution.first_length + 1e-9);
        // Same seed, same path.
        assert_eq!(
            plan(&space, &scene.start, &scene.goal, &options)?.solution().map(|s| &s.path),
            Some(&solution.path)
        );
    }
    Ok(())
}

/// What a validator re-checks: every edge of a planned path, as an edge of its own at the
/// space's resolution. Partial shortcuts cut edges the planner checked whole; the cut pieces are
/// checked again, so each of them passes too.
#[test]
fn every_edge_of_a_planned_path_passes_the_stepped_check_on_its_own() -> Result<(), Box<dyn std::error::Error>>
{
    let (scene, problem) = shelf_reach(&fetch_arm(&fetch()?)?)?;
    let space = problem.space(scene.resolution)?;
    // Seed 166 made a cut piece that grazed the shelf before the pieces were checked.
    for seed in 160..172 {
        let options = PlannerOptions { seed, step_size: scene.step_size, ..PlannerOptions::default() };
        let outcome = plan(&space, &scene.start, &scene.goal, &options)?;
        let solution = outcome.solution().ok_or(format!("seed {seed}: {outcome:?}"))?;
        for (k, edge) in solution.path.windows(2).enumerate() {
            assert!(stepped_edge_is_valid(&space, &edge[0], &edge[1])?, "seed {seed}: edge {k}");
        }
    }
    Ok(())
}

#[test]
fn no_point_of_the_arm_moves_more_than_the_resolution_between_checks(
) -> Result<(), Box<dyn std::error::Error>> {
    let (scene, problem) = shelf_reach(&fetch_arm(&fetch()?)?)?;
    let space = problem.space(scene.resolution)?;
    let options = PlannerOptions { seed: 2, step_size: scene.step_size, ..PlannerOptions::default() };
    let solution = plan(&space, &scene.start, &scene.goal, &options)?.solution().cloned().ok_or("no path")?;
    let dense = discretise(&space, &solution.path);
    let shapes = space.shapes();
    // Each ball's radius, found by its link and origin in the sphere-covered model.
    let radii: Vec<f64> = shapes
        .shapes
        .iter()
        .map(|(link, origin, _)| {
            problem.model.links[*link]
                .collisions
                .iter()
                .find(|(o, _)| o == origin)
                .map(|(_, shape)| match shape {
                    atamp_geometry::Shape3::Sphere { radius } => *radius,
                    _ => 0.0,
                })
                .unwrap_or(0.0)
        })
        .collect();
    assert!(radii.iter().all(|r| *r > 0.0));
    let mut largest: f64 = 0.0;
    for w in dense.windows(2) {
        let a = shapes.placed(&problem.model, &problem.chain, &problem.base, &w[0])?;
        let b = shapes.placed(&problem.model, &problem.chain, &problem.base, &w[1])?;
        for ((pa, pb), r) in a.iter().zip(&b).zip(&radii) {
            // The ball's centre and the six extreme points of its surface.
            let offsets = [
                [0.0, 0.0, 0.0],
                [*r, 0.0, 0.0],
                [-r, 0.0, 0.0],
                [0.0, *r, 0.0],
                [0.0, -r, 0.0],
                [0.0, 0.0, *r],
                [0.0, 0.0, -r],
            ];
            for o in offsets {
                let p = nalgebra::Point3::from(o);
                let moved = (pa * p - pb * p).norm();
                largest = largest.max(moved);
                assert!(moved <= scene.resolution + 1e-9, "moved {moved}");
            }
        }
    }
    assert!(largest > scene.resolution / 4.0, "the bound is not vacuous: largest step {largest}");
    Ok(())
}

#[test]
fn continuous_joints_take_the_short_way_round() -> Result<(), Box<dyn std::error::Error>> {
    let (scene, problem) = shelf_reach(&fetch_arm(&fetch()?)?)?;
    let space = problem.space(scene.resolution)?;
    // The upper-arm roll (coordinate 2) is continuous: from 3.0 to -3.0 is 0.283 rad, not 6.
    let mut a = scene.start.clone();
    let mut b = scene.start.clone();
    a[2] = 3.0;
    b[2] = -3.0;
    let d = space.distance(&a, &b);
    assert!((d - (std::f64::consts::TAU - 6.0)).abs() < 1e-12, "{d}");
    let middle = space.interpolate(&a, &b, 0.5);
    assert!((middle[2].abs() - std::f64::consts::PI).abs() < 1e-12, "{middle:?}");
    assert!((path_length(&space, &[a.clone(), middle, b.clone()]) - d).abs() < 1e-12);
    // The shoulder pan (coordinate 0) is limited: no wrapping.
    let (mut c, mut e) = (scene.start.clone(), scene.start.clone());
    c[0] = -1.5;
    e[0] = 1.5;
    assert!((space.distance(&c, &e) - 3.0).abs() < 1e-12);
    Ok(())
}

#[test]
fn an_arm_ignoring_movable_bodies_names_the_item_in_its_way() -> Result<(), Box<dyn std::error::Error>> {
    use atamp_geometry::{Mobility, Pose3, Shape3};
    use atamp_motion::{plan_ignoring_movable, JointSpace, Obstacles};
    let robot = fetch()?;
    let (scene, mut problem) = shelf_reach(&fetch_arm(&robot)?)?;
    // A box standing in the compartment's mouth, where every way in passes, and one off to the side.
    let in_the_way = problem.world.add(
        "in-the-way",
        "item",
        Shape3::cuboid(0.06, 0.85, 0.2),
        Pose3::translation(0.76, 0.0, 0.68),
        Mobility::Movable,
    )?;
    problem.world.add(
        "aside",
        "item",
        Shape3::cuboid(0.1, 0.1, 0.1),
        Pose3::translation(0.0, 1.5, 0.3),
        Mobility::Movable,
    )?;
    let space = JointSpace::new(
        &problem.model,
        &problem.chain,
        problem.base,
        &problem.world,
        scene.resolution,
        Obstacles::fixed_only(),
    )?;
    let options = PlannerOptions { seed: 0, step_size: scene.step_size, ..PlannerOptions::default() };
    let (outcome, obstructions) = plan_ignoring_movable(&space, &scene.start, &scene.goal, &options)?;
    assert!(outcome.solution().is_some());
    assert_eq!(obstructions, [in_the_way]);
    // Counting movable bodies, the goal itself is in collision: the arm reaches through the box.
    let all = JointSpace::new(
        &problem.model,
        &problem.chain,
        problem.base,
        &problem.world,
        scene.resolution,
        Obstacles::all(),
    )?;
    assert!(!all.is_valid(&scene.goal)?);
    assert!(space.is_valid(&scene.goal)?);
    Ok(())
}

#[test]
fn with_self_collision_the_arm_may_not_touch_the_robot() -> Result<(), Box<dyn std::error::Error>> {
    let robot = fetch()?;
    let (scene, problem) = shelf_reach(&fetch_arm(&robot)?)?;
    // The shelf scene's start, the arm swung out and bent down, puts the gripper on the base's
    // cylinder: a scene for comparing planners that check no self-collision.
    let space = problem.space(scene.resolution)?;
    assert!(space.is_valid(&scene.start)?);
    assert_eq!(space.self_contact(&scene.start)?, None);
    let guarded = problem.space(scene.resolution)?.with_self_collision()?;
    assert!(!guarded.is_valid(&scene.start)?);
    assert_eq!(guarded.self_contact(&scene.start)?, Some(("base_link".into(), "gripper_link".into())));
    // Unbent at the wrist, the same swing is clear of the base.
    let clear: Vec<f64> =
        scene.start.iter().enumerate().map(|(i, q)| if i == 5 { 0.0 } else { *q }).collect();
    assert_eq!(guarded.self_contact(&clear)?, None);
    Ok(())
}

/// Lazily, the trees' edges are checked at a few points only; a returned path's edges are each
/// checked in full first, so every one passes the stepped check, the same seed gives the same
/// path, and on the shelf the search costs fewer checks than checking every edge as it grows.
#[test]
fn lazy_paths_pass_the_stepped_check_edge_by_edge_at_fewer_checks() -> Result<(), Box<dyn std::error::Error>>
{
    let (scene, problem) = shelf_reach(&fetch_arm(&fetch()?)?)?;
    let space = problem.space(scene.resolution)?;
    let (mut lazy_checks, mut eager_checks) = (0, 0);
    for seed in 0..8 {
        let options = PlannerOptions { seed, step_size: scene.step_size, ..PlannerOptions::default() };
        let lazily = PlannerOptions { lazy: true, ..options.clone() };
        let outcome = plan(&space, &scene.start, &scene.goal, &lazily)?;
        let solution = outcome.solution().ok_or(format!("seed {seed}: {outcome:?}"))?;
        for path in [&solution.first_path, &solution.path] {
            for (k, edge) in path.windows(2).enumerate() {
                assert!(stepped_edge_is_valid(&space, &edge[0], &edge[1])?, "seed {seed}: edge {k}");
            }
        }
        let again = plan(&space, &scene.start, &scene.goal, &lazily)?;
        assert_eq!(again.solution().map(|s| &s.path), Some(&solution.path));
        lazy_checks += solution.statistics.first_solution_checks;
        let eager = plan(&space, &scene.start, &scene.goal, &options)?;
        eager_checks += eager.solution().ok_or("no eager path")?.statistics.first_solution_checks;
    }
    assert!(lazy_checks < eager_checks, "lazy {lazy_checks} against eager {eager_checks}");
    Ok(())
}
