//! The one place where pest's errors become atamp diagnostics: a span over the whole file and
//! rule names renamed to words a user knows. No rule name ever reaches a message.

use pest::error::{ErrorVariant, InputLocation};

use crate::cst::{Item, ItemKind};
use crate::diagnostic::{ParseError, ParseErrorKind};
use crate::grammar::{Rule, CONNECTIVES};
use crate::span::Span;

/// Converts a pest error from parsing `src[offset..]` (or part of it) into a diagnostic.
/// `form` is the top-level form being parsed, used to find the innermost list around the error
/// and so the shape of form to show in the help line.
pub fn convert(error: &pest::error::Error<Rule>, src: &str, offset: usize, form: &Item) -> ParseError {
    let mut position = match error.location {
        InputLocation::Pos(p) => p,
        InputLocation::Span((start, _)) => start,
    } + offset;
    let mut positives: Vec<Rule> = match &error.variant {
        ErrorVariant::ParsingError { positives, .. } => positives.clone(),
        ErrorVariant::CustomError { .. } => Vec::new(),
    };
    // With error detail on, pest also tracks literal tokens such as `)`, which often fail
    // further into the input than any rule: prefer that position and what was expected there.
    let mut tokens = Vec::new();
    if let Some(attempts) = error.parse_attempts() {
        let detailed = attempts.max_position + offset;
        // A position inside a token (the exponent of a malformed number, say) says less than
        // the token's start, which pest's own position already gives.
        let at_boundary =
            detailed == 0 || src[..detailed.min(src.len())].chars().next_back().is_some_and(is_delimiter);
        if detailed >= position && at_boundary {
            if detailed > position {
                positives.clear();
            }
            position = detailed;
            for stack in attempts.call_stacks() {
                if let Some(rule) = stack.deepest.get_rule().copied() {
                    positives.push(rule);
                }
            }
            tokens = attempts.expected_tokens();
        }
    }
    let position = position.min(src.len());
    let positives = positives.as_slice();
    let (found, found_span) = describe_token(src, position);
    let expects_name = positives.iter().any(|rule| {
        matches!(rule, Rule::name | Rule::name_group | Rule::typed_names | Rule::qualified_name | Rule::term)
    });
    let token = &src[found_span.start..found_span.end];
    if expects_name && starts_like_bad_name(token) {
        return ParseError::new(ParseErrorKind::InvalidName { found: token.to_string() }, found_span);
    }
    let mut expected: Vec<String> = Vec::new();
    for rule in positives {
        if let Some(words) = rule_words(*rule) {
            if !expected.iter().any(|e| e == words) {
                expected.push(words.to_string());
            }
        }
    }
    for token in tokens {
        // pest does not export its token type; its `Display` writes sensitive tokens as they
        // are and insensitive ones (our keywords) in upper case.
        let token = token.to_string();
        // Only `)` is worth naming: the other literals live inside tokens (a number's sign) or
        // are keywords that their rules already name.
        if token != ")" {
            continue;
        }
        let words = "`)`".to_string();
        if !expected.contains(&words) {
            expected.push(words);
        }
    }
    // A phrase contained in another (`minimize` in "`minimize` or `maximize`") adds nothing,
    // and a whole section named beside the keys expected inside it only confuses.
    let all = expected.clone();
    expected.retain(|e| !all.iter().any(|other| other != e && other.contains(e.as_str())));
    if expected.iter().any(|e| !e.starts_with("`(:")) {
        expected.retain(|e| !e.starts_with("`(:"));
    }
    if expected.iter().any(|e| e == "a type") {
        expected.retain(|e| e != "a name");
    }
    if expected.is_empty() && is_connective(token) {
        // Only an atom's guard against connectives fails with nothing expected.
        expected.push("an atom `(PREDICATE ARG…)`".to_string());
    }
    let form_shape = innermost_shape(src, form, position);
    ParseError::new(ParseErrorKind::Syntax { expected, found, form_shape }, found_span)
}

/// A token that a user meant as a name but that cannot be one: it starts with a digit, `_`, a
/// non-ASCII letter or punctuation other than PDDL's own.
fn starts_like_bad_name(token: &str) -> bool {
    match token.chars().next() {
        Some(c) => !(c.is_ascii_alphabetic() || matches!(c, '(' | ')' | '?' | ':' | '-' | '"' | '=')),
        None => false,
    }
}

/// Whether `word` opens a compound condition or effect.
fn is_connective(word: &str) -> bool {
    CONNECTIVES.iter().any(|c| c.eq_ignore_ascii_case(word))
}

/// Words for the token at `position`, and its span.
fn describe_token(src: &str, position: usize) -> (String, Span) {
    let rest = &src[position..];
    match rest.chars().next() {
        None => ("the end of the file".to_string(), Span::new(position, position)),
        Some(')') => ("`)`".to_string(), Span::new(position, position + 1)),
        Some('(') => {
            let head: String =
                rest[1..].trim_start().chars().take_while(|c| !is_delimiter(*c)).take(40).collect();
            let words = if head.is_empty() { "a list".to_string() } else { format!("`({head} …)`") };
            (words, Span::new(position, position + 1))
        }
        Some(_) => {
            let len: usize =
                rest.char_indices().find(|(i, c)| *i > 0 && is_delimiter(*c)).map_or(rest.len(), |(i, _)| i);
            let token = &rest[..len];
            let shown: String = token.chars().take(40).collect();
            (format!("`{shown}`"), Span::new(position, position + len))
        }
    }
}

fn is_delimiter(c: char) -> bool {
    c.is_whitespace() || matches!(c, '(' | ')' | ';' | '"')
}

/// The expected shape of the innermost list of `form` around `position` whose head atamp
/// knows (`(?x - )` inside an `(:action …)` gives the action's shape).
fn innermost_shape(src: &str, form: &Item, position: usize) -> Option<&'static str> {
    let mut current = form;
    let mut shape = None;
    loop {
        let ItemKind::List(children) = &current.kind else { return shape };
        let head = children.iter().find(|c| !c.is_comment());
        if let Some(head) = head.filter(|h| matches!(h.kind, ItemKind::Atom)) {
            if let Some(known) = src.get(head.span.start..head.span.end).and_then(crate::shapes::shape_of) {
                shape = Some(known);
            }
        }
        match children
            .iter()
            .find(|c| matches!(c.kind, ItemKind::List(_)) && c.span.start < position && position < c.span.end)
        {
            Some(child) => current = child,
            None => return shape,
        }
    }
}

/// What a grammar rule means, in a user's words; `None` for rules that only structure the
/// grammar and would add noise to a message.
pub fn rule_words(rule: Rule) -> Option<&'static str> {
    if let Some(keyword) = keyword_text(rule) {
        return Some(keyword_words(keyword));
    }
    let words = match rule {
        Rule::name | Rule::name_group | Rule::typed_names => "a name",
        Rule::qualified_name => "a name such as `std/distance`",
        Rule::variable | Rule::variable_group | Rule::typed_variables | Rule::task_parameter_group => {
            "a variable such as `?x`"
        }
        Rule::number => "a number",
        Rule::string => "a string in double quotes",
        Rule::option_key | Rule::keyword_argument => "an option such as `:ignore`",
        Rule::empty_list => "`()`",
        Rule::type_ref | Rule::either_type => "a type",
        Rule::type_suffix | Rule::value_type => "`- TYPE`",
        Rule::requirement => "a requirement flag such as `:strips`",
        Rule::atom_skeleton | Rule::function_group => "a signature `(NAME ?x - TYPE …)`",
        Rule::condition
        | Rule::and_condition
        | Rule::or_condition
        | Rule::not_condition
        | Rule::imply_condition
        | Rule::exists_condition
        | Rule::forall_condition
        | Rule::comparison => "a condition",
        Rule::atom => "an atom `(PREDICATE ARG…)`",
        Rule::comparison_operator => "a comparison such as `=`",
        Rule::effect
        | Rule::and_effect
        | Rule::forall_effect
        | Rule::when_effect
        | Rule::not_effect
        | Rule::numeric_effect => "an effect",
        Rule::assign_operator => "`assign`, `increase` or `decrease`",
        Rule::function_term => "a function term such as `(total-cost)`",
        Rule::expression | Rule::arithmetic | Rule::call => "an expression",
        Rule::arithmetic_operator => "an operator such as `+`",
        Rule::parameters_key => "`:parameters`",
        Rule::precondition_key => "`:precondition`",
        Rule::effect_key => "`:effect`",
        Rule::sample_key => "`:sample`",
        Rule::motion_key => "`:motion`",
        Rule::cost_key => "`:cost`",
        Rule::sample_binding => "a binding `(?OUTPUT SAMPLER ARG…)`",
        Rule::module_path => "a module such as `std/geometry2d` or a file in double quotes",
        Rule::robot_urdf => "`(:urdf \"FILE\")`",
        Rule::robot_base => "`(:base TYPE)`",
        Rule::robot_arm => "`(:arm FROM-LINK TO-LINK)`",
        Rule::robot_carry => "`(:carry JOINT-VALUE…)`",
        Rule::shape
        | Rule::disk
        | Rule::box_shape
        | Rule::cylinder
        | Rule::capsule
        | Rule::hull
        | Rule::compound
        | Rule::link_shape => "a shape such as `(disk 0.25)`",
        Rule::point => "a point `(X Y)`",
        Rule::placed_shape => "a part `(at POSE SHAPE)`",
        Rule::pose_literal => "a pose such as `(pose2 0 0 0)`",
        Rule::region_target => "a region name",
        Rule::region_body | Rule::rect | Rule::box_region | Rule::union_region => {
            "a region such as `(rect 0 0 6 6)`"
        }
        Rule::inputs_key => "`:inputs`",
        Rule::outputs_key => "`:outputs`",
        Rule::draw_key => "`:draw`",
        Rule::certifies_key => "`:certifies`",
        Rule::init_value => "a value `(= (FUNCTION ARG…) VALUE)`",
        Rule::optimization => "`minimize` or `maximize`",
        Rule::task_signature => "a task signature `(NAME ?x - TYPE …)`",
        Rule::subset_type => "`(subset-of TYPE…)`",
        Rule::goal_key => "`:goal`",
        Rule::weight_key => "`:weight`",
        Rule::include_key => "`:include`",
        Rule::place_state_key => "`:state`",
        Rule::attempts_key => "`:attempts`",
        Rule::domain_header => "`(domain NAME)`",
        Rule::problem_header => "`(problem NAME)`",
        Rule::tasks_header => "`(tasks NAME)`",
        Rule::features_header => "`(features NAME)`",
        Rule::scene_header => "`(scene NAME)`",
        Rule::module_header => "`(module NAME)`",
        Rule::builtin => "`(:builtin …)`",
        Rule::width_key => "`:width`",
        Rule::options_key => "`:options`",
        Rule::doc_key => "`:doc`",
        Rule::requirements => "`(:requirements …)`",
        Rule::types => "`(:types …)`",
        Rule::constants => "`(:constants …)`",
        Rule::predicates => "`(:predicates …)`",
        Rule::functions => "`(:functions …)`",
        Rule::action => "`(:action …)`",
        Rule::derived => "`(:derived …)`",
        Rule::import => "`(:import …)`",
        Rule::robot => "`(:robot …)`",
        Rule::state => "`(:state …)`",
        Rule::shape_decl => "`(:shape …)`",
        Rule::region_decl => "`(:region …)`",
        Rule::workspace => "`(:workspace …)`",
        Rule::test_decl => "`(:test …)`",
        Rule::sampler => "`(:sampler …)`",
        Rule::domain_ref => "`(:domain NAME)`",
        Rule::objects => "`(:objects …)`",
        Rule::init => "`(:init …)`",
        Rule::goal => "`(:goal …)`",
        Rule::metric => "`(:metric …)`",
        Rule::task_decl => "`(:task …)`",
        Rule::nodes => "`(:nodes …)`",
        Rule::edges => "`(:edges …)`",
        Rule::place => "`(:place …)`",
        Rule::EOI => "the end of the form",
        _ => return None,
    };
    Some(words)
}

/// A keyword quoted for a message; leaked strings are avoided by matching the known set.
fn keyword_words(keyword: &'static str) -> &'static str {
    KEYWORD_WORDS.iter().find(|(k, _)| *k == keyword).map_or("a keyword", |(_, words)| words)
}

/// The keyword text of each keyword rule, and that text in backticks.
macro_rules! keywords {
    ($($rule:ident => $text:literal),* $(,)?) => {
        /// The text of a keyword rule, or `None` for any other rule.
        pub fn keyword_text(rule: Rule) -> Option<&'static str> {
            match rule {
                $(Rule::$rule => Some($text),)*
                _ => None,
            }
        }
        const KEYWORD_WORDS: &[(&str, &str)] = &[$(($text, concat!("`", $text, "`")),)*];
    };
}

keywords! {
    kw_define => "define", kw_domain => "domain", kw_problem => "problem", kw_tasks => "tasks",
    kw_features => "features", kw_scene => "scene", kw_requirements => ":requirements",
    kw_types => ":types", kw_constants => ":constants", kw_predicates => ":predicates",
    kw_functions => ":functions", kw_action => ":action", kw_parameters => ":parameters",
    kw_precondition => ":precondition", kw_effect => ":effect", kw_derived => ":derived",
    kw_domain_ref => ":domain", kw_objects => ":objects", kw_init => ":init", kw_goal => ":goal",
    kw_metric => ":metric", kw_minimize => "minimize", kw_maximize => "maximize", kw_and => "and",
    kw_or => "or", kw_not => "not", kw_imply => "imply", kw_exists => "exists",
    kw_forall => "forall", kw_when => "when", kw_either => "either", kw_assign => "assign",
    kw_increase => "increase", kw_decrease => "decrease", kw_scale_up => "scale-up",
    kw_scale_down => "scale-down", kw_import => ":import", kw_robot => ":robot",
    kw_urdf => ":urdf", kw_base => ":base", kw_arm => ":arm", kw_carry => ":carry", kw_state => ":state",
    kw_shape => ":shape", kw_region => ":region", kw_workspace => ":workspace",
    kw_test => ":test", kw_observe => ":observe", kw_sampler => ":sampler", kw_inputs => ":inputs",
    kw_outputs => ":outputs", kw_draw => ":draw", kw_certifies => ":certifies",
    kw_sample => ":sample", kw_motion => ":motion", kw_cost => ":cost", kw_task => ":task",
    kw_weight => ":weight", kw_subset_of => "subset-of", kw_nodes => ":nodes",
    kw_edges => ":edges", kw_include => ":include", kw_place => ":place",
    kw_attempts => ":attempts", kw_disk => "disk", kw_box => "box", kw_rect => "rect", kw_union => "union",
    kw_cylinder => "cylinder", kw_capsule => "capsule", kw_hull => "hull",
    kw_compound => "compound", kw_at => "at", kw_link => "link", kw_pose2 => "pose2",
    kw_pose3 => "pose3", kw_module => "module", kw_builtin => ":builtin", kw_width => ":width",
    kw_doc => ":doc", kw_options => ":options",
}
