//! `signloom convert INPUT --to hns|gestural|text -o OUTPUT`.
//!
//! `--to hns` writes one canonical SiGML document: `hns_sign`s rewritten canonically, every
//! other unit (gestural signs, settings, unknown elements) exactly as read. `--to text` writes
//! one `gloss<TAB>hamnosys` line per sign. `--to gestural` writes one SiGML document in which
//! every `hns_sign` whose HamNoSys parses is lowered to a `hamgestural_sign` and every gestural
//! sign is rewritten canonically; a sign that cannot be converted stays as it was, with an error. Diagnostics go to standard error in `check`'s text
//! form; the output is written even when some signs have errors (exit status 1), and whatever
//! the chosen form cannot hold is said there, never dropped silently.

use super::Status;
use super::check::text_line;
use super::input;
use signloom::sigml::gestural::{self, from_hns};
use signloom::sigml::{self, SigmlDocument, SignBody};

/// What `convert` can write.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Target {
    /// HNS-SiGML (`hns_sign` elements).
    Hns,
    /// Gestural SiGML (`hamgestural_sign`).
    Gestural,
    /// One `gloss<TAB>hamnosys` line per sign.
    Text,
}

/// Arguments of `signloom convert`.
#[derive(Debug, clap::Args)]
pub struct ConvertArgs {
    /// A .sigml file, a HamNoSys text file, or - for standard input.
    #[arg(value_name = "INPUT")]
    pub input: String,
    /// The form to write.
    #[arg(long, value_enum)]
    pub to: Target,
    /// Where to write it (- for standard output).
    #[arg(short = 'o', long = "output", value_name = "OUTPUT")]
    pub output: String,
}

/// Runs `convert`.
pub fn run(args: &ConvertArgs) -> anyhow::Result<Status> {
    let input = input::read_input(&args.input)?;
    let document = match input.document {
        Ok(document) => document,
        Err(error) => {
            eprintln!(
                "{}:{}: error: {}",
                input.name,
                error.position(),
                error.message()
            );
            return Ok(Status::InputErrors);
        }
    };
    let mut had_errors = report(&input.name, &document);
    let output = match args.to {
        Target::Text => {
            let text = to_text(&input.name, &document);
            for remark in &text.remarks {
                eprintln!("{remark}");
            }
            had_errors |= text.lost_signs;
            text.lines
        }
        Target::Hns => sigml::write(&document),
        Target::Gestural => {
            let (gestural, lost_signs) = to_gestural(&input.name, document);
            had_errors |= lost_signs;
            sigml::write(&gestural)
        }
    };
    input::write_output(&args.output, &output)?;
    Ok(if had_errors {
        Status::InputErrors
    } else {
        Status::Success
    })
}

/// Prints every diagnostic of the document on standard error; true if there was an error.
fn report(file: &str, document: &SigmlDocument) -> bool {
    for remark in &document.diagnostics {
        eprintln!(
            "{file}:{}: {}: {}",
            remark.position,
            remark.diagnostic.severity.as_str(),
            remark.diagnostic.message
        );
    }
    let mut had_errors = false;
    for (index, sign) in document.signs().enumerate() {
        let diagnosed = sigml::diagnose(sign);
        had_errors |= !diagnosed.is_ok();
        for diagnostic in &diagnosed.diagnostics {
            eprintln!("{}", text_line(file, index, sign, diagnostic));
        }
    }
    had_errors
}

/// A document in the text form, with what that form could not hold.
struct TextForm {
    /// The `gloss<TAB>hamnosys` lines.
    lines: String,
    /// Messages about what was not written.
    remarks: Vec<String>,
    /// True if a sign could not be written at all (it is not HamNoSys).
    lost_signs: bool,
}

fn to_text(file: &str, document: &SigmlDocument) -> TextForm {
    let mut lines = Vec::new();
    let mut remarks = Vec::new();
    let mut lost_signs = false;
    for (index, sign) in document.signs().enumerate() {
        let gloss = sign.gloss();
        match &sign.body {
            SignBody::Hns(hns) => {
                let has_nonmanual = hns
                    .nonmanual
                    .as_ref()
                    .is_some_and(|nonmanual| nonmanual.elements().next().is_some());
                if has_nonmanual {
                    remarks.push(format!(
                        "{file}:{}: warning: sign {index} \"{gloss}\": its non-manual part has no place in the text form and is not written (convert --to hns keeps it)",
                        sign.position
                    ));
                }
                lines.push((gloss, hns.text()));
            }
            SignBody::Gestural(element) | SignBody::Other(element) => {
                lost_signs = true;
                remarks.push(format!(
                    "{file}:{}: error: sign {index} \"{gloss}\" is a <{}>, which has no HamNoSys text form; it is not written",
                    sign.position, element.name
                ));
            }
        }
    }
    let (text, glosses_changed) =
        sigml::text::write(lines.iter().map(|(gloss, text)| (*gloss, text.as_str())));
    if glosses_changed {
        remarks.push(format!(
            "{file}: warning: tabs and line breaks in glosses were written as spaces (the text form uses them as separators)"
        ));
    }
    TextForm {
        lines: text,
        remarks,
        lost_signs,
    }
}

/// The document with every convertible sign in gestural form; true if a sign could not be
/// converted (it is kept as it was, and the reason is on standard error).
fn to_gestural(file: &str, mut document: SigmlDocument) -> (SigmlDocument, bool) {
    let mut lost_signs = false;
    for (index, item) in document.items.iter_mut().enumerate() {
        let sigml::Item::Sign(sign) = item else {
            continue;
        };
        let converted = match &sign.body {
            SignBody::Hns(hns) => match from_hns(hns, sign.position) {
                Ok((spec, remarks)) => {
                    for remark in &remarks {
                        eprintln!("{}", text_line(file, index, sign, remark));
                    }
                    Some(gestural::write_sign(&spec))
                }
                Err(why) => {
                    lost_signs = true;
                    eprintln!(
                        "{file}:{}: error: sign {index} \"{}\" is kept as hns_sign: {why}",
                        sign.position,
                        sign.gloss()
                    );
                    None
                }
            },
            SignBody::Gestural(element) => {
                let (spec, found) = gestural::read_sign(element);
                // A sign with errors is kept verbatim: rewriting would drop what was not understood.
                (!found.iter().any(|d| d.is_error())).then(|| gestural::write_sign(&spec))
            }
            SignBody::Other(_) => None,
        };
        if let Some(element) = converted {
            sign.body = SignBody::Gestural(element);
        }
    }
    (document, lost_signs)
}
