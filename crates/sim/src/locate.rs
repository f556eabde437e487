//! Key paths (`uavs[0].speed_m_s`) and their lines in the scenario text.
//!
//! Validation names every problem by the key path of the bad value. This module maps a key
//! path to the line where the TOML text defines it (for checks made after parsing) and a
//! byte offset of a parser or serde error back to the key path it falls in.

use std::fmt;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Seg {
    /// A key of a table.
    Key(String),
    /// An index into an array (an array of tables such as `[[uavs]]`).
    Index(usize),
}

/// A key path from the document root, displayed as `uavs[0].speed_m_s`.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub(crate) struct KeyPath(Vec<Seg>);

impl KeyPath {
    /// The root of the document (displays as the empty string).
    pub(crate) fn root() -> Self {
        Self(Vec::new())
    }

    /// This path extended by the table key `key`.
    pub(crate) fn key(&self, key: &str) -> Self {
        let mut segs = self.0.clone();
        segs.push(Seg::Key(key.to_owned()));
        Self(segs)
    }

    /// This path extended by the array index `index`.
    pub(crate) fn index(&self, index: usize) -> Self {
        let mut segs = self.0.clone();
        segs.push(Seg::Index(index));
        Self(segs)
    }

    /// The steps of the path.
    pub(crate) fn segs(&self) -> &[Seg] {
        &self.0
    }
}

impl fmt::Display for KeyPath {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, seg) in self.0.iter().enumerate() {
            match seg {
                Seg::Key(k) if i == 0 => write!(f, "{k}")?,
                Seg::Key(k) => write!(f, ".{k}")?,
                Seg::Index(n) => write!(f, "[{n}]")?,
            }
        }
        Ok(())
    }
}

/// The spanned parse of a scenario text, for line look-ups.
///
/// Built from [`DeTable::parse_recoverable`], so it exists even for text with syntax errors
/// (then holding what the parser recovered).
pub(crate) struct Locator<'a> {
    text: &'a str,
    root: Spanned<DeTable<'a>>,
}

impl<'a> Locator<'a> {
    /// Parses `text`; the syntax errors found are returned next to the locator.
    pub(crate) fn parse(text: &'a str) -> (Self, Vec<toml::de::Error>) {
        let (root, errors) = DeTable::parse_recoverable(text);
        (Self { text, root }, errors)
    }

    /// 1-based line of the byte `offset` (clamped to the text).
    pub(crate) fn line_at(&self, offset: usize) -> usize {
        let end = offset.min(self.text.len());
        // `end` may fall inside a multi-byte character: count newlines in bytes.
        1 + self.text.as_bytes()[..end]
            .iter()
            .filter(|&&b| b == b'\n')
            .count()
    }

    /// Line where `path` is defined: the line of its key (or array element); for a key that
    /// is absent, the line of the nearest ancestor that exists; `None` when not even the
    /// first step exists (e.g. a missing top-level section).
    pub(crate) fn line_of(&self, path: &KeyPath) -> Option<usize> {
        let mut table: Option<&DeTable<'a>> = Some(self.root.get_ref());
        let mut value: Option<&DeValue<'a>> = None;
        let mut line = None;
        for seg in path.segs() {
            match seg {
                Seg::Key(k) => {
                    let t = match (table, value) {
                        (Some(t), None) => t,
                        (_, Some(DeValue::Table(t))) => t,
                        _ => return line,
                    };
                    let Some((key, val)) = t.iter().find(|(key, _)| key.get_ref() == k) else {
                        return line;
                    };
                    line = Some(self.line_at(key.span().start));
                    table = None;
                    value = Some(val.get_ref());
                }
                Seg::Index(n) => {
                    let Some(DeValue::Array(arr)) = value else {
                        return line;
                    };
                    let Some(elem) = arr.get(*n) else {
                        return line;
                    };
                    line = Some(self.line_at(elem.span().start));
                    value = Some(elem.get_ref());
                }
            }
        }
        line
    }

    /// The deepest key path whose key or value span holds the byte `offset`
    /// (the root path when none does).
    pub(crate) fn path_at(&self, offset: usize) -> KeyPath {
        let mut path = KeyPath::root();
        let mut current: &DeTable<'a> = self.root.get_ref();
        loop {
            let hit = current.iter().find(|(k, v)| {
                k.span().contains(&offset)
                    || v.span().contains(&offset)
                    || spans_table_contain(v.get_ref(), offset)
            });
            let Some((key, val)) = hit else {
                return path;
            };
            path = path.key(key.get_ref());
            let mut val = val;
            loop {
                match val.get_ref() {
                    DeValue::Table(t) => {
                        current = t;
                        break;
                    }
                    DeValue::Array(arr) => {
                        let found = arr.iter().enumerate().find(|(_, e)| {
                            e.span().contains(&offset) || spans_table_contain(e.get_ref(), offset)
                        });
                        match found {
                            Some((i, e)) => {
                                path = path.index(i);
                                val = e;
                            }
                            None => return path,
                        }
                    }
                    _ => return path,
                }
            }
        }
    }
}

/// Whether a table value holds `offset` in one of its (nested) keys or values: tables made by
/// `[header]` sections do not always span their whole body.
fn spans_table_contain(value: &DeValue<'_>, offset: usize) -> bool {
    match value {
        DeValue::Table(t) => t.iter().any(|(k, v)| {
            k.span().contains(&offset)
                || v.span().contains(&offset)
                || spans_table_contain(v.get_ref(), offset)
        }),
        DeValue::Array(arr) => arr
            .iter()
            .any(|e| e.span().contains(&offset) || spans_table_contain(e.get_ref(), offset)),
        _ => false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TEXT: &str = "name = \"x\"\n\n[sim]\ndt_s = 1.0\n\n[[uavs]]\nspeed_m_s = 14\n\n[[uavs]]\nspeed_m_s = -3\nposition_m = [1, 2]\n";

    #[test]
    fn key_path_display() {
        let p = KeyPath::root().key("uavs").index(1).key("speed_m_s");
        assert_eq!(p.to_string(), "uavs[1].speed_m_s");
        assert_eq!(KeyPath::root().to_string(), "");
    }

    #[test]
    fn line_of_keys_and_missing_keys() {
        let (loc, errors) = Locator::parse(TEXT);
        assert!(errors.is_empty());
        let r = KeyPath::root();
        assert_eq!(loc.line_of(&r.key("name")), Some(1));
        assert_eq!(loc.line_of(&r.key("sim").key("dt_s")), Some(4));
        assert_eq!(
            loc.line_of(&r.key("uavs").index(1).key("speed_m_s")),
            Some(10)
        );
        // A missing key falls back to its table.
        assert_eq!(
            loc.line_of(&r.key("uavs").index(0).key("heading_deg")),
            Some(6)
        );
        // A missing section has no line.
        assert_eq!(loc.line_of(&r.key("target").key("model")), None);
    }

    #[test]
    fn path_at_offsets() {
        let (loc, _) = Locator::parse(TEXT);
        let off = TEXT.find("-3").unwrap();
        assert_eq!(loc.path_at(off).to_string(), "uavs[1].speed_m_s");
        let off = TEXT.find("dt_s").unwrap();
        assert_eq!(loc.path_at(off).to_string(), "sim.dt_s");
        let off = TEXT.find("[1, 2]").unwrap() + 1;
        assert_eq!(loc.path_at(off).to_string(), "uavs[1].position_m[0]");
        assert_eq!(loc.line_at(off), 11);
    }
}
