//! Where recorded rows go. The CSV recorder writes and flushes each row as it comes, so a
//! run that fails keeps every row up to the failure.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

/// Receives the header once, then one row per recording time. Integer and Boolean values
/// arrive as f64 (exact: 32-bit integers, 0 or 1).
pub trait Recorder {
    fn header(&mut self, columns: &[String]) -> io::Result<()>;
    fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()>;
}

/// CSV: `time,component.variable,...`, one row per recording time, numbers in the shortest
/// form that reads back to the same f64.
pub struct CsvRecorder<W: Write> {
    out: W,
    /// Named in I/O errors.
    target: PathBuf,
}

impl CsvRecorder<BufWriter<File>> {
    pub fn create(path: &Path) -> io::Result<CsvRecorder<BufWriter<File>>> {
        let file = File::create(path).map_err(|e| named(path, e))?;
        Ok(CsvRecorder {
            out: BufWriter::new(file),
            target: path.to_owned(),
        })
    }
}

/// Bytes of a CSV of `rows` rows of `columns` values and the time, at most: the longest
/// number written (`-2.2250738585072014e-308`) is 24 characters, plus its separator.
pub fn csv_bytes_at_most(rows: u64, columns: usize) -> u64 {
    rows.saturating_mul(columns as u64 + 1).saturating_mul(25)
}

/// Bytes free for this user on the file system holding `folder`.
pub fn free_bytes(folder: &Path) -> io::Result<u64> {
    use std::os::unix::ffi::OsStrExt;
    let path = std::ffi::CString::new(folder.as_os_str().as_bytes())
        .map_err(|e| io::Error::new(io::ErrorKind::InvalidInput, e))?;
    // SAFETY: statvfs writes only into the zeroed struct it is given.
    let mut stats: libc::statvfs = unsafe { std::mem::zeroed() };
    if unsafe { libc::statvfs(path.as_ptr(), &mut stats) } != 0 {
        return Err(named(folder, io::Error::last_os_error()));
    }
    Ok(u64::from(stats.f_bavail).saturating_mul(u64::from(stats.f_frsize)))
}

fn named(path: &Path, error: io::Error) -> io::Error {
    io::Error::new(error.kind(), format!("{}: {error}", path.display()))
}

/// A CSV field, quoted when it must be (RFC 4180).
fn write_field(out: &mut impl Write, text: &str) -> io::Result<()> {
    if text.contains([',', '"', '\n', '\r']) {
        write!(out, "\"{}\"", text.replace('"', "\"\""))
    } else {
        out.write_all(text.as_bytes())
    }
}

/// A number in its shortest round-trip form; exponent notation for very small or large
/// magnitudes, which plain `{}` would spell out digit by digit.
pub struct Number(pub f64);

impl std::fmt::Display for Number {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let Number(value) = *self;
        let magnitude = value.abs();
        if magnitude != 0.0 && !(1e-5..1e16).contains(&magnitude) && value.is_finite() {
            write!(f, "{value:e}")
        } else {
            write!(f, "{value}")
        }
    }
}

fn write_number(out: &mut impl Write, value: f64) -> io::Result<()> {
    write!(out, "{}", Number(value))
}

impl<W: Write> Recorder for CsvRecorder<W> {
    fn header(&mut self, columns: &[String]) -> io::Result<()> {
        let result = (|| {
            self.out.write_all(b"time")?;
            for column in columns {
                self.out.write_all(b",")?;
                write_field(&mut self.out, column)?;
            }
            self.out.write_all(b"\n")?;
            self.out.flush()
        })();
        result.map_err(|e| named(&self.target, e))
    }

    fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        let result = (|| {
            write_number(&mut self.out, time)?;
            for &value in values {
                self.out.write_all(b",")?;
                write_number(&mut self.out, value)?;
            }
            self.out.write_all(b"\n")?;
            self.out.flush()
        })();
        result.map_err(|e| named(&self.target, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_are_exact_and_names_quoted_when_needed() {
        let mut recorder = CsvRecorder {
            out: Vec::new(),
            target: PathBuf::from("mem"),
        };
        recorder
            .header(&["a.x".into(), "b.\"q\",r".into()])
            .unwrap();
        let values = [0.1 + 0.2, -1e-300, 3.0, f64::NAN, 1e20];
        recorder.row(0.01, &values).unwrap();
        let text = String::from_utf8(recorder.out).unwrap();
        assert_eq!(
            text,
            "time,a.x,\"b.\"\"q\"\",r\"\n0.01,0.30000000000000004,-1e-300,3,NaN,1e20\n"
        );
        let parsed: Vec<f64> = text
            .lines()
            .nth(1)
            .unwrap()
            .split(',')
            .skip(1)
            .map(|v| v.parse().unwrap())
            .collect();
        assert_eq!(parsed[..3], values[..3]);
        assert!(parsed[3].is_nan());
    }
}
