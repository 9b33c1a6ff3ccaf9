//! The stdlib's builtins: their signatures are declared in `stdlib/std/*.atamp` (modules of
//! `(:builtin …)` forms) and embedded in the binary, so the compiler reads no file to know them.

use std::collections::BTreeMap;
use std::sync::OnceLock;

use atamp_lang::ast::{self, Definition, TypeRef};

/// The embedded stdlib modules: name and source.
pub const MODULES: &[(&str, &str)] = &[
    ("std/geometry2d", include_str!("../../stdlib/std/geometry2d.atamp")),
    ("std/geometry3d", include_str!("../../stdlib/std/geometry3d.atamp")),
    ("std/samplers", include_str!("../../stdlib/std/samplers.atamp")),
    ("std/kinematics", include_str!("../../stdlib/std/kinematics.atamp")),
    ("std/features", include_str!("../../stdlib/std/features.atamp")),
];

/// What a builtin takes or returns.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// An object (a body, a robot, a container).
    Object,
    /// A number.
    Real,
    /// A planar pose.
    Pose2,
    /// A spatial pose.
    Pose3,
    /// Either kind of pose.
    Pose,
    /// A robot configuration.
    Conf,
    /// A region.
    Region,
    /// The name of an object type, such as `movable`.
    Type,
    /// A word the builtin interprets, such as `same-class`.
    Word,
    /// A truth value (tests, certificates).
    Bool,
    /// A motion to plan.
    Motion,
}

impl Kind {
    /// The kind a word names, in a builtin's signature, given the word's key
    /// ([`ast::Name::key`]).
    pub fn from_word(key: &str) -> Option<Kind> {
        Some(match key {
            "object" => Kind::Object,
            "real" | "number" => Kind::Real,
            "pose2" => Kind::Pose2,
            "pose3" => Kind::Pose3,
            "pose" => Kind::Pose,
            "conf" => Kind::Conf,
            "region" => Kind::Region,
            "type" => Kind::Type,
            "word" => Kind::Word,
            "bool" => Kind::Bool,
            "motion" => Kind::Motion,
            _ => return None,
        })
    }

    /// The word for messages.
    pub fn word(self) -> &'static str {
        match self {
            Kind::Object => "an object",
            Kind::Real => "a number",
            Kind::Pose2 => "a `pose2`",
            Kind::Pose3 => "a `pose3`",
            Kind::Pose => "a pose",
            Kind::Conf => "a `conf`",
            Kind::Region => "a region",
            Kind::Type => "a type name",
            Kind::Word => "a word",
            Kind::Bool => "a truth value",
            Kind::Motion => "a motion",
        }
    }
}

/// The width of a feature builtin's output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Width {
    /// A fixed number of columns.
    Fixed(u32),
    /// One column per object type of the domain.
    Classes,
    /// The dimension of the domain's pose state: 3 for `pose2`, 6 for `pose3`.
    Pose,
    /// The dimension of the domain's positions: 2 for `pose2`, 3 for `pose3`.
    Position,
}

/// A builtin's declaration.
#[derive(Clone, Debug, PartialEq)]
pub struct Signature {
    /// The module declaring it, e.g. `std/geometry2d`.
    pub module: String,
    /// Its name, called as `std/NAME`.
    pub name: String,
    /// The kinds each parameter accepts.
    pub parameters: Vec<Vec<Kind>>,
    /// What it returns.
    pub result: Kind,
    /// Its feature width, for builtins usable as features.
    pub width: Option<Width>,
    /// The keyword options it accepts.
    pub options: Vec<String>,
    /// Its documentation line.
    pub doc: String,
}

/// Every builtin of the embedded stdlib.
#[derive(Debug, Default)]
pub struct Stdlib {
    /// Builtins by their called name, `std/NAME`.
    pub builtins: BTreeMap<String, Signature>,
    /// The module names.
    pub modules: Vec<String>,
}

/// The embedded stdlib, read once.
pub fn stdlib() -> &'static Stdlib {
    static STDLIB: OnceLock<Stdlib> = OnceLock::new();
    STDLIB.get_or_init(|| {
        let mut stdlib = Stdlib::default();
        for (name, source) in MODULES {
            stdlib.modules.push((*name).to_string());
            // The embedded sources are the project's own and a test checks that they parse
            // and check cleanly; a broken one would only lose its builtins.
            for definition in atamp_lang::parse(source).file.definitions {
                if let Definition::Module(module) = definition {
                    for builtin in &module.builtins {
                        if let Some(signature) = signature(name, builtin) {
                            stdlib.builtins.insert(format!("std/{}", signature.name), signature);
                        }
                    }
                }
            }
        }
        stdlib
    })
}

/// The kinds a written type accepts, or the first word that is not a kind.
pub fn kinds_of(type_: Option<&TypeRef>) -> Result<Vec<Kind>, &ast::Name> {
    let Some(type_) = type_ else { return Ok(vec![Kind::Object]) };
    let names: Vec<&ast::Name> = match type_ {
        TypeRef::Name(n) => vec![n],
        TypeRef::Either { types, .. } => types.iter().collect(),
    };
    names.into_iter().map(|n| Kind::from_word(n.key()).ok_or(n)).collect()
}

/// The width a written `:width` gives.
pub fn width_of(expression: &ast::Expression) -> Option<Width> {
    match expression {
        ast::Expression::Number(n) if n.value >= 1.0 && n.value.fract() == 0.0 => {
            Some(Width::Fixed(n.value as u32))
        }
        ast::Expression::Name(n) if n.is("classes") => Some(Width::Classes),
        ast::Expression::Name(n) if n.is("pose") => Some(Width::Pose),
        ast::Expression::Name(n) if n.is("position") => Some(Width::Position),
        _ => None,
    }
}

/// A builtin's signature, if every word of it is valid (the checker reports those that are not).
pub fn signature(module: &str, builtin: &ast::Builtin) -> Option<Signature> {
    let mut parameters = Vec::new();
    for group in &builtin.signature.parameters {
        let kinds = kinds_of(group.type_.as_ref()).ok()?;
        parameters.extend(std::iter::repeat_n(kinds, group.items.len()));
    }
    let result = match &builtin.result {
        Some(word) => Kind::from_word(word.key())?,
        None => Kind::Bool,
    };
    let width = match &builtin.width {
        Some(w) => Some(width_of(w)?),
        None => None,
    };
    Some(Signature {
        module: module.to_string(),
        name: builtin.signature.name.key().to_string(),
        parameters,
        result,
        width,
        options: builtin.options.iter().map(|o| o.key().to_string()).collect(),
        doc: builtin.doc.as_ref().map(|d| d.value.clone()).unwrap_or_default(),
    })
}
