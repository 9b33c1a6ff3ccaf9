//! Featurisation of NAMO situations: one row per body in object order, every ordered pair an
//! edge, values that match the scene, and widths and names that follow the `features`
//! definition as written.

use atamp_tamp::featurise::{featurise, find, signature, Column, FeatureGraph, Signature};
use atamp_tamp::generate::generate;
use atamp_tamp::load::compile_text;
use atamp_tamp::{ContinuousState, Model, Options, Situation};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

const NAMO: &str = include_str!("../../../domains/namo/namo.atamp");
const OPEN_SCENE: &str = include_str!("../../../domains/namo/open.atamp");
const WALL_SCENE: &str = include_str!("../../../domains/namo/wall.atamp");
/// `namo-open` in the compiled program: the domain's generator is scene 0.
const OPEN: usize = 1;

/// Three blocks on a line across the room (b2 between b1 and b3), the rest along the walls.
const LINE: &str = "(define (scene namo-line)
  (:domain namo)
  (:objects b1 b2 b3 b4 b5 b6 b7 b8 b9 b10 - block)
  (:init
    (= (pose robot) (pose2 0.5 0.5 0)) (= (home robot) (pose2 0.5 0.5 0))
    (= (pose b1) (pose2 1.0 2.5 0)) (= (pose b2) (pose2 2.5 2.5 0)) (= (pose b3) (pose2 4.0 2.5 0))
    (= (pose b4) (pose2 0.8 4.5 0)) (= (pose b5) (pose2 1.5 4.5 0)) (= (pose b6) (pose2 2.2 4.5 0))
    (= (pose b7) (pose2 2.9 4.5 0)) (= (pose b8) (pose2 4.5 0.9 0)) (= (pose b9) (pose2 4.5 4.5 0))
    (= (pose b10) (pose2 3.6 0.5 0))))";
/// `namo-line` after the domain's generator and the two fixed scenes.
const LINE_SCENE: usize = 3;

/// Compiles `domain` with the fixed scenes and featurises scene `scene` with its featurisation.
fn featurised(domain: &str, scene: usize) -> Result<(Model, Signature, FeatureGraph)> {
    let program = compile_text(&[
        ("namo.atamp", domain),
        ("open.atamp", OPEN_SCENE),
        ("wall.atamp", WALL_SCENE),
        ("line.atamp", LINE),
    ])?;
    let model = Model::new(&program, scene)?;
    let featurisation = find(&program, program.scenes[scene].domain, None)?;
    let state = ContinuousState::from_scene(&model.scene, &model.domain);
    let situation = Situation::new(&model, state, &Options::default().settings)?;
    let graph = featurise(&model, featurisation, &situation)?;
    assert_eq!(graph.node_width, featurisation.node_width as usize);
    assert_eq!(graph.edge_width, featurisation.edge_width as usize);
    assert_eq!(graph.node_features.len(), graph.nodes.len() * graph.node_width);
    assert_eq!(graph.edge_features.len(), graph.n_edges() * graph.edge_width);
    Ok((model.clone(), signature(&model.domain, featurisation), graph))
}

fn names(columns: &[Column]) -> Vec<(&str, usize)> {
    columns.iter().map(|c| (c.name.as_str(), c.width)).collect()
}

#[test]
fn namo_open_has_a_row_per_body_and_an_edge_per_ordered_pair() -> Result {
    let (model, signature, graph) = featurised(NAMO, OPEN)?;
    let node_names: Vec<&str> = graph.nodes.iter().map(|o| model.name(*o)).collect();
    assert_eq!(node_names, ["robot", "b1", "b2", "b3", "b4", "b5", "b6", "b7", "b8", "b9", "b10"]);
    // Four types below `object` (block, movable, robot, body), a position, a heading, a distance
    // and a count of crossings.
    assert_eq!(graph.node_width, 10);
    assert_eq!(graph.edge_width, 2);
    assert_eq!(graph.n_edges(), 110);
    assert!((0..11).all(|i| graph.edge(i, i).is_none()));
    assert!(graph.edge(0, 1).is_some() && graph.edge(1, 0).is_some());
    // Sources in node order, targets in node order for each.
    assert_eq!((graph.sources[..3].to_vec(), graph.targets[..3].to_vec()), (vec![0, 0, 0], vec![1, 2, 3]));
    assert_eq!(
        names(&signature.node_features),
        [
            ("(std/one-hot-type ?x)", 4),
            ("(std/position ?x)", 2),
            ("(std/heading ?x :symmetry 4)", 2),
            ("(std/distance ?x robot)", 1),
            ("(std/crossings ?x robot)", 1)
        ]
    );
    assert_eq!(
        names(&signature.edge_features),
        [("(std/distance ?x ?y)", 1), ("(std/count-between ?x ?y movable :clearance 0.35)", 1)]
    );

    let column_of = |type_: &str| model.domain.types.iter().skip(1).position(|t| t.name == type_);
    let robot = graph.node_row(0);
    let mut one_hot = vec![0.0; 4];
    one_hot[column_of("robot").ok_or("no robot type")?] = 1.0;
    assert_eq!(robot[..4], one_hot[..]);
    assert_eq!(robot[4..], [0.5, 0.5, 1.0, 0.0, 0.0, 0.0]);
    let b1 = graph.node_row(1);
    assert_eq!(b1[column_of("block").ok_or("no block type")?], 1.0);
    assert_eq!(b1[4..8], [0.8, 4.5, 1.0, 0.0]);
    let robot_to_b1 = (0.3f64.hypot(4.0)) as f32;
    assert!((b1[8] - robot_to_b1).abs() < 1e-6);
    // In the open scene every block is in reach: no block to pass.
    assert!((1..11).all(|i| graph.node_row(i)[9] == 0.0));
    // Edge features: distance both ways, nothing between neighbours along a wall.
    let there = graph.edge_row(graph.edge(0, 1).ok_or("no edge")?);
    let back = graph.edge_row(graph.edge(1, 0).ok_or("no edge")?);
    assert!((there[0] - robot_to_b1).abs() < 1e-6);
    assert_eq!(there, back);
    assert_eq!(graph.edge_row(graph.edge(1, 2).ok_or("no edge")?)[1], 0.0);
    Ok(())
}

#[test]
fn count_between_sees_the_block_between_two_others() -> Result {
    let (model, _, graph) = featurised(NAMO, LINE_SCENE)?;
    let row = |name: &str| graph.nodes.iter().position(|o| model.name(*o) == name).ok_or("no node");
    let (b1, b2, b3) = (row("b1")?, row("b2")?, row("b3")?);
    assert_eq!(graph.edge_row(graph.edge(b1, b3).ok_or("no edge")?), [3.0, 1.0]);
    assert_eq!(graph.edge_row(graph.edge(b3, b1).ok_or("no edge")?), [3.0, 1.0]);
    assert_eq!(graph.edge_row(graph.edge(b1, b2).ok_or("no edge")?), [1.5, 0.0]);
    Ok(())
}

#[test]
fn editing_the_definition_changes_the_widths_and_the_signature() -> Result {
    let without = NAMO.replace(
        "(std/heading ?x :symmetry 4)\n    (std/distance ?x robot)\n    (std/crossings ?x robot))",
        "(std/heading ?x :symmetry 4))",
    );
    assert_ne!(without, NAMO);
    let (_, signature, graph) = featurised(&without, OPEN)?;
    assert_eq!(graph.node_width, 8);
    assert_eq!(
        names(&signature.node_features),
        [("(std/one-hot-type ?x)", 4), ("(std/position ?x)", 2), ("(std/heading ?x :symmetry 4)", 2)]
    );
    assert_eq!(graph.node_row(0)[4..], [0.5, 0.5, 1.0, 0.0]);

    let twice = NAMO.replace("(std/distance ?x ?y)", "(std/distance ?x ?y)\n    (std/distance ?x ?y)");
    assert_ne!(twice, NAMO);
    let (_, signature, graph) = featurised(&twice, OPEN)?;
    assert_eq!((graph.node_width, graph.edge_width, graph.n_edges()), (10, 3, 110));
    assert_eq!(
        names(&signature.edge_features),
        [
            ("(std/distance ?x ?y)", 1),
            ("(std/distance ?x ?y) #2", 1),
            ("(std/count-between ?x ?y movable :clearance 0.35)", 1)
        ]
    );
    let row = graph.edge_row(0);
    assert_eq!(row[0], row[1]);

    let blocks_only = NAMO.replace("(:edges (?x ?y - body)", "(:edges (?x ?y - block)");
    let (_, _, graph) = featurised(&blocks_only, OPEN)?;
    assert_eq!(graph.n_edges(), 90);
    assert!(graph.sources.iter().chain(&graph.targets).all(|&node| node != 0));
    Ok(())
}

#[test]
fn random_scenes_featurise_the_same_for_the_same_seed() -> Result {
    let program = compile_text(&[("namo.atamp", NAMO)])?;
    let model = Model::new(&program, 0)?;
    let featurisation = find(&program, 0, Some("NAMO-graph"))?;
    let settings = Options::default().settings;
    let first = featurise(&model, featurisation, &generate(&model, 3, &settings)?)?;
    let again = featurise(&model, featurisation, &generate(&model, 3, &settings)?)?;
    let other = featurise(&model, featurisation, &generate(&model, 4, &settings)?)?;
    assert_eq!(first, again);
    assert_ne!(first.node_features, other.node_features);
    assert_eq!(first.n_edges(), 110);
    let missing =
        find(&program, 0, Some("namo-mesh")).err().ok_or("found a featurisation that is not there")?;
    assert_eq!(missing.to_string(), "domain `namo` has no featurisation `namo-mesh`");
    assert_eq!(missing.help(), Some("its featurisations are `namo-graph`"));
    Ok(())
}
