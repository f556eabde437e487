//! The guidance laws and Prop. 4 over arrays: one Rust loop per call over numpy buffers
//! (no per-element Python; each input copied once out of its buffer, whatever its
//! strides, and the law's loop run without the GIL), every element computed by the scalar law of
//! `standoff-guidance` exactly as the simulator calls it.

use std::cell::RefCell;

use glam::DVec2;
use pyo3::buffer::PyBuffer;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyByteArray;
use standoff_guidance::{
    GuidanceInput, GuidanceLaw, GuidanceMode, InfeasibleOrbit, L1, Lvfg, Npfg, OrbitDirection,
    TangentLyapunov, TangentLyapunovPlus, Tvfg, UavLimits, UavState,
};
use standoff_sim::{Keyed, LawKind};

/// The mode keys, indexed by the codes `command` writes.
pub use standoff_sim::MODE_KEYS;

/// The law keys `command` accepts, in the docs' order.
pub fn law_keys() -> Vec<&'static str> {
    LawKind::ALL.iter().map(|l| l.key()).collect()
}

/// `mode`'s index in [`MODE_KEYS`]; 255 for a mode without a key there (as the C ABI's
/// `STANDOFF_MODE_OTHER`).
fn mode_code(mode: GuidanceMode) -> u8 {
    let key = standoff_sim::mode_key(mode);
    MODE_KEYS
        .iter()
        .position(|k| *k == key)
        .map_or(u8::MAX, |i| i as u8)
}

/// One input array, copied out of its buffer: every element, or one value for all
/// (`stride` 0).
struct Input {
    data: Vec<f64>,
    stride: usize,
}

impl Input {
    #[inline]
    fn at(&self, i: usize) -> f64 {
        self.data[i * self.stride]
    }
}

/// Largest input copies kept for the next call, per thread (f64 values, all inputs together):
/// reusing them spares a large call the page faults of fresh memory.
const KEEP_VALUES: usize = 8 << 20;

thread_local! {
    /// The input copies of the last call on this thread, for reuse.
    static SPARE: RefCell<Vec<Vec<f64>>> = const { RefCell::new(Vec::new()) };
}

/// The inputs of one call: float64 buffers (any strides) of `n` elements or of one, copied
/// out into reused vectors ([`give_back`] returns them).
fn inputs(py: Python<'_>, n: usize, objs: &[(&str, &Bound<'_, PyAny>)]) -> PyResult<Vec<Input>> {
    let mut spare = SPARE.with(|s| std::mem::take(&mut *s.borrow_mut()));
    objs.iter()
        .map(|(name, obj)| {
            let buf = PyBuffer::<f64>::get(obj)
                .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
            let len = buf.item_count();
            let stride = match len {
                1 => 0,
                len if len == n => 1,
                len => {
                    return Err(PyValueError::new_err(format!(
                        "{name}: {len} values for {n} states"
                    )));
                }
            };
            let mut data = spare.pop().unwrap_or_default();
            data.resize(len, 0.0);
            buf.copy_to_slice(py, &mut data)
                .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
            Ok(Input { data, stride })
        })
        .collect()
}

/// Keeps the inputs' vectors for the next call on this thread (up to [`KEEP_VALUES`]).
fn give_back(inputs: Vec<Input>) {
    let kept: Vec<Vec<f64>> = inputs.into_iter().map(|i| i.data).collect();
    if kept.iter().map(Vec::capacity).sum::<usize>() <= KEEP_VALUES {
        SPARE.with(|s| *s.borrow_mut() = kept);
    }
}

/// Copies `values` into the writable float64/uint8 buffer `obj` of the same length.
fn output<T: pyo3::buffer::Element + Copy>(
    py: Python<'_>,
    name: &str,
    obj: &Bound<'_, PyAny>,
    values: &[T],
) -> PyResult<()> {
    let buf = PyBuffer::<T>::get(obj).map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    buf.copy_from_slice(py, values)
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))
}

/// A law for many independent states.
enum Law {
    Stateless(Box<dyn GuidanceLaw>),
    /// L1 remembers the previous sample's `eta`: it is forgotten before each state.
    L1(L1),
}

impl Law {
    #[inline]
    fn command(&self, input: &GuidanceInput) -> standoff_guidance::GuidanceCommand {
        match self {
            Self::Stateless(law) => law.command(input),
            Self::L1(law) => {
                law.reset();
                law.command(input)
            }
        }
    }

    fn field(&self, rel_pos: DVec2) -> DVec2 {
        match self {
            Self::Stateless(law) => law.field(rel_pos),
            Self::L1(law) => law.field(rel_pos),
        }
    }
}

/// The law of key `law` about a circle of `radius_m`.
fn build_law(
    law: &str,
    radius_m: f64,
    direction: &str,
    infeasible_orbit: &str,
    nominal_speed_m_s: f64,
) -> PyResult<Law> {
    let kind = LawKind::from_key(law)
        .ok_or_else(|| PyValueError::new_err(standoff_sim::keyed::unknown::<LawKind>(law)))?;
    let dir = <OrbitDirection as Keyed>::from_key(direction).ok_or_else(|| {
        PyValueError::new_err(standoff_sim::keyed::unknown::<OrbitDirection>(direction))
    })?;
    let infeasible = <InfeasibleOrbit as Keyed>::from_key(infeasible_orbit).ok_or_else(|| {
        PyValueError::new_err(standoff_sim::keyed::unknown::<InfeasibleOrbit>(
            infeasible_orbit,
        ))
    })?;
    let law: Box<dyn GuidanceLaw> = match kind {
        LawKind::Lvfg => Box::new(Lvfg::new(radius_m, dir)),
        LawKind::Tvfg => Box::new(Tvfg::new(radius_m, dir)),
        LawKind::TangentLyapunov => Box::new(TangentLyapunov::new(radius_m, dir)),
        LawKind::TangentLyapunovPlus => {
            Box::new(TangentLyapunovPlus::new(radius_m, dir).with_infeasible_orbit(infeasible))
        }
        LawKind::Npfg => Box::new(Npfg::new(radius_m, dir, nominal_speed_m_s)),
        LawKind::L1 => return Ok(Law::L1(L1::new(radius_m, dir))),
        _ => {
            return Err(PyValueError::new_err(format!(
                "law {law:?} is not vectorised"
            )));
        }
    };
    Ok(Law::Stateless(law))
}

/// Heading and speed commands of `law` for `n` states (see `standoff.guidance.command`).
/// Inputs are float64 arrays of `n` values or of one. Returns one bytearray of `18 n` bytes:
/// `n` headings (rad) and `n` speeds (m/s) as native-endian f64, then `n` feasibility bytes
/// (0/1) and `n` mode codes (indices into `MODES`).
#[pyfunction]
#[pyo3(signature = (
    law, n, rel_x, rel_y, heading_rad, speed_m_s, target_vx, target_vy, wind_x, wind_y,
    dt_s, radius_m, direction, turn_rate_max_rad_s, speed_min_m_s, speed_max_m_s,
    min_turn_radius_m, infeasible_orbit, nominal_speed_m_s
))]
#[allow(clippy::too_many_arguments)]
pub fn command<'py>(
    py: Python<'py>,
    law: &str,
    n: usize,
    rel_x: &Bound<'_, PyAny>,
    rel_y: &Bound<'_, PyAny>,
    heading_rad: &Bound<'_, PyAny>,
    speed_m_s: &Bound<'_, PyAny>,
    target_vx: &Bound<'_, PyAny>,
    target_vy: &Bound<'_, PyAny>,
    wind_x: &Bound<'_, PyAny>,
    wind_y: &Bound<'_, PyAny>,
    dt_s: f64,
    radius_m: f64,
    direction: &str,
    turn_rate_max_rad_s: f64,
    speed_min_m_s: f64,
    speed_max_m_s: f64,
    min_turn_radius_m: Option<f64>,
    infeasible_orbit: &str,
    nominal_speed_m_s: f64,
) -> PyResult<Bound<'py, PyByteArray>> {
    let law_obj = build_law(
        law,
        radius_m,
        direction,
        infeasible_orbit,
        nominal_speed_m_s,
    )?;
    let limits = UavLimits {
        speed_min_m_s,
        speed_max_m_s,
        turn_rate_max_rad_s,
        min_turn_radius_m,
    };
    let s = inputs(
        py,
        n,
        &[
            ("rel_x", rel_x),
            ("rel_y", rel_y),
            ("heading_rad", heading_rad),
            ("speed_m_s", speed_m_s),
            ("target_vx", target_vx),
            ("target_vy", target_vy),
            ("wind_x", wind_x),
            ("wind_y", wind_y),
        ],
    )?;
    let [rx, ry, hd, sp, tvx, tvy, wx, wy] = s.as_slice() else {
        return Err(PyValueError::new_err("internal error: inputs"));
    };
    let len = n
        .checked_mul(18)
        .ok_or_else(|| PyValueError::new_err("too many states"))?;
    // The four outputs, written in place into one bytearray that numpy then views: headings
    // and speeds (native-endian f64), feasibility and mode codes (one byte each).
    let out = PyByteArray::new_with(py, len, |buf: &mut [u8]| {
        let (headings, rest) = buf.split_at_mut(8 * n);
        let (speeds, rest) = rest.split_at_mut(8 * n);
        let (feasible, modes) = rest.split_at_mut(n);
        py.detach(|| {
            let outs = headings
                .chunks_exact_mut(8)
                .zip(speeds.chunks_exact_mut(8))
                .zip(feasible.iter_mut().zip(modes.iter_mut()));
            for (i, ((h, s), (f, m))) in outs.enumerate() {
                let rel_pos = DVec2::new(rx.at(i), ry.at(i));
                let input = GuidanceInput {
                    rel_pos,
                    target_vel: DVec2::new(tvx.at(i), tvy.at(i)),
                    wind_vel: DVec2::new(wx.at(i), wy.at(i)),
                    uav: UavState::new(rel_pos, hd.at(i), sp.at(i)),
                    limits,
                    dt_s,
                };
                let cmd = law_obj.command(&input);
                h.copy_from_slice(&cmd.heading_rad.to_ne_bytes());
                s.copy_from_slice(&cmd.speed_m_s.to_ne_bytes());
                *f = u8::from(cmd.feasible);
                *m = mode_code(cmd.mode);
            }
        });
        Ok(())
    });
    give_back(s);
    out
}

/// The field direction of `law` at `n` relative positions (unit vectors, zero where the law
/// defines none), written into `out_x`, `out_y`.
#[pyfunction]
#[allow(clippy::too_many_arguments)]
pub fn field(
    py: Python<'_>,
    law: &str,
    n: usize,
    rel_x: &Bound<'_, PyAny>,
    rel_y: &Bound<'_, PyAny>,
    radius_m: f64,
    direction: &str,
    out_x: &Bound<'_, PyAny>,
    out_y: &Bound<'_, PyAny>,
) -> PyResult<()> {
    // npfg's field does not depend on its nominal airspeed.
    let law = build_law(law, radius_m, direction, "receding-horizon", 14.0)?;
    let s = inputs(py, n, &[("rel_x", rel_x), ("rel_y", rel_y)])?;
    let [rx, ry] = s.as_slice() else {
        return Err(PyValueError::new_err("internal error: inputs"));
    };
    let (mut ox, mut oy) = (vec![0.0; n], vec![0.0; n]);
    for i in 0..n {
        let f = law.field(DVec2::new(rx.at(i), ry.at(i)));
        ox[i] = f.x;
        oy[i] = f.y;
    }
    output(py, "out_x", out_x, &ox)?;
    output(py, "out_y", out_y, &oy)?;
    Ok(())
}

/// Prop. 4 (eq. 13-16) at `n` points, written into `out`
/// (`standoff_predict::coverage_probability`).
#[pyfunction]
pub fn coverage_probability(
    py: Python<'_>,
    n: usize,
    fov_radius_m: &Bound<'_, PyAny>,
    uncertainty_radius_m: &Bound<'_, PyAny>,
    distance_m: &Bound<'_, PyAny>,
    out: &Bound<'_, PyAny>,
) -> PyResult<()> {
    let s = inputs(
        py,
        n,
        &[
            ("fov_radius_m", fov_radius_m),
            ("uncertainty_radius_m", uncertainty_radius_m),
            ("distance_m", distance_m),
        ],
    )?;
    let [rc, rt, d] = s.as_slice() else {
        return Err(PyValueError::new_err("internal error: inputs"));
    };
    let values: Vec<f64> = (0..n)
        .map(|i| standoff_predict::coverage_probability(rc.at(i), rt.at(i), d.at(i)))
        .collect();
    output(py, "out", out, &values)?;
    Ok(())
}
