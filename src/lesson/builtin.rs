//! The built-in lessons: the files of `lessons/`, compiled in (a test checks that every file
//! there is listed).

use super::Lesson;

/// Each built-in lesson's id and file text, in the order the picker lists them.
pub const FILES: [(&str, &str); 22] = [
    (
        "tracking-epsilons",
        include_str!("../../lessons/tracking-epsilons.json"),
    ),
    (
        "tracking-adaptation",
        include_str!("../../lessons/tracking-adaptation.json"),
    ),
    (
        "tracking-unknown-g",
        include_str!("../../lessons/tracking-unknown-g.json"),
    ),
    (
        "tracking-rbf",
        include_str!("../../lessons/tracking-rbf.json"),
    ),
    (
        "tracking-estimation",
        include_str!("../../lessons/tracking-estimation.json"),
    ),
    (
        "tracking-limited",
        include_str!("../../lessons/tracking-limited.json"),
    ),
    (
        "tracking-convergence",
        include_str!("../../lessons/tracking-convergence.json"),
    ),
    (
        "tracking-step-size",
        include_str!("../../lessons/tracking-step-size.json"),
    ),
    (
        "abs-why-abs",
        include_str!("../../lessons/abs-why-abs.json"),
    ),
    (
        "abs-target-slip",
        include_str!("../../lessons/abs-target-slip.json"),
    ),
    ("abs-delay", include_str!("../../lessons/abs-delay.json")),
    (
        "abs-surface-fit",
        include_str!("../../lessons/abs-surface-fit.json"),
    ),
    (
        "abs-sensors",
        include_str!("../../lessons/abs-sensors.json"),
    ),
    (
        "vss-equivalent-control",
        include_str!("../../lessons/vss-equivalent-control.json"),
    ),
    (
        "vss-gao-band",
        include_str!("../../lessons/vss-gao-band.json"),
    ),
    (
        "vss-sampled-sign",
        include_str!("../../lessons/vss-sampled-sign.json"),
    ),
    (
        "vehicle-understeer",
        include_str!("../../lessons/vehicle-understeer.json"),
    ),
    (
        "vehicle-split-mu",
        include_str!("../../lessons/vehicle-split-mu.json"),
    ),
    (
        "vehicle-split-mu-abs",
        include_str!("../../lessons/vehicle-split-mu-abs.json"),
    ),
    (
        "vehicle-esc",
        include_str!("../../lessons/vehicle-esc.json"),
    ),
    (
        "vehicle-esc-sideslip",
        include_str!("../../lessons/vehicle-esc-sideslip.json"),
    ),
    (
        "vehicle-sine-with-dwell",
        include_str!("../../lessons/vehicle-sine-with-dwell.json"),
    ),
];

/// Every built-in lesson, read but not validated (validating runs every step's preset; the
/// tests do it). A file that does not read is a bug the tests catch; it is left out here
/// rather than stopping the program.
pub fn all() -> Vec<Lesson> {
    FILES
        .iter()
        .filter_map(|(_, text)| {
            let value = crate::shell::json_in::from_text(text).ok()?;
            crate::shell::config::deserialize(value).ok()
        })
        .collect()
}

/// The built-in lesson `id`.
pub fn find(id: &str) -> Option<Lesson> {
    all().into_iter().find(|l| l.id == id)
}
