//! The typed IR of every shipped domain and fixture, pinned by snapshots, and its RON form
//! read back unchanged.

use atamp_compiler::{check_files, ir, FileId};

fn repository_file(path: &str) -> String {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..").join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

fn compile(paths: &[&str]) -> ir::Program {
    let parsed: Vec<_> = paths.iter().map(|p| atamp_lang::parse(&repository_file(p))).collect();
    let files: Vec<_> = parsed.iter().enumerate().map(|(i, p)| (FileId(i), &p.file)).collect();
    let checked = check_files(&files);
    assert!(!checked.has_errors(), "{paths:?}: {:#?}", checked.errors);
    checked.program
}

fn pin(name: &str, paths: &[&str]) {
    let program = compile(paths);
    let text = ron::ser::to_string_pretty(&program, ron::ser::PrettyConfig::new()).unwrap();
    let back: ir::Program = ron::from_str(&text).unwrap();
    assert_eq!(back, program, "{name}: RON does not read back");
    assert_eq!(program.version, ir::IR_VERSION);
    insta::assert_snapshot!(name, text);
}

#[test]
fn namo() {
    pin("namo", &["domains/namo/namo.atamp"]);
}

#[test]
fn cabinet() {
    pin("cabinet", &["domains/cabinet/cabinet.atamp"]);
}

#[test]
fn delivery() {
    pin("delivery", &["tests/fixtures/pddl/delivery/domain.pddl", "tests/fixtures/pddl/delivery/p01.pddl"]);
}

#[test]
fn elevator_adl() {
    pin(
        "elevator_adl",
        &["tests/fixtures/pddl/elevator-adl/domain.pddl", "tests/fixtures/pddl/elevator-adl/p01.pddl"],
    );
}

#[test]
fn towers() {
    pin("towers", &["tests/fixtures/pddl/towers/domain.pddl", "tests/fixtures/pddl/towers/p01.pddl"]);
}

#[test]
fn a_region_family_keeps_each_case_and_its_calls_name_the_region() {
    // The cabinet's `(inside cabinet)` and `(inside table)`: both cases, each with its constant,
    // and the sampler's `(inside ?c)` a call of the region, not of a builtin named `inside`.
    let program = compile(&["domains/cabinet/cabinet.atamp"]);
    let domain = &program.domains[0];
    let cases: Vec<(&str, &[Option<String>])> =
        domain.regions.iter().map(|r| (r.name.as_str(), r.arguments.as_slice())).collect();
    let (cabinet, table) = ([Some("cabinet".to_string())], [Some("table".to_string())]);
    assert_eq!(
        cases,
        [
            ("floor", &[][..]),
            ("inside", &cabinet[..]),
            ("inside", &table[..]),
            ("storage", &[][..]),
            ("front", &cabinet[..]),
            ("front", &table[..])
        ]
    );
    // `storage` is the union of the two cases, each a call of the family.
    let storage = &domain.regions[3].body;
    let ir::RegionSpec::Union(parts) = storage else { panic!("{storage:?}") };
    assert!(parts
        .iter()
        .all(|p| matches!(p, ir::RegionSpec::Call(ir::Expression::Call(r, _)) if r == "region:inside")));
    let place_in = domain.samplers.iter().find(|s| s.name == "place-in").expect("the place-in sampler");
    let Some(ir::Expression::Call(builtin, arguments)) = &place_in.draw else {
        panic!("{:?}", place_in.draw)
    };
    assert_eq!(builtin, "std/resting-pose");
    assert!(
        matches!(&arguments[..], [_, ir::Expression::Call(region, of)] if region == "region:inside" && of.len() == 1),
        "{arguments:?}"
    );
}

#[test]
fn a_robot_is_a_constant_of_type_robot_with_its_urdf_located_beside_its_file() {
    let mut sources = atamp_compiler::MemorySources::new();
    let root =
        sources.add("lab/domains/cabinet/cabinet.atamp", &repository_file("domains/cabinet/cabinet.atamp"));
    let compiled = atamp_compiler::compile(&[root], &mut sources);
    assert!(!compiled.has_errors(), "{:#?}", compiled.diagnostics);
    let domain = &compiled.program.domains[0];
    let [robot] = domain.robots.as_slice() else { panic!("{:?}", domain.robots) };
    let object = &domain.constants[robot.object.0 as usize];
    assert_eq!(object.name, "fetch");
    assert_eq!(domain.types[object.type_.0 as usize].name, ir::ROBOT_TYPE);
    assert_eq!(robot.urdf.as_deref(), Some("lab/domains/fetch/fetch.urdf"));
    assert_eq!(robot.base, Some(ir::ValueType::Pose2));
    assert_eq!(robot.arm, Some(("base_link".to_string(), "gripper_link".to_string())));
    assert_eq!(robot.carry, Some(vec![0.1, 0.0, -1.2, 0.0, -1.49, 0.0, -0.85, 0.0]));
    // Without a `robot` type the robot is an object of the root type.
    let untyped = atamp_lang::parse("(define (domain d) (:robot r (:arm a b)))");
    let checked = check_files(&[(FileId(0), &untyped.file)]);
    let domain = &checked.program.domains[0];
    assert_eq!((domain.robots.len(), domain.constants[0].type_), (1, ir::TypeId(0)));
}
