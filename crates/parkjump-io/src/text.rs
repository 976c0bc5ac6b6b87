//! CSV-like text: line splitting, delimiter detection, cell splitting.

use crate::rows::{rows_from_records, Cell, Record};
use crate::{Layout, ReadError, Rows, Units};

/// How the cells of a line are separated.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Delimiter {
    /// `,`
    Comma,
    /// `;` (numbers may use a decimal comma)
    Semicolon,
    /// tab (numbers may use a decimal comma)
    Tab,
    /// one or more spaces or tabs
    Whitespace,
}

impl Delimiter {
    /// The character, for the single-character delimiters.
    fn char(self) -> Option<char> {
        match self {
            Delimiter::Comma => Some(','),
            Delimiter::Semicolon => Some(';'),
            Delimiter::Tab => Some('\t'),
            Delimiter::Whitespace => None,
        }
    }

    /// A comma inside a cell can only be a decimal comma when the comma is
    /// not the delimiter and cannot be mistaken for one.
    fn allows_decimal_comma(self) -> bool {
        matches!(self, Delimiter::Semicolon | Delimiter::Tab)
    }
}

/// Parses CSV-like text into rows.
///
/// The rules, in the order they apply:
///
/// * A UTF-8 byte-order mark at the start is dropped. Lines end in LF, CRLF
///   or a lone CR. Row numbers are 1-based line numbers, counting every line
///   (blank and comment lines too), as a text editor shows them.
/// * Lines whose first non-space character is `#` are comments, skipped.
///   Blank lines (anywhere) are skipped.
/// * The delimiter is detected from the remaining lines: semicolon, then tab,
///   then comma, the first found on every line (else the one found on most
///   lines, if more than half); if none, runs of spaces and tabs. With a
///   semicolon or tab delimiter, a number may use a decimal comma (`1,25`).
///   Cells may be wrapped in double quotes; cells are trimmed.
/// * If neither of the first two cells of the first non-blank line is a
///   number, that line is the header (kept in [`Rows::header`]).
/// * Every other line is a data row: its first two cells must be finite
///   numbers (`1e-3`, `+2.5`, `-0.0` are fine; `NaN`, `inf` are not).
///   Further columns are ignored, whatever they hold (notes, a third
///   coordinate). A line whose first two cells are both empty counts as blank.
/// * Lengths are converted to metres; see [`Layout`] for which columns are
///   lengths. Rows are neither sorted nor checked for order.
///
/// # Errors
///
/// [`ReadError::NotANumber`], [`ReadError::NotFinite`],
/// [`ReadError::EmptyCell`] or [`ReadError::MissingColumn`] naming the first
/// bad row (and column, and text); [`ReadError::Empty`] if there is no data
/// row at all.
///
/// # Example
///
/// ```
/// use parkjump_io::{parse_text, Layout, Units};
///
/// let text = "x_ft;y_ft\r\n0;10\r\n\r\n# knuckle\r\n1,5;9,5\r\n";
/// let rows = parse_text(text, Layout::Xy, Units::Feet)?;
/// assert_eq!(rows.header, Some(("x_ft".into(), "y_ft".into())));
/// assert_eq!(rows.values, vec![(0.0, 3.048), (1.5 * 0.3048, 9.5 * 0.3048)]);
/// assert_eq!(rows.source_rows, vec![2, 5]);
/// # Ok::<(), parkjump_io::ReadError>(())
/// ```
pub fn parse_text(text: &str, layout: Layout, units: Units) -> Result<Rows, ReadError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<(usize, &str)> = split_lines(text)
        .into_iter()
        .enumerate()
        .map(|(i, line)| (i + 1, line))
        .filter(|(_, line)| {
            let line = line.trim();
            !line.is_empty() && !line.starts_with('#')
        })
        .collect();
    let delimiter = detect_delimiter(lines.iter().map(|(_, line)| *line));
    let records = lines.into_iter().map(|(row, line)| Record {
        row,
        first_column: 1,
        cells: split_cells(line, delimiter).into_iter().map(Cell::Text).collect(),
    });
    rows_from_records(records, layout, units, delimiter.allows_decimal_comma())
}

/// Decodes a text file's bytes: UTF-8 (with or without BOM), UTF-16 with a
/// BOM (Excel's "Unicode text" export), and otherwise Latin-1, so that a
/// header such as `angle (°)` written by an old Windows tool still reads.
pub(crate) fn decode(bytes: &[u8]) -> String {
    let utf16 = |be: bool| {
        let units = bytes[2..].chunks(2).map(|pair| match (pair, be) {
            ([hi, lo], true) | ([lo, hi], false) => u16::from_be_bytes([*hi, *lo]),
            // An odd trailing byte cannot be a code unit.
            _ => 0xFFFD,
        });
        char::decode_utf16(units).map(|c| c.unwrap_or(char::REPLACEMENT_CHARACTER)).collect()
    };
    match bytes {
        [0xFF, 0xFE, ..] => utf16(false),
        [0xFE, 0xFF, ..] => utf16(true),
        _ => match std::str::from_utf8(bytes) {
            Ok(s) => s.to_owned(),
            Err(_) => bytes.iter().map(|&b| char::from(b)).collect(),
        },
    }
}

/// Splits on LF, CRLF and lone CR, keeping empty lines so that line numbers
/// match a text editor's.
fn split_lines(text: &str) -> Vec<&str> {
    let bytes = text.as_bytes();
    let mut lines = Vec::new();
    let mut start = 0;
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'\n' => {
                lines.push(&text[start..i]);
                start = i + 1;
            }
            b'\r' => {
                lines.push(&text[start..i]);
                if bytes.get(i + 1) == Some(&b'\n') {
                    i += 1;
                }
                start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    // A final line terminator leaves an empty last "line": harmless, it is blank.
    lines.push(&text[start..]);
    lines
}

/// Picks the delimiter of non-blank, non-comment lines (see [`parse_text`]).
fn detect_delimiter<'a>(lines: impl Iterator<Item = &'a str> + Clone) -> Delimiter {
    // Priority order: a semicolon file may hold decimal commas, a tab file
    // may hold decimal commas, so those must win over the comma.
    const CANDIDATES: [Delimiter; 3] = [Delimiter::Semicolon, Delimiter::Tab, Delimiter::Comma];
    let total = lines.clone().count();
    let counts = CANDIDATES.map(|d| {
        let c = d.char().unwrap_or(',');
        lines.clone().filter(|line| line.contains(c)).count()
    });
    if total == 0 {
        return Delimiter::Comma;
    }
    if let Some(i) = counts.iter().position(|&n| n == total) {
        return CANDIDATES[i];
    }
    let mut best = 0;
    for i in 1..CANDIDATES.len() {
        if counts[i] > counts[best] {
            best = i;
        }
    }
    if counts[best] * 2 > total {
        CANDIDATES[best]
    } else {
        Delimiter::Whitespace
    }
}

/// Splits one line into trimmed cells, honouring double quotes (`""` inside
/// quotes is a literal quote).
fn split_cells(line: &str, delimiter: Delimiter) -> Vec<String> {
    let Some(d) = delimiter.char() else {
        return line.split_whitespace().map(|cell| unquote(cell).to_owned()).collect();
    };
    let mut cells = Vec::new();
    let mut cell = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        if quoted {
            if c == '"' {
                if chars.peek() == Some(&'"') {
                    cell.push('"');
                    chars.next();
                } else {
                    quoted = false;
                }
            } else {
                cell.push(c);
            }
        } else if c == '"' {
            quoted = true;
        } else if c == d {
            cells.push(cell.trim().to_owned());
            cell.clear();
        } else {
            cell.push(c);
        }
    }
    cells.push(cell.trim().to_owned());
    cells
}

fn unquote(cell: &str) -> &str {
    cell.strip_prefix('"').and_then(|c| c.strip_suffix('"')).unwrap_or(cell)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn xy(text: &str) -> Result<Rows, ReadError> {
        parse_text(text, Layout::Xy, Units::Metres)
    }

    #[test]
    fn bom_is_dropped() {
        let rows = xy("\u{feff}x,y\n0,1\n").unwrap();
        assert_eq!(rows.header, Some(("x".into(), "y".into())));
        assert_eq!(rows.values, vec![(0.0, 1.0)]);
        // Without a header, the BOM must not spoil the first number.
        let rows = xy("\u{feff}0,1\n2,3").unwrap();
        assert_eq!(rows.values, vec![(0.0, 1.0), (2.0, 3.0)]);
        assert_eq!(rows.source_rows, vec![1, 2]);
    }

    #[test]
    fn crlf_lf_and_cr_line_endings() {
        for text in ["0,1\r\n2,3\r\n", "0,1\n2,3\n", "0,1\r2,3\r", "0,1\r\n2,3"] {
            let rows = xy(text).unwrap();
            assert_eq!(rows.values, vec![(0.0, 1.0), (2.0, 3.0)], "{text:?}");
            assert_eq!(rows.source_rows, vec![1, 2], "{text:?}");
        }
    }

    #[test]
    fn blank_lines_skipped_but_counted() {
        let rows = xy("\n\nx,y\n\n0,1\n   \n2,3\n\n\n\n").unwrap();
        assert_eq!(rows.values, vec![(0.0, 1.0), (2.0, 3.0)]);
        assert_eq!(rows.source_rows, vec![5, 7]);
        let err = xy("x,y\r\n\r\n0,1\r\n\r\n2,oops\r\n").unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 5, column: 2, text: "oops".into() });
    }

    #[test]
    fn cells_are_trimmed() {
        let rows = xy("  x  ,  y  \n  0.5 ,\t1.5  \n").unwrap();
        assert_eq!(rows.header, Some(("x".into(), "y".into())));
        assert_eq!(rows.values, vec![(0.5, 1.5)]);
    }

    #[test]
    fn delimiters_are_detected() {
        let expected = vec![(0.0, 1.5), (2.0, -3.0)];
        for text in [
            "x,y\n0,1.5\n2,-3\n",
            "x;y\n0;1.5\n2;-3\n",
            "x\ty\n0\t1.5\n2\t-3\n",
            "x y\n0   1.5\n  2 \t -3\n",
            "\"x, m\",\"y, m\"\n\"0\",\"1.5\"\n2,-3\n",
        ] {
            let rows = xy(text).unwrap();
            assert_eq!(rows.values, expected, "{text:?}");
        }
    }

    #[test]
    fn decimal_comma_with_semicolon_or_tab() {
        let rows = xy("x;y\n1,25;3,5\n2;4,0\n").unwrap();
        assert_eq!(rows.values, vec![(1.25, 3.5), (2.0, 4.0)]);
        let rows = xy("1,25\t3,5\n-0,5\t1e-3\n").unwrap();
        assert_eq!(rows.values, vec![(1.25, 3.5), (-0.5, 1e-3)]);
        // With a comma delimiter, "1,25" is two cells.
        let rows = xy("1,25\n").unwrap();
        assert_eq!(rows.values, vec![(1.0, 25.0)]);
    }

    #[test]
    fn header_is_optional() {
        let rows = xy("0,1\n").unwrap();
        assert_eq!(rows.header, None);
        let rows = xy("distance (m),height (m)\n0,1\n").unwrap();
        assert_eq!(rows.header, Some(("distance (m)".into(), "height (m)".into())));
    }

    #[test]
    fn text_after_the_header_is_an_error_with_row_column_and_text() {
        let err = xy("x,y\n0,1\n1,2\nunits,m\n").unwrap_err();
        assert_eq!(err, ReadError::NotANumber { row: 4, column: 1, text: "units".into() });
        assert_eq!(err.to_string(), "row 4, column 1: 'units' is not a number");
    }

    #[test]
    fn comments_are_skipped() {
        let rows = xy("# survey 2024-02-01, crew B\nx,y\n# take-off\n0,1\n  # knuckle\n2,3\n").unwrap();
        assert_eq!(rows.values, vec![(0.0, 1.0), (2.0, 3.0)]);
        assert_eq!(rows.source_rows, vec![4, 6]);
        assert_eq!(rows.header, Some(("x".into(), "y".into())));
    }

    #[test]
    fn extra_columns_are_ignored_missing_ones_are_errors() {
        let rows = xy("x,y,note\n0,1,start\n2,3,,\n4,5,\n").unwrap();
        assert_eq!(rows.values, vec![(0.0, 1.0), (2.0, 3.0), (4.0, 5.0)]);
        let err = xy("x,y\n0,1\n2\n").unwrap_err();
        assert_eq!(err, ReadError::MissingColumn { row: 3, found_columns: 1 });
        let err = xy("0,1\n2,,3\n").unwrap_err();
        assert_eq!(err, ReadError::EmptyCell { row: 2, column: 2 });
        let err = xy("0,1\n,2\n").unwrap_err();
        assert_eq!(err, ReadError::EmptyCell { row: 2, column: 1 });
        // Both used cells empty: a blank row, whatever follows.
        let rows = xy("0,1\n,,note\n2,3\n").unwrap();
        assert_eq!(rows.source_rows, vec![1, 3]);
    }

    #[test]
    fn number_spellings() {
        let rows = xy("1e-3,+2.5\n-0.0,.5\n").unwrap();
        assert_eq!(rows.values, vec![(1e-3, 2.5), (-0.0, 0.5)]);
        assert!(rows.values[1].0.is_sign_negative());
    }

    #[test]
    fn nan_and_inf_are_rejected() {
        for (text, bad) in [
            ("0,1\n1,NaN\n", "NaN"),
            ("0,1\n1,inf\n", "inf"),
            ("0,1\n1,-Infinity\n", "-Infinity"),
            ("0,1\n1,1e999\n", "1e999"),
        ] {
            let err = xy(text).unwrap_err();
            assert_eq!(err, ReadError::NotFinite { row: 2, column: 2, text: bad.into() }, "{text:?}");
        }
        // A first row of NaNs is not taken for a header.
        assert!(matches!(xy("nan,nan\n"), Err(ReadError::NotFinite { row: 1, .. })));
    }

    #[test]
    fn empty_inputs() {
        for text in ["", "\n\n", "\u{feff}", "# only a comment\n", " , \n"] {
            assert!(matches!(xy(text), Err(ReadError::Empty { .. })), "{text:?}");
        }
        let err = xy("x,y\n\n").unwrap_err();
        assert_eq!(err.to_string(), "no data rows: only a header row was found");
    }

    #[test]
    fn feet_apply_to_lengths_only() {
        let rows = parse_text("10,20\n", Layout::Xy, Units::Feet).unwrap();
        assert_eq!(rows.values, vec![(10.0 * 0.3048, 20.0 * 0.3048)]);
        let rows = parse_text("10,20\n", Layout::DistanceAngle, Units::Feet).unwrap();
        assert_eq!(rows.values, vec![(10.0 * 0.3048, 20.0)]);
        let rows = parse_text("10,20\n", Layout::DistanceAngle, Units::Metres).unwrap();
        assert_eq!(rows.values, vec![(10.0, 20.0)]);
    }

    #[test]
    fn order_is_kept_not_checked() {
        let rows = xy("3,0\n1,0\n2,0\n").unwrap();
        let xs: Vec<f64> = rows.values.iter().map(|v| v.0).collect();
        assert_eq!(xs, vec![3.0, 1.0, 2.0]);
    }

    #[test]
    fn decode_handles_common_encodings() {
        assert_eq!(decode(b"\xEF\xBB\xBFx,y"), "\u{feff}x,y");
        assert_eq!(decode(b"angle (\xB0)"), "angle (°)");
        assert_eq!(decode(b"\xFF\xFEx\0,\0y\0"), "x,y");
        assert_eq!(decode(b"\xFE\xFF\0x\0,\0y"), "x,y");
        assert_eq!(decode(b"\xFF\xFEx"), "\u{fffd}");
    }

    /// A small xorshift PRNG: enough to shake the parser, no dependency.
    struct XorShift(u64);

    impl XorShift {
        fn next(&mut self) -> u64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            self.0
        }
    }

    #[test]
    fn never_panics_on_random_input() {
        // Pieces that exercise every rule, plus raw bytes.
        const PIECES: [&str; 24] = [
            ",", ";", "\t", " ", "\n", "\r", "\r\n", "#", "\"", "1", "-", "+", "e", ".", "0,5", "nan", "inf", "x",
            "\u{feff}", "\u{2212}", "é", "1e999", "", "9",
        ];
        let mut rng = XorShift(0x9E37_79B9_7F4A_7C15);
        for _ in 0..5_000 {
            let len = (rng.next() % 40) as usize;
            let mut text = String::new();
            for _ in 0..len {
                text.push_str(PIECES[(rng.next() % PIECES.len() as u64) as usize]);
            }
            for layout in [Layout::Xy, Layout::DistanceAngle] {
                let _ = parse_text(&text, layout, Units::Feet);
            }
            let bytes: Vec<u8> = (0..len).map(|_| rng.next() as u8).collect();
            let decoded = decode(&bytes);
            let _ = parse_text(&decoded, Layout::Xy, Units::Metres);
            let _ = parse_text(&String::from_utf8_lossy(&bytes), Layout::Xy, Units::Metres);
        }
    }
}
