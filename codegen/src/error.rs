//! Errors: located diagnostics (every problem names the file, line, column
//! and field, and says what would be accepted) and the one [`Error`] type
//! every entry point returns.

use std::fmt;
use std::path::PathBuf;

/// Error or warning.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Severity {
    /// The input is rejected.
    Error,
    /// The input is accepted, but looks physically wrong.
    Warning,
}

/// One located problem in an input file.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Diagnostic {
    /// Error or warning.
    pub severity: Severity,
    /// The file, as the user named it.
    pub file: String,
    /// 1-based line (0 when the position is unknown).
    pub line: usize,
    /// 1-based column (0 when the position is unknown).
    pub column: usize,
    /// The field's path in the document, e.g. `joints[2].link.mass`.
    pub field: String,
    /// What is wrong and what is accepted.
    pub message: String,
    /// The source line the position is on, for the snippet.
    pub source_line: Option<String>,
    /// Width of the marked region (at least 1).
    pub width: usize,
}

impl Diagnostic {
    /// The one-line form `file:line:column: severity: field: message`.
    pub fn headline(&self) -> String {
        let severity = match self.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
        };
        let field = if self.field.is_empty() {
            String::new()
        } else {
            format!("{}: ", self.field)
        };
        format!(
            "{}:{}:{}: {severity}: {field}{}",
            self.file, self.line, self.column, self.message
        )
    }
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.headline())?;
        if let (Some(text), true) = (&self.source_line, self.line > 0) {
            let number = self.line.to_string();
            let pad = " ".repeat(number.len());
            // Columns count characters; tabs are kept so the caret lines up.
            let lead: String = text
                .chars()
                .take(self.column.saturating_sub(1))
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            write!(
                f,
                "\n{pad} |\n{number} | {text}\n{pad} | {lead}{}",
                "^".repeat(self.width.max(1))
            )?;
        }
        Ok(())
    }
}

/// Why a robot description could not be loaded.
#[derive(Debug)]
pub enum LoadError {
    /// The file could not be read.
    Io {
        /// The file, as the user named it.
        file: String,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// The file was read but is not a valid robot description. Holds every
    /// error found (and the warnings, for context), in document order.
    Invalid(Vec<Diagnostic>),
}

impl LoadError {
    pub(crate) fn io(file: &str, error: std::io::Error) -> LoadError {
        LoadError::Io {
            file: file.to_string(),
            error,
        }
    }

    /// The errors (not the warnings), in document order.
    pub fn errors(&self) -> Vec<&Diagnostic> {
        match self {
            LoadError::Io { .. } => Vec::new(),
            LoadError::Invalid(d) => d.iter().filter(|d| d.severity == Severity::Error).collect(),
        }
    }
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LoadError::Io { file, error } => write!(f, "{file}: cannot read the file: {error}"),
            LoadError::Invalid(diagnostics) => {
                let n = diagnostics.iter().filter(|d| d.severity == Severity::Error).count();
                for (k, d) in diagnostics.iter().enumerate() {
                    if k > 0 {
                        writeln!(f)?;
                    }
                    writeln!(f, "{d}")?;
                }
                let file = diagnostics.first().map(|d| d.file.as_str()).unwrap_or("");
                write!(
                    f,
                    "{file}: {n} error{} in the robot description",
                    if n == 1 { "" } else { "s" }
                )
            }
        }
    }
}

impl std::error::Error for LoadError {}

/// Why a master-slave pair file could not be loaded (`crate::pair`).
#[derive(Debug)]
pub enum PairError {
    /// The pair file itself could not be read.
    Io {
        /// The file, as the user named it.
        file: String,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// The pair file was read but is not a valid pair.
    Invalid {
        /// The pair file, as the user named it.
        file: String,
        /// Every problem found, in document order; a robot file the pair
        /// names that cannot be read or is invalid is reported at the pair
        /// file's line that names it, followed by the robot file's own
        /// diagnostics (errors and warnings).
        diagnostics: Vec<Diagnostic>,
    },
}

impl PairError {
    /// The errors (not the warnings), the robot files' included, in order.
    pub fn errors(&self) -> Vec<&Diagnostic> {
        match self {
            PairError::Io { .. } => Vec::new(),
            PairError::Invalid { diagnostics, .. } => {
                diagnostics.iter().filter(|d| d.severity == Severity::Error).collect()
            }
        }
    }
}

impl fmt::Display for PairError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            PairError::Io { file, error } => write!(f, "{file}: cannot read the file: {error}"),
            PairError::Invalid { file, diagnostics } => {
                write_diagnostics(f, file, diagnostics, "the master-slave pair")
            }
        }
    }
}

impl std::error::Error for PairError {}

/// Every diagnostic of a file that names other files, then `FILE: N errors in WHAT`.
fn write_diagnostics(f: &mut fmt::Formatter<'_>, file: &str, diagnostics: &[Diagnostic], what: &str) -> fmt::Result {
    let n = diagnostics.iter().filter(|d| d.severity == Severity::Error).count();
    for (k, d) in diagnostics.iter().enumerate() {
        if k > 0 {
            writeln!(f)?;
        }
        writeln!(f, "{d}")?;
    }
    write!(f, "{file}: {n} error{} in {what}", if n == 1 { "" } else { "s" })
}

/// Why a scenario file could not be loaded (`crate::scenario`).
#[derive(Debug)]
pub enum ScenarioError {
    /// The scenario file itself could not be read.
    Io {
        /// The file, as the user named it.
        file: String,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// The scenario file was read but is not a valid scenario.
    Invalid {
        /// The scenario file, as the user named it.
        file: String,
        /// Every problem found, in document order; a pair or robot file the
        /// scenario names that cannot be read or is invalid is reported at
        /// the scenario's line that names it, followed by that file's own
        /// diagnostics.
        diagnostics: Vec<Diagnostic>,
    },
}

impl ScenarioError {
    /// The errors (not the warnings), the named files' included, in order.
    pub fn errors(&self) -> Vec<&Diagnostic> {
        match self {
            ScenarioError::Io { .. } => Vec::new(),
            ScenarioError::Invalid { diagnostics, .. } => {
                diagnostics.iter().filter(|d| d.severity == Severity::Error).collect()
            }
        }
    }
}

impl fmt::Display for ScenarioError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ScenarioError::Io { file, error } => write!(f, "{file}: cannot read the file: {error}"),
            ScenarioError::Invalid { file, diagnostics } => write_diagnostics(f, file, diagnostics, "the scenario"),
        }
    }
}

impl std::error::Error for ScenarioError {}

/// One problem in a states file (`symdyn eval` and the other commands that read states).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct StateProblem {
    /// 1-based line and column, where known.
    pub position: Option<(usize, usize)>,
    /// The field, e.g. `states[2].qd` (empty for a syntax error).
    pub field: String,
    /// What is wrong and what is accepted.
    pub message: String,
}

/// Why generation or a command failed. `Debug` prints the same located text as
/// `Display`, so `fn main() -> Result<(), symdyn::Error>` in a build script
/// reports it readably.
pub enum Error {
    /// A robot description is invalid (every problem, located).
    Load(LoadError),
    /// A master-slave pair file is invalid (every problem, located).
    Pair(PairError),
    /// A scenario file is invalid (every problem, located).
    Scenario(ScenarioError),
    /// A simulation could not run, or stopped (the message says when and why).
    Simulation {
        /// The scenario file.
        file: String,
        /// What happened.
        message: String,
    },
    /// A states file is invalid (every problem, located).
    States {
        /// The file, as the user named it.
        file: String,
        /// The problems, in document order.
        problems: Vec<StateProblem>,
    },
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// What was being done.
        action: &'static str,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// Two robot descriptions generated together have the same name.
    DuplicateRobot {
        /// The second file with the name.
        file: String,
        /// The name.
        name: String,
    },
    /// A build script's output directory is unknown.
    NoOutputDirectory,
    /// A command's arguments do not fit together (the message says how).
    Usage {
        /// What is wrong and what is accepted.
        message: String,
    },
    /// A file named by the macro was not found.
    NotFound {
        /// The path as written.
        path: String,
        /// Where it was looked for.
        looked_in: &'static str,
    },
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Load(e) => write!(f, "{e}"),
            Error::Pair(e) => write!(f, "{e}"),
            Error::Scenario(e) => write!(f, "{e}"),
            Error::Simulation { file, message } => write!(f, "{file}: error: {message}"),
            Error::States { file, problems } => {
                for (k, p) in problems.iter().enumerate() {
                    if k > 0 {
                        writeln!(f)?;
                    }
                    write!(f, "{file}")?;
                    if let Some((line, column)) = p.position {
                        write!(f, ":{line}:{column}")?;
                    }
                    write!(f, ": error: ")?;
                    if !p.field.is_empty() {
                        write!(f, "{}: ", p.field)?;
                    }
                    write!(f, "{}", p.message)?;
                }
                Ok(())
            }
            Error::Io { path, action, error } => write!(f, "{}: cannot {action}: {error}", path.display()),
            Error::DuplicateRobot { file, name } => write!(
                f,
                "{file}: a robot named `{name}` was already generated; robot names must differ"
            ),
            Error::NoOutputDirectory => write!(
                f,
                "symdyn::Builder: no output directory: OUT_DIR is not set (not in a build script); call .out_dir(..)"
            ),
            Error::Usage { message } => write!(f, "error: {message}"),
            Error::NotFound { path, looked_in } => {
                write!(f, "cannot read `{path}`: no such file (looked relative to {looked_in})")
            }
        }
    }
}

impl fmt::Debug for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Display::fmt(self, f)
    }
}

impl std::error::Error for Error {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Error::Load(e) => Some(e),
            Error::Pair(e) => Some(e),
            Error::Scenario(e) => Some(e),
            Error::Io { error, .. } => Some(error),
            _ => None,
        }
    }
}

impl From<PairError> for Error {
    fn from(e: PairError) -> Error {
        Error::Pair(e)
    }
}

impl From<ScenarioError> for Error {
    fn from(e: ScenarioError) -> Error {
        Error::Scenario(e)
    }
}

impl From<LoadError> for Error {
    fn from(e: LoadError) -> Error {
        Error::Load(e)
    }
}
