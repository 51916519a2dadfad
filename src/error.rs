//! Exit statuses: 2 for bad input or an I/O failure, 1 for a check that ran and failed.

/// A check that ran to the end and found a difference (exit status 1).
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct CheckFailed(pub String);

/// The process exit status for an error.
pub fn exit_code(e: &anyhow::Error) -> u8 {
    if e.downcast_ref::<CheckFailed>().is_some() {
        1
    } else {
        2
    }
}
