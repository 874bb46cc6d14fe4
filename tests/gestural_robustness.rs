//! Mutated real signs: the gestural reader never panics, whatever it reads (errors or not)
//! writes back to a sign that reads the same, and performs on both avatars without a panic
//! or a NaN.

mod perform_support;

use proptest::prelude::*;
use signloom::avatar::Avatar;
use signloom::sigml::gestural::{read_sign, write_sign};
use signloom::sigml::tree::{self, Attribute, Element, Node};
use signloom::synth::perform::{PerformOptions, Performer, SignInput};
use std::path::PathBuf;
use std::sync::OnceLock;

/// Attribute values real files and typos produce, mixed into mutations.
const ODD_VALUES: &[&str] = &[
    "",
    "uuo",
    "oi",
    "true",
    "false",
    "0.50.50.5",
    "9",
    "x",
    "-1",
    "NaN",
    "1e400",
];

fn corpus() -> &'static [Element] {
    static SIGNS: OnceLock<Vec<Element>> = OnceLock::new();
    SIGNS.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/corpora/ngt-gestural");
        let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == "sigml"))
            .collect();
        files.sort();
        files
            .iter()
            .step_by(20)
            .map(|path| {
                let document = tree::read(&std::fs::read_to_string(path).unwrap()).unwrap();
                document.root.element("hamgestural_sign").unwrap().clone()
            })
            .collect()
    })
}

/// Applies `choice` to the `target`-th element of the tree (depth first): change an attribute
/// value, drop an attribute, drop a child, or rename the element.
fn mutate(element: &mut Element, target: &mut usize, choice: u8, pick: usize) {
    if *target == 0 {
        match choice % 4 {
            0 if !element.attributes.is_empty() => {
                let index = pick % element.attributes.len();
                element.attributes[index].value = ODD_VALUES[pick % ODD_VALUES.len()].to_string();
            }
            1 if !element.attributes.is_empty() => {
                element.attributes.remove(pick % element.attributes.len());
            }
            2 if !element.children.is_empty() => {
                element.children.remove(pick % element.children.len());
            }
            _ => {
                element.attributes.push(Attribute {
                    name: "mystery".into(),
                    value: ODD_VALUES[pick % ODD_VALUES.len()].into(),
                });
                if pick.is_multiple_of(3) {
                    element.name =
                        ["nomotion", "handconfig", "par_motion", "bogus"][pick % 4].into();
                }
            }
        }
        *target = usize::MAX;
        return;
    }
    *target -= 1;
    for child in &mut element.children {
        if let Node::Element(child) = child {
            mutate(child, target, choice, pick);
            if *target == usize::MAX {
                return;
            }
        }
    }
}

/// A real sign with one to three mutations.
fn mutated_sign() -> impl Strategy<Value = Element> {
    (
        0usize..1000,
        proptest::collection::vec((0usize..40, any::<u8>(), any::<usize>()), 1..4),
    )
        .prop_map(|(sign, mutations)| {
            let signs = corpus();
            let mut element = signs[sign % signs.len()].clone();
            for (target, choice, pick) in mutations {
                let mut target = target;
                mutate(&mut element, &mut target, choice, pick);
            }
            element
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]
    #[test]
    fn mutated_signs_read_without_panic_and_round_trip(element in mutated_sign()) {
        let (spec, _) = read_sign(&element);
        let (again, _) = read_sign(&write_sign(&spec));
        prop_assert_eq!(again, spec);
    }

    #[test]
    fn mutated_signs_perform_without_panic_or_nan(element in mutated_sign()) {
        let (spec, _) = read_sign(&element);
        for avatar in avatars() {
            let mut performer = Performer::new(avatar).expect("built-in avatars perform");
            let animation = performer.perform(
                &[SignInput::unlocated(spec.clone())],
                &PerformOptions::default(),
            );
            prop_assert!(animation.duration().is_finite());
            let problem = perform_support::non_finite(&animation);
            prop_assert!(problem.is_none(), "{problem:?}");
        }
    }
}

fn avatars() -> &'static [Avatar] {
    static AVATARS: OnceLock<Vec<Avatar>> = OnceLock::new();
    AVATARS.get_or_init(perform_support::avatars)
}
