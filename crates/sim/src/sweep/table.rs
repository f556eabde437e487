//! CSV records in and out through the `csv` crate: RFC 4180 quoting where needed, `\n`
//! record ends, every record read back as the exact fields written.

/// The text of `records`, one CSV record each (fields quoted only where needed).
pub(super) fn write_records<I, R, F>(records: I) -> String
where
    I: IntoIterator<Item = R>,
    R: IntoIterator<Item = F>,
    F: AsRef<[u8]>,
{
    let mut writer = csv::WriterBuilder::new()
        .flexible(true)
        .terminator(csv::Terminator::Any(b'\n'))
        .from_writer(Vec::new());
    for record in records {
        // Writing into memory cannot fail; a record that did would be left out, not panic.
        let _ = writer.write_record(record);
    }
    // The fields are UTF-8 text, so the bytes are too.
    match writer.into_inner() {
        Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
        Err(_) => String::new(),
    }
}

/// The records of CSV `text`, each with its line number (from 1).
pub(super) fn read_records(text: &str) -> Result<Vec<(u64, Vec<String>)>, String> {
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut out = Vec::new();
    for record in reader.records() {
        let record = record.map_err(|e| e.to_string())?;
        let line = record.position().map_or(0, csv::Position::line);
        out.push((line, record.iter().map(str::to_owned).collect()));
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn records_round_trip_quoted_fields() {
        let text = write_records([vec!["a", "b,c", "say \"hi\"", "", "x\ny"], vec!["1", "2"]]);
        assert_eq!(text, "a,\"b,c\",\"say \"\"hi\"\"\",,\"x\ny\"\n1,2\n");
        let back = read_records(&text).unwrap();
        assert_eq!(back[0].1, ["a", "b,c", "say \"hi\"", "", "x\ny"]);
        assert_eq!(back[1], (3, vec!["1".to_owned(), "2".to_owned()]));
        assert!(read_records("a,b\n\u{0}").is_ok());
    }
}
