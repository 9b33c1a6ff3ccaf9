//! The IPC plan format: one `(action arg …)` a line, `;` comments (`; cost = N` among them).

/// One step of a plan file, lower-cased.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlanStep {
    /// The action.
    pub action: String,
    /// Its arguments.
    pub arguments: Vec<String>,
    /// The 1-based line it stands on.
    pub line: usize,
}

impl PlanStep {
    /// The step as a ground operator's name: `action arg …`.
    pub fn operator_name(&self) -> String {
        let mut name = self.action.clone();
        for argument in &self.arguments {
            name.push(' ');
            name.push_str(argument);
        }
        name
    }
}

/// A line that is not `(action arg …)`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PlanSyntaxError {
    /// The 1-based line.
    pub line: usize,
    /// The line's text.
    pub text: String,
}

/// Reads a plan file's steps.
pub fn parse_plan(text: &str) -> Result<Vec<PlanStep>, PlanSyntaxError> {
    let mut steps = Vec::new();
    for (index, raw) in text.lines().enumerate() {
        let line = raw.split(';').next().unwrap_or_default().trim();
        if line.is_empty() {
            continue;
        }
        let error = || PlanSyntaxError { line: index + 1, text: raw.to_string() };
        let inner = line.strip_prefix('(').and_then(|l| l.strip_suffix(')')).ok_or_else(error)?;
        let mut words = inner.split_whitespace().map(str::to_ascii_lowercase);
        let action = words.next().ok_or_else(error)?;
        steps.push(PlanStep { action, arguments: words.collect(), line: index + 1 });
    }
    Ok(steps)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_steps_and_skips_comments() {
        let steps =
            parse_plan("(Drive T1 a b)\n; cost = 3 (general cost)\n\n(load p1 t1 b) ; inline\n").unwrap();
        assert_eq!(steps.len(), 2);
        assert_eq!(steps[0].operator_name(), "drive t1 a b");
        assert_eq!(steps[1].line, 4);
    }

    #[test]
    fn rejects_lines_that_are_not_steps() {
        assert_eq!(parse_plan("drive t1 a b\n").unwrap_err().line, 1);
    }
}
