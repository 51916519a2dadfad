//! How a boolean reads in every output format: `yes` or `no`, and blank where the question was
//! not asked. The domain keeps `bool` and `Option<bool>`; only the exporters' rows spell them,
//! through these functions (also as `#[serde(serialize_with = ...)]`).

use serde::Serializer;
use std::fmt::Display;

/// `yes` or `no`.
pub fn yes_no(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

/// `yes`, `no`, or empty for `None` (e.g. no target was given).
pub fn yes_no_blank(b: Option<bool>) -> &'static str {
    b.map_or("", yes_no)
}

/// `serialize_with` form of [`yes_no`].
pub fn ser_yes_no<S: Serializer>(b: &bool, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(yes_no(*b))
}

/// `serialize_with` form of [`yes_no_blank`].
pub fn ser_yes_no_blank<S: Serializer>(b: &Option<bool>, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_str(yes_no_blank(*b))
}

/// `no` for `None`, else what happened (`sat`, `wrap`): a yes that says which.
pub fn ser_no_or<T: Display, S: Serializer>(v: &Option<T>, s: S) -> Result<S::Ok, S::Error> {
    match v {
        Some(x) => s.collect_str(x),
        None => s.serialize_str("no"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spelled_as_the_outputs_always_have() {
        assert_eq!((yes_no(true), yes_no(false)), ("yes", "no"));
        assert_eq!(yes_no_blank(None), "");
        assert_eq!(yes_no_blank(Some(false)), "no");
    }
}
