//! The symbols of a domain: types, constants, predicates, functions, samplers, regions and
//! robots, by folded name (`Name::key`), with the spans of their declarations.

use std::collections::BTreeMap;

use atamp_lang::Span;

use super::types::TypeTable;
use crate::diagnostic::NameKind;
use crate::ir::{FunctionId, ObjectId, PredicateId, TypeSet, Variable};

/// A sampler's signature.
#[derive(Clone, Debug)]
pub struct SamplerSignature {
    /// Its inputs.
    pub inputs: Vec<Variable>,
    /// Its outputs.
    pub outputs: Vec<Variable>,
}

/// Everything a domain declares, for resolving names in its problems and other definitions.
#[derive(Clone, Debug, Default)]
pub struct DomainSymbols {
    /// The type hierarchy.
    pub types: TypeTable,
    /// Constants (and robots) by name.
    pub constants: BTreeMap<String, ObjectId>,
    /// Predicates by name.
    pub predicates: BTreeMap<String, PredicateId>,
    /// Functions and state variables by name.
    pub functions: BTreeMap<String, FunctionId>,
    /// Samplers by name.
    pub samplers: BTreeMap<String, SamplerSignature>,
    /// Regions by name, with the types of their parameters.
    pub regions: BTreeMap<String, Vec<TypeSet>>,
    /// Action names.
    pub actions: BTreeMap<String, Span>,
}

impl DomainSymbols {
    /// What the name whose key is `key` ([`Name::key`](atamp_lang::ast::Name::key)) is, if it
    /// is anything: for "a type, not an object" hints.
    pub fn kind_of(&self, key: &str) -> Option<NameKind> {
        if self.constants.contains_key(key) {
            Some(NameKind::Object)
        } else if self.types.lookup(key).is_some() {
            Some(NameKind::Type)
        } else if self.predicates.contains_key(key) {
            Some(NameKind::Predicate)
        } else if self.functions.contains_key(key) {
            Some(NameKind::Function)
        } else if self.regions.contains_key(key) {
            Some(NameKind::Region)
        } else if self.samplers.contains_key(key) {
            Some(NameKind::Sampler)
        } else if self.actions.contains_key(key) {
            Some(NameKind::Action)
        } else {
            None
        }
    }
}
