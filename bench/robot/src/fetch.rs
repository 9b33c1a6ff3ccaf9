//! Fetch as every section measures it: its URDF, the chain from `base_link` to the gripper (the
//! torso lift and the seven arm joints), and the cabinet domain's scenes with Fetch standing at
//! the cabinet and at the table.

use std::path::{Path, PathBuf};

use atamp_robot::{load_urdf, Chain, PackageMap, RobotModel};
use atamp_tamp::generate::generate;
use atamp_tamp::load::compile_text;
use atamp_tamp::{ContinuousState, Model, Options, Situation};

pub type Error = Box<dyn std::error::Error>;

/// The chain's base and tip links.
pub const BASE: &str = "base_link";
pub const TIP: &str = "gripper_link";

/// The repository's root.
pub fn root() -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    root.canonicalize().unwrap_or(root)
}

/// Fetch's model and arm chain, from the shipped URDF.
pub struct Fetch {
    pub urdf: PathBuf,
    pub model: RobotModel,
    pub chain: Chain,
}

impl Fetch {
    pub fn load() -> Result<Fetch, Error> {
        let urdf = root().join("domains/fetch/fetch.urdf").canonicalize()?;
        let model = load_urdf(&urdf, &PackageMap::default())?;
        let chain = Chain::new(&model, BASE, TIP)?;
        Ok(Fetch { urdf, model, chain })
    }

    /// Each coordinate's limits; `None` for a continuous joint.
    pub fn limits(&self) -> Vec<Option<(f64, f64)>> {
        self.chain.limits(&self.model)
    }

    /// The chain's joint names, in coordinate order.
    pub fn joint_names(&self) -> Vec<String> {
        self.chain.joint_names(&self.model).into_iter().map(String::from).collect()
    }
}

/// The head of the problem file: the URDF, the chain, its coordinates' names; each section adds
/// its own part under its name.
pub fn problem_file(fetch: &Fetch) -> serde_json::Value {
    serde_json::json!({
        "urdf": fetch.urdf,
        "base": BASE,
        "tip": TIP,
        "joints": fetch.joint_names(),
    })
}

/// The cabinet domain read with its fixed scene beside it, for its generator's scenes.
pub fn cabinet_model() -> Result<Model, Error> {
    cabinet_program(0)
}

/// The cabinet's fixed scene (a bowl in front of a mug on the lower shelf, a bottle on the
/// upper one, a mug on the table), Fetch at the origin.
pub fn cabinet_fixed() -> Result<(Model, Situation), Error> {
    let model = cabinet_program(1)?;
    let state = ContinuousState::from_scene(&model.scene, &model.domain);
    let situation = Situation::new(&model, state, &Options::default().settings)?;
    Ok((model, situation))
}

/// The cabinet domain with its fixed scene beside it: scene 0 is the generator's, 1 the fixed.
fn cabinet_program(scene_index: usize) -> Result<Model, Error> {
    let folder = root().join("domains/cabinet");
    let read = |name: &str| -> Result<(String, String), Error> {
        let path = folder.join(name);
        Ok((path.display().to_string(), std::fs::read_to_string(&path)?))
    };
    let ((domain_path, domain), (scene_path, scene)) =
        (read("cabinet.atamp")?, read("front-and-back.atamp")?);
    let program = compile_text(&[(&domain_path, &domain), (&scene_path, &scene)])?;
    Ok(Model::new(&program, scene_index)?)
}

/// Where Fetch stands: before the cabinet's open front, and before the table behind it, as
/// x, y and heading on the floor.
pub const STANDS: [(&str, [f64; 3]); 2] =
    [("at the cabinet", [0.56, 0.0, 0.0]), ("at the table", [-0.45, 0.0, std::f64::consts::PI])];

/// A random cabinet scene from the domain's generator (items on the shelves and the table at
/// collision-free poses), Fetch standing at `stand`.
pub fn cabinet_scene(model: &Model, seed: u64, stand: [f64; 3]) -> Result<Situation, Error> {
    let settings = Options::default().settings;
    let mut situation = generate(model, seed, &settings)?;
    stand_at(model, &mut situation, stand)?;
    Ok(situation)
}

/// Puts Fetch at `stand` (x, y, heading).
pub fn stand_at(model: &Model, situation: &mut Situation, stand: [f64; 3]) -> Result<(), Error> {
    let fetch = model.object("fetch").ok_or("the cabinet domain has no `fetch`")?;
    situation.assign(model, model.pose, &[fetch], vec![stand[0], stand[1], 0.0, 0.0, 0.0, stand[2]])?;
    Ok(())
}
