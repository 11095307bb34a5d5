//! What the controller FMU calls the laws of the control library's
//! registry ([`crate::control::laws::registry`]): the unit and description
//! of each gain's parameter and the description of each law's Enumeration
//! item of `plan.method` and `ctrl.method`.

use crate::control::laws::registry::{GainSpec, LawRow};

/// The gains' parameters: name, unit (`""`: none), description.
const GAINS: &[(&str, &str, &str)] = &[
    (
        "plan.Tp",
        "s",
        "Explicit-time / predefined-time planning horizon T_p",
    ),
    ("plan.m", "", "Explicit-time exponent m, 0 < m < 1/2"),
    ("plan.ec", "", "Explicit-time error bound e_c"),
    ("plan.K", "", "Proportional planner gain K (1/s)"),
    ("plan.c", "", "Finite-time planner gain c"),
    (
        "plan.alpha",
        "",
        "Finite-time planner exponent alpha, 1/2 < alpha < 1",
    ),
    (
        "plan.p",
        "",
        "Predefined-time planner exponent p, 0 < p < 1",
    ),
    (
        "ctrl.Tc",
        "s",
        "Explicit-time / predefined-time tracking horizon T_c",
    ),
    (
        "ctrl.m",
        "",
        "Explicit-time tracking exponent m, 0 < m < 1/2",
    ),
    ("ctrl.esc", "", "Explicit-time joint error bound e_sc"),
    ("ctrl.sc", "", "Explicit-time sliding variable bound s_c"),
    ("ctrl.p", "", "Predefined-time tracking exponent p"),
    ("ctrl.beta", "", "Finite-time surface gain beta"),
    ("ctrl.g", "", "Finite-time exponent g"),
    ("ctrl.rho", "", "Finite-time reaching gain rho"),
    (
        "ctrl.lambda",
        "",
        "Conventional sliding surface slope lambda (1/s)",
    ),
];

/// The Enumeration items of `plan.method`: law name, description.
pub(in crate::fmus) const PLAN_ITEMS: &[(&str, &str)] = &[
    ("explicit_time", "explicit-time (the paper's method)"),
    ("proportional", "proportional -K e"),
    ("finite_time", "finite-time"),
    (
        "dls_only",
        "damped least squares feed-forward, no pose feedback",
    ),
    ("predefined_time", "predefined-time"),
];

/// The Enumeration items of `ctrl.method`: law name, description.
pub(in crate::fmus) const TRACK_ITEMS: &[(&str, &str)] = &[
    (
        "explicit_time",
        "explicit-time terminal sliding mode (the paper's method)",
    ),
    ("off", "no torque"),
    ("predefined_time", "predefined-time sliding mode"),
    ("finite_time", "finite-time sliding mode"),
    ("conventional", "conventional sliding mode, linear surface"),
];

/// The unit and description of the parameter of gain `g`.
pub(in crate::fmus) fn gain_text(g: &GainSpec) -> (&'static str, &'static str) {
    GAINS
        .iter()
        .find(|(n, _, _)| *n == g.name)
        .map(|(_, u, d)| (*u, *d))
        .unwrap_or_else(|| panic!("gain {} has no unit and description in GAINS", g.name))
}

/// The description of the Enumeration item of law `row` in `items`.
pub(in crate::fmus) fn item_text<B>(
    items: &[(&str, &'static str)],
    row: &LawRow<B>,
) -> &'static str {
    items
        .iter()
        .find(|(n, _)| *n == row.name)
        .map(|(_, d)| *d)
        .unwrap_or_else(|| panic!("law {} has no item description", row.name))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::control::laws::registry::{PLANNING_LAWS, TRACKING_LAWS};

    fn names<B>(table: &'static [LawRow<B>]) -> Vec<&'static str> {
        table.iter().map(|r| r.name).collect()
    }

    #[test]
    fn every_law_and_gain_has_its_text_and_every_text_its_law_or_gain() {
        let mut gains: Vec<&str> = Vec::new();
        for g in PLANNING_LAWS
            .iter()
            .flat_map(|r| r.gains)
            .chain(TRACKING_LAWS.iter().flat_map(|r| r.gains))
        {
            assert!(!gain_text(g).1.is_empty(), "{}", g.name);
            if !gains.contains(&g.name) {
                gains.push(g.name);
            }
        }
        let texts: Vec<&str> = GAINS.iter().map(|g| g.0).collect();
        assert_eq!(texts, gains);
        fn items(i: &'static [(&'static str, &'static str)]) -> Vec<&'static str> {
            i.iter().map(|x| x.0).collect()
        }
        assert_eq!(items(PLAN_ITEMS), names(PLANNING_LAWS));
        assert_eq!(items(TRACK_ITEMS), names(TRACKING_LAWS));
    }
}
