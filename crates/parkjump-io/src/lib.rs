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
pub use write::write_csv;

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
    let bytes = std::fs::read(path).map_err(|e| ReadError::Io { path: path.to_owned(), message: e.to_string() })?;
    if sheet::is_spreadsheet(path) {
        sheet::parse_sheet(bytes, layout, units)
    } else {
        parse_text(&text::decode(&bytes), layout, units)
    }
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
