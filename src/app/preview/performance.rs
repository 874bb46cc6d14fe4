//! What the preview performs and the animation it shows: the current sign (or a sequence
//! another panel asked for) turned into performer input, re-synthesized whenever that input
//! or the avatar changes — on every edit, with no button — and the last good animation kept
//! while the notation has errors.

use crate::app::session::Session;
use crate::avatar::{Avatar, Pose};
use crate::notation::Severity;
use crate::phonology::SignSpec;
use crate::phonology::lower::sign_spans;
use crate::sigml::SignBody;
use crate::synth::Animation;
use crate::synth::perform::SignInput;

/// What the preview plays.
///
/// The editor starts on [`PreviewSource::CurrentSign`]. A panel that wants several signs
/// performed one after another (the lexicon panel's multi-selection) sets
/// [`EditorApp::set_preview_source`](crate::app::EditorApp::set_preview_source) to a
/// [`PreviewSource::Sequence`]; setting `CurrentSign` again returns to the edited sign.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum PreviewSource {
    /// The sign in the notation field (or, for a read-only gestural entry, its gestural
    /// form), re-performed on every edit.
    #[default]
    CurrentSign,
    /// These signs as (gloss, sign model), performed as one continuous sequence.
    Sequence(Vec<(String, SignSpec)>),
}

/// What the source gives to perform right now.
#[derive(Clone, Debug, PartialEq)]
pub enum Performable {
    /// These signs, in order.
    Signs(Vec<SignInput>),
    /// Nothing: the sign is empty; the avatar stands at rest.
    Nothing,
    /// The notation has this many errors and cannot be performed as it is.
    Errors(usize),
}

/// What `source` asks the preview to perform, given the open session.
pub fn performable(session: &Session, source: &PreviewSource) -> Performable {
    match source {
        PreviewSource::Sequence(signs) if !signs.is_empty() => Performable::Signs(
            signs
                .iter()
                .map(|(gloss, spec)| {
                    SignInput::unlocated(SignSpec {
                        gloss: gloss.clone(),
                        ..spec.clone()
                    })
                })
                .collect(),
        ),
        PreviewSource::Sequence(_) => Performable::Nothing,
        PreviewSource::CurrentSign => current_sign(session),
    }
}

/// The current HamNoSys sign, or — when the session holds no HamNoSys but only kept gestural
/// signs (a read-only gestural lexicon entry, a gestural SiGML file) — those gestural signs.
fn current_sign(session: &Session) -> Performable {
    let doc = session.current();
    if doc.is_empty() {
        let only_placeholder = session.signs().len() == 1;
        let gestural: Vec<SignInput> = session
            .document()
            .signs()
            .filter_map(|sign| match &sign.body {
                SignBody::Gestural(element) => {
                    let (spec, _) = crate::sigml::gestural::read_sign(element);
                    Some(SignInput::unlocated(SignSpec {
                        gloss: sign.gloss().to_owned(),
                        ..spec
                    }))
                }
                _ => None,
            })
            .collect();
        return if only_placeholder && !gestural.is_empty() {
            Performable::Signs(gestural)
        } else {
            Performable::Nothing
        };
    }
    let errors = doc.analysis().count(Severity::Error);
    if errors > 0 {
        return Performable::Errors(errors);
    }
    let analysis = doc.analysis();
    Performable::Signs(vec![SignInput {
        spec: SignSpec {
            gloss: doc.gloss().to_owned(),
            ..analysis.gestural().0.clone()
        },
        // Where each part is in the notation, so synthesis warnings point at symbols.
        spans: analysis.parsed().signs.iter().map(sign_spans).collect(),
    }])
}

/// Whether the animation shown is the current input's.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Freshness {
    /// It performs the current input.
    Current,
    /// The input is empty: the rest pose.
    Rest,
    /// The notation has errors (this many): the animation is the last one of this sign
    /// that could be performed.
    Stale(usize),
    /// The notation has errors (this many) and nothing of this sign could be performed yet:
    /// the rest pose.
    Unperformable(usize),
}

/// The animation the preview shows and what it was made from.
pub struct Performance {
    animation: Animation,
    performed: Option<Vec<SignInput>>,
    avatar_revision: Option<u64>,
    freshness: Freshness,
    generation: u64,
}

impl Performance {
    /// The rest pose of `avatar`, before anything is performed.
    pub fn new(avatar: &Avatar) -> Performance {
        Performance {
            animation: rest_animation(avatar),
            performed: None,
            avatar_revision: None,
            freshness: Freshness::Rest,
            generation: 0,
        }
    }

    /// The animation to show.
    pub fn animation(&self) -> &Animation {
        &self.animation
    }

    /// Whether [`Performance::animation`] is the current input's (or a stale one's, or rest).
    pub fn freshness(&self) -> Freshness {
        self.freshness
    }

    /// Bumps whenever the animation is replaced (caches of derived drawings compare it).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// Re-synthesizes with `perform` (the synthesizer: signs on an avatar → animation) when the input or the avatar (its `revision`) changed
    /// since the last call; keeps the last good input (performed again on a changed avatar)
    /// while the notation has errors, and shows the rest pose for an empty input. Returns
    /// true when the animation was replaced.
    pub fn update(
        &mut self,
        avatar: &Avatar,
        revision: u64,
        input: Performable,
        perform: impl FnOnce(&Avatar, &[SignInput]) -> Animation,
    ) -> bool {
        let avatar_changed = self.avatar_revision != Some(revision);
        self.avatar_revision = Some(revision);
        let (wanted, freshness) = match &input {
            Performable::Signs(signs) => (Some(signs.as_slice()), Freshness::Current),
            Performable::Nothing => (None, Freshness::Rest),
            Performable::Errors(count) => match self.performed.as_deref() {
                Some(signs) => (Some(signs), Freshness::Stale(*count)),
                None => (None, Freshness::Unperformable(*count)),
            },
        };
        self.freshness = freshness;
        if !avatar_changed && wanted == self.performed.as_deref() {
            return false;
        }
        self.animation = match wanted {
            Some(signs) => perform(avatar, signs),
            None => rest_animation(avatar),
        };
        self.generation += 1;
        match input {
            Performable::Signs(signs) => self.performed = Some(signs),
            Performable::Nothing => self.performed = None,
            Performable::Errors(_) => {}
        }
        true
    }

    /// Forgets what was performed (another sign is being edited now): the avatar stands at
    /// rest until the new sign can be performed, instead of showing the old sign as its
    /// "last good version".
    pub fn forget(&mut self, avatar: &Avatar) {
        if self.performed.take().is_some() {
            self.animation = rest_animation(avatar);
            self.generation += 1;
        }
    }
}

/// The avatar standing at rest: one frame (nothing to perform, or nothing performable).
pub fn rest_animation(avatar: &Avatar) -> Animation {
    // The performer's usual rate, so frame stepping behaves the same on it.
    Animation::new(
        crate::synth::perform::options::DEFAULT_FPS,
        vec![Pose::rest(&avatar.skeleton)],
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::avatar::default_avatar;
    use crate::synth::SignTiming;

    /// A stand-in performer: one frame per sign model field touched, so a different sign
    /// gives a different duration, with one timing per sign.
    fn counting_performer(avatar: &Avatar, signs: &[SignInput]) -> Animation {
        let frames = 1 + signs.len() * 10 + signs.iter().map(|s| s.spec.gloss.len()).sum::<usize>();
        let mut animation = Animation::new(10.0, vec![Pose::rest(&avatar.skeleton); frames]);
        for (index, sign) in signs.iter().enumerate() {
            animation.signs.push(SignTiming {
                index,
                gloss: sign.spec.gloss.clone(),
                start: index as f32,
                end: index as f32 + 0.9,
            });
        }
        animation
    }

    fn session(text: &str) -> Session {
        Session::from_text(text, None)
    }

    #[test]
    fn an_edit_re_performs_and_an_error_keeps_the_last_good_animation() {
        let avatar = default_avatar();
        let mut performance = Performance::new(&avatar);
        let mut session = session("A\thamflathand,hamextfingeru,hampalml,hamchest\n");
        let input = performable(&session, &PreviewSource::CurrentSign);
        assert!(performance.update(&avatar, 0, input.clone(), counting_performer));
        assert_eq!(performance.freshness(), Freshness::Current);
        let first = performance.generation();
        assert!(!performance.update(&avatar, 0, input, counting_performer));
        assert_eq!(
            performance.generation(),
            first,
            "same input: no re-synthesis"
        );

        session.current_mut().set_gloss("LONGER");
        let input = performable(&session, &PreviewSource::CurrentSign);
        assert!(performance.update(&avatar, 0, input, counting_performer));
        assert_eq!(performance.animation().signs[0].gloss, "LONGER");
        let good = performance.animation().duration();

        session.current_mut().replace_selection("x");
        let input = performable(&session, &PreviewSource::CurrentSign);
        assert!(matches!(input, Performable::Errors(n) if n > 0));
        performance.update(&avatar, 0, input, counting_performer);
        assert!(matches!(performance.freshness(), Freshness::Stale(_)));
        assert_eq!(performance.animation().duration(), good);
    }

    #[test]
    fn another_signs_errors_do_not_show_the_previous_sign() {
        let avatar = default_avatar();
        let mut performance = Performance::new(&avatar);
        let good = session("A\thamflathand,hamextfingeru,hampalml,hamchest\n");
        let input = performable(&good, &PreviewSource::CurrentSign);
        performance.update(&avatar, 0, input, counting_performer);
        assert!(performance.animation().frames().len() > 1);
        performance.forget(&avatar);
        let broken = session("B\thamflathand,hamextfingeru,hamchest\n");
        let input = performable(&broken, &PreviewSource::CurrentSign);
        performance.update(&avatar, 0, input, counting_performer);
        assert_eq!(performance.freshness(), Freshness::Unperformable(1));
        assert_eq!(performance.animation().frames().len(), 1, "the rest pose");
    }

    #[test]
    fn a_new_avatar_revision_re_performs_the_same_input() {
        let avatar = default_avatar();
        let mut performance = Performance::new(&avatar);
        let session = session("A\thamflathand,hamextfingeru,hampalml,hamchest\n");
        let input = performable(&session, &PreviewSource::CurrentSign);
        performance.update(&avatar, 0, input.clone(), counting_performer);
        let before = performance.generation();
        assert!(performance.update(&avatar, 1, input, counting_performer));
        assert!(performance.generation() > before);
    }

    #[test]
    fn an_empty_sign_stands_at_rest_and_a_sequence_is_performed_in_order() {
        let avatar = default_avatar();
        let mut performance = Performance::new(&avatar);
        let session = Session::new();
        assert_eq!(
            performable(&session, &PreviewSource::CurrentSign),
            Performable::Nothing
        );
        let spec = |gloss: &str| SignSpec {
            gloss: gloss.to_owned(),
            ..SignSpec::default()
        };
        let sequence = PreviewSource::Sequence(vec![
            ("ONE".to_owned(), spec("ONE")),
            ("TWO".to_owned(), spec("TWO")),
        ]);
        let input = performable(&session, &sequence);
        performance.update(&avatar, 0, input, counting_performer);
        let glosses: Vec<&str> = performance
            .animation()
            .signs
            .iter()
            .map(|s| s.gloss.as_str())
            .collect();
        assert_eq!(glosses, ["ONE", "TWO"]);
        performance.update(&avatar, 0, Performable::Nothing, counting_performer);
        assert_eq!(performance.freshness(), Freshness::Rest);
        assert_eq!(performance.animation().frames().len(), 1);
    }

    #[test]
    fn a_gestural_only_document_performs_its_gestural_signs() {
        let sigml = r#"<sigml><hamgestural_sign gloss="HELLO"><sign_manual>
            <handconfig handshape="flat"/></sign_manual></hamgestural_sign></sigml>"#;
        let session = Session::from_sigml(sigml, None).unwrap();
        match performable(&session, &PreviewSource::CurrentSign) {
            Performable::Signs(signs) => {
                assert_eq!(signs.len(), 1);
                assert_eq!(signs[0].spec.gloss, "HELLO");
                assert!(signs[0].spans.is_empty(), "no notation behind it");
                assert!(signs[0].spec.manual.is_some());
            }
            other => panic!("expected the gestural sign, got {other:?}"),
        }
    }
}
