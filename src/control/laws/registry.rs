//! The registry of the planning laws (`plan.method`) and the tracking laws
//! (`ctrl.method`): one row per law in [`PLANNING_LAWS`] and
//! [`TRACKING_LAWS`].
//!
//! A row ([`LawRow`]) holds what the control code needs of a law: its kind
//! ([`PlanKind`], [`TrackKind`], whose discriminant is the law's integer
//! value), its gains ([`GainSpec`]: key, default, range; the keys are
//! [`PlanGain`] and [`TrackGain`]) and a function that builds the law object
//! from the gain values, checking them. The planner and the tracker build
//! every row of their table (so every gain is validated whatever law is
//! chosen) and keep the chosen one; the controller FMU declares the gains and
//! the Enumeration items from the rows, with the names, units and
//! descriptions it gives them (`src/fmus/controller/laws.rs`). Nothing here
//! knows about FMI.
//!
//! Adding a law: its formula in a file of this directory (a [`RadialLaw`]
//! with a constructor that checks its parameters, see the other files), its
//! kind and any new gain keys, and a row in the table (and the FMU's names
//! and texts of the new kind and gains). A gain shared with another law
//! (such as [`PlanGain::Tp`]) is a `const` [`GainSpec`] named in both rows
//! and declared once, where it first appears. The FMU declares the gains of a
//! table as one block, in the order of their first appearance in the table:
//! a new law's row goes at the end, so its gains follow the existing ones
//! (the parameters declared after the block get new value references).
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

/// A planning law (`plan.method`); its discriminant is the law's interface
/// value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanKind {
    ExplicitTime = 1,
    FiniteTime = 2,
    Proportional = 3,
    DlsOnly = 4,
    PredefinedTime = 5,
}

/// A tracking law (`ctrl.method`); its discriminant is the law's interface
/// value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackKind {
    Off = 0,
    ExplicitTime = 1,
    PredefinedTime = 2,
    FiniteTime = 3,
    Conventional = 4,
}

/// A gain of the planning laws (docs/model.md section 6 symbols).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PlanGain {
    /// Explicit-time and predefined-time horizon `T_p` (s).
    Tp,
    /// Explicit-time exponent `m`.
    M,
    /// Explicit-time error bound `e_c`.
    Ec,
    /// Proportional gain `K` (1/s).
    K,
    /// Finite-time gain `c`.
    C,
    /// Finite-time exponent `alpha`.
    Alpha,
    /// Predefined-time exponent `p`.
    P,
}

/// A gain of the tracking laws (docs/model.md section 7 symbols).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TrackGain {
    /// Explicit-time and predefined-time horizon `T_c` (s).
    Tc,
    /// Explicit-time exponent `m`.
    M,
    /// Explicit-time joint error bound `e_sc`.
    Esc,
    /// Explicit-time sliding variable bound `s_c`.
    Sc,
    /// Predefined-time exponent `p`.
    P,
    /// Finite-time surface gain `beta`.
    Beta,
    /// Finite-time exponent `g`.
    G,
    /// Finite-time reaching gain `rho`.
    Rho,
    /// Conventional surface slope `lambda` (1/s).
    Lambda,
}

/// The kind of the laws of one table: its laws' identity, and the key of
/// their gains.
pub trait LawKind: Copy + Eq + fmt::Debug + Send + Sync + 'static {
    /// The key of a gain of the table's laws.
    type Gain: Copy + Eq + fmt::Debug + Send + Sync + 'static;
    /// The law's interface value.
    fn value(self) -> i32;
}

impl LawKind for PlanKind {
    type Gain = PlanGain;
    fn value(self) -> i32 {
        self as i32
    }
}

impl LawKind for TrackKind {
    type Gain = TrackGain;
    fn value(self) -> i32 {
        self as i32
    }
}

/// One gain of a law: the key the law reads it by, its default and the
/// interval it must lie in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GainSpec<G> {
    pub key: G,
    pub default: f64,
    pub range: GainRange,
}

/// One law of a table: its kind, its gains, and how it is built.
pub struct LawRow<K: LawKind, B> {
    /// Which law (its value is the interface's item value).
    pub kind: K,
    /// The gains the law uses.
    pub gains: &'static [GainSpec<K::Gain>],
    /// Builds the law from the gain values (read by key from the [`Gains`]),
    /// checking them; `None`: no law (no pose feedback, no torque).
    pub build: B,
}

/// The result of building a planning law.
pub type PlanBuilt = Result<Option<Arc<dyn PlanningLaw>>, LawError>;
/// The result of building a tracking law.
pub type TrackBuilt = Result<Option<Arc<dyn TrackingLaw>>, LawError>;

/// A row of [`PLANNING_LAWS`]: built from the gain values.
pub type PlanLaw = LawRow<PlanKind, fn(&Gains<PlanGain>) -> PlanBuilt>;
/// A row of [`TRACKING_LAWS`]: built from the gain values and the floor
/// `delta` (`ctrl.delta`) of `|e|` in the surfaces' singular factors.
pub type TrackLaw = LawRow<TrackKind, fn(&Gains<TrackGain>, f64) -> TrackBuilt>;

impl<K: LawKind, B> PartialEq for LawRow<K, B> {
    fn eq(&self, other: &Self) -> bool {
        self.kind == other.kind
    }
}

impl<K: LawKind, B> fmt::Debug for LawRow<K, B> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("LawRow")
            .field("kind", &self.kind)
            .finish_non_exhaustive()
    }
}

impl<K: LawKind, B> LawRow<K, B> {
    /// The law's interface value.
    pub fn value(&self) -> i32 {
        self.kind.value()
    }
    /// The row of `table` of law `kind`.
    pub fn of(table: &'static [Self], kind: K) -> Option<&'static Self> {
        table.iter().find(|r| r.kind == kind)
    }
    /// The row of `table` with the interface value `value`.
    pub fn with_value(table: &'static [Self], value: i32) -> Option<&'static Self> {
        table.iter().find(|r| r.value() == value)
    }
    /// The rows of `table` by increasing value (the Enumeration's order).
    pub fn by_value(table: &'static [Self]) -> Vec<&'static Self> {
        let mut rows: Vec<&Self> = table.iter().collect();
        rows.sort_by_key(|r| r.value());
        rows
    }
}

/// The values of the gains of a table of laws, by key: every gain of the
/// table once, in the order of its first appearance.
#[derive(Clone, Debug, PartialEq)]
pub struct Gains<G: 'static>(Vec<(&'static GainSpec<G>, f64)>);

impl<G: Copy + PartialEq + 'static> Gains<G> {
    /// Every gain of `table` at its default.
    pub fn defaults<K: LawKind<Gain = G>, B>(table: &'static [LawRow<K, B>]) -> Self {
        let mut v: Vec<(&'static GainSpec<G>, f64)> = Vec::new();
        for g in table.iter().flat_map(|r| r.gains) {
            if !v.iter().any(|(s, _)| s.key == g.key) {
                v.push((g, g.default));
            }
        }
        Gains(v)
    }
    /// The value of the gain `key`; NaN (which no law accepts) if the table
    /// has no such gain.
    pub fn get(&self, key: G) -> f64 {
        self.0
            .iter()
            .find(|(s, _)| s.key == key)
            .map_or(f64::NAN, |(_, v)| *v)
    }
    /// Sets the gain `key`; `false` (and nothing set) if the table has no
    /// such gain.
    #[must_use]
    pub fn set(&mut self, key: G, value: f64) -> bool {
        match self.0.iter_mut().find(|(s, _)| s.key == key) {
            Some((_, v)) => {
                *v = value;
                true
            }
            None => false,
        }
    }
    /// Every gain and its value.
    pub fn iter(&self) -> impl Iterator<Item = (&'static GainSpec<G>, f64)> + '_ {
        self.0.iter().copied()
    }
    /// Every gain's value, in [`Gains::iter`]'s order.
    pub fn values_mut(&mut self) -> impl Iterator<Item = &mut f64> {
        self.0.iter_mut().map(|(_, v)| v)
    }
}

/// Builds every row of `table` (each checks its gains, in table order), then
/// `chosen`: the chosen law, or the first error.
fn build_all<K: LawKind, B, T>(
    table: &'static [LawRow<K, B>],
    chosen: &LawRow<K, B>,
    build: impl Fn(&B) -> Result<T, LawError>,
) -> Result<T, LawError> {
    for row in table {
        build(&row.build)?;
    }
    build(&chosen.build)
}

/// Builds every planning law from `gains` (validating every gain) and
/// returns `chosen` (`None` for no pose feedback).
pub fn build_planning(chosen: &PlanLaw, gains: &Gains<PlanGain>) -> PlanBuilt {
    build_all(PLANNING_LAWS, chosen, |b| b(gains))
}

/// Builds every tracking law from `gains` and `delta` (validating every
/// gain) and returns `chosen` (`None` for no torque).
pub fn build_tracking(chosen: &TrackLaw, gains: &Gains<TrackGain>, delta: f64) -> TrackBuilt {
    build_all(TRACKING_LAWS, chosen, |b| b(gains, delta))
}

fn plan(law: impl PlanningLaw + 'static) -> Option<Arc<dyn PlanningLaw>> {
    Some(Arc::new(law))
}

fn track(law: impl TrackingLaw + 'static) -> Option<Arc<dyn TrackingLaw>> {
    Some(Arc::new(law))
}

/// [`PlanGain::Tp`]: the explicit-time and the predefined-time planning horizon.
const PLAN_TP: GainSpec<PlanGain> = GainSpec {
    key: PlanGain::Tp,
    default: 5.0,
    range: GainRange::POSITIVE,
};

/// The planning laws, all vector-norm forms ([`NormForm`]). The first row is
/// the default.
pub const PLANNING_LAWS: &[PlanLaw] = &[
    LawRow {
        kind: PlanKind::ExplicitTime,
        gains: &[
            PLAN_TP,
            GainSpec {
                key: PlanGain::M,
                default: 0.25,
                range: GainRange::open(0.0, 0.5),
            },
            GainSpec {
                key: PlanGain::Ec,
                default: 3.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g| {
            let law =
                ExplicitTime::new(g.get(PlanGain::Ec), g.get(PlanGain::M), g.get(PlanGain::Tp))?;
            Ok(plan(NormForm(law)))
        },
    },
    LawRow {
        kind: PlanKind::Proportional,
        gains: &[GainSpec {
            key: PlanGain::K,
            default: 3.0,
            range: GainRange::NON_NEGATIVE,
        }],
        build: |g| Ok(plan(NormForm(Proportional::new(g.get(PlanGain::K))?))),
    },
    LawRow {
        kind: PlanKind::FiniteTime,
        gains: &[
            GainSpec {
                key: PlanGain::C,
                default: 0.2,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                key: PlanGain::Alpha,
                default: 0.7,
                range: GainRange::open(0.5, 1.0),
            },
        ],
        build: |g| {
            let law = FiniteTime::new(g.get(PlanGain::C), g.get(PlanGain::Alpha))?;
            Ok(plan(NormForm(law)))
        },
    },
    LawRow {
        kind: PlanKind::DlsOnly,
        gains: &[],
        build: |_| Ok(None),
    },
    LawRow {
        kind: PlanKind::PredefinedTime,
        gains: &[
            GainSpec {
                key: PlanGain::P,
                default: 0.3,
                range: GainRange::open(0.0, 1.0),
            },
            PLAN_TP,
        ],
        build: |g| {
            let law = PredefinedTime::new(g.get(PlanGain::P), g.get(PlanGain::Tp))?;
            Ok(plan(NormForm(law)))
        },
    },
];

/// [`TrackGain::Tc`]: the explicit-time and the predefined-time tracking horizon.
const CTRL_TC: GainSpec<TrackGain> = GainSpec {
    key: TrackGain::Tc,
    default: 2.5,
    range: GainRange::POSITIVE,
};

/// The tracking laws, elementwise sliding modes ([`SlidingMode`]; the
/// conventional law is a surface without reaching term). The first row is
/// the default.
pub const TRACKING_LAWS: &[TrackLaw] = &[
    LawRow {
        kind: TrackKind::ExplicitTime,
        gains: &[
            CTRL_TC,
            GainSpec {
                key: TrackGain::M,
                default: 0.3,
                range: GainRange::open(0.0, 0.5),
            },
            GainSpec {
                key: TrackGain::Esc,
                default: 0.05,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                key: TrackGain::Sc,
                default: 1.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g, delta| {
            let (m, tc) = (g.get(TrackGain::M), g.get(TrackGain::Tc));
            let surface =
                SlidingSurface::new(ExplicitTime::new(g.get(TrackGain::Esc), m, tc)?, delta)?;
            let reaching = Elementwise(ExplicitTime::new(g.get(TrackGain::Sc), m, tc)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        kind: TrackKind::Off,
        gains: &[],
        build: |_, _| Ok(None),
    },
    LawRow {
        kind: TrackKind::PredefinedTime,
        gains: &[
            GainSpec {
                key: TrackGain::P,
                default: 0.3,
                range: GainRange::open(0.0, 1.0),
            },
            CTRL_TC,
        ],
        build: |g, delta| {
            let (p, tc) = (g.get(TrackGain::P), g.get(TrackGain::Tc));
            let surface = SlidingSurface::new(PredefinedTime::new(p, tc)?, delta)?;
            let reaching = Elementwise(PredefinedTime::new(p, tc)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        kind: TrackKind::FiniteTime,
        gains: &[
            GainSpec {
                key: TrackGain::Beta,
                default: 1.0,
                range: GainRange::POSITIVE,
            },
            GainSpec {
                key: TrackGain::G,
                default: 0.5,
                range: GainRange::open(0.0, 1.0),
            },
            GainSpec {
                key: TrackGain::Rho,
                default: 2.0,
                range: GainRange::POSITIVE,
            },
        ],
        build: |g, delta| {
            let gamma = g.get(TrackGain::G);
            let surface =
                SlidingSurface::new(FiniteTimePower::new(g.get(TrackGain::Beta), gamma)?, delta)?;
            let reaching = Elementwise(FiniteTimePower::new(g.get(TrackGain::Rho), gamma)?);
            Ok(track(SlidingMode { surface, reaching }))
        },
    },
    LawRow {
        kind: TrackKind::Conventional,
        gains: &[GainSpec {
            key: TrackGain::Lambda,
            default: 2.0,
            range: GainRange::POSITIVE,
        }],
        build: |g, delta| {
            let surface = SlidingSurface::new(Proportional::new(g.get(TrackGain::Lambda))?, delta)?;
            Ok(track(surface))
        },
    },
];

/// The first (default) planning law.
pub const DEFAULT_PLANNING: &PlanLaw = &PLANNING_LAWS[0];
/// The first (default) tracking law.
pub const DEFAULT_TRACKING: &TrackLaw = &TRACKING_LAWS[0];

/// The row of the planning law `kind`.
pub fn planning_law(kind: PlanKind) -> Option<&'static PlanLaw> {
    LawRow::of(PLANNING_LAWS, kind)
}

/// The row of the tracking law `kind`.
pub fn tracking_law(kind: TrackKind) -> Option<&'static TrackLaw> {
    LawRow::of(TRACKING_LAWS, kind)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_table<K: LawKind, B>(table: &'static [LawRow<K, B>]) {
        let rows = LawRow::by_value(table);
        for w in rows.windows(2) {
            assert!(w[0].value() < w[1].value(), "values unique");
        }
        // a gain shared by two laws is the same specification in both
        for g in table.iter().flat_map(|r| r.gains) {
            for h in table.iter().flat_map(|r| r.gains) {
                assert!(g.key != h.key || g == h, "{:?} differs", g.key);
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
            assert_eq!(law.is_none(), r.kind == PlanKind::DlsOnly);
            for s in r.gains {
                assert!(g.get(s.key).is_finite(), "{:?}", s.key);
            }
        }
        let g = Gains::defaults(TRACKING_LAWS);
        for r in TRACKING_LAWS {
            let law = build_tracking(r, &g, 1e-6).unwrap();
            assert_eq!(law.is_none(), r.kind == TrackKind::Off);
        }
        let keys: Vec<PlanGain> = Gains::defaults(PLANNING_LAWS)
            .iter()
            .map(|(s, _)| s.key)
            .collect();
        use PlanGain::*;
        assert_eq!(keys, [Tp, M, Ec, K, C, Alpha, P]);
    }

    #[test]
    fn every_gain_is_validated_whatever_the_law() {
        let mut g = Gains::defaults(PLANNING_LAWS);
        assert!(g.set(PlanGain::Alpha, 0.2));
        let e = build_planning(planning_law(PlanKind::DlsOnly).unwrap(), &g).unwrap_err();
        assert_eq!(e.name, "alpha");
        let mut g = Gains::defaults(TRACKING_LAWS);
        assert!(g.set(TrackGain::Lambda, -1.0));
        let off = tracking_law(TrackKind::Off).unwrap();
        let e = build_tracking(off, &g, 1e-6).unwrap_err();
        assert_eq!(e.name, "K");
        let g = Gains::defaults(TRACKING_LAWS);
        let e = build_tracking(off, &g, 0.0).unwrap_err();
        assert_eq!(e.name, "delta");
    }
}
