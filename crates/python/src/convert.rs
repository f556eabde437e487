//! Python values to TOML: a scenario given as a dict becomes the TOML document a file with
//! the same keys would hold, so that it is validated by the same code as a file.

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};

/// Deepest nesting of dicts and lists accepted (a scenario needs 3).
const MAX_DEPTH: usize = 32;

/// Why a Python value is no TOML value: the key path (`uavs[0].speed_m_s`) and the reason.
#[derive(Debug)]
pub struct NotToml {
    pub key: String,
    pub message: String,
}

/// `dict` as a TOML table; `prefix` is the key path of the dict (empty at the top).
pub fn table(dict: &Bound<'_, PyAny>, prefix: &str) -> Result<toml::Table, NotToml> {
    match value(dict, prefix, 0)? {
        toml::Value::Table(t) => Ok(t),
        _ => Err(NotToml {
            key: prefix.to_owned(),
            message: format!("expected a dict, got {}", type_name(dict)),
        }),
    }
}

fn type_name(v: &Bound<'_, PyAny>) -> String {
    v.get_type()
        .name()
        .map_or_else(|_| "an unknown type".into(), |n| n.to_string())
}

fn join(prefix: &str, key: &str) -> String {
    if prefix.is_empty() {
        key.to_owned()
    } else {
        format!("{prefix}.{key}")
    }
}

fn value(v: &Bound<'_, PyAny>, key: &str, depth: usize) -> Result<toml::Value, NotToml> {
    let bad = |message: String| NotToml {
        key: key.to_owned(),
        message,
    };
    if depth > MAX_DEPTH {
        return Err(bad(format!("nested deeper than {MAX_DEPTH} levels")));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(toml::Value::Boolean(v.is_truthy().unwrap_or(false)));
    }
    if v.is_instance_of::<PyInt>() {
        return v
            .extract::<i64>()
            .map(toml::Value::Integer)
            .map_err(|_| bad(format!("integer {v} is outside the 64-bit range")));
    }
    if v.is_instance_of::<PyFloat>() {
        return v
            .extract::<f64>()
            .map(toml::Value::Float)
            .map_err(|e| bad(e.to_string()));
    }
    if let Ok(s) = v.cast::<PyString>() {
        return s
            .to_str()
            .map(|s| toml::Value::String(s.to_owned()))
            .map_err(|_| bad("the string is not valid UTF-8".into()));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut t = toml::Table::new();
        for (k, item) in d.iter() {
            let name = k.cast::<PyString>().ok().and_then(|s| s.to_str().ok());
            let Some(k) = name.map(str::to_owned) else {
                return Err(bad(format!(
                    "keys must be strings, got {} {}",
                    type_name(&k),
                    k.repr().map_or_else(|_| "?".into(), |r| r.to_string())
                )));
            };
            let path = join(key, &k);
            t.insert(k, value(&item, &path, depth + 1)?);
        }
        return Ok(toml::Value::Table(t));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let mut items = Vec::new();
        for (i, item) in v.try_iter().map_err(|e| bad(e.to_string()))?.enumerate() {
            let item = item.map_err(|e| bad(e.to_string()))?;
            items.push(value(&item, &format!("{key}[{i}]"), depth + 1)?);
        }
        return Ok(toml::Value::Array(items));
    }
    // numpy scalars and arrays: their plain Python value.
    if let Ok(plain) = v.call_method0("tolist")
        && !plain.is(v)
    {
        return value(&plain, key, depth + 1);
    }
    let what = if v.is_none() {
        "None".to_owned()
    } else {
        type_name(v)
    };
    Err(bad(format!(
        "{what} is not a scenario value (use a number, string, bool, list or dict)"
    )))
}
