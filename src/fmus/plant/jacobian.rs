//! The plant's directional derivatives (`fmi2GetDirectionalDerivative`,
//! `fmi3GetDirectionalDerivative`): the derivatives of the state
//! derivatives and the outputs with respect to the continuous states and
//! the inputs `tau`, `d` at the current point, along the seed.
//!
//! Computed on a copy of the plant (the instance itself is not touched, so
//! every later result is bit for bit what it would have been), from the
//! model's dynamics functions, never an integrator:
//!
//! * `der(state.x) = state.xd` exactly: its derivative is the seed's rates;
//! * the elastic force's part of the bending acceleration,
//!   `-[M^-1]_xx K` times the seed's bending coordinates
//!   ([`Simulation::elastic_jacobian`]), exactly, and what it gives in `qdd`;
//! * everything else by one central difference along the seed, with the
//!   elastic force held at the point's coordinates
//!   ([`Simulation::freeze_elastic_force`]) and the step such that no state
//!   or input moves by more than [`STEP`] of its nominal value (states:
//!   [`host::nominals`]; inputs: [`input_nominals`]).
//!
//! One call costs two evaluations of the right-hand side and the outputs,
//! and one of the mass matrix when the seed moves the bending coordinates.

use super::{vrs, Plant};
use crate::fmi::ModelResult;
use crate::model::host::{self, HostVec, X, XD};
use nalgebra::Vector6;

/// The largest move of a state or input in a difference, relative to its
/// nominal value: about the cube root of the rounding unit, where a central
/// difference's truncation and rounding errors balance.
pub const STEP: f64 = 6e-6;

/// The scales of the inputs' steps (they declare no nominal value): for
/// `tau` the elastic force of one radian of bending, the stiffness `K = E
/// I / l` (N m; the joint forces balance `K x`), for `d` 1 rad/s^2, each
/// at least the input's magnitude.
pub fn input_nominals(stiffness: f64, u: &[f64]) -> [f64; NU] {
    let mut n = [0.0; NU];
    for (k, (n, u)) in n.iter_mut().zip(u).enumerate() {
        let scale = if k < 6 { stiffness } else { 1.0 };
        *n = scale.max(u.abs());
    }
    n
}

/// Number of inputs (`tau`, then `d`).
const NU: usize = 12;

/// The seed as a direction in the states and the inputs.
struct Direction {
    z: HostVec,
    u: [f64; NU],
}

impl Plant {
    /// `out = d unknowns / d knowns * seed` (the layer checked the operands:
    /// Reals, unknowns outputs, state derivatives or initial unknowns,
    /// knowns states or inputs).
    pub(super) fn directional(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> ModelResult {
        let v = *vrs();
        let states = v.states.vrs();
        let inputs = [v.tau.vrs(), v.d.vrs()].concat();
        let mut dir = Direction {
            z: HostVec::zeros(),
            u: [0.0; NU],
        };
        for (&k, &s) in knowns.iter().zip(seed) {
            if let Some(i) = states.iter().position(|&r| r == k) {
                dir.z[i] += s;
            } else if let Some(i) = inputs.iter().position(|&r| r == k) {
                dir.u[i] += s;
            }
        }
        out.fill(0.0);
        if dir.z.iter().chain(&dir.u).all(|s| *s == 0.0) {
            return Ok(());
        }
        // the point, on a copy; in Initialization Mode the initial state
        let mut at = if self.run.is_none() {
            self.started()?
        } else {
            self.clone()
        };
        at.sync_host()?;
        let z0 = at.host_vec();
        let u0: Vec<f64> = inputs.iter().map(|&r| at.vals.get(r)).collect();
        let stiffness = at.run.as_deref().map_or(1.0, |r| r.model().stiffness);
        let u_nominals = input_nominals(stiffness, &u0);
        let scale = dir
            .z
            .iter()
            .zip(host::nominals().iter())
            .map(|(s, n)| s.abs() / n)
            .chain(dir.u.iter().zip(&u_nominals).map(|(s, n)| s.abs() / n))
            .fold(0.0, f64::max);
        let h = STEP / scale;
        let moves_states = dir.z.iter().any(|s| *s != 0.0);
        let dx = dir.z.fixed_rows::<6>(X).into_owned();
        let run = at.run.as_deref_mut().expect("started");
        let (stiff, stiff_qdd) = if dx.iter().any(|s| *s != 0.0) {
            let xdd = run
                .elastic_jacobian()
                .map_err(super::messages::jacobian_failure)?
                * dx;
            let qdd =
                run.paper_acceleration_of(&xdd) - run.paper_acceleration_of(&Vector6::zeros());
            (xdd, qdd)
        } else {
            (Vector6::zeros(), Vector6::zeros())
        };
        run.freeze_elastic_force(Some(z0.fixed_rows::<6>(X).into_owned()));
        let mut plus = vec![0.0; unknowns.len()];
        let mut minus = vec![0.0; unknowns.len()];
        for (sign, values) in [(1.0, &mut plus), (-1.0, &mut minus)] {
            let z = moves_states.then(|| z0 + dir.z * (sign * h));
            let u: Vec<f64> = u0
                .iter()
                .zip(&dir.u)
                .map(|(u, s)| u + sign * h * s)
                .collect();
            at.sample(z.as_ref(), &inputs, &u, unknowns, values)?;
        }
        for (i, &r) in unknowns.iter().enumerate() {
            out[i] = if let Some(k) = v.derivatives.x.vrs().iter().position(|&d| d == r) {
                dir.z[XD + k]
            } else {
                let mut d = (plus[i] - minus[i]) / (2.0 * h);
                if let Some(k) = v.derivatives.xd.vrs().iter().position(|&d| d == r) {
                    d += stiff[k];
                } else if let Some(k) = v.qdd.vrs().iter().position(|&q| q == r) {
                    d += stiff_qdd[k];
                }
                d
            };
        }
        Ok(())
    }

    /// The unknowns' values (`values`) at the states `z` (`None`: as they
    /// are) and the inputs `u` (of the value references `inputs`).
    fn sample(
        &mut self,
        z: Option<&HostVec>,
        inputs: &[u32],
        u: &[f64],
        unknowns: &[u32],
        values: &mut [f64],
    ) -> ModelResult {
        let v = *vrs();
        if let Some(z) = z {
            for (vr, x) in v.states.vrs().iter().zip(z.iter()) {
                self.vals.set(*vr, *x);
            }
            self.host_pending = true;
            self.outputs_dirty = true;
        }
        for (vr, x) in inputs.iter().zip(u) {
            self.vals.set(*vr, *x);
        }
        self.qdd_dirty = true;
        self.derivatives_dirty = true;
        self.sync_host()?;
        let dz = if unknowns.iter().any(|r| v.derivatives.contains(*r)) {
            Some(self.derivatives()?)
        } else {
            None
        };
        if self.outputs_dirty {
            self.write_outputs();
            self.outputs_dirty = false;
        }
        if unknowns.iter().any(|r| v.qdd.contains(*r)) {
            self.update_qdd()?;
        }
        let der = v.derivatives.vrs();
        for (out, &r) in values.iter_mut().zip(unknowns) {
            *out = match (dz, der.iter().position(|&d| d == r)) {
                (Some(dz), Some(k)) => dz[k],
                _ => self.vals.get(r),
            };
        }
        Ok(())
    }
}
