//! Resource limits: sizes a scenario may ask for before validation refuses it.
//!
//! They keep a typo (`duration_s = 1e12`) from exhausting memory or running for days; each
//! refusal names the limit.

/// Largest scenario file read (bytes): 16 MiB.
pub const MAX_SCENARIO_BYTES: u64 = 16 << 20;
/// Largest road map file read (bytes): 64 MiB.
pub const MAX_MAP_BYTES: u64 = 64 << 20;
/// Most steps of one run.
pub const MAX_STEPS: u64 = 10_000_000;
/// Most UAVs in one scenario.
pub const MAX_UAVS: usize = 64;
/// Most trajectory samples kept in memory, counted per UAV (about 120 bytes each).
pub const MAX_RECORDED_UAV_SAMPLES: u64 = 2_000_000;
/// Most waypoints of a waypoint target.
pub const MAX_WAYPOINTS: usize = 100_000;
/// Most particles of a predictor.
pub const MAX_PARTICLES: u64 = 1_000_000;
/// Most destination candidates per planning cycle.
pub const MAX_CANDIDATES: u64 = 100_000;
/// Most particle updates of a whole run (particles x planning cycles x UAVs).
pub const MAX_PARTICLE_UPDATES: u64 = 20_000_000_000;
/// Most obstacles.
pub const MAX_OBSTACLES: usize = 10_000;
/// Most vertices of one polygon obstacle.
pub const MAX_POLYGON_VERTICES: usize = 1_000;
/// Longest scenario or UAV name (characters).
pub const MAX_NAME_CHARS: usize = 200;
