//! Spreadsheets (first worksheet) through calamine.

use std::io::Cursor;
use std::path::Path;

use calamine::{open_workbook_auto_from_rs, Data, Reader};

use crate::rows::{rows_from_records, Cell, Record};
use crate::{Layout, ReadError, Rows, Units};

/// Reads the first worksheet of a spreadsheet's bytes with the rules of
/// [`crate::parse_text`]: number cells and numeric text cells (a decimal comma
/// in text is accepted, since a cell has no delimiter to confuse it with)
/// count as numbers; row and column numbers are those the spreadsheet shows
/// (row 1, column A = 1), whatever the offset of the used range.
///
/// A panic inside the spreadsheet reader on a malformed file is caught and
/// reported as [`ReadError::Sheet`], so no input can bring the caller down.
pub(crate) fn parse_sheet(bytes: Vec<u8>, layout: Layout, units: Units) -> Result<Rows, ReadError> {
    std::panic::catch_unwind(move || parse_sheet_inner(bytes, layout, units)).unwrap_or_else(|_| {
        Err(ReadError::Sheet { message: "the file is malformed (the spreadsheet reader gave up)".into() })
    })
}

fn parse_sheet_inner(bytes: Vec<u8>, layout: Layout, units: Units) -> Result<Rows, ReadError> {
    let mut workbook = open_workbook_auto_from_rs(Cursor::new(bytes))
        .map_err(|e| ReadError::Sheet { message: format!("not a workbook calamine can read ({e})") })?;
    let range = workbook
        .worksheet_range_at(0)
        .ok_or_else(|| ReadError::Sheet { message: "the workbook has no worksheet".into() })?
        .map_err(|e| ReadError::Sheet { message: format!("cannot read the first worksheet ({e})") })?;
    let Some((first_row, first_column)) = range.start() else {
        return Err(ReadError::Empty { what: "the first worksheet is empty".into() });
    };
    let records = range.rows().enumerate().map(|(i, cells)| Record {
        row: first_row as usize + i + 1,
        first_column: first_column as usize + 1,
        cells: cells.iter().map(cell).collect(),
    });
    rows_from_records(records, layout, units, true)
}

fn cell(data: &Data) -> Cell {
    match data {
        Data::Int(i) => Cell::Number(*i as f64),
        Data::Float(f) => Cell::Number(*f),
        Data::String(s) => Cell::Text(s.trim().to_owned()),
        Data::Empty => Cell::Text(String::new()),
        Data::Bool(b) => Cell::Invalid(if *b { "TRUE" } else { "FALSE" }.into()),
        // A date is stored as a serial number; taking it for a length would
        // hide a formatting mistake in the survey sheet.
        Data::DateTime(d) => Cell::Invalid(format!("{d} (a date/time cell)")),
        Data::DateTimeIso(s) | Data::DurationIso(s) => Cell::Invalid(s.clone()),
        Data::Error(e) => Cell::Invalid(e.to_string()),
    }
}

/// Whether a path's extension names a spreadsheet calamine reads.
pub(crate) fn is_spreadsheet(path: &Path) -> bool {
    path.extension()
        .and_then(|e| e.to_str())
        .map(|e| e.to_ascii_lowercase())
        .is_some_and(|e| matches!(e.as_str(), "xlsx" | "xlsm" | "xlsb" | "xls" | "ods"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    use rust_xlsxwriter::{Workbook, XlsxError};

    /// A unique path in the system temp dir; removed on drop.
    struct TempFile(PathBuf);

    impl TempFile {
        fn new(name: &str) -> Self {
            use std::sync::atomic::{AtomicUsize, Ordering};
            static COUNTER: AtomicUsize = AtomicUsize::new(0);
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let nanos = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
            TempFile(std::env::temp_dir().join(format!("parkjump-io-{}-{nanos}-{n}-{name}", std::process::id())))
        }
    }

    impl Drop for TempFile {
        fn drop(&mut self) {
            let _ = std::fs::remove_file(&self.0);
        }
    }

    /// Writes a workbook whose first sheet is filled by `fill`.
    fn workbook(name: &str, fill: impl FnOnce(&mut rust_xlsxwriter::Worksheet) -> Result<(), XlsxError>) -> TempFile {
        let file = TempFile::new(name);
        let mut wb = Workbook::new();
        fill(wb.add_worksheet()).expect("fill worksheet");
        // A second sheet that must be ignored.
        wb.add_worksheet().write_string(0, 0, "not this one").expect("write second sheet");
        wb.save(&file.0).expect("save workbook");
        file
    }

    fn read(file: &TempFile, layout: Layout, units: Units) -> Result<Rows, ReadError> {
        crate::read_file(&file.0, layout, units)
    }

    #[test]
    fn header_numbers_and_numeric_strings() {
        let file = workbook("basic.xlsx", |ws| {
            ws.write_string(0, 0, "x (m)")?;
            ws.write_string(0, 1, "y (m)")?;
            ws.write_number(1, 0, 0.0)?;
            ws.write_number(1, 1, 2.5)?;
            // Row 3 left empty: skipped, still counted.
            ws.write_string(3, 0, " 1,5 ")?;
            ws.write_string(3, 1, "-1e-3")?;
            ws.write_string(3, 2, "a note in column C")?;
            Ok(())
        });
        let rows = read(&file, Layout::Xy, Units::Metres).unwrap();
        assert_eq!(rows.header, Some(("x (m)".into(), "y (m)".into())));
        assert_eq!(rows.values, vec![(0.0, 2.5), (1.5, -1e-3)]);
        assert_eq!(rows.source_rows, vec![2, 4]);
    }

    #[test]
    fn offset_range_keeps_excel_row_and_column_numbers() {
        // Data starts at C5 (row index 4, column index 2).
        let file = workbook("offset.xlsx", |ws| {
            ws.write_string(4, 2, "distance")?;
            ws.write_string(4, 3, "angle")?;
            ws.write_number(5, 2, 10.0)?;
            ws.write_number(5, 3, 30.0)?;
            ws.write_number(6, 2, 20.0)?;
            ws.write_string(6, 3, "steep")?;
            Ok(())
        });
        let err = read(&file, Layout::DistanceAngle, Units::Feet).unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 7, column: 4, text: "steep".into() });
        let file = workbook("offset-ok.xlsx", |ws| {
            ws.write_number(4, 2, 10.0)?;
            ws.write_number(4, 3, 30.0)?;
            ws.write_number(7, 2, 20.0)?;
            ws.write_number(7, 3, 25.0)?;
            Ok(())
        });
        let rows = read(&file, Layout::DistanceAngle, Units::Feet).unwrap();
        assert_eq!(rows.header, None);
        assert_eq!(rows.values, vec![(10.0 * 0.3048, 30.0), (20.0 * 0.3048, 25.0)]);
        assert_eq!(rows.source_rows, vec![5, 8]);
    }

    #[test]
    fn bad_cells_are_named() {
        let file = workbook("bad.xlsx", |ws| {
            ws.write_number(0, 0, 0.0)?;
            ws.write_number(0, 1, 1.0)?;
            ws.write_number(1, 0, 1.0)?;
            ws.write_boolean(1, 1, true)?;
            Ok(())
        });
        let err = read(&file, Layout::Xy, Units::Metres).unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 2, column: 2, text: "TRUE".into() });
        let file = workbook("nan.xlsx", |ws| {
            ws.write_number(0, 0, 0.0)?;
            ws.write_string(0, 1, "NaN")?;
            Ok(())
        });
        let err = read(&file, Layout::Xy, Units::Metres).unwrap_err();
        assert!(matches!(err, ReadError::NotFinite { row: 1, column: 2, .. }), "{err:?}");
        let file = workbook("missing.xlsx", |ws| {
            ws.write_number(0, 0, 0.0)?;
            ws.write_number(0, 1, 1.0)?;
            ws.write_number(1, 0, 2.0)?;
            Ok(())
        });
        let err = read(&file, Layout::Xy, Units::Metres).unwrap_err();
        assert_eq!(err, ReadError::EmptyCell { row: 2, column: 2 });
    }

    #[test]
    fn single_column_sheet_is_missing_a_column() {
        let file = workbook("one-column.xlsx", |ws| {
            ws.write_number(0, 0, 0.0)?;
            ws.write_number(1, 0, 1.0)?;
            Ok(())
        });
        let err = read(&file, Layout::Xy, Units::Metres).unwrap_err();
        assert_eq!(err, ReadError::MissingColumn { row: 1, found_columns: 1 });
    }

    #[test]
    fn empty_and_header_only_sheets() {
        let file = workbook("empty.xlsx", |_| Ok(()));
        assert!(matches!(read(&file, Layout::Xy, Units::Metres), Err(ReadError::Empty { .. })));
        let file = workbook("header-only.xlsx", |ws| {
            ws.write_string(0, 0, "x")?;
            ws.write_string(0, 1, "y")?;
            Ok(())
        });
        assert!(matches!(read(&file, Layout::Xy, Units::Metres), Err(ReadError::Empty { .. })));
    }

    #[test]
    fn not_a_workbook_is_a_sheet_error() {
        let file = TempFile::new("garbage.xlsx");
        std::fs::write(&file.0, b"x,y\n0,1\n").unwrap();
        assert!(matches!(read(&file, Layout::Xy, Units::Metres), Err(ReadError::Sheet { .. })));
    }

    #[test]
    fn extension_dispatch_ignores_case() {
        assert!(is_spreadsheet(Path::new("a/survey.XLSX")));
        assert!(is_spreadsheet(Path::new("survey.xlsm")));
        assert!(!is_spreadsheet(Path::new("survey.csv")));
        assert!(!is_spreadsheet(Path::new("xlsx")));
    }
}

#[cfg(test)]
mod fuzz {
    use super::*;

    #[test]
    fn mutated_workbooks_never_panic() {
        let mut wb = rust_xlsxwriter::Workbook::new();
        let ws = wb.add_worksheet();
        for r in 0..20u32 {
            ws.write_number(r, 0, f64::from(r)).unwrap();
            ws.write_string(r, 1, "1,5").unwrap();
        }
        let good = wb.save_to_buffer().unwrap();
        let mut state = 0x2545_F491_4F6C_DD1Du64;
        let mut next = move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            state
        };
        for _ in 0..2_000 {
            let mut bytes = good.clone();
            for _ in 0..1 + next() % 8 {
                let i = (next() % bytes.len() as u64) as usize;
                bytes[i] = next() as u8;
            }
            let _ = parse_sheet(bytes, Layout::Xy, Units::Metres);
        }
    }
}
