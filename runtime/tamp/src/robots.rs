//! Robots declared with `(:robot …)`, built when a scene is read: the URDF loaded from the path
//! the compiler located, the arm's chain and gripper, and the base's footprint on the floor.

use std::path::Path;

use atamp_compiler::ir::RobotDef;
use atamp_geometry::{Pose3, Shape2, Shape3};
use atamp_robot::{load_urdf, Chain, PackageMap, RobotError, RobotModel, SelfCollision};
use atamp_stdlib::scene::Arm;

use crate::error::TampError;
use crate::shapes::footprint;

/// What refinement builds of a declared robot.
#[derive(Clone, Debug)]
pub struct BuiltRobot {
    /// Its arm, where it declares one.
    pub arm: Option<Arm>,
    /// The floor its base covers: its root link's collision geometry seen from above.
    pub footprint: Option<Shape2>,
}

/// Loads a robot's URDF and builds its arm; a robot without `:urdf` is a body like any other.
pub fn build_robot(name: &str, def: &RobotDef) -> Result<BuiltRobot, TampError> {
    let Some(path) = &def.urdf else {
        if def.arm.is_some() {
            return Err(TampError::model(
                format!("robot `{name}` has an `:arm` but no `:urdf` to find its links in"),
                "add `(:urdf \"FILE.urdf\")` to its `(:robot …)`",
            ));
        }
        return Ok(BuiltRobot { arm: None, footprint: None });
    };
    let urdf_error = |error: RobotError| {
        TampError::model(
            format!("robot `{name}`: {path}: {error}"),
            "a robot's `(:urdf \"FILE\")` names a URDF file with primitive collision shapes",
        )
    };
    let model = load_urdf(Path::new(path), &PackageMap::default()).map_err(urdf_error)?;
    let root = &model.links[model.root];
    let base_footprint = (!root.collisions.is_empty())
        .then(|| footprint(&Shape3::Compound { parts: root.collisions.clone() }));
    let arm = match &def.arm {
        Some((from, to)) => Some(arm(model, from, to, def.carry.as_deref()).map_err(|error| match error {
            ArmError::Robot(error) => urdf_error(error),
            ArmError::Moving { root } => TampError::model(
                format!("robot `{name}`: a joint that moves lies between its base and the arm's link `{from}`"),
                format!("start the arm at the base's link, `(:arm {root} {to})`, so that the chain holds every joint that moves the gripper"),
            ),
            ArmError::Carry(problem) => TampError::model(
                format!("robot `{name}`: its `:carry` configuration {problem}"),
                "give `(:carry …)` one value per joint of the arm, base first, within the joints' limits, \
                 where the arm touches no other link of the robot",
            ),
        })?),
        None if def.carry.is_some() => {
            return Err(TampError::model(
                format!("robot `{name}` has a `:carry` configuration but no `:arm`"),
                "add `(:arm FROM-LINK TO-LINK)`: the configuration is the arm's",
            ))
        }
        None => None,
    };
    let footprint = match &arm {
        Some(arm) => Some(carrying_footprint(arm).map_err(urdf_error)?),
        None => base_footprint,
    };
    Ok(BuiltRobot { arm, footprint })
}

/// The floor a robot with an arm covers as it drives, the arm in its carry configuration: every
/// link's collision shapes seen from above (the other joints at 0). Furniture covers its whole
/// footprint on the floor, so a drive this footprint clears touches nothing in space.
fn carrying_footprint(arm: &Arm) -> Result<Shape2, RobotError> {
    let model = &arm.model;
    let mut positions = vec![0.0; model.joints.len()];
    for (&joint, value) in arm.chain.movable.iter().zip(&arm.conf) {
        positions[joint] = *value;
    }
    let links = model.link_poses(&positions)?;
    let parts = model
        .links
        .iter()
        .zip(&links)
        .flat_map(|(link, pose)| {
            link.collisions.iter().map(move |(origin, shape)| (pose * origin, shape.clone()))
        })
        .collect();
    Ok(footprint(&Shape3::Compound { parts }))
}

/// Why an arm cannot be built: the URDF lacks a link, the arm starts past a moving joint, or
/// its carry configuration is not one of its configurations.
enum ArmError {
    Robot(RobotError),
    Moving { root: String },
    Carry(String),
}

impl From<RobotError> for ArmError {
    fn from(error: RobotError) -> Self {
        ArmError::Robot(error)
    }
}

/// The arm from link `from` to link `to`: mounted where `from` is fixed on the base, its
/// gripper the tip link's collision geometry, and its configuration `carry` (checked: one value
/// per joint, within limits, touching no other link), else every joint at 0 brought within its
/// limits.
fn arm(model: RobotModel, from: &str, to: &str, carry: Option<&[f64]>) -> Result<Arm, ArmError> {
    let chain = Chain::new(&model, from, to)?;
    let root = model.links[model.root].name.clone();
    let to_mount = Chain::new(&model, &root, from)?;
    if to_mount.dof() > 0 {
        return Err(ArmError::Moving { root });
    }
    let mount: Pose3 = to_mount.tip_pose(&model, &[])?;
    let gripper = Shape3::Compound { parts: model.links[chain.tip].collisions.clone() };
    let limits = chain.limits(&model);
    let conf: Vec<f64> = match carry {
        Some(values) => {
            check_carry(&model, &chain, &limits, values)?;
            values.to_vec()
        }
        None => {
            limits.iter().map(|limits| limits.map_or(0.0, |(low, high)| 0.0f64.clamp(low, high))).collect()
        }
    };
    Ok(Arm { model, chain, mount, conf, gripper })
}

/// A carry configuration must be a configuration of the arm the robot can hold.
fn check_carry(
    model: &RobotModel,
    chain: &Chain,
    limits: &[Option<(f64, f64)>],
    values: &[f64],
) -> Result<(), ArmError> {
    if values.len() != chain.dof() {
        return Err(ArmError::Carry(format!(
            "has {} values, and the arm {} joints",
            values.len(),
            chain.dof()
        )));
    }
    let names = chain.joint_names(model);
    for ((value, limit), joint) in values.iter().zip(limits).zip(&names) {
        if let Some((low, high)) = limit {
            if !(*low..=*high).contains(value) {
                return Err(ArmError::Carry(format!("puts `{joint}` at {value}, outside [{low}, {high}]")));
            }
        }
    }
    if let Some((a, b)) = SelfCollision::new(model, chain)?.first_contact(model, chain, values)? {
        let (a, b) = (&model.links[a].name, &model.links[b].name);
        return Err(ArmError::Carry(format!("puts `{a}` against `{b}`")));
    }
    Ok(())
}
