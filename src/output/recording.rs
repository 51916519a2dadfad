//! A writer that keeps its first I/O error, for streams handed to serializers (csv and
//! serde_json wrap an I/O error in their own, or keep only its kind): the writers of this
//! module report the error itself, with their flag and path.

use std::io::{self, Write};

pub(crate) struct Recording<W: Write> {
    out: W,
    pub(crate) failed: Option<io::Error>,
}

impl<W: Write> Recording<W> {
    pub(crate) fn new(out: W) -> Self {
        Recording { out, failed: None }
    }

    pub(crate) fn into_inner(self) -> W {
        self.out
    }

    fn keep(&mut self, e: io::Error) -> io::Error {
        let copy = io::Error::new(e.kind(), e.to_string());
        self.failed.get_or_insert(e);
        copy
    }
}

impl<W: Write> Write for Recording<W> {
    fn write(&mut self, buf: &[u8]) -> io::Result<usize> {
        self.out.write(buf).map_err(|e| self.keep(e))
    }
    fn flush(&mut self) -> io::Result<()> {
        self.out.flush().map_err(|e| self.keep(e))
    }
}
