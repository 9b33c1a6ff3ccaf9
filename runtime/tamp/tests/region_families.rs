//! Region families case by case: `(:region (half west) …)` and `(:region (half east) …)` are
//! two regions, and a draw from `(half west)` samples the west case's rectangle, not the first
//! case declared and not a builtin of the family's name. A family over a variable,
//! `(:region (beside ?b - block) (CALL …))`, is its body computed for the object given.

mod support;

use support::{fixed_start, model, Result, NAMO, OPEN, RANDOM};

use atamp_compiler::ir::{Argument, Expression};
use atamp_geometry::Region2;
use atamp_stdlib::{Region, Value};
use atamp_tamp::generate::generate;
use atamp_tamp::interpret::Interpreter;
use atamp_tamp::Options;
use rand::SeedableRng;

/// NAMO with the floor split into two halves, a family with a case for each side, and its
/// generator drawing every block from `(half SIDE)`.
fn halved_namo(side: &str) -> Result<String> {
    let edits = [
        ("(:constants robot - robot)", "(:constants robot - robot west east - side)".to_string()),
        ("    movable robot - body)", "    movable robot - body\n    side)".to_string()),
        (
            "(:region floor (rect 0.4 0.4 4.6 4.6))",
            "(:region floor (rect 0.4 0.4 4.6 4.6))\n  (:region (half west) (rect 0.4 0.4 2.2 4.6))\n  \
             (:region (half east) (rect 2.8 0.4 4.6 4.6))"
                .to_string(),
        ),
        ("    :draw (std/uniform-pose floor)", format!("    :draw (std/uniform-pose (half {side}))")),
    ];
    let mut text = NAMO.to_string();
    for (old, new) in edits {
        if !text.contains(old) {
            return Err(format!("NAMO no longer holds `{old}` as this test expects").into());
        }
        text = text.replacen(old, &new, 1);
    }
    Ok(text)
}

/// The x of every block's centre in the scene generated from `seed`.
fn block_xs(domain: &str, seed: u64) -> Result<Vec<f64>> {
    let model = model(domain, RANDOM)?;
    let situation = generate(&model, seed, &Options::default().settings)?;
    let world = &situation.scene.planar;
    Ok(world.bodies().filter(|(_, b)| b.class == "block").map(|(_, b)| b.pose.translation.x).collect())
}

#[test]
fn a_draw_from_a_familys_case_samples_that_case() -> Result {
    for seed in 0..4 {
        let west = block_xs(&halved_namo("west")?, seed)?;
        let east = block_xs(&halved_namo("east")?, seed)?;
        assert_eq!((west.len(), east.len()), (10, 10));
        assert!(west.iter().all(|&x| (0.4..=2.2).contains(&x)), "west: {west:?}");
        assert!(east.iter().all(|&x| (2.8..=4.6).contains(&x)), "east: {east:?}");
    }
    Ok(())
}

#[test]
fn a_family_over_a_variable_is_its_body_for_the_object_given() -> Result {
    let family = "(:region floor (rect 0.4 0.4 4.6 4.6))";
    let domain =
        NAMO.replacen(family, &format!("{family}\n  (:region (beside ?b - block) (std/room-floor ?b))"), 1);
    let model = model(&domain, OPEN)?;
    let situation = fixed_start(&model)?;
    let b3 = model.object("b3").ok_or("no b3")?;
    let call = Expression::Call("region:beside".into(), vec![Expression::Argument(Argument::Object(b3))]);
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let found = Interpreter::new(&model).evaluate(&call, &[], &situation, &mut rng, None)?;
    // `std/room-floor` of a body is its bounding rectangle: b3's 0.55 m square at (2.2, 4.5).
    let Value::Region(Region::Planar(Region2::Rect { min, max })) = found else {
        return Err(format!("{found:?}").into());
    };
    let near = |a: f64, b: f64| (a - b).abs() < 1e-6;
    assert!(near(min.x, 2.2 - 0.275) && near(max.x, 2.2 + 0.275), "{min:?} {max:?}");
    assert!(near(min.y, 4.5 - 0.275) && near(max.y, 4.5 + 0.275), "{min:?} {max:?}");
    Ok(())
}
