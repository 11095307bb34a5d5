//! What the controller FMU calls the laws of the control library's
//! registry ([`crate::control::laws::registry`]): the name, unit and
//! description of each gain's parameter, and the name, label and
//! description of each law's Enumeration item of `plan.method` and
//! `ctrl.method`. A kind or a gain key without its text does not compile.

use crate::control::laws::registry::{LawKind, PlanGain, PlanKind, TrackGain, TrackKind};

/// A law's Enumeration item.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(in crate::fmus) struct Item {
    /// The item's name (`"explicit_time"`).
    pub name: &'static str,
    /// Short name in the method parameter's description (`"explicit-time"`).
    pub label: &'static str,
    /// The item's description.
    pub description: &'static str,
}

/// A gain's parameter.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(in crate::fmus) struct GainParam {
    /// The parameter's name (`"plan.Tp"`).
    pub name: &'static str,
    /// Its unit (`""`: none).
    pub unit: &'static str,
    /// Its description.
    pub description: &'static str,
}

/// The FMU's names and texts of the laws of one table and of their gains.
pub(in crate::fmus) trait LawNames: LawKind {
    /// The law's Enumeration item.
    fn item(self) -> Item;
    /// The parameter of gain `g`.
    fn gain(g: Self::Gain) -> GainParam;
}

const fn item(name: &'static str, label: &'static str, description: &'static str) -> Item {
    Item {
        name,
        label,
        description,
    }
}

const fn gain(name: &'static str, unit: &'static str, description: &'static str) -> GainParam {
    GainParam {
        name,
        unit,
        description,
    }
}

impl LawNames for PlanKind {
    fn item(self) -> Item {
        match self {
            Self::ExplicitTime => item(
                "explicit_time",
                "explicit-time",
                "explicit-time (the paper's method)",
            ),
            Self::Proportional => item("proportional", "proportional", "proportional -K e"),
            Self::FiniteTime => item("finite_time", "finite-time", "finite-time"),
            Self::DlsOnly => item(
                "dls_only",
                "DLS only",
                "damped least squares feed-forward, no pose feedback",
            ),
            Self::PredefinedTime => item("predefined_time", "predefined-time", "predefined-time"),
        }
    }

    fn gain(g: PlanGain) -> GainParam {
        match g {
            PlanGain::Tp => gain(
                "plan.Tp",
                "s",
                "Explicit-time / predefined-time planning horizon T_p",
            ),
            PlanGain::M => gain("plan.m", "", "Explicit-time exponent m, 0 < m < 1/2"),
            PlanGain::Ec => gain("plan.ec", "", "Explicit-time error bound e_c"),
            PlanGain::K => gain("plan.K", "", "Proportional planner gain K (1/s)"),
            PlanGain::C => gain("plan.c", "", "Finite-time planner gain c"),
            PlanGain::Alpha => gain(
                "plan.alpha",
                "",
                "Finite-time planner exponent alpha, 1/2 < alpha < 1",
            ),
            PlanGain::P => gain(
                "plan.p",
                "",
                "Predefined-time planner exponent p, 0 < p < 1",
            ),
        }
    }
}

impl LawNames for TrackKind {
    fn item(self) -> Item {
        match self {
            Self::ExplicitTime => item(
                "explicit_time",
                "explicit-time SMC",
                "explicit-time terminal sliding mode (the paper's method)",
            ),
            Self::Off => item("off", "off", "no torque"),
            Self::PredefinedTime => item(
                "predefined_time",
                "predefined-time SMC",
                "predefined-time sliding mode",
            ),
            Self::FiniteTime => item("finite_time", "finite-time SMC", "finite-time sliding mode"),
            Self::Conventional => item(
                "conventional",
                "conventional SMC",
                "conventional sliding mode, linear surface",
            ),
        }
    }

    fn gain(g: TrackGain) -> GainParam {
        match g {
            TrackGain::Tc => gain(
                "ctrl.Tc",
                "s",
                "Explicit-time / predefined-time tracking horizon T_c",
            ),
            TrackGain::M => gain(
                "ctrl.m",
                "",
                "Explicit-time tracking exponent m, 0 < m < 1/2",
            ),
            TrackGain::Esc => gain("ctrl.esc", "", "Explicit-time joint error bound e_sc"),
            TrackGain::Sc => gain("ctrl.sc", "", "Explicit-time sliding variable bound s_c"),
            TrackGain::P => gain("ctrl.p", "", "Predefined-time tracking exponent p"),
            TrackGain::Beta => gain("ctrl.beta", "", "Finite-time surface gain beta"),
            TrackGain::G => gain("ctrl.g", "", "Finite-time exponent g"),
            TrackGain::Rho => gain("ctrl.rho", "", "Finite-time reaching gain rho"),
            TrackGain::Lambda => gain(
                "ctrl.lambda",
                "",
                "Conventional sliding surface slope lambda (1/s)",
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::laws::registry::{LawRow, PLANNING_LAWS, TRACKING_LAWS};

    fn check<K: LawNames, B>(table: &'static [LawRow<K, B>], prefix: &str) {
        let items: Vec<&str> = table.iter().map(|r| r.kind.item().name).collect();
        for (i, n) in items.iter().enumerate() {
            assert!(!items[..i].contains(n), "item {n} twice");
        }
        let mut keys = Vec::new();
        let mut names: Vec<&str> = Vec::new();
        for g in table.iter().flat_map(|r| r.gains) {
            if keys.contains(&g.key) {
                continue;
            }
            keys.push(g.key);
            let p = K::gain(g.key);
            assert!(p.name.starts_with(prefix), "{}", p.name);
            assert!(!p.description.is_empty(), "{}", p.name);
            assert!(!names.contains(&p.name), "{} twice", p.name);
            names.push(p.name);
        }
    }

    #[test]
    fn every_law_and_gain_has_its_own_name_and_text() {
        check(PLANNING_LAWS, "plan.");
        check(TRACKING_LAWS, "ctrl.");
    }
}
