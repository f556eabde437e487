//! Validation of `[[obstacles]]` (shapes, appearance times) and `[avoidance]`.

use glam::DVec2;
use standoff_obstacles::{Obstacle, ObstacleField, PaperConfig, Planner};

use super::{Checker, Rule};
use crate::file::{AvoidanceFile, ObstacleFile};
use crate::keyed::Keyed;
use crate::limits;
use crate::locate::KeyPath;
use crate::scenario::{ObstacleSettings, TargetSpec, UavConfig};

impl Checker<'_> {
    pub(super) fn obstacles(
        &mut self,
        list: Vec<ObstacleFile>,
        avoidance: Option<AvoidanceFile>,
        uavs: Option<&[UavConfig]>,
        target: Option<&TargetSpec>,
    ) -> Option<ObstacleSettings> {
        let p = KeyPath::root().key("obstacles");
        if list.len() > limits::MAX_OBSTACLES {
            self.problem(
                &p,
                format!(
                    "lists {} obstacles, more than the limit of {}",
                    list.len(),
                    limits::MAX_OBSTACLES
                ),
            );
            return None;
        }
        let mut obstacles = Vec::with_capacity(list.len());
        let mut ok = true;
        for (i, o) in list.into_iter().enumerate() {
            match self.obstacle(o, &p.index(i)) {
                Some(o) => obstacles.push(o),
                None => ok = false,
            }
        }
        let a = avoidance.unwrap_or_default();
        let ap = KeyPath::root().key("avoidance");
        let planner = self
            .keyed_or(a.planner.as_deref(), &ap.key("planner"), PlannerKind::Exact)
            .map(PlannerKind::planner);
        let margin = match a.safety_margin_m {
            None => Some(None),
            Some(m) => self
                .check(m, &ap.key("safety_margin_m"), Rule::NonNegative)
                .map(Some),
        };
        if !ok {
            return None;
        }
        let field = ObstacleField::new(obstacles);
        // Defined but doubtful: starting inside a no-fly zone, a target inside one.
        for (i, u) in uavs.unwrap_or_default().iter().enumerate() {
            if field.point_clearance_m(u.start.pos, 0.0) < 0.0 {
                self.warn(
                    &KeyPath::root().key("uavs").index(i).key("position_m"),
                    "the UAV starts inside an obstacle: it leaves it by the shortest way first",
                );
            }
        }
        if let Some(t) = target
            && field.point_clearance_m(t.initial_pos(), 0.0) < 0.0
        {
            self.warn(
                &KeyPath::root().key("target"),
                "the target starts inside an obstacle: the UAVs orbit outside the obstacle's boundary",
            );
        }
        Some(ObstacleSettings {
            field,
            planner: planner?,
            safety_margin_m: margin?,
        })
    }

    fn obstacle(&mut self, o: ObstacleFile, p: &KeyPath) -> Option<Obstacle> {
        let shape_key = p.key("shape");
        let name = self.required(o.shape.clone(), &shape_key)?;
        let shape: Shape = self.keyed(&name, &shape_key)?;
        let allowed = shape.keys();
        let present = [
            ("center_m", o.center_m.is_some()),
            ("radius_m", o.radius_m.is_some()),
            ("vertices_m", o.vertices_m.is_some()),
            ("half_extents_m", o.half_extents_m.is_some()),
            ("rotation_deg", o.rotation_deg.is_some()),
            ("from_m", o.from_m.is_some()),
            ("to_m", o.to_m.is_some()),
        ];
        let mut stray = false;
        for (key, given) in present {
            if given && !allowed.contains(&key) {
                self.problem(
                    &p.key(key),
                    format!(
                        "is not a key of obstacle shape {name:?} (its keys: {}, appears_at_s)",
                        allowed.join(", ")
                    ),
                );
                stray = true;
            }
        }
        let appears = self.num_or(
            o.appears_at_s,
            &p.key("appears_at_s"),
            Rule::NonNegative,
            0.0,
        );
        let built = match shape {
            Shape::Circle => {
                let c = self.req_point(o.center_m, &p.key("center_m"));
                let r = self.num(o.radius_m, &p.key("radius_m"), Rule::Positive);
                Obstacle::circle(c?, r?)
            }
            Shape::Polygon => {
                let key = p.key("vertices_m");
                let v = self.required(o.vertices_m, &key)?;
                if v.len() > limits::MAX_POLYGON_VERTICES {
                    self.problem(
                        &key,
                        format!(
                            "lists {} vertices, more than the limit of {}",
                            v.len(),
                            limits::MAX_POLYGON_VERTICES
                        ),
                    );
                    return None;
                }
                let mut pts = Vec::with_capacity(v.len());
                for (i, pt) in v.into_iter().enumerate() {
                    pts.push(self.point(pt, &key.index(i)));
                }
                let pts: Option<Vec<DVec2>> = pts.into_iter().collect();
                Obstacle::convex_polygon(&pts?)
            }
            Shape::Rectangle => {
                let c = self.req_point(o.center_m, &p.key("center_m"));
                let key = p.key("half_extents_m");
                let h = self.required(o.half_extents_m, &key).and_then(|h| {
                    let x = self.check(h[0], &key.index(0), Rule::Positive);
                    let y = self.check(h[1], &key.index(1), Rule::Positive);
                    Some(DVec2::new(x?, y?))
                });
                let rot = self.num_or(o.rotation_deg, &p.key("rotation_deg"), Rule::Finite, 0.0);
                Obstacle::rectangle(c?, h?, rot?.to_radians())
            }
            Shape::Capsule => {
                let a = self.req_point(o.from_m, &p.key("from_m"));
                let b = self.req_point(o.to_m, &p.key("to_m"));
                let r = self.num(o.radius_m, &p.key("radius_m"), Rule::Positive);
                Obstacle::capsule(a?, b?, r?)
            }
        };
        if stray {
            return None;
        }
        match built.and_then(|o| o.appearing_at(appears.unwrap_or(0.0))) {
            Ok(o) => appears.map(|_| o),
            Err(e) => {
                self.problem(p, e.to_string());
                None
            }
        }
    }

    fn req_point(&mut self, v: Option<[f64; 2]>, key: &KeyPath) -> Option<DVec2> {
        let v = self.required(v, key)?;
        self.point(v, key)
    }
}

/// The value of `avoidance.planner`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PlannerKind {
    Exact,
    Paper,
}

impl Keyed for PlannerKind {
    const WHAT: &'static str = "planner";
    const ALL: &'static [Self] = &[Self::Exact, Self::Paper];

    fn key(self) -> &'static str {
        match self {
            Self::Exact => "exact",
            Self::Paper => "paper",
        }
    }
}

impl PlannerKind {
    /// The planner, the paper's with its default configuration.
    fn planner(self) -> Planner {
        match self {
            Self::Exact => Planner::Exact,
            Self::Paper => Planner::Paper(PaperConfig::default()),
        }
    }
}

/// The value of `obstacles[].shape`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Shape {
    Circle,
    Polygon,
    Rectangle,
    Capsule,
}

impl Keyed for Shape {
    const WHAT: &'static str = "obstacle shape";
    const ALL: &'static [Self] = &[Self::Circle, Self::Polygon, Self::Rectangle, Self::Capsule];

    fn key(self) -> &'static str {
        match self {
            Self::Circle => "circle",
            Self::Polygon => "polygon",
            Self::Rectangle => "rectangle",
            Self::Capsule => "capsule",
        }
    }
}

impl Shape {
    /// The keys of an obstacle of this shape, besides `shape` and `appears_at_s`.
    fn keys(self) -> &'static [&'static str] {
        match self {
            Self::Circle => &["center_m", "radius_m"],
            Self::Polygon => &["vertices_m"],
            Self::Rectangle => &["center_m", "half_extents_m", "rotation_deg"],
            Self::Capsule => &["from_m", "to_m", "radius_m"],
        }
    }
}
