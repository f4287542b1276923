//! Where the entries of a scenario are in its text, so that an error found while building
//! (an unknown name, a broken rule) says `file:line:column` like a parse error does, and
//! the decoding of a file's bytes as UTF-8 with the place of the first invalid byte.

use toml::de::DeTable;
use toml::Spanned;

use crate::error::{Error, Result};

/// The entries of one scenario text (a second, span-keeping parse of it).
pub(super) struct Locator<'a> {
    text: &'a str,
    root: Option<Spanned<DeTable<'a>>>,
}

impl<'a> Locator<'a> {
    /// The entries of `text` (which has parsed as a scenario already; if it somehow does not
    /// parse here, nothing is located and errors keep line 0).
    pub(super) fn new(text: &'a str) -> Self {
        Self {
            text,
            root: DeTable::parse(text).ok(),
        }
    }

    /// The 1-based line and column of the value at `path`: dotted keys with indices, e.g.
    /// `bodies[1].points[0]` (its `[[bodies.points]]` header, or the `{` of an inline
    /// table), `simulation.step` (the value) or `recording.variables[2]`. `None` when it is
    /// not in the text (a default).
    pub(super) fn entry(&self, path: &str) -> Option<(usize, usize)> {
        let mut table: Option<&DeTable<'a>> = Some(self.root.as_ref()?.get_ref());
        let mut start = None;
        for segment in path.split('.') {
            let (key, indices) = match segment.find('[') {
                Some(k) => (&segment[..k], &segment[k..]),
                None => (segment, ""),
            };
            let mut value = table?.get(key)?;
            for index in indices.split('[').skip(1) {
                let index: usize = index.strip_suffix(']')?.parse().ok()?;
                value = value.get_ref().as_array()?.get(index)?;
            }
            start = Some(value.span().start);
            table = value.get_ref().as_table();
        }
        start.map(|offset| line_column(self.text, offset))
    }

    /// `error` with the place of `path` ([`Self::entry`]) when it is a scenario error
    /// without one.
    pub(super) fn locate(&self, error: Error, path: &str) -> Error {
        match error {
            Error::Scenario {
                file,
                line: 0,
                column: 0,
                message,
            } => {
                let (line, column) = self.entry(path).unwrap_or((0, 0));
                Error::Scenario {
                    file,
                    line,
                    column,
                    message,
                }
            }
            other => other,
        }
    }

    /// The 1-based line of `path` (0 when not found).
    pub(super) fn line(&self, path: &str) -> usize {
        self.entry(path).map_or(0, |(line, _)| line)
    }
}

/// 1-based line and column (in characters) of a byte offset.
pub(super) fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}

/// The bytes of a scenario file as text: an [`Error::Scenario`] located at the first byte
/// that is not valid UTF-8 (line, column in characters, and its byte offset in the message)
/// otherwise.
pub fn decode<'b>(bytes: &'b [u8], source: &str) -> Result<&'b str> {
    std::str::from_utf8(bytes).map_err(|e| {
        let offset = e.valid_up_to();
        // Everything before the first invalid byte is valid UTF-8.
        let valid = std::str::from_utf8(&bytes[..offset]).unwrap_or_default();
        let (line, column) = line_column(valid, offset);
        let byte = bytes.get(offset).copied().unwrap_or_default();
        let what = match e.error_len() {
            Some(_) => "is not valid UTF-8",
            None => "starts a UTF-8 sequence that the file ends in the middle of",
        };
        Error::Scenario {
            file: source.into(),
            line,
            column,
            message: format!(
                "byte 0x{byte:02X} at byte offset {offset} {what}: a scenario file must be UTF-8 text"
            ),
        }
    })
}

/// Reads the scenario file `path` as UTF-8 text ([`decode`]); `source` names it in errors.
pub fn read_file(path: &std::path::Path, source: &str) -> Result<String> {
    let bytes = std::fs::read(path).map_err(|e| Error::Scenario {
        file: source.into(),
        line: 0,
        column: 0,
        message: format!("cannot read the file: {e}"),
    })?;
    decode(&bytes, source).map(str::to_owned)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries_of_arrays_of_tables_and_inline_arrays_are_found() {
        let text = "[simulation]\nduration = 1.0\n\n[[events]]\ntime = 1.0\n\n[[events]]\ntime = 2.0\n\
                    [[bodies]]\nname = 'a'\n  [[bodies.points]]\n  name = 'p'\n  [[bodies.points]]\n  name = 'q'\n\
                    [recording]\nvariables = ['x']\n";
        let l = Locator::new(text);
        assert_eq!(l.entry("events[0]"), Some((4, 1)));
        assert_eq!(l.entry("events[1]"), Some((7, 1)));
        assert_eq!(l.entry("events[2]"), None);
        assert_eq!(l.entry("bodies[0].points[1]"), Some((13, 3)));
        assert_eq!(l.entry("simulation.duration"), Some((2, 12)));
        assert_eq!(l.entry("simulation.step"), None);
        assert_eq!(l.entry("recording.variables[0]"), Some((16, 14)));
        assert_eq!(l.entry("simulation[0]"), None);
        let inline = "triggers = [\n  { name = 'a' },\n  { name = 'b' },\n]\n";
        assert_eq!(Locator::new(inline).line("triggers[1]"), 3);
        assert_eq!(Locator::new("not toml [").line("triggers[1]"), 0);
    }

    #[test]
    fn item10_invalid_utf8_is_located_at_its_first_byte() {
        let bytes = b"[simulation]\nduration = 1.0\n# caf\xe9\nstep = 0.1\n";
        let err = decode(bytes, "bad.toml").unwrap_err();
        let Error::Scenario {
            file,
            line,
            column,
            message,
        } = &err
        else {
            panic!("{err:?}")
        };
        assert_eq!((file.as_str(), *line, *column), ("bad.toml", 3, 6), "{message}");
        assert!(
            message.contains("0xE9") && message.contains("byte offset 33"),
            "{message}"
        );
        assert!(err.to_string().starts_with("bad.toml:3:6: byte 0xE9"), "{err}");
        // Multi-byte characters before it count as one column each.
        let err = decode(
            "é = 1\n\u{1F680}x"
                .as_bytes()
                .iter()
                .copied()
                .chain([0xFF])
                .collect::<Vec<_>>()
                .as_slice(),
            "s",
        )
        .unwrap_err();
        assert!(
            err.to_string().starts_with("s:2:3: byte 0xFF at byte offset 12"),
            "{err}"
        );
        // A sequence cut off by the end of the file.
        let err = decode(b"a = 1\n\xe2\x82", "s").unwrap_err();
        assert!(
            err.to_string()
                .starts_with("s:2:1: byte 0xE2 at byte offset 6 starts"),
            "{err}"
        );
        assert_eq!(decode(b"a = 1\n", "s").unwrap(), "a = 1\n");
    }
}
