//! The synthesizer the preview keeps between edits: one [`Performer`] per avatar revision
//! (its rigs and the placer's handshape cache survive from keystroke to keystroke), asked to
//! perform whenever the input changes.

use crate::avatar::Avatar;
use crate::synth::perform::{PerformOptions, Performer, SignInput};
use crate::synth::{Animation, SynthWarning, WarningKind};

/// A performer for the current avatar, rebuilt when the avatar's revision changes.
#[derive(Default)]
pub struct Synthesizer {
    /// The revision the performer was built for, and the performer (or why there is none).
    performer: Option<(u64, Result<Performer, String>)>,
    options: PerformOptions,
}

impl Synthesizer {
    /// Performs `signs` on `avatar` (at `revision`) with the default options: the editor's
    /// 30 fps, ambient motion, right-handed. An avatar that cannot sign gives its rest pose
    /// with the reason as a warning.
    pub fn perform(&mut self, avatar: &Avatar, revision: u64, signs: &[SignInput]) -> Animation {
        if self
            .performer
            .as_ref()
            .is_none_or(|(seen, _)| *seen != revision)
        {
            let performer = Performer::new(avatar).map_err(|error| error.to_string());
            self.performer = Some((revision, performer));
        }
        match self.performer.as_mut().map(|(_, performer)| performer) {
            Some(Ok(performer)) => performer.perform(signs, &self.options),
            Some(Err(reason)) => {
                let mut animation = super::performance::rest_animation(avatar);
                animation.warnings.push(SynthWarning {
                    sign: 0,
                    span: None,
                    time: None,
                    kind: WarningKind::Unsupported,
                    message: format!("this avatar cannot sign: {reason}"),
                });
                animation
            }
            None => super::performance::rest_animation(avatar),
        }
    }
}
