//! A tiny CSV writer for figure data (numbers in shortest round-trip form).

use std::fmt::Write as _;

/// One CSV cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Cell<'a> {
    /// A number; non-finite values become an empty cell.
    Num(f64),
    /// A text cell (must not hold commas, quotes or newlines: figure labels do not).
    Text(&'a str),
}

/// CSV text under construction.
#[derive(Debug, Clone, PartialEq)]
pub struct Csv {
    text: String,
}

impl Csv {
    /// Starts a CSV with the given header columns.
    pub fn new(header: &[&str]) -> Self {
        let mut text = header.join(",");
        text.push('\n');
        Self { text }
    }

    /// Appends one row.
    pub fn row(&mut self, cells: &[Cell<'_>]) {
        for (i, c) in cells.iter().enumerate() {
            if i > 0 {
                self.text.push(',');
            }
            match c {
                Cell::Num(x) if x.is_finite() => {
                    let _ = write!(self.text, "{x}");
                }
                Cell::Num(_) => {}
                Cell::Text(t) => self.text.push_str(t),
            }
        }
        self.text.push('\n');
    }

    /// The finished text.
    pub fn finish(self) -> String {
        self.text
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn writes_header_rows_and_empty_non_finite() {
        let mut c = Csv::new(&["a", "b", "c"]);
        c.row(&[Cell::Num(0.1), Cell::Num(f64::NAN), Cell::Text("lvfg")]);
        assert_eq!(c.finish(), "a,b,c\n0.1,,lvfg\n");
    }
}
