//! A cap on the length of one line of a CSV input, so that an endless input
//! without newlines (a stream of zero bytes) is refused with the line it is
//! on instead of growing the record buffer until the allocation fails. The
//! inputs read whole (the cell sidecar, the load paths) have a cap on their
//! size instead, [`crate::input::MAX_FILE`].

use std::io::{self, Read};

/// The longest line accepted, in bytes: 1 MiB, some 2500 times a contact row
/// of 16 full-precision numbers (about 400 bytes).
pub const MAX_LINE: usize = 1 << 20;

/// The error the reader stops with: the 1-based line that exceeds [`MAX_LINE`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("line {line} is longer than {MAX_LINE} bytes")]
pub(crate) struct LineTooLong {
    /// The 1-based line number.
    pub line: u64,
}

/// `inner`, failing with [`LineTooLong`] once a line exceeds [`MAX_LINE`] bytes.
pub(crate) struct LineCap<R> {
    inner: R,
    line: u64,
    run: usize,
}

impl<R> LineCap<R> {
    pub(crate) fn new(inner: R) -> Self {
        Self {
            inner,
            line: 1,
            run: 0,
        }
    }
}

impl<R: Read> Read for LineCap<R> {
    fn read(&mut self, buf: &mut [u8]) -> io::Result<usize> {
        let n = self.inner.read(buf)?;
        for &b in &buf[..n] {
            if b == b'\n' {
                self.line += 1;
                self.run = 0;
            } else {
                self.run += 1;
                if self.run > MAX_LINE {
                    return Err(io::Error::other(LineTooLong { line: self.line }));
                }
            }
        }
        Ok(n)
    }
}

/// The [`LineTooLong`] inside a CSV error, if that is what stopped it.
pub(crate) fn line_too_long(e: &csv::Error) -> Option<LineTooLong> {
    match e.kind() {
        csv::ErrorKind::Io(io) => io.get_ref()?.downcast_ref::<LineTooLong>().copied(),
        _ => None,
    }
}

#[cfg(test)]
mod tests {
    use super::{LineCap, MAX_LINE};
    use std::io::Read;

    /// Lines up to the cap pass whole; the first byte beyond it fails, naming its line.
    #[test]
    fn a_line_beyond_the_cap_fails_with_its_number() {
        let mut ok = vec![b'a'; MAX_LINE];
        ok.push(b'\n');
        let mut out = Vec::new();
        LineCap::new(&ok[..])
            .read_to_end(&mut out)
            .expect("at the cap");
        assert_eq!(out, ok);
        ok.extend(std::iter::repeat_n(0u8, MAX_LINE + 1));
        let e = LineCap::new(&ok[..])
            .read_to_end(&mut Vec::new())
            .expect_err("beyond the cap");
        assert_eq!(
            e.to_string(),
            format!("line 2 is longer than {MAX_LINE} bytes")
        );
    }
}
