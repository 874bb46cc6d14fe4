//! Undo and redo of site calibration: each step is the whole site table before it (a few
//! hundred sites, ~15 kB), and the edits of one site in a row (a drag, typing a number) merge
//! into one step until the step is sealed.

use crate::avatar::SiteTable;

/// How many site edits can be undone: far more than a calibration session needs, and at
/// ~15 kB a step the history stays under a few MB.
pub const UNDO_DEPTH: usize = 200;

/// The undo and redo stacks of one avatar's sites.
#[derive(Clone, Debug, Default)]
pub struct SiteHistory {
    undo: Vec<SiteTable>,
    redo: Vec<SiteTable>,
    /// The site whose edits are merged into the newest step (a drag in progress).
    open_edit: Option<String>,
}

impl SiteHistory {
    /// Call before changing `sites`: records them as a step, unless this edit of `site`
    /// continues the open step. `None` is a change of the whole table (a revert), always a
    /// step of its own. Anything redoable is dropped.
    pub fn before_edit(&mut self, site: Option<&str>, sites: &SiteTable) {
        let continues = site.is_some() && self.open_edit.as_deref() == site;
        if !continues {
            if self.undo.len() == UNDO_DEPTH {
                self.undo.remove(0);
            }
            self.undo.push(sites.clone());
        }
        self.open_edit = site.map(str::to_owned);
        self.redo.clear();
    }

    /// Ends the open step: the next edit starts a new one.
    pub fn seal(&mut self) {
        self.open_edit = None;
    }

    /// True when there is a step to undo.
    pub fn can_undo(&self) -> bool {
        !self.undo.is_empty()
    }

    /// True when there is an undone step to redo.
    pub fn can_redo(&self) -> bool {
        !self.redo.is_empty()
    }

    /// Puts `sites` back as they were before the newest step; false when there is none.
    pub fn undo(&mut self, sites: &mut SiteTable) -> bool {
        self.seal();
        let Some(previous) = self.undo.pop() else {
            return false;
        };
        self.redo.push(std::mem::replace(sites, previous));
        true
    }

    /// Re-applies the step undone last; false when there is none.
    pub fn redo(&mut self, sites: &mut SiteTable) -> bool {
        self.seal();
        let Some(next) = self.redo.pop() else {
            return false;
        };
        self.undo.push(std::mem::replace(sites, next));
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;

    #[test]
    fn edits_of_one_site_merge_until_sealed_and_a_revert_is_its_own_step() {
        let table = default_avatar().sites;
        let mut history = SiteHistory::default();
        history.before_edit(Some("nose"), &table);
        history.before_edit(Some("nose"), &table);
        history.before_edit(Some("chin"), &table);
        history.seal();
        history.before_edit(Some("chin"), &table);
        history.before_edit(None, &table);
        history.before_edit(None, &table);
        let mut sites = table.clone();
        let mut steps = 0;
        while history.undo(&mut sites) {
            steps += 1;
        }
        assert_eq!(steps, 5);
        assert!(history.can_redo());
    }

    #[test]
    fn the_oldest_step_goes_beyond_the_depth() {
        let table = default_avatar().sites;
        let mut history = SiteHistory::default();
        for _ in 0..UNDO_DEPTH + 10 {
            history.before_edit(None, &table);
        }
        let mut sites = table.clone();
        let mut steps = 0;
        while history.undo(&mut sites) {
            steps += 1;
        }
        assert_eq!(steps, UNDO_DEPTH);
    }

    #[test]
    fn a_new_edit_drops_what_could_be_redone() {
        let table = default_avatar().sites;
        let mut history = SiteHistory::default();
        history.before_edit(Some("nose"), &table);
        let mut sites = table.clone();
        assert!(history.undo(&mut sites));
        assert!(history.can_redo());
        history.before_edit(Some("chin"), &sites);
        assert!(!history.can_redo());
    }
}
