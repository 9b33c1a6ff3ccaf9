//! RRT-Connect in SE(2): paths are found, re-check collision-free at ten times finer resolution,
//! are the same for the same seed, and respect the edge-checking bound; failures say why; motions
//! ignoring movable bodies name the bodies in the way.

use atamp_geometry::{pose2, Mobility, Shape2, World2};
use atamp_motion::scenes::room_with_boxes;
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{
    discretise, plan, plan_ignoring_movable, Failure, Obstacles, Outcome, PlannerOptions, Se2Space,
};
use nalgebra::{Point2, Vector2};

fn options(seed: u64) -> PlannerOptions {
    PlannerOptions { seed, step_size: 1.5, ..PlannerOptions::default() }
}

#[test]
fn room_paths_are_collision_free_at_fine_resolution() -> Result<(), Box<dyn std::error::Error>> {
    let scene = room_with_boxes();
    let world = scene.world()?;
    let space = scene.space(&world, Obstacles::all())?;
    let mut fine_scene = scene.clone();
    fine_scene.resolution /= 10.0;
    let fine = fine_scene.space(&world, Obstacles::all())?;
    for seed in 0..5 {
        let outcome = plan(&space, &scene.start, &scene.goal, &options(seed))?;
        let solution = outcome.solution().ok_or(format!("seed {seed}: {outcome:?}"))?;
        assert_eq!(solution.path.first().map(Vec::as_slice), Some(&scene.start[..]));
        assert_eq!(solution.path.last().map(Vec::as_slice), Some(&scene.goal[..]));
        for path in [&solution.path, &solution.first_path] {
            for q in discretise(&fine, path) {
                assert!(fine.is_valid(&q)?, "seed {seed}: {q:?} collides");
            }
        }
        let straight = Vector2::new(scene.goal[0] - scene.start[0], scene.goal[1] - scene.start[1]).norm();
        assert!(solution.length >= straight && solution.length <= solution.first_length + 1e-9);
        assert!(solution.statistics.collision_checks > 0);
    }
    Ok(())
}

#[test]
fn the_same_seed_gives_the_same_path() -> Result<(), Box<dyn std::error::Error>> {
    let scene = room_with_boxes();
    let world = scene.world()?;
    let space = scene.space(&world, Obstacles::all())?;
    let first = plan(&space, &scene.start, &scene.goal, &options(3))?;
    let again = plan(&space, &scene.start, &scene.goal, &options(3))?;
    let other = plan(&space, &scene.start, &scene.goal, &options(4))?;
    let path = |o: &Outcome| o.solution().map(|s| s.path.clone());
    assert!(path(&first).is_some());
    assert_eq!(path(&first), path(&again));
    assert_ne!(path(&first), path(&other));
    Ok(())
}

#[test]
fn no_point_of_the_robot_moves_more_than_the_resolution_between_checks(
) -> Result<(), Box<dyn std::error::Error>> {
    let scene = room_with_boxes();
    let world = scene.world()?;
    let space = scene.space(&world, Obstacles::all())?;
    let solution =
        plan(&space, &scene.start, &scene.goal, &options(1))?.solution().cloned().ok_or("no path")?;
    // The robot's farthest points: the rims of its two disks.
    let rim: Vec<Point2<f64>> = (0..16)
        .flat_map(|k| {
            let a = k as f64 * std::f64::consts::TAU / 16.0;
            scene.robot_disks.iter().map(move |d| Point2::new(d[0] + d[2] * a.cos(), d[1] + d[2] * a.sin()))
        })
        .collect();
    let dense = discretise(&space, &solution.path);
    for w in dense.windows(2) {
        let (a, b) = (pose2(w[0][0], w[0][1], w[0][2]), pose2(w[1][0], w[1][1], w[1][2]));
        for p in &rim {
            assert!((a * p - b * p).norm() <= scene.resolution + 1e-9);
        }
    }
    Ok(())
}

/// A corridor closed by one movable box, with a fixed wall on either side of it.
fn plugged() -> Result<(World2, Se2Space<'static>, Se2Space<'static>), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    world.add("wall-low", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 1.2, 0.0), Mobility::Fixed)?;
    world.add("wall-high", "wall", Shape2::rectangle(0.2, 2.4), pose2(5.0, 4.8, 0.0), Mobility::Fixed)?;
    world.add("plug", "box", Shape2::rectangle(0.6, 1.2), pose2(5.0, 3.0, 0.0), Mobility::Movable)?;
    world.add("aside", "box", Shape2::rectangle(0.6, 0.6), pose2(8.0, 1.0, 0.0), Mobility::Movable)?;
    let world: &'static World2 = Box::leak(Box::new(world));
    let robot = Shape2::Disk { radius: 0.3 };
    let (min, max) = (Point2::new(0.0, 0.0), Point2::new(10.0, 6.0));
    let all = Se2Space::new(world, &robot, min, max, 0.05, Obstacles::all())?;
    let fixed = Se2Space::new(world, &robot, min, max, 0.05, Obstacles::fixed_only())?;
    Ok((world.clone(), all, fixed))
}

#[test]
fn ignoring_movable_bodies_reports_the_one_in_the_way() -> Result<(), Box<dyn std::error::Error>> {
    let (world, all, fixed) = plugged()?;
    let (start, goal) = ([1.0, 3.0, 0.0], [9.0, 3.0, 0.0]);
    let limited = PlannerOptions { max_iterations: 2000, ..options(0) };
    assert!(matches!(plan(&all, &start, &goal, &limited)?, Outcome::Failed(Failure::IterationLimit, _)));
    let (outcome, obstructions) = plan_ignoring_movable(&fixed, &start, &goal, &options(0))?;
    assert!(outcome.solution().is_some());
    let names: Vec<&str> =
        obstructions.iter().map(|id| world.body(*id).map(|b| b.name.as_str())).collect::<Result<_, _>>()?;
    assert_eq!(names, ["plug"]);
    Ok(())
}

#[test]
fn failures_say_why() -> Result<(), Box<dyn std::error::Error>> {
    let (_world, all, _) = plugged()?;
    let inside_wall = [5.0, 1.0, 0.0];
    assert!(matches!(
        plan(&all, &inside_wall, &[1.0, 1.0, 0.0], &options(0))?,
        Outcome::Failed(Failure::InvalidStart, _)
    ));
    assert!(matches!(
        plan(&all, &[1.0, 1.0, 0.0], &inside_wall, &options(0))?,
        Outcome::Failed(Failure::InvalidGoal, _)
    ));
    let hurried = PlannerOptions { time_limit: std::time::Duration::ZERO, ..options(0) };
    assert!(matches!(
        plan(&all, &[1.0, 1.0, 0.0], &[9.0, 1.0, 0.0], &hurried)?,
        Outcome::Failed(Failure::TimeLimit, _)
    ));
    assert!(plan(&all, &[1.0, 1.0], &[9.0, 1.0, 0.0], &options(0)).is_err());
    Ok(())
}

/// A lazy search's trees may grow across a wall thinner than the gap between the points it
/// checks an edge at; the path it returns never does: each of its edges is checked in full
/// first, and one that fails is cut from its tree, so the search goes round by the doorway.
#[test]
fn a_lazy_path_goes_round_a_wall_its_trees_stepped_over() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = World2::new();
    // A 2 cm wall across the room at x = 5, open only near y = 9.
    world.add("wall", "wall", Shape2::rectangle(0.02, 8.0), pose2(5.0, 4.0, 0.0), Mobility::Fixed)?;
    let robot = Shape2::Disk { radius: 0.1 };
    let (low, high) = (Point2::new(0.0, 0.0), Point2::new(10.0, 10.0));
    let room = |resolution: f64| Se2Space::new(&world, &robot, low, high, resolution, Obstacles::all());
    let (space, fine) = (room(0.05)?, room(0.005)?);
    let (start, goal) = ([4.0, 1.0, 0.0], [6.0, 1.0, 0.0]);
    for seed in 0..5 {
        let options = PlannerOptions { seed, step_size: 3.0, lazy: true, ..PlannerOptions::default() };
        let outcome = plan(&space, &start, &goal, &options)?;
        let solution = outcome.solution().ok_or(format!("seed {seed}: {outcome:?}"))?;
        for path in [&solution.first_path, &solution.path] {
            for q in discretise(&fine, path) {
                assert!(fine.is_valid(&q)?, "seed {seed}: {q:?} is in the wall");
            }
            assert!(path.iter().any(|q| q[1] > 8.0), "seed {seed}: the path does not go by the doorway");
        }
    }
    Ok(())
}
