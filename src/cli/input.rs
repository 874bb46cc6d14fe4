//! Reading the INPUT arguments every command takes: a `.sigml` file, a HamNoSys text file
//! (one sign per line), or `-` for standard input. Every command that reads signs (check,
//! convert, animate, lexicon import) goes through [`read_inputs`], so they all accept the same
//! files and number signs the same way (from 0, in file order).

use anyhow::{Context, bail};
use signloom::sigml::{self, SigmlDocument, SigmlError};
use std::io::Read;

/// The argument that means standard input (and, for OUTPUT, standard output).
pub const STDIO: &str = "-";

/// One INPUT, read.
pub struct Input {
    /// The argument as given (`-` for standard input); what diagnostics name.
    pub name: String,
    /// Its signs, or why the file is not readable SiGML (malformed XML, not a SiGML root).
    pub document: Result<SigmlDocument, SigmlError>,
}

/// Reads every INPUT. A file that cannot be read at all (missing, not UTF-8) is an error for
/// the whole command (exit status 2); a file with bad content is not.
pub fn read_inputs(names: &[String]) -> anyhow::Result<Vec<Input>> {
    names.iter().map(|name| read_input(name)).collect()
}

/// Reads one INPUT.
pub fn read_input(name: &str) -> anyhow::Result<Input> {
    let bytes = if name == STDIO {
        let mut bytes = Vec::new();
        std::io::stdin()
            .read_to_end(&mut bytes)
            .context("cannot read standard input")?;
        bytes
    } else {
        std::fs::read(name).with_context(|| format!("cannot read {name}"))?
    };
    let Ok(source) = String::from_utf8(bytes) else {
        bail!("{name} is not UTF-8 text (SiGML and HamNoSys text files are UTF-8)");
    };
    let document = sigml::input::read_signs(name, &source);
    Ok(Input {
        name: name.to_string(),
        document,
    })
}

/// Writes OUTPUT (`-`: standard output).
pub fn write_output(name: &str, content: &str) -> anyhow::Result<()> {
    if name == STDIO {
        use std::io::Write;
        let mut stdout = std::io::stdout().lock();
        stdout
            .write_all(content.as_bytes())
            .and_then(|()| stdout.flush())
            .context("cannot write to standard output")
    } else {
        std::fs::write(name, content).with_context(|| format!("cannot write {name}"))
    }
}
