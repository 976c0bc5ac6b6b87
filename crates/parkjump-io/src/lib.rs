#![doc = include_str!("../README.md")]
#![warn(missing_docs)]

mod error;
mod rows;
mod sheet;
mod text;
mod units;
mod write;

use std::path::Path;

pub use error::ReadError;
pub use rows::Rows;
pub use text::parse_text;
pub use units::{Layout, ParseLayoutError, ParseUnitsError, Units, METRES_PER_FOOT};
pub use write::{csv_number, write_csv, write_csv_text, OutputSet, WriteError};

/// Reads a survey file into rows.
///
/// A path ending in `.xlsx`, `.xlsm`, `.xlsb`, `.xls` or `.ods` (any case) is
/// read as a spreadsheet: its first worksheet, with the rules of
/// [`parse_text`] (header detection, blank rows skipped, first two columns of
/// the used range), number cells or numeric text cells, and row and column
/// numbers as the spreadsheet shows them (row 1 is the sheet's first row,
/// column A is 1, whatever the offset of the used range). Any other path is
/// read as text (UTF-8 with or without BOM, UTF-16 with BOM, else Latin-1)
/// and given to [`parse_text`].
///
/// # Errors
///
/// [`ReadError::Io`] if the file cannot be read, [`ReadError::Sheet`] if a
/// spreadsheet cannot be opened, and otherwise the errors of [`parse_text`].
pub fn read_file(path: &Path, layout: Layout, units: Units) -> Result<Rows, ReadError> {
    let bytes = read_bytes(path)?;
    if sheet::is_spreadsheet(path) {
        sheet::parse_sheet(bytes, layout, units)
    } else {
        parse_text(&text::decode(&bytes), layout, units)
    }
}

/// Largest input file read, bytes (200 MB): a survey of a 1 km run every
/// centimetre is about 3 MB of text, so 200 MB leaves room for any real file
/// while refusing a runaway one before it is read into memory.
pub const MAX_INPUT_BYTES: u64 = 200_000_000;

/// Largest magnitude of a survey value (a coordinate, distance or angle), in
/// the file's own unit: 10⁸ is 100 000 km, beyond any easting or northing
/// (UTM northings stay under 10⁷ m), so a larger value is a wrong file or
/// column, and spans of 10³⁰⁸ would overflow every row count and integration.
pub const MAX_SURVEY_VALUE: f64 = 1e8;

/// Reads a whole input file, refusing what is not a regular file (checked
/// without opening it, so a FIFO with no writer cannot block) and anything
/// larger than [`MAX_INPUT_BYTES`] (checked before reading, and again while
/// reading in case the file grows).
///
/// # Errors
/// [`ReadError::NotAFile`], [`ReadError::TooLarge`] or [`ReadError::Io`].
pub fn read_bytes(path: &Path) -> Result<Vec<u8>, ReadError> {
    use std::io::Read as _;
    let io = |e: std::io::Error| ReadError::Io { path: path.to_owned(), message: e.to_string() };
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        let kind = if meta.is_dir() { "a directory" } else { special_kind(&meta) };
        return Err(ReadError::NotAFile { path: path.to_owned(), kind });
    }
    let too_large = |size: u64| ReadError::TooLarge {
        path: path.to_owned(),
        size_mb: size as f64 / 1e6,
        limit_mb: MAX_INPUT_BYTES / 1_000_000,
    };
    if meta.len() > MAX_INPUT_BYTES {
        return Err(too_large(meta.len()));
    }
    let mut bytes = Vec::with_capacity(meta.len() as usize);
    std::fs::File::open(path).map_err(io)?.take(MAX_INPUT_BYTES + 1).read_to_end(&mut bytes).map_err(io)?;
    if bytes.len() as u64 > MAX_INPUT_BYTES {
        return Err(too_large(bytes.len() as u64));
    }
    Ok(bytes)
}

/// Reads a whole UTF-8 text input file (a TOML spec) with the checks of [`read_bytes`].
///
/// # Errors
/// Those of [`read_bytes`], or [`ReadError::Io`] for text that is not UTF-8.
pub fn read_text(path: &Path) -> Result<String, ReadError> {
    String::from_utf8(read_bytes(path)?)
        .map_err(|e| ReadError::Io { path: path.to_owned(), message: format!("not UTF-8 text ({e})") })
}

fn special_kind(meta: &std::fs::Metadata) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        let t = meta.file_type();
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    let _ = meta;
    "a special file"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn missing_file_is_an_io_error_naming_the_path() {
        let path = Path::new("/definitely/not/here/survey.csv");
        let err = read_file(path, Layout::Xy, Units::Metres).unwrap_err();
        assert!(matches!(&err, ReadError::Io { path: p, .. } if p == path), "{err:?}");
        assert!(err.to_string().starts_with("cannot read '/definitely/not/here/survey.csv': "));
    }

    #[test]
    fn special_files_are_refused_without_blocking() {
        let dir = std::env::temp_dir();
        assert!(matches!(
            read_file(&dir, Layout::Xy, Units::Metres),
            Err(ReadError::NotAFile { kind: "a directory", .. })
        ));
        #[cfg(unix)]
        {
            let e = read_file(Path::new("/dev/zero"), Layout::Xy, Units::Metres).unwrap_err();
            assert!(matches!(e, ReadError::NotAFile { kind: "a device", .. }), "{e}");
            let fifo = dir.join(format!("parkjump-io-{}-fifo", std::process::id()));
            let _ = std::fs::remove_file(&fifo);
            // The mkfifo(1) tool, not the C call: the workspace forbids `unsafe`.
            assert!(std::process::Command::new("mkfifo").arg(&fifo).status().unwrap().success());
            let e = read_file(&fifo, Layout::Xy, Units::Metres).unwrap_err();
            let _ = std::fs::remove_file(&fifo);
            assert!(matches!(e, ReadError::NotAFile { kind: "a FIFO", .. }), "{e}");
        }
    }

    #[test]
    fn a_file_over_the_cap_is_refused_before_reading() {
        let path = std::env::temp_dir().join(format!("parkjump-io-{}-big.csv", std::process::id()));
        let f = std::fs::File::create(&path).unwrap();
        f.set_len(MAX_INPUT_BYTES + 1).unwrap(); // sparse: no disk used
        let e = read_file(&path, Layout::Xy, Units::Metres).unwrap_err();
        let _ = std::fs::remove_file(&path);
        assert!(matches!(e, ReadError::TooLarge { limit_mb: 200, .. }), "{e}");
        assert!(e.to_string().contains("200 MB"), "{e}");
    }

    #[test]
    fn text_file_in_latin1_with_crlf() {
        let path = std::env::temp_dir().join(format!("parkjump-io-{}-latin1.txt", std::process::id()));
        std::fs::write(&path, b"distance;angle (\xB0)\r\n0;-10\r\n2,5;-9\r\n").unwrap();
        let rows = read_file(&path, Layout::DistanceAngle, Units::Metres);
        let _ = std::fs::remove_file(&path);
        let rows = rows.unwrap();
        assert_eq!(rows.header, Some(("distance".into(), "angle (°)".into())));
        assert_eq!(rows.values, vec![(0.0, -10.0), (2.5, -9.0)]);
    }
}
