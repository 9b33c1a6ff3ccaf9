//! Variables in scope while checking an action, axiom, test, sampler or goal: declared in
//! order, each getting the next slot, visible until the quantifier that bound it closes.

use atamp_lang::ast;

use super::reporter::Reporter;
use super::types::{value_type, TypeTable};
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{TypeId, TypeSet, Variable, VariableType};

/// The variables of one schema and which of them are visible.
#[derive(Clone, Debug, Default)]
pub struct Scope {
    /// Every variable declared so far, by slot.
    pub variables: Vec<Variable>,
    /// Visible variables: (folded name, slot), innermost last.
    visible: Vec<(String, u32)>,
}

impl Scope {
    /// Declares the variables of a typed list, reporting duplicates within the list and names
    /// that shadow a visible variable; returns their slots.
    pub fn declare(
        &mut self,
        groups: &ast::TypedVariables,
        types: &TypeTable,
        reporter: &mut Reporter<'_>,
    ) -> Vec<u32> {
        let first_new = self.visible.len();
        let mut slots = Vec::new();
        for group in groups {
            let type_ = match &group.type_ {
                None => VariableType::Objects(TypeSet(vec![TypeId(0)])),
                Some(ast::TypeRef::Name(name)) if value_type(name.key()).is_some() => {
                    VariableType::Value(value_type(name.key()).unwrap_or(crate::ir::ValueType::Number))
                }
                Some(written) => VariableType::Objects(types.resolve(written, reporter)),
            };
            for variable in &group.items {
                slots.push(self.declare_one(variable, type_.clone(), first_new, reporter));
            }
        }
        slots
    }

    /// Declares one variable of a known type.
    pub fn declare_one(
        &mut self,
        variable: &ast::Variable,
        type_: VariableType,
        first_new: usize,
        reporter: &mut Reporter<'_>,
    ) -> u32 {
        let key = variable.key().to_string();
        if let Some(position) = self.visible.iter().rposition(|(name, _)| *name == key) {
            let kind = if position >= first_new {
                CompileErrorKind::Duplicate { kind: NameKind::Variable, name: format!("?{}", variable.text) }
            } else {
                CompileErrorKind::ShadowedVariable { name: variable.text.clone() }
            };
            reporter.error(kind, variable.span);
        }
        let slot = self.variables.len() as u32;
        self.variables.push(Variable { name: key.clone(), type_ });
        self.visible.push((key, slot));
        slot
    }

    /// How many variables are visible, to restore when a quantifier closes.
    pub fn mark(&self) -> usize {
        self.visible.len()
    }

    /// Hides the variables declared since `mark`.
    pub fn restore(&mut self, mark: usize) {
        self.visible.truncate(mark);
    }

    /// The slot of the visible variable whose key is `key` ([`ast::Variable::key`]).
    pub fn lookup(&self, key: &str) -> Option<u32> {
        self.visible.iter().rev().find(|(n, _)| n == key).map(|(_, slot)| *slot)
    }

    /// The names of visible variables, for suggestions.
    pub fn visible_names(&self) -> impl Iterator<Item = &str> {
        self.visible.iter().map(|(n, _)| n.as_str())
    }
}
