//! Autosave of the lexicon entry being edited: when typing pauses for
//! [`AUTOSAVE_IDLE_SECONDS`], or the window loses focus, what Ctrl+S would save is written to
//! the lexicon's autosave slot, so that a crash or a killed process loses at most the last
//! moments of work (the next start offers it back: see `panels::recovery`).
//!
//! The slot is written by a background thread with its own connection to the lexicon
//! ([`Autosaver`]): a commit waits for the disk (`synchronous = FULL`), and the editor must
//! never stall a keystroke on that. Commands reach the thread in order, so a "clear" sent
//! after a save always lands after any autosave queued before it. The thread is started by
//! the first autosave, so an editor that never edits an entry never opens a second connection.
//!
//! [`IdleTimer`] is the pure decision of *when* to write (unit-tested without egui or SQLite).

use crate::lexicon::{EntryData, EntryId, Lexicon};
use std::collections::BTreeSet;
use std::path::PathBuf;
use std::sync::mpsc::{self, Receiver, Sender};
use std::thread::JoinHandle;

/// How long typing must pause before the entry is autosaved, in seconds. Two seconds is what
/// word processors use for "after you stop typing": long enough that a burst of keystrokes
/// causes one write, short enough that a crash loses a few symbols at most.
pub const AUTOSAVE_IDLE_SECONDS: f64 = 2.0;

/// What an autosave holds: the entry, the version the edit started from, and the fields as
/// Ctrl+S would save them.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Snapshot {
    /// The entry being edited.
    pub id: EntryId,
    /// The stored version the edit is based on.
    pub base_version: i64,
    /// The edited fields.
    pub data: EntryData,
}

/// Decides when an edit is due for autosave: after it has stood unchanged for
/// [`AUTOSAVE_IDLE_SECONDS`], or at once when the window loses focus; never twice for the same
/// content.
#[derive(Debug, Default)]
pub struct IdleTimer {
    /// The unsaved content not yet autosaved, and when it last changed (egui time, seconds).
    pending: Option<(Snapshot, f64)>,
    /// The content last handed out for writing.
    written: Option<Snapshot>,
}

impl IdleTimer {
    /// Looks at the unsaved edit (`None`: nothing unsaved) at time `now`; returns the snapshot
    /// to write now, if one is due. `focus_lost` makes a pending edit due at once.
    pub fn observe(
        &mut self,
        now: f64,
        unsaved: Option<Snapshot>,
        focus_lost: bool,
    ) -> Option<Snapshot> {
        let Some(snapshot) = unsaved else {
            self.pending = None;
            return None;
        };
        if self.written.as_ref() == Some(&snapshot) {
            self.pending = None;
            return None;
        }
        let changed_at = match &self.pending {
            Some((pending, at)) if *pending == snapshot => *at,
            _ => now,
        };
        if focus_lost || now - changed_at >= AUTOSAVE_IDLE_SECONDS {
            self.pending = None;
            self.written = Some(snapshot.clone());
            Some(snapshot)
        } else {
            self.pending = Some((snapshot, changed_at));
            None
        }
    }

    /// Seconds until the pending edit falls due (for scheduling a repaint), if one is pending.
    pub fn due_in(&self, now: f64) -> Option<f64> {
        self.pending
            .as_ref()
            .map(|(_, at)| (at + AUTOSAVE_IDLE_SECONDS - now).max(0.0))
    }

    /// Forgets what was written (the slot was cleared, or holds something else now).
    pub fn reset(&mut self) {
        self.pending = None;
        self.written = None;
    }

    /// Records that the slot already holds `snapshot` (an edit just recovered from it).
    pub fn already_written(&mut self, snapshot: Snapshot) {
        self.pending = None;
        self.written = Some(snapshot);
    }
}

/// What the writer thread is asked to do, in order.
enum Command {
    Write(Box<Snapshot>),
    Clear(EntryId),
    /// Answer once everything sent before has been done.
    Flush(Sender<()>),
}

/// The background writer of the autosave slot, and the timer deciding when it writes.
pub struct Autosaver {
    path: Option<PathBuf>,
    timer: IdleTimer,
    worker: Option<(Sender<Command>, JoinHandle<()>)>,
    failures: Option<Receiver<String>>,
    /// Entries whose slot this editor has written and not cleared since.
    written: BTreeSet<EntryId>,
}

impl Autosaver {
    /// An autosaver for the lexicon at `path` (`None`: no lexicon, nothing is ever written).
    pub fn new(path: Option<PathBuf>) -> Autosaver {
        Autosaver {
            path,
            timer: IdleTimer::default(),
            worker: None,
            failures: None,
            written: BTreeSet::new(),
        }
    }

    /// Called every frame with the unsaved edit of the entry being edited (`None` when there
    /// is none); writes it to the slot when it is due. Returns the seconds until it would be
    /// due, for the caller to schedule a repaint.
    pub fn tick(&mut self, now: f64, unsaved: Option<Snapshot>, focus_lost: bool) -> Option<f64> {
        self.path.as_ref()?;
        if let Some(snapshot) = self.timer.observe(now, unsaved, focus_lost) {
            self.written.insert(snapshot.id.clone());
            self.send(Command::Write(Box::new(snapshot)));
        }
        self.timer.due_in(now)
    }

    /// The slot of `id` was (or must be) emptied: the entry was saved, or its edit discarded.
    pub fn clear(&mut self, id: &EntryId) {
        self.timer.reset();
        if self.written.remove(id) {
            self.send(Command::Clear(id.clone()));
        }
    }

    /// Clears every slot this editor wrote and waits until that is on disk (a clean quit).
    pub fn clear_all_and_flush(&mut self) {
        for id in std::mem::take(&mut self.written) {
            self.send(Command::Clear(id));
        }
        self.timer.reset();
        self.flush();
    }

    /// The slot holds `snapshot` already (it was just recovered): no need to write it again.
    pub fn recovered(&mut self, snapshot: Snapshot) {
        self.written.insert(snapshot.id.clone());
        self.timer.already_written(snapshot);
    }

    /// Waits until every write and clear asked for so far is done.
    pub fn flush(&mut self) {
        if let Some((sender, _)) = &self.worker {
            let (done, wait) = mpsc::channel();
            if sender.send(Command::Flush(done)).is_ok() {
                // An error here means the thread ended; its failure was reported.
                let _ = wait.recv();
            }
        }
    }

    /// Autosave failures since the last call, worded for the status bar.
    pub fn failures(&mut self) -> Vec<String> {
        self.failures
            .as_ref()
            .map(|receiver| receiver.try_iter().collect())
            .unwrap_or_default()
    }

    fn send(&mut self, command: Command) {
        let Some(path) = self.path.clone() else {
            return;
        };
        let (sender, _) = self.worker.get_or_insert_with(|| {
            let (sender, commands) = mpsc::channel();
            let (report, failures) = mpsc::channel();
            self.failures = Some(failures);
            let handle = std::thread::Builder::new()
                .name("signloom autosave".to_owned())
                .spawn(move || write_slots(path, commands, report))
                .expect("the operating system starts a thread");
            (sender, handle)
        });
        // A send fails only when the thread has ended, after reporting why.
        let _ = sender.send(command);
    }
}

impl Drop for Autosaver {
    /// Lets the writer finish what it was asked (the sender is dropped, the thread's loop ends).
    fn drop(&mut self) {
        if let Some((sender, handle)) = self.worker.take() {
            drop(sender);
            let _ = handle.join();
        }
    }
}

/// The writer thread: opens its own connection on the first command and carries commands out
/// in order until the editor drops its sender.
fn write_slots(path: PathBuf, commands: Receiver<Command>, report: Sender<String>) {
    let mut lexicon = match Lexicon::open(&path) {
        Ok(lexicon) => lexicon,
        Err(error) => {
            let _ = report.send(format!("autosave is off: {error}"));
            return;
        }
    };
    for command in commands {
        let outcome = match command {
            Command::Write(snapshot) => {
                lexicon.autosave(&snapshot.id, Some(snapshot.base_version), &snapshot.data)
            }
            Command::Clear(id) => lexicon.discard_autosave(&id),
            Command::Flush(done) => {
                let _ = done.send(());
                Ok(())
            }
        };
        if let Err(error) = outcome {
            let _ = report.send(format!("autosave failed: {error}"));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snapshot(hamnosys: &str) -> Snapshot {
        Snapshot {
            id: "01HZZZZZZZZZZZZZZZZZZZZZZZ".parse().unwrap(),
            base_version: 1,
            data: EntryData::new("HOUSE", hamnosys),
        }
    }

    #[test]
    fn an_edit_is_written_once_typing_has_paused() {
        let mut timer = IdleTimer::default();
        assert_eq!(timer.observe(0.0, Some(snapshot("a")), false), None);
        assert_eq!(timer.observe(1.0, Some(snapshot("ab")), false), None);
        // Each keystroke restarts the wait.
        assert_eq!(timer.observe(2.5, Some(snapshot("ab")), false), None);
        assert_eq!(timer.due_in(2.5), Some(0.5));
        assert_eq!(
            timer.observe(3.0, Some(snapshot("ab")), false),
            Some(snapshot("ab"))
        );
        // Not again for the same content.
        assert_eq!(timer.observe(10.0, Some(snapshot("ab")), false), None);
        assert_eq!(timer.due_in(10.0), None);
    }

    #[test]
    fn losing_focus_writes_at_once() {
        let mut timer = IdleTimer::default();
        assert_eq!(timer.observe(0.0, Some(snapshot("a")), false), None);
        assert_eq!(
            timer.observe(0.1, Some(snapshot("a")), true),
            Some(snapshot("a"))
        );
    }

    #[test]
    fn nothing_unsaved_means_nothing_pending() {
        let mut timer = IdleTimer::default();
        timer.observe(0.0, Some(snapshot("a")), false);
        assert_eq!(timer.observe(5.0, None, false), None);
        assert_eq!(timer.due_in(5.0), None);
    }

    #[test]
    fn after_a_reset_the_same_content_is_written_again() {
        let mut timer = IdleTimer::default();
        timer.observe(0.0, Some(snapshot("a")), true);
        timer.reset();
        assert_eq!(
            timer.observe(1.0, Some(snapshot("a")), true),
            Some(snapshot("a"))
        );
    }
}
