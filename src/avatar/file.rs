//! Avatar files (`avatars/*.toml`): measurements and a site table. Loading reports every
//! problem with file, line and field; a site the file does not define is derived from the
//! measurements, with a warning. Saving writes the same format atomically.

use super::error::{AvatarError, AvatarWarning};
use super::geometry::BodyGeometry;
use super::measurements::Measurements;
use super::model::Avatar;
use super::sites::{Site, SiteTable};
use super::skeleton::Skeleton;
use glam::Vec3;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::io::Write;
use std::path::Path;

/// A site further than this from its joint is a typo (the longest segment carrying sites,
/// the upper arm, is ≈ 0.3 m; the head's top is 0.13 m from the skull base).
pub const MAX_SITE_OFFSET: f32 = 0.5;
/// Normals whose length is within this of 1 are kept exactly as written (so a file round
/// trips bit for bit, and normals rounded to four decimals stay as the user wrote them: a
/// 0.1 % length error changes no direction); others are normalised.
const UNIT_NORMAL_TOLERANCE: f32 = 1e-3;

/// An avatar read from a file, with the warnings the user must see.
#[derive(Clone, Debug)]
pub struct Loaded {
    /// The avatar.
    pub avatar: Avatar,
    /// Everything that was repaired or derived on the way.
    pub warnings: Vec<AvatarWarning>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawFile {
    name: String,
    #[serde(default)]
    description: String,
    measurements: Measurements,
    #[serde(default)]
    sites: BTreeMap<String, RawSite>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSite {
    parent: String,
    offset: [f32; 3],
    normal: [f32; 3],
}

/// Reads an avatar file from disk.
pub fn load(path: &Path) -> Result<Loaded, AvatarError> {
    let source = std::fs::read_to_string(path).map_err(|source| AvatarError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    parse(&source, &path.display().to_string())
}

/// Reads an avatar from TOML text; `file` names it in messages.
pub fn parse(source: &str, file: &str) -> Result<Loaded, AvatarError> {
    let raw: RawFile = toml::from_str(source).map_err(|error| {
        let offset = error.span().map_or(0, |span| span.start);
        let field = field_at(source, offset);
        let message = error.message().trim().to_string();
        AvatarError::Invalid {
            file: file.to_string(),
            line: line_of(source, offset),
            message: if field.is_empty() {
                message
            } else {
                format!("field `{field}`: {message}")
            },
            field,
        }
    })?;
    let invalid = |table: &str, key: &str, field: String, message: String| AvatarError::Invalid {
        file: file.to_string(),
        line: locate(source, table, key),
        field,
        message,
    };
    if raw.name.trim().is_empty() {
        return Err(invalid(
            "",
            "name",
            "name".into(),
            "field `name`: the avatar needs a name".into(),
        ));
    }
    raw.measurements.validate().map_err(|(name, message)| {
        invalid(
            "measurements",
            name,
            format!("measurements.{name}"),
            format!("measurement `{name}`: {message}"),
        )
    })?;
    let skeleton = Skeleton::from_measurements(&raw.measurements);
    let geometry = BodyGeometry::build(&raw.measurements, &skeleton);
    let derived = SiteTable::derive(&raw.measurements, &skeleton, &geometry);

    let mut given: BTreeMap<&str, Site> = BTreeMap::new();
    for (name, site) in &raw.sites {
        let bad = |what: &str, message: String| {
            invalid(
                "sites",
                name,
                format!("sites.{name}.{what}"),
                format!("site `{name}`: {message}"),
            )
        };
        let parent = skeleton.joint(&site.parent).ok_or_else(|| {
            let hint = match skeleton.similar_names(&site.parent).as_slice() {
                [] => String::new(),
                names => format!(" (did you mean `{}`?)", names.join("`, `")),
            };
            bad(
                "parent",
                format!(
                    "parent joint `{}` is not a joint of this skeleton{hint}",
                    site.parent
                ),
            )
        })?;
        let offset = Vec3::from(site.offset);
        if !offset.is_finite() || offset.length() > MAX_SITE_OFFSET {
            return Err(bad(
                "offset",
                format!(
                    "offset {:?} is more than {MAX_SITE_OFFSET} m from joint `{}` (offsets are metres in the joint's frame)",
                    site.offset, site.parent
                ),
            ));
        }
        let normal = Vec3::from(site.normal);
        if !normal.is_finite() || normal.length() < 1e-3 {
            return Err(bad(
                "normal",
                format!("normal {:?} has no direction", site.normal),
            ));
        }
        let normal = if (normal.length() - 1.0).abs() <= UNIT_NORMAL_TOLERANCE {
            normal
        } else {
            normal.normalize()
        };
        given.insert(
            name.as_str(),
            Site {
                name: name.clone(),
                parent,
                offset,
                normal,
            },
        );
    }

    let mut warnings = Vec::new();
    let mut sites = Vec::with_capacity(derived.len());
    let mut missing = Vec::new();
    for default in derived.iter() {
        match given.remove(default.name.as_str()) {
            Some(site) => sites.push(site),
            None => {
                missing.push(default.name.clone());
                sites.push(default.clone());
            }
        }
    }
    for name in missing {
        warnings.push(AvatarWarning {
            file: file.to_string(),
            line: None,
            message: format!(
                "site `{name}` is missing; using the default derived from the measurements"
            ),
        });
    }
    for (name, site) in given {
        let similar: Vec<&str> = derived
            .iter()
            .map(|s| s.name.as_str())
            .filter(|standard| close_names(name, standard))
            .collect();
        if !similar.is_empty() {
            warnings.push(AvatarWarning {
                file: file.to_string(),
                line: Some(locate(source, "sites", name)),
                message: format!(
                    "site `{name}` is not a standard site (did you mean `{}`?); kept as a custom site",
                    similar.join("`, `")
                ),
            });
        }
        sites.push(site);
    }
    let avatar = Avatar::assemble(
        &raw.name,
        &raw.description,
        raw.measurements,
        skeleton,
        geometry,
        SiteTable::new(sites),
    );
    Ok(Loaded { avatar, warnings })
}

/// Two site names that differ by one or two edits (a likely typo).
fn close_names(a: &str, b: &str) -> bool {
    let (a, b) = (a.as_bytes(), b.as_bytes());
    if a.len().abs_diff(b.len()) > 2 {
        return false;
    }
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    for (i, &ca) in a.iter().enumerate() {
        let mut current = vec![i + 1; b.len() + 1];
        for (k, &cb) in b.iter().enumerate() {
            current[k + 1] = (previous[k] + usize::from(ca != cb))
                .min(previous[k + 1] + 1)
                .min(current[k] + 1);
        }
        previous = current;
    }
    previous[b.len()] <= 2
}

/// 1-based line of a byte offset.
fn line_of(source: &str, offset: usize) -> usize {
    source[..offset.min(source.len())].matches('\n').count() + 1
}

/// The table header (`[name]`) in force at a line, if any.
fn header_of(line: &str) -> Option<String> {
    let trimmed = line.trim();
    (trimmed.starts_with('[') && !trimmed.starts_with("[[")).then(|| {
        trimmed
            .trim_start_matches('[')
            .split(']')
            .next()
            .unwrap_or("")
            .trim()
            .to_string()
    })
}

/// The key a line assigns (`forearm = 0.27` → `forearm`).
fn key_of(line: &str) -> Option<&str> {
    let (key, _) = line.split_once('=')?;
    let key = key.trim().trim_matches('"');
    (!key.is_empty() && !key.starts_with('#')).then_some(key)
}

/// Dotted path of the field at a byte offset: table, key on that line, and the innermost
/// inline-table key before the offset (`sites.chin.offset`).
fn field_at(source: &str, offset: usize) -> String {
    let offset = offset.min(source.len());
    let line_start = source[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = source[offset..]
        .find('\n')
        .map_or(source.len(), |i| offset + i);
    let line = &source[line_start..line_end];
    let table = source[..line_start].lines().rev().find_map(header_of);
    let mut path: Vec<String> = table.into_iter().filter(|t| !t.is_empty()).collect();
    if let Some(header) = header_of(line) {
        return header;
    }
    if let Some(key) = key_of(line) {
        path.push(key.to_string());
        let before = &line[..offset - line_start];
        let here = &line[offset - line_start..];
        let key_here = here
            .split_once('=')
            .map(|(k, _)| k.trim())
            .filter(|k| !k.is_empty() && k.bytes().all(|b| b.is_ascii_alphanumeric() || b == b'_'));
        if let (Some(key), true) = (key_here, before.contains('{')) {
            path.push(key.to_string());
        } else if let Some(brace) = before.find('{') {
            let inner = &before[brace + 1..];
            if let Some(inner_key) = inner.rsplit(',').next().and_then(key_of) {
                path.push(inner_key.to_string());
            } else if let Some(last) = inner.rsplit(',').find_map(key_of) {
                path.push(last.to_string());
            }
        }
    }
    path.join(".")
}

/// Line (1-based) of `key` inside `[table]` (`""` = the top level); the table header's line,
/// or 1, when the key is not written in the file.
fn locate(source: &str, table: &str, key: &str) -> usize {
    let mut current = String::new();
    let mut table_line = 1;
    for (index, line) in source.lines().enumerate() {
        if let Some(header) = header_of(line) {
            current = header;
            if current == table {
                table_line = index + 1;
            }
            continue;
        }
        if current == table && key_of(line) == Some(key) {
            return index + 1;
        }
    }
    table_line
}

/// The avatar in file form.
pub fn to_toml(avatar: &Avatar) -> String {
    let mut out = String::new();
    out.push_str("# signloom avatar (format: docs/avatar.md).\n");
    out.push_str("# Metres; H-Anim frame: +Y up, the avatar faces +Z, +X is the avatar's left.\n");
    out.push_str(&format!("name = {}\n", toml_string(&avatar.name)));
    out.push_str(&format!(
        "description = {}\n\n",
        toml_string(&avatar.description)
    ));
    out.push_str("[measurements]\n");
    for (name, value) in avatar.measurements.fields() {
        out.push_str(&format!("{name} = {value:?}\n"));
    }
    out.push_str("\n# Sites: parent joint, offset from the joint's centre in its frame, unit outward normal.\n");
    out.push_str("# A site left out is derived from the measurements (with a warning).\n");
    out.push_str("[sites]\n");
    for site in avatar.sites.iter() {
        let o = site.offset;
        let n = site.normal;
        out.push_str(&format!(
            "{} = {{ parent = \"{}\", offset = [{:?}, {:?}, {:?}], normal = [{:?}, {:?}, {:?}] }}\n",
            toml_key(&site.name),
            avatar.skeleton.get(site.parent).name,
            o.x,
            o.y,
            o.z,
            n.x,
            n.y,
            n.z
        ));
    }
    out
}

fn toml_string(text: &str) -> String {
    toml::Value::String(text.to_string()).to_string()
}

fn toml_key(name: &str) -> String {
    if !name.is_empty()
        && name
            .bytes()
            .all(|b| b.is_ascii_alphanumeric() || b == b'_' || b == b'-')
    {
        name.to_string()
    } else {
        toml_string(name)
    }
}

/// Writes the avatar to `path` atomically: a temporary file in the same directory, flushed
/// to disk, then renamed over the target, so a crash never leaves a half-written avatar.
pub fn save(avatar: &Avatar, path: &Path) -> Result<(), AvatarError> {
    let write_error = |source| AvatarError::Write {
        path: path.to_path_buf(),
        source,
    };
    let directory = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let file_name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let temporary = directory.join(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut file = std::fs::File::create(&temporary)?;
        file.write_all(to_toml(avatar).as_bytes())?;
        file.sync_all()?;
        std::fs::rename(&temporary, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    result.map_err(write_error)
}
