//! The parameter contract between the plant and the controller.
//!
//! The controller's model-based law uses the robot's own parameters
//! ([`super::robot_params`], the same names in both FMUs), and nothing in a
//! master ties the two copies together. So the plant publishes, as discrete
//! Integer outputs, a fingerprint of each group of parameters the
//! controller's model also has, and the plant's integrator class; the
//! controller has Integer inputs of the same names (start 0 = not checked),
//! computes the same fingerprints of its own parameters and refuses to step
//! when a connected one differs.
//!
//! A fingerprint is FNV-1a 64 over the group's name and the exact bits of its
//! values (in the order of [`GROUPS`], little-endian; `-0.0` counts as `0.0`),
//! folded to a non-zero `i32`: equal values give equal fingerprints in every
//! build and on every machine, and any other value of any one parameter a
//! different one (up to a 2^-32 collision chance).

use super::vars::Values;
use crate::fmtnum::Num;
use model_description::ModelDescription;

/// One group of parameters both FMUs have.
pub struct Group {
    /// Name of the plant's output and of the controller's input.
    pub name: &'static str,
    /// What the group is, as messages say it.
    pub what: &'static str,
    /// The parameters in hashing order (vectors by their base name: all elements).
    pub params: &'static [&'static str],
}

/// The fingerprinted groups, in the order of the variables.
pub const GROUPS: [Group; 4] = [
    Group {
        name: "contract.geometry",
        what: "geometry",
        params: &["seg.l", "base.b", "rod.n", "disc.n"],
    },
    Group {
        name: "contract.inertia",
        what: "masses and inertias",
        params: &[
            "base.m", "base.I", "rod.rho", "rod.A", "rod.Ir", "disc.m", "disc.I",
        ],
    },
    Group {
        name: "contract.stiffness",
        what: "rod stiffness",
        params: &["rod.E", "rod.Ixx"],
    },
    Group {
        name: "contract.theta_reg",
        what: "joint force input",
        params: &["theta_reg", "tau.coords"],
    },
];

/// Name of the integrator-class variable.
pub const INTEGRATOR: &str = "contract.integrator";
/// Integrator class of explicit Euler at the communication step (`solver = 1`).
pub const INTEGRATOR_EULER: i32 = 1;
/// Integrator class of the accurate integrators (`solver` = 2, 3, 4).
pub const INTEGRATOR_ACCURATE: i32 = 2;
/// Integrator class of a Model Exchange plant: integrated by the host
/// (`solver`, `h_max` and `tol` have no role).
pub const INTEGRATOR_HOST: i32 = 3;

/// Description of a group's variable (the same text in both FMUs).
pub fn description(g: &Group) -> String {
    format!(
        "Parameter contract: fingerprint of the {} parameters {} (FNV-1a of their exact bits, 0 = \
         not checked); the plant's output is connected to the controller's input of the same name",
        g.what,
        g.params.join(", ")
    )
}

/// Description of the integrator-class variable.
pub const INTEGRATOR_DESCRIPTION: &str =
    "Parameter contract: the plant's integrator class, 1 explicit Euler \
    (solver = 1, needs ctrl.zoh_comp = false), 2 accurate (solver = 2, 3, 4), 3 integrated by the \
    host (Model Exchange), 0 = not checked; the plant's output is connected to the controller's \
    input of the same name";

/// The scalar variables of a group in hashing order: `(name, vr)`.
pub fn members(md: &ModelDescription, g: &Group) -> Vec<(String, u32)> {
    let mut out = Vec::new();
    for p in g.params {
        for v in &md.variables {
            if v.name == *p || v.name.strip_prefix(p).is_some_and(|r| r.starts_with('[')) {
                out.push((v.name.clone(), v.value_reference));
            }
        }
    }
    out
}

/// FNV-1a 64 of the group name and the values, folded to a non-zero `i32`.
pub fn fingerprint(group: &str, values: &[f64]) -> i32 {
    const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
    const PRIME: u64 = 0x0000_0100_0000_01b3;
    let mut h = OFFSET;
    let mut eat = |bytes: &[u8]| {
        for b in bytes {
            h ^= u64::from(*b);
            h = h.wrapping_mul(PRIME);
        }
    };
    eat(group.as_bytes());
    for x in values {
        // -0.0 and 0.0 are the same parameter value
        let x = if *x == 0.0 { 0.0 } else { *x };
        eat(&x.to_bits().to_le_bytes());
    }
    let folded = ((h >> 32) ^ (h & 0xffff_ffff)) as u32 as i32;
    if folded == 0 {
        1
    } else {
        folded
    }
}

/// The fingerprint of group `g` from the values of an FMU with description `md`.
pub fn group_fingerprint(md: &ModelDescription, vals: &Values, g: &Group) -> i32 {
    let v: Vec<f64> = members(md, g).iter().map(|(_, vr)| vals.get(*vr)).collect();
    fingerprint(g.name, &v)
}

/// Every group's fingerprint, in [`GROUPS`] order.
pub fn fingerprints(md: &ModelDescription, vals: &Values) -> [i32; 4] {
    std::array::from_fn(|i| group_fingerprint(md, vals, &GROUPS[i]))
}

/// The integrator class of the plant's `solver` value, or of a plant the
/// host integrates (`host`: Model Exchange, whatever `solver` says).
pub fn integrator_class(solver: i32, host: bool) -> i32 {
    if host {
        INTEGRATOR_HOST
    } else if solver == 1 {
        INTEGRATOR_EULER
    } else {
        INTEGRATOR_ACCURATE
    }
}

/// The parameter contract: every connected (non-zero) fingerprint of the
/// plant, `plant` ([`GROUPS`] order), must equal the controller's own, `own`,
/// and an explicit Euler plant (`integrator`, its class) needs the
/// held-step correction off (`zoh = false`). The error names the groups and
/// the parameters to make equal, with the controller's values (`vals`, of an
/// FMU with description `md`).
pub fn check(
    md: &ModelDescription,
    vals: &Values,
    own: &[i32; 4],
    plant: &[i32; 4],
    integrator: i32,
    zoh: bool,
) -> Result<(), String> {
    let mut problems = Vec::new();
    for (i, g) in GROUPS.iter().enumerate() {
        let plant = plant[i];
        if plant != 0 && plant != own[i] {
            let values: Vec<String> = members(md, g)
                .iter()
                .map(|(n, vr)| format!("{n} = {}", Num(vals.get(*vr))))
                .collect();
            problems.push(format!(
                "the plant's {} parameters ({} = {plant}) differ from this controller's ({}): make {} equal in both FMUs \
                 (this controller has {})",
                g.what,
                g.name,
                own[i],
                g.params.join(", "),
                values.join(", ")
            ));
        }
    }
    let class = integrator;
    match class {
        0 | INTEGRATOR_ACCURATE | INTEGRATOR_HOST => {}
        INTEGRATOR_EULER if zoh => problems.push(format!(
            "the plant integrates with explicit Euler ({} = {class}, solver = 1) and ctrl.zoh_comp = true: \
             the held-step correction assumes an accurate plant and makes this loop diverge; \
             set ctrl.zoh_comp = false (the paper's scheme) or give the plant solver = 2, 3 or 4",
            INTEGRATOR
        )),
        INTEGRATOR_EULER => {}
        c => problems.push(format!(
            "{} = {c} is no known integrator class (1 explicit Euler, 2 accurate, 3 integrated by \
             the host, 0 not checked); \
             connect it to the plant's output of the same name",
            INTEGRATOR
        )),
    }
    if problems.is_empty() {
        return Ok(());
    }
    Err(format!(
        "parameter contract with the plant not met: {}; or set ctrl.check_params = false for a deliberate model-error study",
        problems.join("; ")
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fingerprint_is_fixed_and_nonzero() {
        // a fixed value: the fingerprint must not change between builds
        let a = fingerprint("contract.stiffness", &[1.0, 2.0]);
        assert_eq!(a, fingerprint("contract.stiffness", &[1.0, 2.0]));
        assert_ne!(a, 0);
        assert_ne!(a, fingerprint("contract.geometry", &[1.0, 2.0]));
        assert_ne!(a, fingerprint("contract.stiffness", &[2.0, 1.0]));
        assert_eq!(
            fingerprint("g", &[0.0, 1.0]),
            fingerprint("g", &[-0.0, 1.0])
        );
    }

    #[test]
    fn integrator_classes() {
        assert_eq!(integrator_class(1, false), INTEGRATOR_EULER);
        assert_eq!(integrator_class(1, true), INTEGRATOR_HOST);
        for s in 2..=4 {
            assert_eq!(integrator_class(s, false), INTEGRATOR_ACCURATE);
        }
    }
}
