//! The editor's current avatar: where it came from, the avatar as calibrated in the sites
//! panel, the copy last saved or loaded (to know what is unsaved and to revert), the site the
//! preview highlights, undo/redo of site edits, and a revision number the preview watches to
//! re-synthesize. No egui here: the sites panel and the avatar picker drive it, and it is
//! unit-tested on its own.

use crate::avatar::{
    self, Avatar, AvatarError, AvatarSource, AvatarWarning, DEFAULT_AVATAR, JointId, Loaded,
    MAX_SITE_OFFSET, Site, SiteTable,
};
use glam::Vec3;
use std::path::{Path, PathBuf};

/// How many site edits can be undone: far more than a calibration session needs, and each
/// step is one site table (≈ 300 sites, ~15 kB), so the history stays under a few MB.
const UNDO_DEPTH: usize = 200;
/// A normal shorter than this has no usable direction (the avatar loader's own threshold).
const MIN_NORMAL_LENGTH: f32 = 1e-3;

/// Why an avatar edit, switch or save did not happen. The current avatar is unchanged.
#[derive(Debug, thiserror::Error)]
pub enum AvatarEditError {
    /// The site named is not one of this avatar's.
    #[error("the avatar `{avatar}` has no site `{site}`")]
    UnknownSite {
        /// The avatar's name.
        avatar: String,
        /// The site asked for.
        site: String,
    },
    /// The joint index is not one of the skeleton's.
    #[error("joint #{0} is not a joint of this skeleton")]
    UnknownJoint(usize),
    /// The offset would make the file unloadable ([`MAX_SITE_OFFSET`]).
    #[error(
        "site `{site}`: an offset of {length:.3} m from joint `{joint}` is more than {MAX_SITE_OFFSET} m (choose a joint nearer the site)"
    )]
    OffsetTooFar {
        /// The site.
        site: String,
        /// The joint it would hang from.
        joint: String,
        /// How far the offset reaches (m).
        length: f32,
    },
    /// The normal given has no direction (zero or not finite).
    #[error("site `{0}`: the normal needs a direction (it is zero or not a number)")]
    NoDirection(String),
    /// The offset given is not a number.
    #[error("site `{0}`: the offset is not a number")]
    NotFinite(String),
    /// Saving over an avatar built into the program.
    #[error(
        "`{0}` is built into signloom and cannot be overwritten: use Save as new avatar… to keep the calibration"
    )]
    BuiltIn(String),
    /// Loading or writing the avatar file failed (located: `FILE:LINE: …`).
    #[error(transparent)]
    Avatar(#[from] AvatarError),
}

/// The avatar the editor shows, synthesizes with and calibrates.
#[derive(Clone, Debug)]
pub struct CurrentAvatar {
    source: AvatarSource,
    avatar: Avatar,
    saved: Avatar,
    warnings: Vec<AvatarWarning>,
    revision: u64,
    highlighted: Option<String>,
    undo: Vec<SiteTable>,
    redo: Vec<SiteTable>,
    /// The site whose edits are being merged into one undo step (a drag in progress).
    open_edit: Option<String>,
}

impl Default for CurrentAvatar {
    /// The built-in default avatar.
    fn default() -> Self {
        CurrentAvatar::built_in(DEFAULT_AVATAR).expect("the built-in default avatar is valid")
    }
}

impl CurrentAvatar {
    /// The avatar `loaded` from `source`, unmodified.
    pub fn new(source: AvatarSource, loaded: Loaded) -> CurrentAvatar {
        CurrentAvatar {
            source,
            saved: loaded.avatar.clone(),
            avatar: loaded.avatar,
            warnings: loaded.warnings,
            revision: 0,
            highlighted: None,
            undo: Vec::new(),
            redo: Vec::new(),
            open_edit: None,
        }
    }

    /// The built-in avatar called `name` (one of [`avatar::BUILT_IN`]).
    pub fn built_in(name: &str) -> Result<CurrentAvatar, AvatarEditError> {
        let (name, _) = avatar::BUILT_IN
            .iter()
            .find(|(known, _)| *known == name)
            .ok_or_else(|| AvatarError::UnknownName {
                name: name.to_owned(),
                known: avatar::BUILT_IN
                    .iter()
                    .map(|(n, _)| n.to_string())
                    .collect(),
            })?;
        let source = AvatarSource::BuiltIn(name);
        let loaded = avatar::load_source(&source)?;
        Ok(CurrentAvatar::new(source, loaded))
    }

    /// Where the avatar came from (and where Save writes, for a file).
    pub fn source(&self) -> &AvatarSource {
        &self.source
    }

    /// The avatar as edited: what the preview synthesizes and draws.
    pub fn avatar(&self) -> &Avatar {
        &self.avatar
    }

    /// The avatar as last loaded or saved.
    pub fn saved(&self) -> &Avatar {
        &self.saved
    }

    /// What loading the avatar repaired or derived (missing sites, likely typos).
    pub fn warnings(&self) -> &[AvatarWarning] {
        &self.warnings
    }

    /// Changes on every switch, edit, undo, redo and revert: the preview re-synthesizes when
    /// it differs from the one it last used. Highlighting does not change it.
    pub fn revision(&self) -> u64 {
        self.revision
    }

    /// The site the preview draws highlighted (the one selected in the sites panel).
    pub fn highlighted_site(&self) -> Option<&str> {
        self.highlighted.as_deref()
    }

    /// Highlights `site` (`None` clears). A name that is not a site of the avatar clears it.
    pub fn highlight(&mut self, site: Option<&str>) {
        self.highlighted = site
            .filter(|name| self.avatar.site(name).is_some())
            .map(str::to_owned);
    }

    /// True when the avatar differs from its last saved or loaded copy.
    pub fn is_modified(&self) -> bool {
        self.avatar != self.saved
    }

    /// True when Save can write back to where the avatar came from (a file, not a built-in).
    pub fn can_save_in_place(&self) -> bool {
        matches!(self.source, AvatarSource::File(_))
    }

    /// Switches to the avatar `loaded` from `source`, discarding unsaved edits (the caller has
    /// asked the user). The highlighted site stays highlighted if the new avatar has it.
    pub fn switch_to(&mut self, source: AvatarSource, loaded: Loaded) {
        let highlighted = self.highlighted.take();
        let revision = self.revision;
        *self = CurrentAvatar::new(source, loaded);
        self.revision = revision + 1;
        self.highlight(highlighted.as_deref());
    }

    /// Loads `source` and switches to it (unsaved edits are discarded: the caller has asked).
    /// On error nothing changes and the error says where the file is wrong (`FILE:LINE: …`).
    pub fn load(&mut self, source: AvatarSource) -> Result<(), AvatarEditError> {
        let loaded = avatar::load_source(&source)?;
        self.switch_to(source, loaded);
        Ok(())
    }

    /// The site called `name` as edited.
    pub fn site(&self, name: &str) -> Option<&Site> {
        self.avatar.site(name)
    }

    /// The site called `name` as last saved (`None` for a site the saved avatar lacks).
    pub fn saved_site(&self, name: &str) -> Option<&Site> {
        self.saved.site(name)
    }

    /// True when the site differs from its saved copy.
    pub fn is_site_modified(&self, name: &str) -> bool {
        self.site(name) != self.saved_site(name)
    }

    /// Moves the site to `offset` (m, in its parent joint's frame).
    pub fn set_site_offset(&mut self, name: &str, offset: Vec3) -> Result<(), AvatarEditError> {
        let site = self.checked_site(name)?;
        let joint = self.avatar.skeleton.get(site.parent).name;
        let offset = checked_offset(name, joint, offset)?;
        self.edit(name, |site| site.offset = offset);
        Ok(())
    }

    /// Moves the site by `delta` (m, in its parent joint's frame): the nudge buttons.
    pub fn nudge_site(&mut self, name: &str, delta: Vec3) -> Result<(), AvatarEditError> {
        let offset = self.checked_site(name)?.offset + delta;
        self.set_site_offset(name, offset)
    }

    /// Points the site's outward normal along `normal` (in its parent's frame; normalised).
    pub fn set_site_normal(&mut self, name: &str, normal: Vec3) -> Result<(), AvatarEditError> {
        self.checked_site(name)?;
        if !normal.is_finite() || normal.length() < MIN_NORMAL_LENGTH {
            return Err(AvatarEditError::NoDirection(name.to_owned()));
        }
        let normal = normal.normalize();
        self.edit(name, |site| site.normal = normal);
        Ok(())
    }

    /// Hangs the site from `parent`, re-expressing its offset (and normal) in the new joint's
    /// frame so that it stays where it is on the body at rest. Joint frames are aligned with
    /// the world at rest (docs/avatar.md), so the normal keeps its components.
    pub fn set_site_parent(&mut self, name: &str, parent: JointId) -> Result<(), AvatarEditError> {
        let site = self.checked_site(name)?;
        let joints = self.avatar.skeleton.joints();
        let joint = joints
            .get(parent.0)
            .ok_or(AvatarEditError::UnknownJoint(parent.0))?;
        let rest_position = site.rest_position(&self.avatar.skeleton);
        let offset = checked_offset(name, joint.name, rest_position - joint.rest_centre)?;
        self.edit(name, |site| {
            site.parent = parent;
            site.offset = offset;
        });
        Ok(())
    }

    /// Puts the site back as it was last saved.
    pub fn revert_site(&mut self, name: &str) -> Result<(), AvatarEditError> {
        self.checked_site(name)?;
        let Some(saved) = self.saved.site(name).cloned() else {
            return Err(AvatarEditError::UnknownSite {
                avatar: self.saved.name.clone(),
                site: name.to_owned(),
            });
        };
        if self.site(name) != Some(&saved) {
            self.seal_edits();
            self.edit(name, |site| *site = saved);
            self.seal_edits();
        }
        Ok(())
    }

    /// Puts every site back as last saved (undoable).
    pub fn revert(&mut self) {
        if self.avatar.sites != self.saved.sites {
            self.seal_edits();
            self.push_undo();
            self.avatar.sites = self.saved.sites.clone();
            self.revision += 1;
        }
    }

    /// Ends the current undo step: edits of the same site until now (one drag) undo together;
    /// the next edit starts a new step. Call when a drag or text entry ends.
    pub fn seal_edits(&mut self) {
        self.open_edit = None;
    }

    /// True when there is a site edit to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// True when there is an undone site edit to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Undoes the last site edit (or revert); false when there is none.
    pub fn undo(&mut self) -> bool {
        self.seal_edits();
        let Some(sites) = self.undo.pop() else {
            return false;
        };
        self.redo
            .push(std::mem::replace(&mut self.avatar.sites, sites));
        self.revision += 1;
        true
    }

    /// Redoes the last undone site edit; false when there is none.
    pub fn redo(&mut self) -> bool {
        self.seal_edits();
        let Some(sites) = self.redo.pop() else {
            return false;
        };
        self.undo
            .push(std::mem::replace(&mut self.avatar.sites, sites));
        self.revision += 1;
        true
    }

    /// Writes the avatar back to its file, atomically, and returns the file. A built-in avatar cannot be
    /// overwritten ([`AvatarEditError::BuiltIn`]): save it as a new avatar instead.
    pub fn save(&mut self) -> Result<PathBuf, AvatarEditError> {
        let path = match &self.source {
            AvatarSource::File(path) => path.clone(),
            AvatarSource::BuiltIn(name) => return Err(AvatarEditError::BuiltIn(name.to_string())),
        };
        avatar::save(&self.avatar, &path)?;
        self.saved = self.avatar.clone();
        Ok(path)
    }

    /// Writes the avatar, with every site, as a new avatar file at `path` (atomically) and
    /// continues editing that file. The avatar is named after the file (`my-signer.toml` →
    /// `my-signer`), so `--avatar my-signer` finds it in the user's avatar directory. The file
    /// loads back to an equal avatar and saves back byte for byte.
    pub fn save_as(&mut self, path: &Path) -> Result<(), AvatarEditError> {
        let mut renamed = self.avatar.clone();
        if let Some(stem) = path.file_stem().map(|s| s.to_string_lossy())
            && !stem.trim().is_empty()
        {
            renamed.name = stem.into_owned();
        }
        avatar::save(&renamed, path)?;
        if renamed.name != self.avatar.name {
            self.revision += 1;
        }
        self.avatar = renamed;
        self.saved = self.avatar.clone();
        self.source = AvatarSource::File(PathBuf::from(path));
        self.warnings.clear();
        Ok(())
    }

    fn checked_site(&self, name: &str) -> Result<&Site, AvatarEditError> {
        self.avatar
            .site(name)
            .ok_or_else(|| AvatarEditError::UnknownSite {
                avatar: self.avatar.name.clone(),
                site: name.to_owned(),
            })
    }

    /// Applies `change` to the (existing) site, recording undo and bumping the revision.
    fn edit(&mut self, name: &str, change: impl FnOnce(&mut Site)) {
        if self.open_edit.as_deref() != Some(name) {
            self.push_undo();
            self.open_edit = Some(name.to_owned());
        }
        if let Some(site) = self.avatar.sites.get_mut(name) {
            change(site);
        }
        self.redo.clear();
        self.revision += 1;
    }

    fn push_undo(&mut self) {
        if self.undo.len() == UNDO_DEPTH {
            self.undo.remove(0);
        }
        self.undo.push(self.avatar.sites.clone());
    }
}

/// `offset` if the avatar file can hold it (finite, within [`MAX_SITE_OFFSET`] of `joint`).
fn checked_offset(site: &str, joint: &str, offset: Vec3) -> Result<Vec3, AvatarEditError> {
    if !offset.is_finite() {
        return Err(AvatarEditError::NotFinite(site.to_owned()));
    }
    if offset.length() > MAX_SITE_OFFSET {
        return Err(AvatarEditError::OffsetTooFar {
            site: site.to_owned(),
            joint: joint.to_owned(),
            length: offset.length(),
        });
    }
    Ok(offset)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MM: f32 = 1e-3;

    #[test]
    fn starts_on_the_built_in_default_unmodified() {
        let current = CurrentAvatar::default();
        assert_eq!(current.avatar().name, "default");
        assert_eq!(current.source(), &AvatarSource::BuiltIn("default"));
        assert!(!current.is_modified());
        assert!(!current.can_save_in_place());
        assert_eq!(current.highlighted_site(), None);
    }

    #[test]
    fn an_offset_edit_moves_the_site_marks_it_modified_and_bumps_the_revision() {
        let mut current = CurrentAvatar::default();
        let before = current.site("nose").unwrap().offset;
        let revision = current.revision();
        current
            .nudge_site("nose", Vec3::new(0.0, 0.0, 5.0 * MM))
            .unwrap();
        assert!(
            (current.site("nose").unwrap().offset - before - Vec3::Z * 5.0 * MM).length() < 1e-7
        );
        assert!(current.revision() > revision);
        assert!(current.is_modified());
        assert!(current.is_site_modified("nose"));
        assert!(!current.is_site_modified("chin"));
    }

    #[test]
    fn changing_the_parent_keeps_the_site_where_it_is() {
        let mut current = CurrentAvatar::default();
        let skeleton = current.avatar().skeleton.clone();
        let before = current.site("nose").unwrap().rest_position(&skeleton);
        let neck = skeleton.joint("vc4").unwrap();
        current.set_site_parent("nose", neck).unwrap();
        let site = current.site("nose").unwrap();
        assert_eq!(site.parent, neck);
        assert!((site.rest_position(&skeleton) - before).length() < 1e-6);
    }

    #[test]
    fn a_parent_too_far_away_is_refused_and_nothing_changes() {
        let mut current = CurrentAvatar::default();
        let fingertip = current
            .avatar()
            .skeleton
            .joint("r_carpal_distal_interphalangeal_2")
            .unwrap();
        let error = current.set_site_parent("headtop", fingertip).unwrap_err();
        assert!(
            matches!(error, AvatarEditError::OffsetTooFar { .. }),
            "{error}"
        );
        assert!(!current.is_modified());
        assert!(!current.can_undo());
    }

    #[test]
    fn normals_are_normalised_and_a_zero_normal_is_refused() {
        let mut current = CurrentAvatar::default();
        current
            .set_site_normal("chin", Vec3::new(0.0, 0.0, 3.0))
            .unwrap();
        assert_eq!(current.site("chin").unwrap().normal, Vec3::Z);
        assert!(matches!(
            current.set_site_normal("chin", Vec3::ZERO),
            Err(AvatarEditError::NoDirection(_))
        ));
        assert!(matches!(
            current.set_site_offset("no_such_site", Vec3::ZERO),
            Err(AvatarEditError::UnknownSite { .. })
        ));
    }

    #[test]
    fn a_drag_undoes_as_one_step_and_redo_brings_it_back() {
        let mut current = CurrentAvatar::default();
        let original = current.site("chin").unwrap().clone();
        for _ in 0..10 {
            current.nudge_site("chin", Vec3::X * MM).unwrap();
        }
        current.seal_edits();
        current.nudge_site("chin", Vec3::Y * MM).unwrap();
        let after_drag_y = current.site("chin").unwrap().clone();
        assert!(current.undo());
        assert!(
            (current.site("chin").unwrap().offset - original.offset - Vec3::X * 10.0 * MM).length()
                < 1e-6
        );
        assert!(current.undo());
        assert_eq!(current.site("chin").unwrap(), &original);
        assert!(!current.is_modified());
        assert!(!current.undo());
        assert!(current.redo());
        assert!(current.redo());
        assert_eq!(current.site("chin").unwrap(), &after_drag_y);
    }

    #[test]
    fn revert_restores_a_site_or_the_whole_avatar_and_can_be_undone() {
        let mut current = CurrentAvatar::default();
        current.nudge_site("chin", Vec3::X * MM).unwrap();
        current.nudge_site("nose", Vec3::X * MM).unwrap();
        current.revert_site("chin").unwrap();
        assert!(!current.is_site_modified("chin"));
        assert!(current.is_site_modified("nose"));
        current.revert();
        assert!(!current.is_modified());
        assert!(current.undo());
        assert!(current.is_site_modified("nose"));
    }

    #[test]
    fn a_built_in_avatar_is_not_overwritten() {
        let mut current = CurrentAvatar::default();
        current.nudge_site("chin", Vec3::X * MM).unwrap();
        assert!(matches!(current.save(), Err(AvatarEditError::BuiltIn(_))));
        assert!(current.is_modified());
    }

    #[test]
    fn save_as_writes_a_file_that_loads_back_equal_and_saves_byte_identically() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("calibrated.toml");
        let mut current = CurrentAvatar::default();
        current
            .nudge_site("nose", Vec3::new(MM, -2.0 * MM, 5.0 * MM))
            .unwrap();
        current
            .set_site_normal("nose", Vec3::new(0.1, 0.2, 1.0))
            .unwrap();
        current.save_as(&path).unwrap();
        assert!(!current.is_modified());
        assert_eq!(current.avatar().name, "calibrated");
        assert_eq!(current.source(), &AvatarSource::File(path.clone()));
        let written = std::fs::read_to_string(&path).unwrap();
        let loaded = avatar::load(&path).unwrap();
        assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
        assert_eq!(&loaded.avatar, current.avatar());
        assert_eq!(avatar::to_toml(&loaded.avatar), written);
        // Saving in place now works and changes nothing on disk.
        current.save().unwrap();
        assert_eq!(std::fs::read_to_string(&path).unwrap(), written);
    }

    #[test]
    fn a_broken_file_gives_a_located_error_and_keeps_the_avatar() {
        let directory = tempfile::tempdir().unwrap();
        let path = directory.path().join("broken.toml");
        let good = avatar::to_toml(&avatar::default_avatar());
        std::fs::write(
            &path,
            good.replacen("parent = \"skullbase\"", "parent = \"skulbase\"", 1),
        )
        .unwrap();
        let mut current = CurrentAvatar::default();
        current.highlight(Some("nose"));
        current.nudge_site("nose", Vec3::X * MM).unwrap();
        let revision = current.revision();
        let error = current.load(AvatarSource::File(path.clone())).unwrap_err();
        let message = error.to_string();
        assert!(
            message.starts_with(&format!("{}:", path.display())) && message.contains("skulbase"),
            "{message}"
        );
        assert_eq!(current.avatar().name, "default");
        assert!(current.is_site_modified("nose"));
        assert_eq!(current.revision(), revision);
        assert_eq!(current.highlighted_site(), Some("nose"));
    }

    #[test]
    fn switching_discards_edits_keeps_the_highlight_and_bumps_the_revision() {
        let mut current = CurrentAvatar::default();
        current.highlight(Some("chin"));
        current.nudge_site("chin", Vec3::X * MM).unwrap();
        let revision = current.revision();
        current.load(AvatarSource::BuiltIn("compact")).unwrap();
        assert_eq!(current.avatar().name, "compact");
        assert!(!current.is_modified());
        assert!(!current.can_undo());
        assert!(current.revision() > revision);
        assert_eq!(current.highlighted_site(), Some("chin"));
    }
}
