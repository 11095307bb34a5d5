//! The registry of the planning laws (`plan.method`) and the tracking laws
//! (`ctrl.method`): one row per law in [`PLANNING_LAWS`] and
//! [`TRACKING_LAWS`].
//!
//! A row ([`LawRow`]) holds what the control code needs of a law: its name
//! and integer value, a short label, its gains ([`GainSpec`]: name, default,
//! range) and a function that builds the law object from the gain values,
//! checking them. The planner and the tracker build every row of their
//! table (so every gain is validated whatever law is chosen) and keep the
//! chosen one; the controller FMU declares the gains and the Enumeration
//! items from the rows, with the units and descriptions it gives them
//! (`src/fmus/controller/laws.rs`). Nothing here knows about FMI.
//!
//! Adding a law: its formula in a file of this directory (a [`RadialLaw`]
//! with a constructor that checks its parameters, see the other files), and
//! a row in the table (and the FMU's unit and description of each new gain
//! and of the Enumeration item). A gain shared with another law (such as `plan.Tp`) is
//! a `const` [`GainSpec`] named in both rows and declared once, where it
//! first appears. The FMU declares the gains of a table as one block, in
//! the order of their first appearance in the table: a new law's row goes at
//! the end, so its gains follow the existing ones (the parameters declared
//! after the block get new value references).
//!
//! [`RadialLaw`]: super::RadialLaw

use super::{
    ConvergenceLaw, Elementwise, ExplicitTime, FiniteTime, FiniteTimePower, LawError, NormForm,
    PredefinedTime, Proportional, SlidingMode, SlidingSurface,
};
use nalgebra::Vector6;
use std::fmt;
use std::sync::Arc;

/// A planning law as the planner uses it: the rate `e_dot = law(e)` of the
/// pose error (paper eq. 56 and the comparators).
pub trait PlanningLaw: fmt::Debug + Send + Sync {
    /// `law(e)`; exactly zero at `e = 0`.
    fn rate(&self, e: &Vector6<f64>) -> Vector6<f64>;
}

impl<L: ConvergenceLaw<6> + fmt::Debug + Send + Sync> PlanningLaw for L {
    #[inline]
    fn rate(&self, e: &Vector6<f64>) -> Vector6<f64> {
        ConvergenceLaw::rate(self, e)
    }
}

/// A tracking law as the tracker uses it (paper eqs. 63-65).
pub trait TrackingLaw: fmt::Debug + Send + Sync {
    /// `(s, Phi'(e) de + reaching(s))` for the error `e` and rate error `de`:
    /// the sliding variable and what is subtracted from `qdd_d` besides the
    /// robust term `k sat(s/phi)`.
    fn terms(&self, e: &Vector6<f64>, de: &Vector6<f64>) -> (Vector6<f64>, Vector6<f64>);
}

/// The interval a gain must lie in (the FMU declares it as the parameter's
/// `min`/`max` and refuses a value outside it); the law's constructor checks
/// its own conditions.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainRange {
    pub lo: f64,
    pub lo_open: bool,
    pub hi: f64,
    pub hi_open: bool,
}

impl GainRange {
    /// `(0, inf)`.
    pub const POSITIVE: GainRange = GainRange::open(0.0, f64::INFINITY);
    /// `[0, inf)`.
    pub const NON_NEGATIVE: GainRange = GainRange {
        lo: 0.0,
        lo_open: false,
        hi: f64::INFINITY,
        hi_open: true,
    };
    /// `(lo, hi)`.
    pub const fn open(lo: f64, hi: f64) -> Self {
        GainRange {
            lo,
            lo_open: true,
            hi,
            hi_open: true,
        }
    }
}

/// One gain of a law: the name the law reads it by (the FMU's parameter
/// name, `"plan.Tp"`), its default and the interval it must lie in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainSpec {
    pub name: &'static str,
    pub default: f64,
    pub range: GainRange,
}

/// One law of a table: its name, value and label, and how it is built.
pub struct LawRow<B> {
    /// Name (`"explicit_time"`, the FMU's Enumeration item).
    pub name: &'static str,
    /// Value (the FMU's item value).
    pub value: i32,
    /// Short name (`"explicit-time"`).
    pub label: &'static str,
    /// The gains the law uses.
    pub gains: &'static [GainSpec],
    /// Builds the law from the gain values (read by name from the [`Gains`]),
    /// checking them; `None`: no law (no pose feedback, no torque).
    pub build: B,
}

/// The result of building a planning law.
pub type PlanBuilt = Result<Option<Arc<dyn PlanningLaw>>, LawError>;
/// The result of building a tracking law.
pub type TrackBuilt = Result<Option<Arc<dyn TrackingLaw>>, LawError>;

/// A row of [`PLANNING_LAWS`]: built from the gain values.
pub type PlanLaw = LawRow<fn(&Gains) -> PlanBuilt>;
/// A row of [`TRACKING_LAWS`]: built from the gain values and the floor
/// `delta` (`ctrl.delta`) of `|e|` in the surfaces' singular factors.
pub type TrackLaw = LawRow<fn(&Gains, f64) -> TrackBuilt>;

impl<B> PartialEq for LawRow<B> {
    fn eq(&self, other: &Self) -> bool {
        self.value == other.value && self.name == other.name
    }
}

impl<B> fmt::Debug for LawRow<B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LawRow")
            .field("name", &self.name)
            .field("value", &self.value)
            .finish_non_exhaustive()
    }
}

impl<B> LawRow<B> {
    /// The row of `table` named `name`.
    pub fn named(table: &'static [Self], name: &str) -> Option<&'static Self> {
        table.iter().find(|r| r.name == name)
    }
    /// The row of `table` with the interface value `value`.
    pub fn with_value(table: &'static [Self], value: i32) -> Option<&'static Self> {
        table.iter().find(|r| r.value == value)
    }
    /// The rows of `table` by increasing value (the Enumeration's order).
    pub fn by_value(table: &'static [Self]) -> Vec<&'static Self> {
        let mut rows: Vec<&Self> = table.iter().collect();
        rows.sort_by_key(|r| r.value);
        rows
    }
}

/// The values of the gains of a table of laws, by name: every gain of the
/// table once, in the order of its first appearance.
#[derive(Clone, Debug, PartialEq)]
pub struct Gains(Vec<(&'static GainSpec, f64)>);

impl Gains {
    /// Every gain of `table` at its default.
    pub fn defaults<B>(table: &'static [LawRow<B>]) -> Self {
        let mut v: Vec<(&'static GainSpec, f64)> = Vec::new();
        for g in table.iter().flat_map(|r| r.gains) {
            if !v.iter().any(|(s, _)| s.name == g.name) {
                v.push((g, g.default));
            }
        }
        Gains(v)
    }
    /// The value of the gain `name`; NaN (which no law accepts) if the table
    /// has no such gain.
    pub fn get(&self, name: &str) -> f64 {
        self.0
            .iter()
            .find(|(s, _)| s.name == name)
            .map_or(f64::NAN, |(_, v)| *v)
    }
    /// Sets the gain `name`; `false` (and nothing set) if the table has no
    /// such gain.
    #[must_use]
    pub fn set(&mut self, name: &str, value: f64) -> bool {
        match self.0.iter_mut().find(|(s, _)| s.name == name) {
            Some((_, v)) => {
                *v = value;
                true
            }
            None => false,
        }
    }
    /// Every gain and its value.
    pub fn iter(&self) -> impl Iterator<Item = (&'static GainSpec, f64)> + '_ {
        self.0.iter().copied()
    }
    /// Every gain's value, in [`Gains::iter`]'s order.
    pub fn values_mut(&mut self) -> impl Iterator<Item = &mut f64> {
        self.0.iter_mut().map(|(_, v)| v)
    }
}

/// Builds every row of `table` (each checks its gains, in table order), then
/// `chosen`: the chosen law, or the first error.
fn build_all<B, T>(
    table: &'static [LawRow<B>],
    chosen: &LawRow<B>,
    build: impl Fn(&B) -> Result<T, LawError>,
) -> Result<T, LawError> {
    for row in table {
        build(&row.build)?;
    }
    build(&chosen.build)
}

/// Builds every planning law from `gains` (validating every gain) and
/// returns `chosen` (`None` for no pose feedback).
pub fn build_planning(chosen: &PlanLaw, gains: &Gains) -> PlanBuilt {
    build_all(PLANNING_LAWS, chosen, |b| b(gains))
}

/// Builds every tracking law from `gains` and `delta` (validating every
/// gain) and returns `chosen` (`None` for no torque).
pub fn build_tracking(chosen: &TrackLaw, gains: &Gains, delta: f64) -> TrackBuilt {
    build_all(TRACKING_LAWS, chosen, |b| b(gains, delta))
}

fn plan(law: impl PlanningLaw + 'static) -> Option<Arc<dyn PlanningLaw>> {
    Some(Arc::new(law))
}

fn track(law: impl TrackingLaw + 'static) -> Option<Arc<dyn TrackingLaw>> {
    Some(Arc::new(law))
}

/// `plan.Tp`: the explicit-time and the predefined-time planning horizon.
const PLAN_TP: GainSpec = GainSpec {
    name: "plan.Tp",
    default: 5.0,
    range: GainRange::POSITIVE,
};

/// The planning laws, all vector-norm forms ([`NormForm`]). The first row is
/// the default.
pub const PLANNING_LAWS: &[PlanLaw] = &[
    LawRow {
        name: "explicit_time",
        value: 1,
        label: "explicit-time",
        gains: &[
            PLAN_TP,
            GainSpec {
                name: "plan.m",
                default: 0.25,
                range: GainRange::open(0.0, 0.5),
            },
            GainSpec {
                name: "plan.ec",
                default: 3.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g| {
            let law = ExplicitTime::new(g.get("plan.ec"), g.get("plan.m"), g.get("plan.Tp"))?;
            Ok(plan(NormForm(law)))
        },
    },
    LawRow {
        name: "proportional",
        value: 3,
        label: "proportional",
        gains: &[GainSpec {
            name: "plan.K",
            default: 3.0,
            range: GainRange::NON_NEGATIVE,
        }],
        build: |g| Ok(plan(NormForm(Proportional::new(g.get("plan.K"))?))),
    },
    LawRow {
        name: "finite_time",
        value: 2,
        label: "finite-time",
        gains: &[
            GainSpec {
                name: "plan.c",
                default: 0.2,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                name: "plan.alpha",
                default: 0.7,
                range: GainRange::open(0.5, 1.0),
            },
        ],
        build: |g| {
            let law = FiniteTime::new(g.get("plan.c"), g.get("plan.alpha"))?;
            Ok(plan(NormForm(law)))
        },
    },
    LawRow {
        name: "dls_only",
        value: 4,
        label: "DLS only",
        gains: &[],
        build: |_| Ok(None),
    },
    LawRow {
        name: "predefined_time",
        value: 5,
        label: "predefined-time",
        gains: &[
            GainSpec {
                name: "plan.p",
                default: 0.3,
                range: GainRange::open(0.0, 1.0),
            },
            PLAN_TP,
        ],
        build: |g| {
            let law = PredefinedTime::new(g.get("plan.p"), g.get("plan.Tp"))?;
            Ok(plan(NormForm(law)))
        },
    },
];

/// `ctrl.Tc`: the explicit-time and the predefined-time tracking horizon.
const CTRL_TC: GainSpec = GainSpec {
    name: "ctrl.Tc",
    default: 2.5,
    range: GainRange::POSITIVE,
};

/// The tracking laws, elementwise sliding modes ([`SlidingMode`]; the
/// conventional law is a surface without reaching term). The first row is
/// the default.
pub const TRACKING_LAWS: &[TrackLaw] = &[
    LawRow {
        name: "explicit_time",
        value: 1,
        label: "explicit-time SMC",
        gains: &[
            CTRL_TC,
            GainSpec {
                name: "ctrl.m",
                default: 0.3,
                range: GainRange::open(0.0, 0.5),
            },
            GainSpec {
                name: "ctrl.esc",
                default: 0.05,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                name: "ctrl.sc",
                default: 1.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g, delta| {
            let (m, tc) = (g.get("ctrl.m"), g.get("ctrl.Tc"));
            let surface = SlidingSurface::new(ExplicitTime::new(g.get("ctrl.esc"), m, tc)?, delta)?;
            let reaching = Elementwise(ExplicitTime::new(g.get("ctrl.sc"), m, tc)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        name: "off",
        value: 0,
        label: "off",
        gains: &[],
        build: |_, _| Ok(None),
    },
    LawRow {
        name: "predefined_time",
        value: 2,
        label: "predefined-time SMC",
        gains: &[
            GainSpec {
                name: "ctrl.p",
                default: 0.3,
                range: GainRange::open(0.0, 1.0),
            },
            CTRL_TC,
        ],
        build: |g, delta| {
            let (p, tc) = (g.get("ctrl.p"), g.get("ctrl.Tc"));
            let surface = SlidingSurface::new(PredefinedTime::new(p, tc)?, delta)?;
            let reaching = Elementwise(PredefinedTime::new(p, tc)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        name: "finite_time",
        value: 3,
        label: "finite-time SMC",
        gains: &[
            GainSpec {
                name: "ctrl.beta",
                default: 1.0,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                name: "ctrl.g",
                default: 0.5,
                range: GainRange::open(0.0, 1.0),
            },
            GainSpec {
                name: "ctrl.rho",
                default: 2.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g, delta| {
            let gamma = g.get("ctrl.g");
            let surface =
                SlidingSurface::new(FiniteTimePower::new(g.get("ctrl.beta"), gamma)?, delta)?;
            let reaching = Elementwise(FiniteTimePower::new(g.get("ctrl.rho"), gamma)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        name: "conventional",
        value: 4,
        label: "conventional SMC",
        gains: &[GainSpec {
            name: "ctrl.lambda",
            default: 2.0,
            range: GainRange::POSITIVE,
        }],
        build: |g, delta| {
            let surface = SlidingSurface::new(Proportional::new(g.get("ctrl.lambda"))?, delta)?;
            Ok(track(surface))
        },
    },
];

/// The first (default) planning law.
pub const DEFAULT_PLANNING: &PlanLaw = &PLANNING_LAWS[0];
/// The first (default) tracking law.
pub const DEFAULT_TRACKING: &TrackLaw = &TRACKING_LAWS[0];

/// The planning law named `name` (`"explicit_time"`).
pub fn planning_law(name: &str) -> Option<&'static PlanLaw> {
    LawRow::named(PLANNING_LAWS, name)
}

/// The tracking law named `name` (`"explicit_time"`, `"off"`).
pub fn tracking_law(name: &str) -> Option<&'static TrackLaw> {
    LawRow::named(TRACKING_LAWS, name)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_table<B>(table: &'static [LawRow<B>]) {
        let rows = LawRow::by_value(table);
        for w in rows.windows(2) {
            assert!(w[0].value < w[1].value, "values unique");
        }
        for r in table {
            assert!(table.iter().filter(|o| o.name == r.name).count() == 1);
        }
        // a gain shared by two laws is the same specification in both
        for g in table.iter().flat_map(|r| r.gains) {
            for h in table.iter().flat_map(|r| r.gains) {
                assert!(g.name != h.name || g == h, "{} differs", g.name);
            }
        }
    }

    #[test]
    fn tables_are_consistent_and_every_law_builds_at_its_defaults() {
        check_table(PLANNING_LAWS);
        check_table(TRACKING_LAWS);
        let g = Gains::defaults(PLANNING_LAWS);
        for r in PLANNING_LAWS {
            let law = build_planning(r, &g).unwrap();
            assert_eq!(law.is_none(), r.name == "dls_only");
            for s in r.gains {
                assert!(g.get(s.name).is_finite(), "{}", s.name);
            }
        }
        let g = Gains::defaults(TRACKING_LAWS);
        for r in TRACKING_LAWS {
            let law = build_tracking(r, &g, 1e-6).unwrap();
            assert_eq!(law.is_none(), r.name == "off");
        }
        let names: Vec<&str> = Gains::defaults(PLANNING_LAWS)
            .iter()
            .map(|(s, _)| s.name)
            .collect();
        assert_eq!(
            names,
            [
                "plan.Tp",
                "plan.m",
                "plan.ec",
                "plan.K",
                "plan.c",
                "plan.alpha",
                "plan.p"
            ]
        );
    }

    #[test]
    fn every_gain_is_validated_whatever_the_law() {
        let mut g = Gains::defaults(PLANNING_LAWS);
        assert!(g.set("plan.alpha", 0.2));
        assert!(!g.set("plan.nonesuch", 0.2));
        let e = build_planning(planning_law("dls_only").unwrap(), &g).unwrap_err();
        assert_eq!(e.name, "alpha");
        let mut g = Gains::defaults(TRACKING_LAWS);
        assert!(g.set("ctrl.lambda", -1.0));
        let e = build_tracking(tracking_law("off").unwrap(), &g, 1e-6).unwrap_err();
        assert_eq!(e.name, "K");
        let g = Gains::defaults(TRACKING_LAWS);
        let e = build_tracking(tracking_law("off").unwrap(), &g, 0.0).unwrap_err();
        assert_eq!(e.name, "delta");
    }
}
