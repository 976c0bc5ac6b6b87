//! The one error type of this crate.
//!
//! Every variant that concerns a cell carries the 1-based row and column as a
//! spreadsheet or a text editor shows them, and the offending text, so the
//! message can be shown to a park manager as it is.

use std::path::PathBuf;

use thiserror::Error;

/// Everything that can go wrong while turning a survey file into rows.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ReadError {
    /// The file could not be opened or read.
    #[error("cannot read '{}': {message}", path.display())]
    Io {
        /// The file asked for.
        path: PathBuf,
        /// What the operating system said.
        message: String,
    },
    /// The path is not a regular file (a directory, a FIFO, a device such as
    /// `/dev/zero`): refused without opening it, so nothing blocks or reads
    /// forever.
    #[error("cannot read '{}': it is not a regular file ({kind})", path.display())]
    NotAFile {
        /// The path given.
        path: PathBuf,
        /// What it is instead, in words.
        kind: &'static str,
    },
    /// The file is larger than [`crate::MAX_INPUT_BYTES`].
    #[error("cannot read '{}': it holds {size_mb:.1} MB, more than the {limit_mb} MB limit for an input file", path.display())]
    TooLarge {
        /// The path given.
        path: PathBuf,
        /// Its size, MB (10⁶ bytes).
        size_mb: f64,
        /// The limit, MB.
        limit_mb: u64,
    },
    /// A cell in one of the two used columns is not a number.
    #[error("row {row}, column {column}: '{text}' is not a number")]
    NotANumber {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
        /// 1-based column (A = 1 in a spreadsheet).
        column: usize,
        /// The cell's text, trimmed.
        text: String,
    },
    /// A cell holds NaN or infinity (or a number too large for an `f64`),
    /// which no survey instrument produces.
    #[error("row {row}, column {column}: '{text}' is not a finite number; a survey value must be a measurement")]
    NotFinite {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
        /// 1-based column (A = 1 in a spreadsheet).
        column: usize,
        /// The cell's text, trimmed.
        text: String,
    },
    /// A cell holds a number larger in magnitude than
    /// [`crate::MAX_SURVEY_VALUE`]: no survey spans that (a wrong file or
    /// column), and the spans computed from it would overflow.
    #[error("row {row}, column {column}: '{text}' is beyond ±{limit:e}, larger than any survey; is this the right file and column?")]
    TooFar {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
        /// 1-based column (A = 1 in a spreadsheet).
        column: usize,
        /// The cell's text, trimmed.
        text: String,
        /// The limit, in the file's own unit.
        limit: f64,
    },
    /// One of the two used cells of a data row is empty while the other is not.
    #[error("row {row}, column {column} is empty; every data row needs two values")]
    EmptyCell {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
        /// 1-based column (A = 1 in a spreadsheet) of the empty cell.
        column: usize,
    },
    /// A data row with fewer than two columns.
    #[error("row {row} has {found_columns} column(s); every data row needs two values")]
    MissingColumn {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
        /// How many columns the row has.
        found_columns: usize,
    },
    /// A data row of a [`crate::Layout::Enz`] survey without its third value.
    #[error(
        "row {row} has no elevation (third column); an enz survey needs easting, northing and elevation on every row"
    )]
    MissingElevation {
        /// 1-based row (line in a text file, row in a spreadsheet).
        row: usize,
    },
    /// No data rows at all.
    #[error("no data rows: {what}")]
    Empty {
        /// What was found instead, in words.
        what: String,
    },
    /// The spreadsheet could not be opened or has no usable worksheet.
    #[error("cannot read the spreadsheet: {message}")]
    Sheet {
        /// What went wrong, in words.
        message: String,
    },
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_read_well() {
        let e = ReadError::NotANumber { row: 7, column: 2, text: "abc".into() };
        assert_eq!(e.to_string(), "row 7, column 2: 'abc' is not a number");
        let e = ReadError::MissingColumn { row: 3, found_columns: 1 };
        assert_eq!(e.to_string(), "row 3 has 1 column(s); every data row needs two values");
        let e = ReadError::Io { path: PathBuf::from("survey.csv"), message: "No such file".into() };
        assert_eq!(e.to_string(), "cannot read 'survey.csv': No such file");
    }
}
