//! The campaign's CSV as it is flown: rows appended in the samples' order and flushed
//! regularly, so that an interrupted campaign keeps every row it wrote; and the reading
//! back of an interrupted campaign's CSV for `--resume`.

use std::fs::File;
use std::io::{BufRead, BufReader, Seek, SeekFrom, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::outcome::{Flown, Outcome, ERROR_COLUMN, RESULT_COLUMNS};
use super::results::{csv_row, csv_sample, Tally};
use super::samples::Source;

/// The rows held before they go to the file: at most this many bytes...
const FLUSH_BYTES: usize = 1 << 20;
/// ...or this long.
const FLUSH_EVERY: Duration = Duration::from_secs(1);

/// The CSV being written. Rows are gathered in a buffer of whole lines and written with one
/// `write_all` when it is full or a second old, so that the file always ends with a
/// complete row unless the process dies inside that write (a trailing piece of a row that
/// `--resume` drops).
pub struct RowWriter {
    path: PathBuf,
    file: File,
    buffer: String,
    since: Instant,
}

impl RowWriter {
    /// A new CSV at `path` with its header.
    pub fn create(path: &Path, header: &str) -> Result<Self, String> {
        let file = File::create(path).map_err(|e| io(path, e))?;
        let mut w = Self::on(path, file);
        w.buffer.push_str(header);
        w.flush()?;
        Ok(w)
    }

    /// The CSV at `path`, cut to its first `len` bytes (the header and the complete rows
    /// that `--resume` kept), the next rows appended.
    pub fn append(path: &Path, len: u64) -> Result<Self, String> {
        let mut file = std::fs::OpenOptions::new()
            .write(true)
            .open(path)
            .map_err(|e| io(path, e))?;
        file.set_len(len).map_err(|e| io(path, e))?;
        file.seek(SeekFrom::End(0)).map_err(|e| io(path, e))?;
        Ok(Self::on(path, file))
    }

    fn on(path: &Path, file: File) -> Self {
        Self {
            path: path.to_path_buf(),
            file,
            buffer: String::with_capacity(FLUSH_BYTES + 4096),
            since: Instant::now(),
        }
    }

    pub fn push(&mut self, flown: &Flown) -> Result<(), String> {
        csv_row(flown, &mut self.buffer);
        if self.buffer.len() >= FLUSH_BYTES || self.since.elapsed() >= FLUSH_EVERY {
            self.flush()?;
        }
        Ok(())
    }

    /// Write the rows held to the file (the operating system's: a process killed after
    /// this loses none of them).
    pub fn flush(&mut self) -> Result<(), String> {
        self.file
            .write_all(self.buffer.as_bytes())
            .and_then(|()| self.file.flush())
            .map_err(|e| io(&self.path, e))?;
        self.buffer.clear();
        self.since = Instant::now();
        Ok(())
    }
}

fn io(path: &Path, e: impl std::fmt::Display) -> String {
    format!("{}: {e}", path.display())
}

/// What an interrupted campaign's CSV holds, checked against the campaign.
#[derive(Debug)]
pub struct Prefix {
    /// Complete rows, the first samples of the campaign in order.
    pub rows: usize,
    /// Bytes of the header and those rows: a trailing incomplete line is past them.
    pub len: u64,
    /// The last complete row (without its newline), for flying it again.
    pub last: Option<String>,
    /// The bytes of an incomplete last line dropped.
    pub dropped: usize,
}

/// Read the CSV of an interrupted campaign: its header must be the campaign's, and its rows
/// the campaign's first samples in order, each with the number and the values (as written,
/// to the digit) that the campaign's seed or `--from-csv` file gives it. The rows' results
/// go into `tally`. Only lines ended by a newline count: a trailing piece of a line (the
/// process died while writing it) is dropped, even one that would parse.
pub fn read_prefix(
    path: &Path,
    header: &str,
    source: &Source,
    seed: Option<u64>,
    tally: &mut Tally,
) -> Result<Prefix, String> {
    let file = File::open(path).map_err(|e| io(path, e))?;
    let mut reader = BufReader::with_capacity(1 << 16, file);
    let refuse = |line: usize, why: String| {
        Err(format!(
            "cannot resume from {}: line {line}: {why}; it is not a CSV of this campaign \
             (give the same --seed, --sigma, --uniform or --from-csv, vehicle and --set as the \
             interrupted run, or another --csv or --out)",
            path.display()
        ))
    };
    let mut line = Vec::new();
    let mut len = 0u64;
    let mut read = |line: &mut Vec<u8>| -> Result<bool, String> {
        line.clear();
        let n = reader.read_until(b'\n', line).map_err(|e| io(path, e))?;
        Ok(n > 0 && line.last() == Some(&b'\n'))
    };
    if !read(&mut line)? {
        return Err(format!(
            "cannot resume from {}: it has no complete header line (an empty file?); remove it \
             to start the campaign afresh",
            path.display()
        ));
    }
    if line != header.as_bytes() {
        return refuse(
            1,
            format!(
                "its header is {:?}, this campaign's is {:?}",
                String::from_utf8_lossy(&line).trim_end(),
                header.trim_end()
            ),
        );
    }
    len += line.len() as u64;
    let (names, n) = (source.names().len(), source.len());
    let mut rows = 0;
    let mut last = None;
    let mut expected = String::new();
    loop {
        if !read(&mut line)? {
            return Ok(Prefix {
                rows,
                len,
                last,
                dropped: line.len(),
            });
        }
        let at = rows + 2; // the line's number in the file
        let Ok(text) = std::str::from_utf8(&line[..line.len() - 1]) else {
            return refuse(at, "it is not UTF-8".into());
        };
        if rows >= n {
            return refuse(
                at,
                format!("the CSV has more rows than the campaign's {n} samples"),
            );
        }
        let (sample, values) = source.row(rows);
        expected.clear();
        csv_sample(sample, &values, &mut expected);
        let Some(results) = text.strip_prefix(expected.as_str()) else {
            let whose = match seed {
                Some(seed) => format!("seed {seed}"),
                None => "the --from-csv file".into(),
            };
            let got: Vec<&str> = text.split(',').take(1 + names).collect();
            return refuse(
                at,
                format!(
                    "the row starts {:?}, but sample {} of {whose} is {:?}",
                    got.join(","),
                    rows + 1,
                    expected.trim_end_matches(',')
                ),
            );
        };
        let bad = || format!("{text:?} is not a row of results");
        let Some(fields) = split_fields(results).filter(|f| f.len() == RESULT_COLUMNS.len()) else {
            return refuse(at, bad());
        };
        let error = &fields[ERROR_COLUMN];
        let numbers: Vec<&str> = fields
            .iter()
            .enumerate()
            .filter(|(k, _)| *k != ERROR_COLUMN)
            .map(|(_, f)| f.as_str())
            .collect();
        if error.is_empty() {
            let parsed: Vec<f64> = numbers
                .iter()
                .map(|f| f.parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| {
                    format!(
                        "cannot resume from {}: line {at}: {}",
                        path.display(),
                        bad()
                    )
                })?;
            let x: [f64; 11] = parsed.try_into().expect("11 numbers");
            tally.add_flight(&Outcome::from_numbers(x));
        } else if numbers.iter().all(|f| f.is_empty()) {
            tally.add_failure(sample, error);
        } else {
            return refuse(at, bad());
        }
        len += line.len() as u64;
        rows += 1;
        last = Some(text.to_string());
    }
}

/// The command line `words` (this process's, `std::env::args`) with `--resume`, shell-quoted
/// where needed: what the message of an interrupted campaign tells the user to run.
pub fn resume_command(words: impl IntoIterator<Item = String>) -> String {
    let quote = |a: String| {
        let plain = |c: char| c.is_ascii_alphanumeric() || "-_./=,:+@%".contains(c);
        if !a.is_empty() && a.chars().all(plain) {
            a
        } else {
            format!("'{}'", a.replace('\'', "'\\''"))
        }
    };
    let mut words: Vec<String> = words.into_iter().map(quote).collect();
    if !words.iter().any(|w| w == "--resume") {
        words.push("--resume".into());
    }
    words.join(" ")
}

/// The fields of a CSV line (without its newline), each as `output::csv_field` wrote it:
/// plain, or in quotes with a quote doubled. None if a quoted field is not closed, or is
/// followed by anything but a comma.
fn split_fields(line: &str) -> Option<Vec<String>> {
    let mut fields = Vec::new();
    let mut rest = line;
    loop {
        if let Some(quoted) = rest.strip_prefix('"') {
            let mut field = String::new();
            let mut chars = quoted.char_indices();
            let after = loop {
                let (i, c) = chars.next()?;
                if c != '"' {
                    field.push(c);
                } else if quoted[i + 1..].starts_with('"') {
                    field.push('"');
                    chars.next();
                } else {
                    break &quoted[i + 1..];
                }
            };
            fields.push(field);
            match after.strip_prefix(',') {
                Some(r) => rest = r,
                None if after.is_empty() => return Some(fields),
                None => return None,
            }
        } else {
            match rest.split_once(',') {
                Some((field, r)) => {
                    fields.push(field.to_string());
                    rest = r;
                }
                None => {
                    fields.push(rest.to_string());
                    return Some(fields);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dispersion::results::csv_header;
    use crate::dispersion::samples::{parse_sigma, Draws};

    fn source(seed: u64) -> Source {
        let d = [parse_sigma("CD=0.012").unwrap()];
        Source::Drawn {
            names: vec!["CD".into()],
            draws: Draws::new(&d, &[0.24], seed),
            n: 5,
        }
    }

    fn flown(source: &Source, i: usize) -> Flown {
        let (sample, values) = source.row(i);
        let result = if i == 1 {
            Err("m_fuel = 40 kg, \"too much\"".into())
        } else {
            Ok(Outcome {
                h_max: 1000.0 + i as f64 / 3.0,
                t_apogee: 2.0,
                r_impact: 30.0 + i as f64,
                t_impact: 4.0,
                g_load_max: 5.0,
                q_max: 6.0,
                east: -0.1 * i as f64,
                north: 29.0 + i as f64 / 7.0,
                v_impact: 150.0,
                apogee_east: 0.0,
                apogee_north: 20.0 + i as f64,
            })
        };
        Flown {
            sample,
            values,
            result,
        }
    }

    #[test]
    fn the_resume_command_is_quoted_for_the_shell() {
        let words = |w: &[&str]| w.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        assert_eq!(
            resume_command(words(&["apogee", "dispersion", "--sigma", "CD=0.01"])),
            "apogee dispersion --sigma CD=0.01 --resume"
        );
        assert_eq!(
            resume_command(words(&["apogee", "--out", "my dir", "--set", "x=it's", ""])),
            "apogee --out 'my dir' --set 'x=it'\\''s' '' --resume"
        );
        let again = words(&["apogee", "--resume", "--seed", "2"]);
        assert_eq!(resume_command(again), "apogee --resume --seed 2");
    }

    #[test]
    fn fields_are_split_as_csv_field_quotes_them() {
        let f = |s: &str| split_fields(s).map(|v| v.join("|"));
        assert_eq!(f("1,,2").as_deref(), Some("1||2"));
        assert_eq!(f(",\"a, \"\"b\"\"\",3").as_deref(), Some("|a, \"b\"|3"));
        assert_eq!(f("\"x\"").as_deref(), Some("x"));
        assert_eq!(f("\"open,1"), None);
        assert_eq!(f("\"x\"y,1"), None);
        for reason in ["plain", "a, b", "say \"no\", twice", ""] {
            let line = format!("1,{},2", crate::output::csv_field(reason));
            assert_eq!(split_fields(&line).unwrap(), ["1", reason, "2"]);
        }
    }

    #[test]
    fn a_prefix_is_read_back_to_the_same_tally_and_a_broken_line_is_dropped() {
        let dir = std::env::temp_dir().join(format!("apogee-stream-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("prefix.csv");
        let s = source(3);
        let header = csv_header(s.names());
        let mut w = RowWriter::create(&path, &header).unwrap();
        let mut written = Tally::default();
        for i in 0..3 {
            w.push(&flown(&s, i)).unwrap();
            written.add(&flown(&s, i));
        }
        w.flush().unwrap();
        drop(w);
        let whole = std::fs::metadata(&path).unwrap().len();
        // A row cut short by a crash: "4,0.2" would even parse.
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .unwrap();
        f.write_all(b"4,0.2").unwrap();
        drop(f);
        let mut tally = Tally::default();
        let p = read_prefix(&path, &header, &s, Some(3), &mut tally).unwrap();
        assert_eq!((p.rows, p.len, p.dropped), (3, whole, 5));
        assert_eq!(tally, written);
        assert_eq!(tally.failures[0].1, "m_fuel = 40 kg, \"too much\"");
        // Another seed's draws are refused, with the line and what differs.
        let e =
            read_prefix(&path, &header, &source(4), Some(4), &mut Tally::default()).unwrap_err();
        assert!(e.contains("line 2") && e.contains("seed 4"), "{e}");
        let e = read_prefix(&path, "sample,Isp\n", &s, Some(3), &mut Tally::default()).unwrap_err();
        assert!(e.contains("header"), "{e}");
        // Appending after the cut gives the rows of a campaign written at once.
        let mut w = RowWriter::append(&path, p.len).unwrap();
        for i in 3..5 {
            w.push(&flown(&s, i)).unwrap();
        }
        w.flush().unwrap();
        let all: Vec<Flown> = (0..5).map(|i| flown(&s, i)).collect();
        assert_eq!(
            std::fs::read_to_string(&path).unwrap(),
            crate::dispersion::csv(s.names(), &all)
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
