//! A small CSV writer for outputs (profiles, trajectories, sweeps).

use std::io;

/// Writes a header line and then one line per row, comma-separated, with
/// LF line endings. Numbers are written with `{}` of `f64`: the shortest text
/// that reads back to the same `f64` (so `0.1` stays `0.1`, and a round trip
/// through [`crate::parse_text`] is exact). Header cells that need it are
/// quoted.
///
/// The caller chooses the units; put them in the header (`x_m`, `speed_m_s`).
///
/// # Errors
///
/// An [`io::Error`] if writing fails, or of kind
/// [`io::ErrorKind::InvalidInput`] if a row does not have as many values as
/// the header has names (nothing of that row is written).
///
/// # Example
///
/// ```
/// let mut out = Vec::new();
/// parkjump_io::write_csv(&mut out, &["x_m", "y_m"], [vec![0.0, 1.5], vec![2.0, -0.25]])?;
/// assert_eq!(String::from_utf8(out).unwrap(), "x_m,y_m\n0,1.5\n2,-0.25\n");
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_csv<W: io::Write>(writer: W, header: &[&str], rows: impl IntoIterator<Item = Vec<f64>>) -> io::Result<()> {
    let mut csv = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(writer);
    csv.write_record(header)?;
    for (i, row) in rows.into_iter().enumerate() {
        if row.len() != header.len() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("output row {} has {} values but the header has {} columns", i + 1, row.len(), header.len()),
            ));
        }
        csv.write_record(row.iter().map(|v| v.to_string()))?;
    }
    csv.flush()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{parse_text, Layout, Units};

    #[test]
    fn round_trips_through_parse_text() {
        let values = vec![(0.1, 1.0 / 3.0), (-0.0, 1e-300), (1e10, -2.5)];
        let mut out = Vec::new();
        write_csv(&mut out, &["x_m", "y_m"], values.iter().map(|&(a, b)| vec![a, b])).unwrap();
        let text = String::from_utf8(out).unwrap();
        let rows = parse_text(&text, Layout::Xy, Units::Metres).unwrap();
        assert_eq!(rows.values, values);
        assert_eq!(rows.header, Some(("x_m".into(), "y_m".into())));
    }

    #[test]
    fn header_cells_are_quoted_when_needed() {
        let mut out = Vec::new();
        write_csv(&mut out, &["x, m", "y"], [vec![1.0, 2.0]]).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "\"x, m\",y\n1,2\n");
    }

    #[test]
    fn wrong_row_length_is_an_error() {
        let mut out = Vec::new();
        let err = write_csv(&mut out, &["a", "b"], [vec![1.0, 2.0], vec![3.0]]).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(err.to_string().contains("output row 2"), "{err}");
    }
}
