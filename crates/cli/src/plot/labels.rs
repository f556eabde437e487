//! What the plots call things: the paper's names of the guidance laws and panel titles.

use standoff_sim::{LawKind, Scenario};

/// The paper's name of a guidance law (`LVFG`, `TVFG`, `T+LVFG`, ...).
pub fn law_label(law: LawKind) -> &'static str {
    match law {
        LawKind::Lvfg => "LVFG",
        LawKind::Tvfg => "TVFG",
        LawKind::TangentLyapunov => "T+LVFG",
        LawKind::Npfg => "NPFG",
        LawKind::L1 => "L1",
        _ => "T+LVFG+",
    }
}

/// [`law_label`] for a law's scenario-file key; unknown keys are shown as they are.
pub fn law_key_label(key: &str) -> String {
    LawKind::from_key(key).map_or_else(|| key.to_owned(), |l| law_label(l).to_owned())
}

/// The scenario name plus its wind, e.g. `fig12-wind02 (wind 2 m/s toward -45 deg)`.
pub fn panel_title(scenario: &Scenario) -> String {
    let w = scenario.wind_vel();
    if w.length() > 0.0 {
        let speed = format!("{:.2}", w.length());
        let speed = speed.trim_end_matches('0').trim_end_matches('.');
        let toward = format!("{:.1}", w.y.atan2(w.x).to_degrees());
        let toward = toward.trim_end_matches('0').trim_end_matches('.');
        format!("{} (wind {speed} m/s toward {toward} deg)", scenario.name)
    } else {
        scenario.name.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn law_labels() {
        assert_eq!(law_key_label("tlvfg"), "T+LVFG");
        assert_eq!(law_key_label("lvfg"), "LVFG");
        assert_eq!(law_key_label("mystery"), "mystery");
    }
}
