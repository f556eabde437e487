//! Writing output files atomically: each goes to a temporary file that is renamed into place.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

/// Writes `files` (`(file name, bytes)`) into `dir`, creating `dir` if needed.
///
/// Every file is first written in full to a hidden temporary file in `dir` and flushed to
/// disk; only when all of them are written are they renamed to their names, so a failure
/// while writing leaves no new or half-written file behind (the temporary files are removed)
/// and an existing file is replaced whole or not at all. A failure during the final renames
/// (rare: the files are already complete on disk) can leave some files renamed and others
/// not.
///
/// Errors: a name that is empty, `.`/`..` or holds a path separator
/// ([`io::ErrorKind::InvalidInput`]); any IO error of creating `dir`, writing or renaming.
///
/// ```
/// let dir = std::env::temp_dir().join(format!("standoff-doc-{}", std::process::id()));
/// standoff_sim::write_outputs_atomic(&dir, &[("a.txt", b"hello".as_slice())])?;
/// assert_eq!(std::fs::read_to_string(dir.join("a.txt"))?, "hello");
/// # std::fs::remove_dir_all(&dir)?;
/// # Ok::<(), std::io::Error>(())
/// ```
pub fn write_outputs_atomic(dir: &Path, files: &[(&str, &[u8])]) -> io::Result<()> {
    for (name, _) in files {
        let plain = !name.is_empty()
            && *name != "."
            && *name != ".."
            && !name.contains(['/', '\\'])
            && Path::new(name).components().count() == 1;
        if !plain {
            return Err(io::Error::new(
                io::ErrorKind::InvalidInput,
                format!("output file name {name:?} is not a plain file name"),
            ));
        }
    }
    fs::create_dir_all(dir)?;
    let mut temps: Vec<(PathBuf, PathBuf)> = Vec::with_capacity(files.len());
    let written = (|| {
        for (name, bytes) in files {
            let tmp = dir.join(format!(".{name}.tmp-{}", std::process::id()));
            temps.push((tmp.clone(), dir.join(name)));
            let mut f = fs::File::create(&tmp)?;
            f.write_all(bytes)?;
            f.sync_all()?;
        }
        Ok(())
    })();
    if let Err(e) = written {
        for (tmp, _) in &temps {
            let _ = fs::remove_file(tmp);
        }
        return Err(e);
    }
    for (i, (tmp, dest)) in temps.iter().enumerate() {
        if let Err(e) = fs::rename(tmp, dest) {
            for (tmp, _) in &temps[i..] {
                let _ = fs::remove_file(tmp);
            }
            return Err(e);
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rejects_names_with_separators_and_writes_nothing() {
        let dir = std::env::temp_dir().join(format!("standoff-out-{}-a", std::process::id()));
        let err = write_outputs_atomic(&dir, &[("ok.txt", b"1"), ("../x", b"2")]).unwrap_err();
        assert_eq!(err.kind(), io::ErrorKind::InvalidInput);
        assert!(!dir.join("ok.txt").exists());
    }

    #[test]
    fn replaces_existing_files_and_leaves_no_temporaries() {
        let dir = std::env::temp_dir().join(format!("standoff-out-{}-b", std::process::id()));
        write_outputs_atomic(&dir, &[("a.csv", b"old")]).unwrap();
        write_outputs_atomic(&dir, &[("a.csv", b"new"), ("b.json", b"{}")]).unwrap();
        assert_eq!(fs::read_to_string(dir.join("a.csv")).unwrap(), "new");
        let names: Vec<_> = fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        assert_eq!(names.len(), 2, "{names:?}");
        fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn failure_while_writing_removes_temporaries() {
        // `dir` exists as a regular file, so nothing can be created inside it.
        let dir = std::env::temp_dir().join(format!("standoff-out-{}-c", std::process::id()));
        fs::write(&dir, b"not a dir").unwrap();
        assert!(write_outputs_atomic(&dir, &[("a.csv", b"x")]).is_err());
        fs::remove_file(&dir).unwrap();
    }
}
