//! Bounded reads of the inputs read whole: the periodic-cell sidecar of the
//! DEM reader ([`crate::dem::CellVectors::from_json`]) and the load paths
//! ([`crate::driver::LoadPath::from_toml`], `mohr drive`'s file). An endless
//! input (`/dev/zero`, a pipe that never closes) is refused once it passes
//! [`MAX_FILE`] bytes instead of growing a buffer until memory runs out.
//!
//! The inputs streamed line by line (the DEM contact and positions CSV) have
//! their own cap on the length of one line, in `dem`'s reader.
//!
//! ```
//! use mohr_core::input::{read_capped, InputError, MAX_FILE};
//! let endless = std::io::repeat(b' ');
//! let e = read_capped(endless, "/dev/zero", MAX_FILE).unwrap_err();
//! assert!(matches!(e, InputError::TooLarge { read, .. } if read == MAX_FILE + 1));
//! ```

use std::fs::File;
use std::io::Read;
use std::path::Path;
use thiserror::Error;

/// The largest input read whole, in bytes: 16 MiB (16 777 216 bytes). A cell
/// sidecar is some hundred bytes and a load path some hundred bytes a
/// segment, so this holds paths of tens of thousands of segments while the
/// memory of a read stays bounded.
pub const MAX_FILE: u64 = 16 << 20;

/// Why an input could not be read whole.
#[derive(Debug, Error)]
pub enum InputError {
    /// The file could not be opened or read.
    #[error("{file}: cannot read it: {source}; check the path")]
    Io {
        /// The file as named by the user.
        file: String,
        /// What the system said.
        source: std::io::Error,
    },
    /// More than the cap: the read stopped after `read` bytes.
    #[error(
        "{file}: more than {max} bytes (the read stopped after {read}); an input read whole is capped at {max} bytes so that an endless stream cannot exhaust memory: check that the path names the file meant (not a device or a stream), or split the input"
    )]
    TooLarge {
        /// The file as named by the user.
        file: String,
        /// The bytes read before stopping: one more than `max`.
        read: u64,
        /// The cap, [`MAX_FILE`] for [`read_to_string`].
        max: u64,
    },
    /// Bytes that are not UTF-8 text.
    #[error(
        "{file}: byte {offset} is not UTF-8 text; save the file as UTF-8 (TOML and JSON are text)"
    )]
    NotUtf8 {
        /// The file as named by the user.
        file: String,
        /// The 0-based offset of the first byte that is not valid UTF-8.
        offset: usize,
    },
}

/// The whole text of the file at `path`, refused beyond [`MAX_FILE`] bytes.
///
/// # Errors
/// [`InputError`] naming the file: it cannot be read, it is larger than
/// [`MAX_FILE`] (or endless), or it is not UTF-8.
pub fn read_to_string(path: &Path) -> Result<String, InputError> {
    let file = path.display().to_string();
    match File::open(path) {
        Ok(f) => read_capped(f, &file, MAX_FILE),
        Err(source) => Err(InputError::Io { file, source }),
    }
}

/// The whole text of `reader`, called `name` in messages, refused once it
/// passes `max` bytes: at most `max + 1` bytes are ever read.
///
/// # Errors
/// [`InputError`] naming `name`: a read error, more than `max` bytes, or
/// bytes that are not UTF-8.
pub fn read_capped<R: Read>(reader: R, name: &str, max: u64) -> Result<String, InputError> {
    let mut bytes = Vec::new();
    reader
        .take(max.saturating_add(1))
        .read_to_end(&mut bytes)
        .map_err(|source| InputError::Io {
            file: name.to_string(),
            source,
        })?;
    let read = bytes.len() as u64;
    if read > max {
        return Err(InputError::TooLarge {
            file: name.to_string(),
            read,
            max,
        });
    }
    String::from_utf8(bytes).map_err(|e| InputError::NotUtf8 {
        file: name.to_string(),
        offset: e.utf8_error().valid_up_to(),
    })
}

#[cfg(test)]
mod tests {
    use super::{InputError, MAX_FILE, read_capped};

    /// Exactly the cap passes whole; one byte more fails, with the size read.
    #[test]
    fn the_cap_is_inclusive_and_one_byte_more_fails() {
        let at = vec![b' '; MAX_FILE as usize];
        assert_eq!(
            read_capped(&at[..], "at", MAX_FILE)
                .expect("at the cap")
                .len() as u64,
            MAX_FILE
        );
        let over = vec![b' '; MAX_FILE as usize + 1];
        let e = read_capped(&over[..], "over", MAX_FILE).expect_err("over the cap");
        assert_eq!(
            e.to_string(),
            format!(
                "over: more than {MAX_FILE} bytes (the read stopped after {}); an input read whole is capped at {MAX_FILE} bytes so that an endless stream cannot exhaust memory: check that the path names the file meant (not a device or a stream), or split the input",
                MAX_FILE + 1
            )
        );
    }

    /// An endless reader stops after `max + 1` bytes.
    #[test]
    fn an_endless_reader_stops_after_the_cap() {
        let e = read_capped(std::io::repeat(0), "/dev/zero", 1000).expect_err("endless");
        assert!(
            matches!(e, InputError::TooLarge { read: 1001, max: 1000, ref file } if file == "/dev/zero"),
            "{e}"
        );
    }

    /// Bytes that are not UTF-8 are named by their offset.
    #[test]
    fn bytes_that_are_not_utf8_are_named_by_offset() {
        let e = read_capped(&b"ab\xffc"[..], "bin", 10).expect_err("not UTF-8");
        assert_eq!(
            e.to_string(),
            "bin: byte 2 is not UTF-8 text; save the file as UTF-8 (TOML and JSON are text)"
        );
    }
}
