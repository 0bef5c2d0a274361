//! CSV results: a header `time,comp.var,...` and one row per communication point, written
//! through a buffer and flushed on finish (success, error or Ctrl-C alike).
//!
//! Plain comma-separated numbers with a one-line header are what pandas.read_csv and fmpy's
//! plotting read; Reals are written in Rust's shortest round-trip form, so no digit is lost.

use std::fs::File;
use std::io::{self, BufWriter, Write};
use std::path::{Path, PathBuf};

use super::{Observer, TIME};
use crate::master::{Ports, RunError};

#[derive(Debug, Clone, Copy)]
enum Column {
    Real(usize, usize),
    Int(usize, usize),
    Bool(usize, usize),
}

/// Writes the chosen outputs (all by default) to a CSV file.
pub struct CsvWriter {
    path: PathBuf,
    out: BufWriter<File>,
    filter: Option<Vec<String>>,
    columns: Vec<Column>,
    rows: u64,
    buffer: zmij::Buffer,
}

impl CsvWriter {
    /// Creates `path`; `columns` (as `comp.var`) selects a subset, in that order.
    pub fn create(path: &Path, columns: Option<Vec<String>>) -> io::Result<Self> {
        let file = File::create(path)
            .map_err(|e| io::Error::new(e.kind(), format!("{}: {e}", path.display())))?;
        Ok(CsvWriter {
            path: path.to_path_buf(),
            out: BufWriter::with_capacity(1 << 16, file),
            filter: columns,
            columns: Vec::new(),
            rows: 0,
            buffer: zmij::Buffer::new(),
        })
    }

    /// Rows written so far.
    pub fn rows(&self) -> u64 {
        self.rows
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

/// Every output as (column name, column), in component then type order.
fn all_columns(names: &[String], outputs: &[Ports]) -> Vec<(String, Column)> {
    let mut all = Vec::new();
    for (s, (name, p)) in names.iter().zip(outputs).enumerate() {
        all.extend(
            p.real_names
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("{name}.{v}"), Column::Real(s, i))),
        );
        all.extend(
            p.int_names
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("{name}.{v}"), Column::Int(s, i))),
        );
        all.extend(
            p.bool_names
                .iter()
                .enumerate()
                .map(|(i, v)| (format!("{name}.{v}"), Column::Bool(s, i))),
        );
    }
    all
}

/// Writes `,value` in the shortest form that reads back to the same double (zmij: plain
/// decimals for ordinary magnitudes, an exponent for tiny and huge ones), without allocating.
fn write_real(out: &mut impl Write, buffer: &mut zmij::Buffer, v: f64) -> io::Result<()> {
    out.write_all(b",")?;
    out.write_all(buffer.format(v).as_bytes())
}

/// The names of every recordable output (`comp.var`), for validating a column choice early.
pub fn column_names(names: &[String], outputs: &[Ports]) -> Vec<String> {
    all_columns(names, outputs)
        .into_iter()
        .map(|(n, _)| n)
        .collect()
}

impl Observer for CsvWriter {
    fn start(&mut self, names: &[String], outputs: &[Ports]) -> io::Result<()> {
        let all = all_columns(names, outputs);
        let chosen: Vec<(String, Column)> = match &self.filter {
            None => all,
            Some(wanted) => wanted
                .iter()
                .map(|w| {
                    all.iter().find(|(n, _)| n == w).cloned().ok_or_else(|| {
                        io::Error::new(
                            io::ErrorKind::InvalidInput,
                            format!("--columns: no output named '{w}'"),
                        )
                    })
                })
                .collect::<io::Result<_>>()?,
        };
        write!(self.out, "{TIME}")?;
        for (name, _) in &chosen {
            write!(self.out, ",{name}")?;
        }
        writeln!(self.out)?;
        self.columns = chosen.into_iter().map(|(_, c)| c).collect();
        Ok(())
    }

    fn record(&mut self, time: f64, outputs: &[Ports]) -> io::Result<()> {
        self.out.write_all(self.buffer.format(time).as_bytes())?;
        for c in &self.columns {
            match *c {
                Column::Real(s, i) => {
                    write_real(&mut self.out, &mut self.buffer, outputs[s].real[i])?
                }
                Column::Int(s, i) => write!(self.out, ",{}", outputs[s].int[i])?,
                Column::Bool(s, i) => write!(self.out, ",{}", outputs[s].bool[i])?,
            }
        }
        writeln!(self.out)?;
        self.rows += 1;
        Ok(())
    }

    fn finish(&mut self, _error: Option<&RunError>) -> io::Result<()> {
        self.out.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::write_real;

    #[test]
    fn reals_round_trip_in_their_shortest_form() {
        let cases = [
            (0.005, ",0.005"),
            (1.0103768807305902e-17, ",1.0103768807305902e-17"),
            (-0.94, ",-0.94"),
            (0.0, ",0.0"),
            (-2.5e20, ",-2.5e+20"),
            (39.47841760435743, ",39.47841760435743"),
        ];
        for (v, text) in cases {
            let mut out = Vec::new();
            write_real(&mut out, &mut zmij::Buffer::new(), v).unwrap();
            assert_eq!(String::from_utf8(out).unwrap(), text);
            assert_eq!(text[1..].parse::<f64>().unwrap(), v);
        }
    }
}
