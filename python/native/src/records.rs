//! A run's rows laid out as the NumPy structured array `simulate_ssp` returns: one record
//! per row, `time` (float64) then each column in its kind (float64, int32, bool), packed
//! (NumPy's layout for a list of fields, no alignment), in native byte order. Python views
//! the bytes as the array (`np.frombuffer`), so every value is written once, here.

use std::io;

use airship_cosim::master::Kind;
use airship_cosim::Recorder;

pub struct Records {
    kinds: Vec<Kind>,
    pub names: Vec<String>,
    pub bytes: Vec<u8>,
}

impl Records {
    /// Records of the columns of `kinds`, room reserved for `rows` of them.
    pub fn new(kinds: Vec<Kind>, rows: u64) -> Records {
        let record_size = 8 + kinds.iter().map(|&k| size(k)).sum::<usize>();
        let bytes = Vec::with_capacity(record_size.saturating_mul(usize::try_from(rows).unwrap_or(0)));
        Records { kinds, names: Vec::new(), bytes }
    }

    pub fn kinds(&self) -> impl Iterator<Item = Kind> + '_ {
        self.kinds.iter().copied()
    }
}

fn size(kind: Kind) -> usize {
    match kind {
        Kind::Real => 8,
        Kind::Integer => 4,
        Kind::Boolean => 1,
    }
}

impl Recorder for Records {
    fn header(&mut self, columns: &[String]) -> io::Result<()> {
        if columns.len() != self.kinds.len() {
            return Err(io::Error::other(format!("{} columns recorded for {} planned", columns.len(), self.kinds.len())));
        }
        self.names = columns.to_vec();
        Ok(())
    }

    /// The master hands every value as f64; Integer and Boolean values are whole numbers and
    /// 0 or 1, converted as NumPy's float64 -> int32 and -> bool casts would.
    fn row(&mut self, time: f64, values: &[f64]) -> io::Result<()> {
        self.bytes.extend_from_slice(&time.to_ne_bytes());
        for (&kind, &value) in self.kinds.iter().zip(values) {
            match kind {
                Kind::Real => self.bytes.extend_from_slice(&value.to_ne_bytes()),
                Kind::Integer => self.bytes.extend_from_slice(&(value as i32).to_ne_bytes()),
                Kind::Boolean => self.bytes.push(u8::from(value != 0.0)),
            }
        }
        Ok(())
    }
}
