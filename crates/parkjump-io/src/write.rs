//! Writing outputs safely: a small CSV writer, and [`OutputSet`], which
//! stages every output of a command in a temporary file beside its target
//! and renames them all into place only when the whole command succeeded.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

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

/// Formats an optional number for a CSV cell: the shortest round-tripping
/// text of a finite value, and an empty cell for `None` or a non-finite
/// value (a row that has one says why in its own `reason` column).
pub fn csv_number(value: Option<f64>) -> String {
    match value {
        Some(v) if v.is_finite() => v.to_string(),
        _ => String::new(),
    }
}

/// Writes a header line and rows of ready-made text cells (see
/// [`csv_number`]), quoted where needed, LF line endings.
///
/// # Errors
/// As [`write_csv`]: an I/O error, or `InvalidInput` for a row whose length
/// differs from the header's.
pub fn write_csv_text<W: io::Write>(
    writer: W,
    header: &[&str],
    rows: impl IntoIterator<Item = Vec<String>>,
) -> io::Result<()> {
    let mut csv = csv::WriterBuilder::new().terminator(csv::Terminator::Any(b'\n')).from_writer(writer);
    csv.write_record(header)?;
    for (i, row) in rows.into_iter().enumerate() {
        if row.len() != header.len() {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("output row {} has {} values but the header has {} columns", i + 1, row.len(), header.len()),
            ));
        }
        csv.write_record(&row)?;
    }
    csv.flush()
}

/// Why an output could not be written.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum WriteError {
    /// The output would overwrite one of the command's own input files.
    #[error("refusing to write '{}': it is the input file '{}' (choose another output path)", output.display(), input.display())]
    SameAsInput {
        /// The output path, as given.
        output: PathBuf,
        /// The input it resolves to, as given.
        input: PathBuf,
    },
    /// Two outputs of one command name the same file.
    #[error("'{}' is given for two outputs of one command", path.display())]
    TwiceAnOutput {
        /// The path, as given.
        path: PathBuf,
    },
    /// The target exists and is not a regular file (a directory, a FIFO, a device).
    #[error("refusing to write '{}': it exists and is not a regular file", path.display())]
    NotARegularFile {
        /// The path, as given.
        path: PathBuf,
    },
    /// The operating system refused.
    // Not a `source` field: the message already holds the OS's words, and
    // a source would print them twice after `{:#}` ("…: No such file or
    // directory (os error 2): No such file or directory (os error 2)").
    #[error("cannot write '{}': {error}", path.display())]
    Io {
        /// The output path, as given.
        path: PathBuf,
        /// What the operating system said.
        error: io::Error,
    },
}

/// Identity of a file: device and inode where the platform has them, else
/// the canonical path.
#[derive(Debug, Clone, PartialEq, Eq)]
enum FileId {
    #[cfg(unix)]
    Inode(u64, u64),
    Canonical(PathBuf),
}

fn file_id(path: &Path) -> Option<FileId> {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        if let Ok(m) = std::fs::metadata(path) {
            return Some(FileId::Inode(m.dev(), m.ino()));
        }
    }
    std::fs::canonicalize(path).ok().map(FileId::Canonical)
}

/// The absolute form of a path that may not exist yet (its parent resolved).
fn resolved(path: &Path) -> PathBuf {
    let parent = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => Path::new("."),
    };
    let name = path.file_name().map(PathBuf::from).unwrap_or_default();
    std::fs::canonicalize(parent).map(|p| p.join(&name)).unwrap_or_else(|_| path.to_path_buf())
}

struct Staged {
    target: PathBuf,
    temp: PathBuf,
}

/// Every output file of one command, committed all at once.
///
/// Each output is written to a fresh temporary file in the target's own
/// directory (so the final rename stays on one file system and is atomic);
/// [`OutputSet::commit`] renames them all into place. Until then no existing
/// file is touched, and dropping the set without committing removes the
/// temporary files: a command that fails, even on its second output, leaves
/// every existing file as it was. Two runs writing the same path concurrently
/// each rename a complete file, so the target is always one whole output.
///
/// Inputs registered with [`OutputSet::input`] are protected: an output that
/// is the same file (same path, a link to it, or another spelling) is
/// refused, both when it is staged and again at commit.
///
/// ```
/// # let dir = std::env::temp_dir().join(format!("parkjump-io-doc-{}", std::process::id()));
/// # std::fs::create_dir_all(&dir).unwrap();
/// let survey = dir.join("survey.csv");
/// std::fs::write(&survey, "0,0\n1,-1\n").unwrap();
/// let mut out = parkjump_io::OutputSet::new();
/// out.input(&survey);
/// assert!(out.write(&survey, b"x_m\n").is_err()); // would overwrite the input
/// out.write(&dir.join("stations.csv"), b"x_m\n0\n").unwrap();
/// assert!(!dir.join("stations.csv").exists()); // nothing until commit
/// out.commit().unwrap();
/// assert_eq!(std::fs::read_to_string(dir.join("stations.csv")).unwrap(), "x_m\n0\n");
/// # std::fs::remove_dir_all(&dir).unwrap();
/// ```
#[derive(Default)]
pub struct OutputSet {
    inputs: Vec<(PathBuf, FileId)>,
    staged: Vec<Staged>,
}

static TEMP_COUNTER: AtomicUsize = AtomicUsize::new(0);

impl OutputSet {
    /// An empty set.
    pub fn new() -> Self {
        Self::default()
    }

    /// Registers an input file that no output may overwrite.
    pub fn input(&mut self, path: &Path) {
        if let Some(id) = file_id(path) {
            self.inputs.push((path.to_path_buf(), id));
        }
    }

    /// Checks that `target` may be staged: not an input, not staged twice,
    /// not an existing special file or directory.
    ///
    /// # Errors
    /// As [`OutputSet::create`], without creating anything.
    pub fn check(&self, target: &Path) -> Result<(), WriteError> {
        if let Ok(m) = std::fs::metadata(target) {
            if !m.is_file() {
                return Err(WriteError::NotARegularFile { path: target.to_path_buf() });
            }
        }
        let id = file_id(target);
        let canon = FileId::Canonical(resolved(target));
        for (input, input_id) in &self.inputs {
            let same_canon = std::fs::canonicalize(input).ok().map(FileId::Canonical) == Some(canon.clone());
            if id.as_ref() == Some(input_id) || same_canon {
                return Err(WriteError::SameAsInput { output: target.to_path_buf(), input: input.clone() });
            }
        }
        if self.staged.iter().any(|s| resolved(&s.target) == resolved(target)) {
            return Err(WriteError::TwiceAnOutput { path: target.to_path_buf() });
        }
        Ok(())
    }

    /// Opens a temporary file for `target` and returns a writer to it; the
    /// content reaches `target` only at [`OutputSet::commit`]. Use this to
    /// stream a large output without holding it in memory.
    ///
    /// # Errors
    /// [`WriteError::SameAsInput`], [`WriteError::TwiceAnOutput`],
    /// [`WriteError::NotARegularFile`], or the operating system's refusal to
    /// create a file in the target's directory.
    pub fn create(&mut self, target: &Path) -> Result<BufWriter<File>, WriteError> {
        self.check(target)?;
        let dir = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        let name = target.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "output".into());
        let io_err = |error| WriteError::Io { path: target.to_path_buf(), error };
        loop {
            let n = TEMP_COUNTER.fetch_add(1, Ordering::Relaxed);
            let temp = dir.join(format!(".{name}.{}-{n}.parkjump-tmp", std::process::id()));
            match std::fs::OpenOptions::new().write(true).create_new(true).open(&temp) {
                Ok(f) => {
                    self.staged.push(Staged { target: target.to_path_buf(), temp });
                    return Ok(BufWriter::new(f));
                }
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(io_err(e)),
            }
        }
    }

    /// Stages `bytes` as the content of `target`.
    ///
    /// # Errors
    /// As [`OutputSet::create`], or a failed write.
    pub fn write(&mut self, target: &Path, bytes: &[u8]) -> Result<(), WriteError> {
        let mut w = self.create(target)?;
        w.write_all(bytes).and_then(|_| w.flush()).map_err(|error| WriteError::Io { path: target.to_path_buf(), error })
    }

    /// The targets staged so far, in order.
    pub fn targets(&self) -> impl Iterator<Item = &Path> {
        self.staged.iter().map(|s| s.target.as_path())
    }

    /// Renames every staged file into place (after checking the inputs
    /// once more) and returns the targets written.
    ///
    /// # Errors
    /// A refused target (nothing is renamed then), or a failed rename; the
    /// remaining temporary files are removed either way.
    pub fn commit(mut self) -> Result<Vec<PathBuf>, WriteError> {
        let staged = std::mem::take(&mut self.staged);
        for (i, s) in staged.iter().enumerate() {
            let rest = OutputSet { inputs: self.inputs.clone(), staged: Vec::new() };
            if let Err(e) = rest.check(&s.target) {
                for s in &staged[i..] {
                    let _ = std::fs::remove_file(&s.temp);
                }
                for s in &staged[..i] {
                    let _ = std::fs::remove_file(&s.temp);
                }
                return Err(e);
            }
        }
        let mut done = Vec::new();
        for (i, s) in staged.iter().enumerate() {
            if let Err(error) = std::fs::rename(&s.temp, &s.target) {
                for s in &staged[i..] {
                    let _ = std::fs::remove_file(&s.temp);
                }
                return Err(WriteError::Io { path: s.target.clone(), error });
            }
            done.push(s.target.clone());
        }
        Ok(done)
    }
}

impl Drop for OutputSet {
    fn drop(&mut self) {
        for s in &self.staged {
            let _ = std::fs::remove_file(&s.temp);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{parse_text, Layout, Units};

    #[test]
    fn round_trips_through_parse_text() {
        // Within MAX_SURVEY_VALUE (1e8), the largest a survey may hold.
        let values = vec![(0.1, 1.0 / 3.0), (-0.0, 1e-300), (1e7, -2.5)];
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

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("parkjump-io-write-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn nothing_is_written_before_commit_and_a_dropped_set_leaves_no_trace() {
        let d = dir("drop");
        let a = d.join("a.csv");
        std::fs::write(&a, "old").unwrap();
        {
            let mut set = OutputSet::new();
            set.write(&a, b"new").unwrap();
            set.write(&d.join("b.svg"), b"<svg/>").unwrap();
            assert_eq!(std::fs::read_to_string(&a).unwrap(), "old");
        }
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "old");
        let names: Vec<_> = std::fs::read_dir(&d).unwrap().map(|e| e.unwrap().file_name()).collect();
        assert_eq!(names, vec![std::ffi::OsString::from("a.csv")], "temporary files left behind");
        let mut set = OutputSet::new();
        set.write(&a, b"new").unwrap();
        assert_eq!(set.commit().unwrap(), vec![a.clone()]);
        assert_eq!(std::fs::read_to_string(&a).unwrap(), "new");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn an_input_is_never_an_output_however_it_is_spelled() {
        let d = dir("same");
        let input = d.join("survey.csv");
        std::fs::write(&input, "0,0\n").unwrap();
        let mut set = OutputSet::new();
        set.input(&input);
        let other_spelling = d.join(".").join("survey.csv");
        for p in [&input, &other_spelling] {
            let e = set.write(p, b"x").unwrap_err();
            assert!(matches!(e, WriteError::SameAsInput { .. }), "{e}");
            assert!(e.to_string().contains("survey.csv"), "{e}");
        }
        #[cfg(unix)]
        {
            let link = d.join("link.csv");
            std::os::unix::fs::symlink(&input, &link).unwrap();
            assert!(matches!(set.write(&link, b"x"), Err(WriteError::SameAsInput { .. })));
            let hard = d.join("hard.csv");
            std::fs::hard_link(&input, &hard).unwrap();
            assert!(matches!(set.write(&hard, b"x"), Err(WriteError::SameAsInput { .. })));
        }
        set.write(&d.join("out.csv"), b"x").unwrap();
        assert!(matches!(set.write(&d.join("out.csv"), b"y"), Err(WriteError::TwiceAnOutput { .. })));
        assert!(matches!(set.write(&d, b"y"), Err(WriteError::NotARegularFile { .. })));
        drop(set);
        assert_eq!(std::fs::read_to_string(&input).unwrap(), "0,0\n");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn concurrent_writers_to_one_path_leave_one_whole_file() {
        let d = dir("race");
        let target = d.join("out.svg");
        let bodies: Vec<String> = (0..8).map(|i| format!("<svg>{}</svg>\n", i.to_string().repeat(20_000))).collect();
        std::thread::scope(|s| {
            for b in &bodies {
                let t = target.clone();
                s.spawn(move || {
                    for _ in 0..5 {
                        let mut set = OutputSet::new();
                        set.write(&t, b.as_bytes()).unwrap();
                        set.commit().unwrap();
                    }
                });
            }
        });
        let got = std::fs::read_to_string(&target).unwrap();
        assert!(bodies.contains(&got), "a mixed or truncated file of {} bytes", got.len());
        assert_eq!(std::fs::read_dir(&d).unwrap().count(), 1, "temporary files left behind");
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn text_cells_and_missing_numbers() {
        let mut out = Vec::new();
        let rows = [vec![csv_number(Some(1.5)), csv_number(None), csv_number(Some(f64::NAN)), "no landing".into()]];
        write_csv_text(&mut out, &["a", "b", "c", "reason"], rows).unwrap();
        assert_eq!(String::from_utf8(out).unwrap(), "a,b,c,reason\n1.5,,,no landing\n");
    }
}
