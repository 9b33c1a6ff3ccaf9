//! Collision verdicts: random arm configurations of Fetch among the cabinet, the table and the
//! items of random cabinet scenes, checked as the planner checks them (the links' exact URDF
//! primitives against every body, and the robot against itself over the pairs its
//! allowed-collision rule leaves), written with the scene's bodies, the links checked against
//! the world and the link pairs checked against each other, for PyBullet and coal to judge.

use atamp_geometry::{Pose3, Shape3};
use atamp_motion::space::ConfigurationSpace;
use atamp_motion::{JointSpace, Obstacles};
use atamp_robot::ik::random_configuration;
use atamp_robot::SelfCollision;
use rand_chacha::ChaCha8Rng;
use serde_json::{json, Value};

use crate::fetch::{cabinet_model, cabinet_scene, Error, Fetch, STANDS};
use crate::fk::pose_json;
use crate::stats::micros_per_call;

/// A shape as the peer builds it; `None` for one it has no primitive for.
fn shape_json(shape: &Shape3) -> Option<Value> {
    Some(match shape {
        Shape3::Box { half_extents } => json!({ "box": [half_extents.x, half_extents.y, half_extents.z] }),
        Shape3::Cylinder { half_height, radius } => json!({ "cylinder": [radius, half_height] }),
        Shape3::Sphere { radius } => json!({ "sphere": radius }),
        Shape3::Capsule { half_length, radius } => json!({ "capsule": [radius, half_length] }),
        _ => return None,
    })
}

/// A body's primitives, each with its pose in the world (a compound's parts flattened).
fn parts(shape: &Shape3, pose: &Pose3, out: &mut Vec<Value>) -> Result<(), Error> {
    match shape {
        Shape3::Compound { parts: inner } => {
            for (offset, part) in inner {
                parts(part, &(pose * offset), out)?;
            }
        }
        other => {
            let shape = shape_json(other).ok_or_else(|| format!("no primitive for {other:?}"))?;
            out.push(json!({ "shape": shape, "pose": pose_json(pose) }));
        }
    }
    Ok(())
}

/// The section's problem and atamp's verdicts: `count` configurations over the two stands.
pub fn run(fetch: &Fetch, count: usize, rng: &mut ChaCha8Rng) -> Result<Value, Error> {
    let model = cabinet_model()?;
    let mut scenes = Vec::new();
    let mut all_us = Vec::new();
    let mut free = 0usize;
    for (index, (label, stand)) in STANDS.iter().enumerate() {
        let situation = cabinet_scene(&model, index as u64, *stand)?;
        let scene = &situation.scene;
        let arm = scene.robot("fetch")?.arm.as_ref().ok_or("fetch has no arm")?;
        let base = scene.base_pose3("fetch")? * arm.mount;
        let resolution = scene.settings.arm_resolution;
        let space =
            JointSpace::new(&arm.model, &arm.chain, base, &scene.spatial, resolution, Obstacles::all())?
                .with_self_collision()?;
        let configurations: Vec<Vec<f64>> =
            (0..count / STANDS.len()).map(|_| random_configuration(space.limits(), rng)).collect();
        let mut verdicts = Vec::with_capacity(configurations.len());
        let mut contacts = Vec::with_capacity(configurations.len());
        for q in &configurations {
            let valid = space.is_valid(q)?;
            free += usize::from(valid);
            verdicts.push(valid);
            contacts.push(if valid { Value::Null } else { json!(space.contact(q)?) });
        }
        let us = micros_per_call(&configurations, |q| {
            std::hint::black_box(space.is_valid(q).ok());
        });
        all_us.push(us);
        let mut bodies = Vec::new();
        for (_, body) in scene.spatial.bodies() {
            let mut primitives = Vec::new();
            parts(&body.shape, &body.pose, &mut primitives)?;
            bodies.push(json!({ "name": body.name, "class": body.class, "parts": primitives }));
        }
        let name = |link: usize| arm.model.links[link].name.clone();
        let mut world_links: Vec<String> =
            space.shapes().shapes.iter().map(|(link, ..)| name(*link)).collect();
        world_links.dedup();
        let self_pairs: Vec<[String; 2]> = SelfCollision::new(&arm.model, &arm.chain)?
            .checked_link_pairs()
            .into_iter()
            .map(|(a, b)| [name(a), name(b)])
            .collect();
        scenes.push(json!({
            "label": label,
            "base": pose_json(&base),
            "bodies": bodies,
            "world_links": world_links,
            "self_pairs": self_pairs,
            "configurations": configurations,
            "valid": verdicts,
            "contact": contacts,
            "atamp_us": us,
        }));
    }
    println!("## Collision checking ({count} configurations among the cabinet scenes)");
    println!();
    println!("| scene | µs per check (links against the world and themselves) |");
    println!("|---|---|");
    for ((label, _), us) in STANDS.iter().zip(&all_us) {
        println!("| Fetch {label} | {us:.2} |");
    }
    println!();
    println!("{free} of {count} configurations are free.");
    println!();
    Ok(json!({ "joints": fetch.joint_names(), "scenes": scenes }))
}
