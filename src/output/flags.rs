//! How a boolean reads in every output format: `yes` or `no`, and blank where the question was
//! not asked. The domain keeps `bool` and `Option<bool>`; only the exporters' rows spell them.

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
