//! Finding an avatar from `--avatar NAME|PATH`: shared by every command that takes one
//! (`avatar show`, `animate`, `render`) and by the editor.
//!
//! A value that ends in `.toml` or contains a path separator is a file. Otherwise it is a
//! name, looked up as `NAME.toml` in the user's avatar directory (where the editor saves
//! calibrated avatars), then in `./avatars/`, then among the avatars built into the program
//! (the ones shipped in `avatars/`).

use super::error::AvatarError;
use super::file::{self, Loaded};
use std::path::PathBuf;

/// The name of the avatar used when none is given.
pub const DEFAULT_AVATAR: &str = "default";

/// The shipped avatars, compiled in so that names work wherever the program runs.
pub const BUILT_IN: [(&str, &str); 2] = [
    ("default", include_str!("../../avatars/default.toml")),
    ("compact", include_str!("../../avatars/compact.toml")),
];

/// Where an avatar comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum AvatarSource {
    /// One of [`BUILT_IN`].
    BuiltIn(&'static str),
    /// A file on disk.
    File(PathBuf),
}

impl std::fmt::Display for AvatarSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            AvatarSource::BuiltIn(name) => write!(f, "built-in:{name}"),
            AvatarSource::File(path) => write!(f, "{}", path.display()),
        }
    }
}

/// The directories searched for avatar names, in order.
#[derive(Clone, Debug, Default)]
pub struct AvatarLibrary {
    /// Directories holding `NAME.toml` files.
    pub directories: Vec<PathBuf>,
}

impl AvatarLibrary {
    /// The user's avatar directory, then `./avatars/`.
    pub fn standard() -> AvatarLibrary {
        let mut directories = Vec::new();
        if let Some(dirs) = directories::ProjectDirs::from("org", "signloom", "signloom") {
            directories.push(dirs.data_dir().join("avatars"));
        }
        directories.push(PathBuf::from("avatars"));
        AvatarLibrary { directories }
    }

    /// Decides where `spec` (a name or a path; `None` = the default avatar) comes from.
    pub fn resolve(&self, spec: Option<&str>) -> Result<AvatarSource, AvatarError> {
        let spec = spec.unwrap_or(DEFAULT_AVATAR);
        if looks_like_path(spec) {
            return Ok(AvatarSource::File(PathBuf::from(spec)));
        }
        for directory in &self.directories {
            let candidate = directory.join(format!("{spec}.toml"));
            if candidate.is_file() {
                return Ok(AvatarSource::File(candidate));
            }
        }
        BUILT_IN
            .iter()
            .find(|(name, _)| *name == spec)
            .map(|(name, _)| AvatarSource::BuiltIn(name))
            .ok_or_else(|| AvatarError::UnknownName {
                name: spec.to_string(),
                known: self.known_names(),
            })
    }

    /// Resolves and loads `spec`.
    pub fn load(&self, spec: Option<&str>) -> Result<(AvatarSource, Loaded), AvatarError> {
        let source = self.resolve(spec)?;
        let loaded = load_source(&source)?;
        Ok((source, loaded))
    }

    /// Every avatar name available, sorted.
    pub fn known_names(&self) -> Vec<String> {
        let mut names: Vec<String> = BUILT_IN.iter().map(|(n, _)| n.to_string()).collect();
        for directory in &self.directories {
            let Ok(entries) = std::fs::read_dir(directory) else {
                continue;
            };
            for entry in entries.flatten() {
                let path = entry.path();
                if path.extension().is_some_and(|e| e == "toml")
                    && let Some(stem) = path.file_stem()
                {
                    names.push(stem.to_string_lossy().into_owned());
                }
            }
        }
        names.sort();
        names.dedup();
        names
    }
}

fn looks_like_path(spec: &str) -> bool {
    spec.ends_with(".toml") || spec.contains('/') || spec.contains(std::path::MAIN_SEPARATOR)
}

/// Loads an avatar from where [`AvatarLibrary::resolve`] found it.
pub fn load_source(source: &AvatarSource) -> Result<Loaded, AvatarError> {
    match source {
        AvatarSource::File(path) => file::load(path),
        AvatarSource::BuiltIn(name) => {
            let text = BUILT_IN
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, text)| *text)
                .unwrap_or_default();
            file::parse(text, &source.to_string())
        }
    }
}

/// The built-in default avatar. Its file is part of the program and is checked by the test
/// suite to load without errors or warnings, so this cannot fail at run time.
pub fn default_avatar() -> super::Avatar {
    load_source(&AvatarSource::BuiltIn(DEFAULT_AVATAR))
        .map(|loaded| loaded.avatar)
        .expect("the built-in default avatar is valid (tests/avatar_file.rs)")
}
