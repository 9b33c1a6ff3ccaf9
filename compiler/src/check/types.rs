//! The object type hierarchy of a domain: declaration (with `either` parents), cycle detection,
//! and the subtype questions type checking asks.

use std::collections::BTreeMap;

use atamp_lang::ast::{self, TypeRef};

use super::reporter::Reporter;
use crate::diagnostic::{CompileErrorKind, NameKind};
use crate::ir::{Type, TypeId, TypeSet, ValueType};

/// Names atamp reserves for values rather than objects.
pub const VALUE_TYPES: &[&str] = &["number", "real", "pose2", "pose3", "conf"];

/// The value type the reserved name whose key is `key` ([`ast::Name::key`]) denotes.
pub fn value_type(key: &str) -> Option<ValueType> {
    match key {
        "number" | "real" => Some(ValueType::Number),
        "pose2" => Some(ValueType::Pose2),
        "pose3" => Some(ValueType::Pose3),
        "conf" => Some(ValueType::Conf),
        _ => None,
    }
}

/// The types of one domain.
#[derive(Clone, Debug, Default)]
pub struct TypeTable {
    /// Types by id; `0` is `object`.
    pub types: Vec<Type>,
    by_name: BTreeMap<String, TypeId>,
}

impl TypeTable {
    /// Builds the table from a domain's `(:types …)` sections, reporting duplicates, unknown
    /// parents, reserved names and cycles.
    pub fn build(sections: &[&ast::TypedNames], reporter: &mut Reporter<'_>) -> TypeTable {
        let mut table = TypeTable::default();
        table.insert("object");
        // Declare every name first, so that a parent may be declared after its child.
        let mut declared: BTreeMap<String, atamp_lang::Span> = BTreeMap::new();
        for groups in sections {
            for group in groups.iter() {
                for name in &group.items {
                    let key = name.key();
                    if value_type(key).is_some() {
                        reporter.error(CompileErrorKind::ReservedType { name: name.text.clone() }, name.span);
                        continue;
                    }
                    if key == "object" {
                        continue;
                    }
                    // Listing a type again (`a - b` then `a - c`), or after it appeared as a
                    // parent, adds parents, not a second type; IPC files repeat harmlessly.
                    declared.entry(key.to_string()).or_insert(name.span);
                    if table.lookup(key).is_some() {
                        continue;
                    }
                    table.insert(key);
                }
                // A parent that is never listed on the left is declared implicitly, as PDDL
                // planners accept (`(:types truck - vehicle)` declares `vehicle`).
                for parent in group.type_.iter().flat_map(type_names) {
                    let key = parent.key();
                    if value_type(key).is_none() && table.lookup(key).is_none() {
                        table.insert(key);
                    }
                }
            }
        }
        for groups in sections {
            for group in groups.iter() {
                let parents: Vec<TypeId> =
                    group.type_.iter().flat_map(type_names).filter_map(|p| table.lookup(p.key())).collect();
                for name in &group.items {
                    let Some(id) = table.lookup(name.key()) else { continue };
                    if id.0 == 0 {
                        continue;
                    }
                    let entry = &mut table.types[id.0 as usize];
                    for parent in &parents {
                        if !entry.parents.contains(parent) && *parent != id {
                            entry.parents.push(*parent);
                        }
                    }
                }
            }
        }
        // Types without a parent are children of `object`.
        for index in 1..table.types.len() {
            if table.types[index].parents.is_empty() {
                table.types[index].parents.push(TypeId(0));
            }
        }
        table.report_cycles(reporter, &declared);
        table
    }

    fn insert(&mut self, name: &str) -> TypeId {
        let id = TypeId(self.types.len() as u32);
        self.types.push(Type { name: name.to_string(), parents: Vec::new() });
        self.by_name.insert(name.to_string(), id);
        id
    }

    /// The type whose key ([`ast::Name::key`]) is `key`.
    pub fn lookup(&self, key: &str) -> Option<TypeId> {
        self.by_name.get(key).copied()
    }

    /// Every type name, for suggestions.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.by_name.keys().map(String::as_str)
    }

    /// The name of a type.
    pub fn name(&self, id: TypeId) -> &str {
        self.types.get(id.0 as usize).map_or("?", |t| t.name.as_str())
    }

    /// Whether `sub` is `ancestor` or one of its descendants.
    pub fn is_subtype(&self, sub: TypeId, ancestor: TypeId) -> bool {
        if ancestor.0 == 0 {
            return true;
        }
        let mut pending = vec![sub];
        let mut seen = vec![false; self.types.len()];
        while let Some(current) = pending.pop() {
            if current == ancestor {
                return true;
            }
            let Some(slot) = seen.get_mut(current.0 as usize) else { continue };
            if std::mem::replace(slot, true) {
                continue;
            }
            pending.extend(self.types[current.0 as usize].parents.iter().copied());
        }
        false
    }

    /// Whether every type of `inner` lies within some type of `outer`.
    pub fn within(&self, inner: &TypeSet, outer: &TypeSet) -> bool {
        inner.0.iter().all(|i| outer.0.iter().any(|o| self.is_subtype(*i, *o)))
    }

    /// Whether some object could belong to both sets (one type lies within the other).
    pub fn overlaps(&self, a: &TypeSet, b: &TypeSet) -> bool {
        a.0.iter().any(|x| b.0.iter().any(|y| self.is_subtype(*x, *y) || self.is_subtype(*y, *x)))
    }

    /// A type set's words for messages: `block`, `(either a b)`.
    pub fn describe(&self, set: &TypeSet) -> String {
        match set.0.as_slice() {
            [one] => format!("`{}`", self.name(*one)),
            many => {
                let names: Vec<&str> = many.iter().map(|t| self.name(*t)).collect();
                format!("`(either {})`", names.join(" "))
            }
        }
    }

    /// Reports every declared type that is its own ancestor.
    fn report_cycles(&self, reporter: &mut Reporter<'_>, declared: &BTreeMap<String, atamp_lang::Span>) {
        for (index, t) in self.types.iter().enumerate().skip(1) {
            let id = TypeId(index as u32);
            let cyclic = t.parents.iter().any(|p| *p != TypeId(0) && self.is_subtype(*p, id));
            if cyclic {
                let span = declared.get(&t.name).copied().unwrap_or_default();
                reporter.error(CompileErrorKind::CyclicType { name: t.name.clone() }, span);
            }
        }
    }

    /// Resolves a written type to a set, reporting unknown names.
    pub fn resolve(&self, type_: &TypeRef, reporter: &mut Reporter<'_>) -> TypeSet {
        let mut set = Vec::new();
        for name in type_names(type_) {
            match self.lookup(name.key()) {
                Some(id) => set.push(id),
                None => {
                    let suggestion = super::suggest(&name.text, self.names());
                    reporter.error(
                        CompileErrorKind::Unknown {
                            kind: NameKind::Type,
                            name: name.text.clone(),
                            suggestion,
                            actually: None,
                        },
                        name.span,
                    );
                }
            }
        }
        if set.is_empty() {
            set.push(TypeId(0));
        }
        TypeSet(set)
    }
}

/// The names in a type reference.
pub fn type_names(type_: &TypeRef) -> Vec<&ast::Name> {
    match type_ {
        TypeRef::Name(name) => vec![name],
        TypeRef::Either { types, .. } => types.iter().collect(),
    }
}
