//! Dotted key paths (`uavs[0].speed_m_s`) into a parsed TOML document: parsing, writing a
//! value, and how values show in CSV cells and messages.

use toml::{Table, Value};

/// One step of a dotted path: a key, then zero or more array indices.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(super) struct PathStep {
    key: String,
    indices: Vec<usize>,
}

/// Parses `a.b[0].c`: keys of letters, digits, `_` and `-`, each followed by `[i]`s.
pub(super) fn parse_path(path: &str) -> Result<Vec<PathStep>, String> {
    if path.is_empty() {
        return Err("the key path is empty".into());
    }
    path.split('.')
        .map(|part| {
            let (key, mut rest) = part.split_at(part.find('[').unwrap_or(part.len()));
            if key.is_empty()
                || !key
                    .chars()
                    .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
            {
                return Err(format!("bad key {part:?} in the key path"));
            }
            let mut indices = Vec::new();
            while !rest.is_empty() {
                let close = rest
                    .find(']')
                    .filter(|_| rest.starts_with('['))
                    .ok_or_else(|| format!("bad index in {part:?}: use name[0]"))?;
                let i = rest[1..close]
                    .parse::<usize>()
                    .map_err(|_| format!("bad index in {part:?}: use name[0]"))?;
                indices.push(i);
                rest = &rest[close + 1..];
            }
            Ok(PathStep {
                key: key.to_owned(),
                indices,
            })
        })
        .collect()
}

/// Writes `value` at `path` in `doc`, creating missing tables on the way. An index must
/// name an existing array element.
pub(super) fn set_path(doc: &mut Table, path: &str, value: Value) -> Result<(), String> {
    let steps = parse_path(path)?;
    let mut table = doc;
    let mut value = Some(value);
    for (n, step) in steps.iter().enumerate() {
        let last = n + 1 == steps.len();
        if last && step.indices.is_empty() {
            table.insert(
                step.key.clone(),
                value.take().unwrap_or(Value::Boolean(false)),
            );
            return Ok(());
        }
        let mut slot = table
            .entry(step.key.clone())
            .or_insert_with(|| Value::Table(Table::new()));
        for (j, &i) in step.indices.iter().enumerate() {
            let Value::Array(items) = slot else {
                return Err(format!("{} is not an array", step.key));
            };
            let len = items.len();
            slot = items
                .get_mut(i)
                .ok_or_else(|| format!("index {i} is past the {len} entries of {}", step.key))?;
            if last && j + 1 == step.indices.len() {
                *slot = value.take().unwrap_or(Value::Boolean(false));
                return Ok(());
            }
        }
        table = match slot {
            Value::Table(t) => t,
            _ => return Err(format!("{} is not a table", step.key)),
        };
    }
    Ok(())
}

/// How a swept value shows in the CSV: strings bare, everything else as TOML.
pub(super) fn cell_text(value: &Value) -> String {
    match value {
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

/// A value for a message, at most 60 characters.
pub(super) fn short(value: &Value) -> String {
    let s = value.to_string();
    if s.chars().count() > 60 {
        format!("{}...", s.chars().take(57).collect::<String>())
    } else {
        s
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_parse_and_set() {
        let mut doc: Table =
            toml::from_str("[[uavs]]\nspeed_m_s = 1.0\n[[uavs]]\nspeed_m_s = 2.0\n").unwrap();
        set_path(&mut doc, "uavs[1].speed_m_s", Value::Float(9.0)).unwrap();
        set_path(&mut doc, "wind.speed_m_s", Value::Float(3.0)).unwrap();
        assert_eq!(doc["uavs"][1]["speed_m_s"].as_float(), Some(9.0));
        assert_eq!(doc["uavs"][0]["speed_m_s"].as_float(), Some(1.0));
        assert_eq!(doc["wind"]["speed_m_s"].as_float(), Some(3.0));
        let e = set_path(&mut doc, "uavs[2].speed_m_s", Value::Float(1.0)).unwrap_err();
        assert!(e.contains("index 2 is past the 2 entries"), "{e}");
        assert!(set_path(&mut doc, "wind.speed_m_s.x", Value::Float(1.0)).is_err());
        assert!(parse_path("a..b").is_err());
        assert!(parse_path("a[x]").is_err());
        assert!(parse_path("a[1").is_err());
        assert_eq!(
            parse_path("a[1][2]").unwrap(),
            vec![PathStep {
                key: "a".into(),
                indices: vec![1, 2]
            }]
        );
    }
}
