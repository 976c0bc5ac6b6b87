//! The rules shared by every source: blank rows, the optional header,
//! numbers, units. Text and spreadsheets only differ in how they produce
//! [`Record`]s.

use crate::{Layout, ReadError, Units};

/// Clean numeric rows read from a survey.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Rows {
    /// The two used columns of each data row, in source order, unsorted.
    /// Lengths are in metres (converted from feet if asked); the angle of
    /// [`Layout::DistanceAngle`] is in degrees, as read.
    pub values: Vec<(f64, f64)>,
    /// For each entry of `values`, the 1-based row (text line, or spreadsheet
    /// row as the spreadsheet shows it) it came from. Use it to map a point
    /// index reported by the library back to the file.
    pub source_rows: Vec<usize>,
    /// The third column of each data row for [`Layout::Enz`] (the
    /// elevation, in metres); empty for the two-column layouts.
    pub third: Vec<f64>,
    /// The header's first two cells (trimmed) if the first non-blank row was
    /// a header; the second is empty if the header had a single cell.
    pub header: Option<(String, String)>,
}

/// One cell as a source produced it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Cell {
    /// A number the source already typed as such (a spreadsheet number cell).
    Number(f64),
    /// Text, already trimmed; empty text is an empty cell.
    Text(String),
    /// Something that is never a number, shown to the user as this text
    /// (a boolean, a date, a spreadsheet error such as `#DIV/0!`).
    Invalid(String),
}

/// Longest cell text quoted back in an error message, characters: enough to
/// recognise any real cell (a date, `#DIV/0!`, a mistyped number).
const QUOTED_CELL_CHARS: usize = 40;

impl Cell {
    fn is_empty(&self) -> bool {
        matches!(self, Cell::Text(t) if t.is_empty())
    }

    /// The cell as quoted back in an error: at most [`QUOTED_CELL_CHARS`]
    /// characters (a file that is not a survey can hold a 5 MB "cell", which
    /// would otherwise be echoed whole), control characters shown as U+FFFD.
    fn display(&self) -> String {
        let full = match self {
            Cell::Number(v) => v.to_string(),
            Cell::Text(t) | Cell::Invalid(t) => t.clone(),
        };
        let n = full.chars().count();
        let shown: String =
            full.chars().take(QUOTED_CELL_CHARS).map(|c| if c.is_control() { '\u{FFFD}' } else { c }).collect();
        if n > QUOTED_CELL_CHARS {
            format!("{shown}… ({n} characters)")
        } else {
            shown
        }
    }
}

/// One source row.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Record {
    /// 1-based row as the user sees it.
    pub row: usize,
    /// 1-based column of `cells[0]` (more than 1 for a spreadsheet whose used
    /// range does not start in column A).
    pub first_column: usize,
    /// The row's cells, all of them (only the first two are used).
    pub cells: Vec<Cell>,
}

/// Parses a number the way a survey writes it: `1e-3`, `+2.5`, `-0.0`, a
/// Unicode minus sign, and, if `decimal_comma`, `1,25` for 1.25 (a single
/// comma and no point). Returns `None` if it is not a number at all, and
/// `Some` of a possibly non-finite value otherwise.
pub(crate) fn parse_number(text: &str, decimal_comma: bool) -> Option<f64> {
    let text = text.trim();
    // Spreadsheets and word processors turn '-' into U+2212 MINUS SIGN.
    let mut owned = text.replace('\u{2212}', "-");
    if decimal_comma && !owned.contains('.') && owned.matches(',').count() == 1 {
        owned = owned.replace(',', ".");
    }
    owned.parse::<f64>().ok()
}

fn is_blank(cell: Option<&Cell>) -> bool {
    cell.is_none() || cell.is_some_and(Cell::is_empty)
}

fn is_number(cell: Option<&Cell>, decimal_comma: bool) -> bool {
    match cell {
        Some(Cell::Number(_)) => true,
        Some(Cell::Text(t)) => parse_number(t, decimal_comma).is_some(),
        Some(Cell::Invalid(_)) | None => false,
    }
}

fn number(cell: &Cell, row: usize, column: usize, decimal_comma: bool) -> Result<f64, ReadError> {
    let value = match cell {
        Cell::Number(v) => Some(*v),
        Cell::Text(t) if t.is_empty() => return Err(ReadError::EmptyCell { row, column }),
        Cell::Text(t) => parse_number(t, decimal_comma),
        Cell::Invalid(_) => None,
    };
    match value {
        Some(v) if v.is_finite() && v.abs() > crate::MAX_SURVEY_VALUE => {
            Err(ReadError::TooFar { row, column, text: cell.display(), limit: crate::MAX_SURVEY_VALUE })
        }
        Some(v) if v.is_finite() => Ok(v),
        Some(_) => Err(ReadError::NotFinite { row, column, text: cell.display() }),
        None => Err(ReadError::NotANumber { row, column, text: cell.display() }),
    }
}

/// Applies the shared rules to a source's records.
///
/// * A record whose first two cells are both empty (or absent) is blank and
///   skipped; its row number is simply never used.
/// * The first non-blank record is a header if neither of its first two cells
///   is a number. If one is a number, it is a data row (so a typo in the
///   first data row is reported, not silently taken for a header).
/// * Every later record must have two numeric, finite cells; further cells
///   are ignored.
/// * Lengths are multiplied by `units.metres_per_unit()`.
pub(crate) fn rows_from_records(
    records: impl IntoIterator<Item = Record>,
    layout: Layout,
    units: Units,
    decimal_comma: bool,
) -> Result<Rows, ReadError> {
    let scale = units.metres_per_unit();
    let second_scale = if layout.second_is_length() { scale } else { 1.0 };
    let mut rows = Rows::default();
    let mut seen_first = false;
    for record in records {
        let first = record.cells.first();
        let second = record.cells.get(1);
        if is_blank(first) && is_blank(second) {
            continue;
        }
        if !seen_first {
            seen_first = true;
            if !is_number(first, decimal_comma) && !is_number(second, decimal_comma) {
                rows.header =
                    Some((first.map(Cell::display).unwrap_or_default(), second.map(Cell::display).unwrap_or_default()));
                continue;
            }
        }
        let (Some(first), Some(second)) = (first, second) else {
            return Err(ReadError::MissingColumn { row: record.row, found_columns: record.cells.len() });
        };
        if layout.columns() == 3 {
            let third = match record.cells.get(2) {
                Some(c) if !c.is_empty() => c,
                _ => return Err(ReadError::MissingElevation { row: record.row }),
            };
            rows.third.push(number(third, record.row, record.first_column + 2, decimal_comma)? * scale);
        }
        let a = number(first, record.row, record.first_column, decimal_comma)?;
        let b = number(second, record.row, record.first_column + 1, decimal_comma)?;
        rows.values.push((a * scale, b * second_scale));
        rows.source_rows.push(record.row);
    }
    if rows.values.is_empty() {
        let what = if rows.header.is_some() {
            "only a header row was found"
        } else {
            "the input is empty, or holds only blank and comment rows"
        };
        return Err(ReadError::Empty { what: what.into() });
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(s: &str) -> Cell {
        Cell::Text(s.into())
    }

    #[test]
    fn numbers_in_survey_spellings() {
        assert_eq!(parse_number("1e-3", false), Some(1e-3));
        assert_eq!(parse_number("+2.5", false), Some(2.5));
        let z = parse_number("-0.0", false).unwrap();
        assert!(z == 0.0 && z.is_sign_negative());
        assert_eq!(parse_number("\u{2212}1.5", false), Some(-1.5));
        assert_eq!(parse_number("1,25", true), Some(1.25));
        assert_eq!(parse_number("1,25", false), None);
        assert_eq!(parse_number("1,2,5", true), None);
        assert_eq!(parse_number("abc", true), None);
        assert!(parse_number("NaN", false).is_some_and(f64::is_nan));
    }

    #[test]
    fn a_huge_cell_is_quoted_short_and_a_huge_value_refused() {
        let long = "1".repeat(5_000_000) + "x";
        let records = vec![Record { row: 2, first_column: 1, cells: vec![text(&long), text("2")] }];
        let err = rows_from_records(records, Layout::Xy, Units::Metres, false).unwrap_err().to_string();
        assert!(err.len() < 120 && err.contains("(5000001 characters)"), "{err}");
        let records = vec![
            Record { row: 1, first_column: 1, cells: vec![text("0"), text("0")] },
            Record { row: 2, first_column: 1, cells: vec![text("1e308"), text("-1")] },
        ];
        let err = rows_from_records(records, Layout::Xy, Units::Metres, false).unwrap_err();
        assert!(matches!(err, ReadError::TooFar { row: 2, column: 1, .. }), "{err:?}");
        assert!(!err.to_string().contains("inf"), "{err}");
        let bell = vec![Record { row: 3, first_column: 1, cells: vec![text("a\u{7}b"), text("2")] }];
        let err = rows_from_records(bell, Layout::Xy, Units::Metres, false).unwrap_err().to_string();
        assert!(!err.contains('\u{7}'), "{err}");
    }

    #[test]
    fn typed_numbers_and_invalid_cells() {
        let records = vec![
            Record { row: 2, first_column: 3, cells: vec![Cell::Number(1.0), text("2")] },
            Record { row: 3, first_column: 3, cells: vec![Cell::Number(1.0), Cell::Invalid("#DIV/0!".into())] },
        ];
        let err = rows_from_records(records, Layout::Xy, Units::Metres, false).unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 3, column: 4, text: "#DIV/0!".into() });
    }

    #[test]
    fn enz_reads_three_lengths_and_names_a_missing_third() {
        let records = vec![
            Record { row: 1, first_column: 1, cells: vec![text("E"), text("N"), text("Z")] },
            Record { row: 2, first_column: 1, cells: vec![text("100"), text("200"), text("30")] },
            Record { row: 3, first_column: 1, cells: vec![text("101"), text("201"), text("29.5")] },
        ];
        let rows = rows_from_records(records.clone(), Layout::Enz, Units::Feet, false).unwrap();
        assert_eq!(rows.values, vec![(100.0 * 0.3048, 200.0 * 0.3048), (101.0 * 0.3048, 201.0 * 0.3048)]);
        assert_eq!(rows.third, vec![30.0 * 0.3048, 29.5 * 0.3048]);
        let mut short = records;
        short[2].cells.pop();
        let err = rows_from_records(short, Layout::Enz, Units::Metres, false).unwrap_err();
        assert_eq!(err, ReadError::MissingElevation { row: 3 });
        assert!(err.to_string().contains("row 3 has no elevation"));
    }

    #[test]
    fn mixed_first_row_is_data_not_header() {
        let records = vec![Record { row: 1, first_column: 1, cells: vec![text("1O"), text("2")] }];
        let err = rows_from_records(records, Layout::Xy, Units::Metres, false).unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 1, column: 1, text: "1O".into() });
    }
}
