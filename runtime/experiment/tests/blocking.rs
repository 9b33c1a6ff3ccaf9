//! The blocking measure on the cabinet's fixed scene, Fetch before the cabinet: of the three
//! items in the cabinet, the bowl in front of the mug is the one in another class's way; and
//! a measure naming a task, predicate or object the domain lacks is refused with its reason.

use std::path::Path;

use atamp_experiment::blocking::{Blocked, BlockingMeasure};
use atamp_experiment::schema::Blocking;
use atamp_tamp::load::compile_text;
use atamp_tamp::task::parse;
use atamp_tamp::{ContinuousState, Model, Options, Situation};

type Result<T = ()> = std::result::Result<T, Box<dyn std::error::Error>>;

/// The cabinet domain with its front-and-back scene (a bowl before a mug on the lower shelf).
fn front_and_back() -> Result<(Model, Situation)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../domains/cabinet");
    let read = |name: &str| -> Result<(String, String)> {
        let path = root.join(name);
        Ok((path.display().to_string(), std::fs::read_to_string(&path)?))
    };
    let ((domain_path, domain), (scene_path, scene)) =
        (read("cabinet.atamp")?, read("front-and-back.atamp")?);
    let program = compile_text(&[(&domain_path, &domain), (&scene_path, &scene)])?;
    let model = Model::new(&program, 1)?;
    let mut situation = Situation::new(
        &model,
        ContinuousState::from_scene(&model.scene, &model.domain),
        &Options::default().settings,
    )?;
    let fetch = model.object("fetch").ok_or("no fetch")?;
    situation.assign(&model, model.pose, &[fetch], vec![0.56, 0.0, 0.0, 0.0, 0.0, 0.0])?;
    Ok((model, situation))
}

fn measure(after: &str, among: &str, test: &str) -> Blocking {
    Blocking { after: after.into(), among: among.into(), test: test.into(), heading: "share".into() }
}

#[test]
fn the_item_in_front_of_another_class_is_the_one_counted() -> Result {
    let (model, situation) = front_and_back()?;
    let cabinet =
        BlockingMeasure::resolve(&model, &measure("load", "(in ?x cabinet)", "(obstructs ?x ?y cabinet)"))?;
    assert!(cabinet.follows(&parse(&model, "(load (mug bowl))")?));
    assert!(!cabinet.follows(&parse(&model, "(unload (mug))")?));
    // In the cabinet: bowl1 and mug1 on the lower shelf, bottle1 on the upper one.
    assert_eq!(cabinet.measure(&model, &situation, 0)?, Blocked { counted: 3, blocking: 1 });
    // On the table the mug stands alone.
    let table =
        BlockingMeasure::resolve(&model, &measure("unload", "(in ?x table)", "(obstructs ?x ?y table)"))?;
    assert_eq!(table.measure(&model, &situation, 0)?, Blocked { counted: 1, blocking: 0 });
    Ok(())
}

#[test]
fn a_measure_the_domain_cannot_read_is_refused_with_its_reason() -> Result {
    let (model, _) = front_and_back()?;
    for (blocking, reason) in [
        (measure("tidy", "(in ?x cabinet)", "(obstructs ?x ?y cabinet)"), "not a task of the distribution"),
        (measure("load", "(in ?x cupboard)", "(obstructs ?x ?y cabinet)"), "no object of the scene"),
        (measure("load", "(holding ?x)", "(obstructs ?x ?y cabinet)"), "neither observed nor tested"),
        (measure("load", "(in mug1 cabinet)", "(obstructs ?x ?y cabinet)"), "has no `?x`"),
        (measure("load", "(in ?x cabinet)", "obstructs"), "is not an atom"),
    ] {
        let error = BlockingMeasure::resolve(&model, &blocking).err().ok_or(reason)?.to_string();
        assert!(error.contains(reason), "{error}");
    }
    Ok(())
}
