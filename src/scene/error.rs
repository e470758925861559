//! [`SceneError`]: a refusal of a scene, naming the dotted key, the value as written, the line
//! and what is allowed.

/// A malformed scene: the key (dotted path, e.g. `load[2].x`), the offending value, the line
/// (1-based, for file input) and what is wrong.
///
/// Displayed as `line L: KEY = VALUE: MESSAGE`; the `line L: ` part is left out when the line is
/// unknown (scenes built in code), ` = VALUE` when the key is missing (empty value), and
/// `KEY = VALUE: ` when the error is not about one key (TOML syntax errors, empty key).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{}", self.render())]
pub struct SceneError {
    /// Dotted key, e.g. `plate.poisson`, `load[2].x` (indices from 0, in file order); `load`
    /// for the `[[load]]` array as a whole; empty for TOML syntax errors.
    pub key: String,
    /// The value as written in the file (for scenes built in code: as `to_toml_string` would
    /// write it); empty when the key is missing.
    pub value: String,
    /// 1-based line of the key in the file; `None` for scenes built in code.
    pub line: Option<usize>,
    /// What is wrong and what is allowed.
    pub message: String,
}

impl SceneError {
    /// An error about `key` with value `value` (line unknown).
    pub fn new(key: impl Into<String>, value: impl Into<String>, message: impl Into<String>) -> SceneError {
        SceneError { key: key.into(), value: value.into(), line: None, message: message.into() }
    }

    /// The same error at 1-based line `line`.
    pub fn at_line(mut self, line: usize) -> SceneError {
        self.line = Some(line);
        self
    }

    fn render(&self) -> String {
        let mut s = String::new();
        if let Some(l) = self.line {
            s.push_str(&format!("line {l}: "));
        }
        if !self.key.is_empty() {
            s.push_str(&self.key);
            if !self.value.is_empty() {
                s.push_str(" = ");
                s.push_str(&self.value);
            }
            s.push_str(": ");
        }
        s.push_str(&self.message);
        s
    }
}
