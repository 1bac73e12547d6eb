//! The exact directional derivative of the gear pair's right-hand side and outputs (the FMU's
//! Jacobian): forward-mode automatic differentiation with a value–tangent pair ([`D`]) over the
//! top level of [`GearPair::rhs`](crate::solver::OdeSystem::rhs) and [`GearPair::outputs`],
//! the mesh tables and the friction law supplying their own derivatives (the slope of each
//! linearly interpolated cell, the derivatives of the STE cubics and of the harmonic series,
//! the chain rule through the Xu–Kahraman regression). Switches stay on the branch the point
//! takes: the contact (drive, separated, coast), the sliding direction λ_i, the tooth pairs in
//! contact, the clamps of the friction law. A separate path: the right-hand side itself is not
//! touched.

use super::{GearPair, MeshExcitation, NDOF, NSTATE, THETA_G, THETA_P};
use crate::dynamics::{BodyOutputs, FrictionLaw, MeshOutputs, Outputs, State};
use crate::friction::ContactKinematics;
use crate::mesh::{PairSample, MAX_PAIRS};
use std::f64::consts::TAU;
use std::ops::{Add, AddAssign, Div, Mul, Neg, Sub, SubAssign};

/// A value v with its derivative d along the direction of differentiation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct D {
    v: f64,
    d: f64,
}

impl D {
    /// A constant (derivative 0).
    const fn c(v: f64) -> Self {
        Self { v, d: 0.0 }
    }

    const fn new(v: f64, d: f64) -> Self {
        Self { v, d }
    }

    /// |x|, with the derivative of the side of 0 the value is on.
    fn abs(self) -> Self {
        if self.v < 0.0 {
            -self
        } else {
            self
        }
    }
}

impl Add for D {
    type Output = D;
    fn add(self, o: D) -> D {
        D::new(self.v + o.v, self.d + o.d)
    }
}

impl Sub for D {
    type Output = D;
    fn sub(self, o: D) -> D {
        D::new(self.v - o.v, self.d - o.d)
    }
}

impl Mul for D {
    type Output = D;
    fn mul(self, o: D) -> D {
        D::new(self.v * o.v, self.d * o.v + self.v * o.d)
    }
}

impl Mul<f64> for D {
    type Output = D;
    fn mul(self, k: f64) -> D {
        D::new(self.v * k, self.d * k)
    }
}

impl Mul<D> for f64 {
    type Output = D;
    fn mul(self, x: D) -> D {
        D::new(self * x.v, self * x.d)
    }
}

impl Div for D {
    type Output = D;
    fn div(self, o: D) -> D {
        D::new(self.v / o.v, (self.d * o.v - self.v * o.d) / (o.v * o.v))
    }
}

impl Neg for D {
    type Output = D;
    fn neg(self) -> D {
        D::new(-self.v, -self.d)
    }
}

impl AddAssign for D {
    fn add_assign(&mut self, o: D) {
        *self = *self + o;
    }
}

impl SubAssign for D {
    fn sub_assign(&mut self, o: D) {
        *self = *self - o;
    }
}

/// One tooth pair in contact: its data with their derivatives.
#[derive(Debug, Clone, Copy, Default)]
struct Pair {
    share: D,
    position: D,
}

/// The mesh at one point with derivatives (the tangent counterpart of `MeshCore`).
struct Mesh {
    phase: D,
    stiffness: D,
    ste: D,
    backlash: D,
    coast_threshold: D,
    delta: D,
    delta_rate: D,
    deflection: D,
    force: D,
    friction_force: D,
    friction_moment_pinion: D,
    friction_moment_gear: D,
    speeds: [D; 2],
    pairs: [Pair; MAX_PAIRS],
    pairs_in_contact: usize,
    mu: [D; MAX_PAIRS],
}

/// The derivative of a [`PairSample`] field along the phase: value and slope times dφ.
fn along(value: f64, slope: f64, d_phase: f64) -> D {
    D::new(value, slope * d_phase)
}

impl GearPair {
    /// The directional derivative at (t, y) along the seed `dy_seed` of the states and
    /// `d_inputs` = (dT_pm, dT_g) of the input torques (N·m): the derivative of the right-hand
    /// side dy/dt (state order) and of every output (each field of the returned [`Outputs`]
    /// the derivative of the same field of [`GearPair::outputs`]; the contact state and the
    /// time read 0). Exact to rounding on the branch the point takes (see the module).
    pub fn directional_derivative(
        &self,
        t: f64,
        y: &State,
        dy_seed: &State,
        d_inputs: [f64; 2],
    ) -> (State, Outputs) {
        let x: [D; NSTATE] = std::array::from_fn(|i| D::new(y[i], dy_seed[i]));
        let m = self.mesh_tangent(t, &x);
        let (q, qd) = x.split_at(NDOF);
        let tp = self.drive_torque_tangent(t, &x, d_inputs[0]);
        let load = D::new(self.inputs.load_torque, d_inputs[1]);
        let mut f = [D::default(); NDOF];
        for i in 0..NDOF {
            f[i] =
                -(self.normal[i] * m.force) - self.support_k[i] * q[i] - self.support_c[i] * qd[i]
                    + self.friction_dir[i] * m.friction_force;
        }
        f[THETA_P] += tp + m.friction_moment_pinion;
        f[THETA_G] += -load + m.friction_moment_gear;
        let mut dy = [0.0; NSTATE];
        for i in 0..NDOF {
            dy[i] = qd[i].d;
            dy[NDOF + i] = (f[i] * self.inv_mass[i]).d;
        }
        if !self.drivetrain {
            let (u_p, u_g) = self.rigid_mode;
            let lambda = (u_p * f[THETA_P] + u_g * f[THETA_G]) * self.rigid_mode_inv_mass;
            dy[NDOF + THETA_P] -= (lambda * u_p).d;
            dy[NDOF + THETA_G] -= (lambda * u_g).d;
        }
        if !self.translational {
            for &i in &crate::dynamics::TRANSLATIONS {
                dy[i] = 0.0;
                dy[NDOF + i] = 0.0;
            }
        }
        let outputs = self.outputs_tangent(&x, &m, tp, load);
        (dy, outputs)
    }

    /// [`GearPair::drive_torque`] with its derivative (`d_input`: that of T_pm).
    fn drive_torque_tangent(&self, t: f64, x: &[D; NSTATE], d_input: f64) -> D {
        let base = D::new(self.inputs.drive_torque, d_input);
        if self.torque_fluctuation == 0.0 {
            return base;
        }
        let angle = if self.drivetrain {
            x[THETA_P]
        } else {
            D::c(self.nominal_speed * t)
        };
        base + D::new(
            self.torque_fluctuation * libm::sin(angle.v),
            self.torque_fluctuation * libm::cos(angle.v) * angle.d,
        )
    }

    /// `mesh_core` with derivatives, and the tooth pairs the outputs weight by.
    fn mesh_tangent(&self, t: f64, x: &[D; NSTATE]) -> Mesh {
        let n = self.pinion_teeth / TAU;
        let (phase, phase_rate) = if self.drivetrain {
            (n * x[THETA_P], n * x[NDOF + THETA_P])
        } else {
            (
                D::c(n * self.nominal_speed * t),
                D::c(n * self.nominal_speed),
            )
        };
        let (s, cell) = self.mesh.scalars(phase.v);
        let ds = self.mesh.scalar_slopes(phase.v, cell);
        let dp = phase.d;
        let stiffness = along(s.stiffness, ds.stiffness, dp);
        let ste = along(s.ste, ds.ste, dp);
        let ste_slope = along(s.ste_slope, ds.ste_slope, dp);
        let backlash = along(s.backlash, ds.backlash, dp);
        let roughness = along(s.roughness_ste, ds.roughness_ste, dp);
        let drive_threshold = D::c(s.drive_clearance);
        let coast_threshold = -(backlash + roughness);
        let (mut vq, mut vqd) = (D::c(0.0), D::c(0.0));
        for i in 0..NDOF {
            vq += self.normal[i] * x[i];
            vqd += self.normal[i] * x[NDOF + i];
        }
        let delta = vq - ste;
        let delta_rate = vqd - ste_slope * phase_rate;
        let deflection = if delta.v > drive_threshold.v {
            delta - drive_threshold
        } else if delta.v < coast_threshold.v {
            delta - coast_threshold
        } else {
            D::c(0.0)
        };
        let separated = deflection.v == 0.0;
        let damping = if self.damping_in_contact_only && separated {
            D::c(0.0)
        } else {
            self.mesh_damping * delta_rate
        };
        let force = stiffness * deflection + damping;
        let (wp, wg) = (x[NDOF + THETA_P], x[NDOF + THETA_G]);
        let speeds = if self.drivetrain {
            [wp, wg]
        } else {
            [
                D::c(self.nominal_speed) + wp,
                D::c(self.nominal_speed * self.speed_ratio) + wg,
            ]
        };
        let mut m = Mesh {
            phase,
            stiffness,
            ste,
            backlash,
            coast_threshold,
            delta,
            delta_rate,
            deflection,
            force,
            friction_force: D::c(0.0),
            friction_moment_pinion: D::c(0.0),
            friction_moment_gear: D::c(0.0),
            speeds,
            pairs: [Pair::default(); MAX_PAIRS],
            pairs_in_contact: 0,
            mu: [D::c(0.0); MAX_PAIRS],
        };
        if let (MeshExcitation::Tabulated(table), Some(cell)) = (&self.mesh, cell) {
            let resolution = table.resolution() as f64;
            table.for_each_pair_with_slopes(cell, |slot, pair, slope| {
                let k = m.pairs_in_contact;
                m.pairs_in_contact += 1;
                m.pairs[k] = Pair {
                    share: along(pair.share, slope.share, dp),
                    position: along(pair.position, slope.position, dp),
                };
                if self.friction != FrictionLaw::None {
                    self.add_friction_tangent(&mut m, k, slot, cell, resolution, pair, slope);
                }
            });
        }
        m
    }

    /// `add_friction` for one tooth pair (the k-th in contact, table column `slot`), with
    /// derivatives.
    #[allow(clippy::too_many_arguments)]
    fn add_friction_tangent(
        &self,
        m: &mut Mesh,
        k: usize,
        slot: usize,
        cell: crate::mesh::Cell,
        resolution: f64,
        pair: PairSample,
        slope: PairSample,
    ) {
        let FrictionLaw::XuKahraman(law) = &self.friction else {
            return;
        };
        let dp = m.phase.d;
        let share = m.pairs[k].share;
        let load = (share * m.force).abs();
        let length = along(pair.length, slope.length, dp);
        if load.v <= 0.0 || length.v <= 0.0 {
            return;
        }
        let rho_p = along(pair.rho_pinion, slope.rho_pinion, dp);
        let rho_g = along(pair.rho_gear, slope.rho_gear, dp);
        let [wp, wg] = m.speeds;
        let (vp, vg) = (wp * rho_p, wg * rho_g);
        let split = match &self.friction_table {
            Some(tab) if m.force.v != 0.0 => {
                let (c, dc) = tab.at_with_slope(cell, slot, resolution);
                let dc = crate::friction::ContactTerms {
                    pressure_factor: dc.pressure_factor * dp,
                    ln_geometry: dc.ln_geometry * dp,
                };
                law.mu_split_tangent(c, dc, m.force.v, m.force.d, vp.v, vp.d, vg.v, vg.d)
            }
            _ => None,
        };
        let (mu, d_mu) = split.unwrap_or_else(|| {
            let w = load / length;
            law.mu_tangent(
                &ContactKinematics::from_rotation(wp.v, rho_p.v, wg.v, rho_g.v, w.v),
                &ContactKinematics {
                    rolling_speed_pinion: vp.d,
                    rolling_speed_gear: vg.d,
                    curvature_radius_pinion: rho_p.d,
                    curvature_radius_gear: rho_g.d,
                    load_per_length: w.d,
                },
            )
        });
        let mu = D::new(mu, d_mu);
        m.mu[k] = mu;
        let sliding = vg.v - vp.v;
        let lambda = if sliding > 0.0 {
            1.0
        } else if sliding < 0.0 {
            -1.0
        } else {
            0.0
        };
        let f = lambda * (mu * load);
        m.friction_force += f;
        m.friction_moment_pinion += f * rho_p;
        m.friction_moment_gear -= f * rho_g;
    }

    /// The derivatives of [`GearPair::outputs`].
    fn outputs_tangent(&self, x: &[D; NSTATE], m: &Mesh, tp: D, load: D) -> Outputs {
        let body = |o: usize, speed: D| {
            let mut b = BodyOutputs {
                theta: x[o + 3].d,
                theta_rate: x[NDOF + o + 3].d,
                speed: speed.d,
                ..BodyOutputs::default()
            };
            for j in 0..3 {
                b.displacement[j] = x[o + j].d;
                b.velocity[j] = x[NDOF + o + j].d;
                b.bearing_force[j] =
                    self.support_k[o + j] * x[o + j].d + self.support_c[o + j] * x[NDOF + o + j].d;
            }
            b
        };
        let pairs = &m.pairs[..m.pairs_in_contact];
        let total = pairs.iter().fold(D::c(0.0), |s, p| s + p.share);
        let weighted = |f: &dyn Fn(usize) -> D| {
            if total.v > 0.0 {
                ((0..pairs.len()).fold(D::c(0.0), |s, i| s + pairs[i].share * f(i)) / total).d
            } else {
                0.0
            }
        };
        let holding_torque = if self.drivetrain {
            0.0
        } else {
            let f_p = -(self.normal[THETA_P] * m.force) + tp + m.friction_moment_pinion;
            let f_g = -(self.normal[THETA_G] * m.force) - load + m.friction_moment_gear;
            let (u_p, u_g) = self.rigid_mode;
            -((u_p * f_p + u_g * f_g).d) / u_p
        };
        Outputs {
            time: 0.0,
            mesh: MeshOutputs {
                dte: m.delta.d,
                dte_rate: m.delta_rate.d,
                force: m.force.d,
                stiffness: m.stiffness.d,
                ste: m.ste.d,
                backlash: m.backlash.d,
                deflection: m.deflection.d,
                drive_threshold: 0.0,
                coast_threshold: m.coast_threshold.d,
                contact: 0,
                friction_coefficient: weighted(&|i| m.mu[i]),
                friction_force: m.friction_force.d,
                contact_position: weighted(&|i| pairs[i].position),
                phase: m.phase.d,
                pair_friction: [m.mu[0].d, m.mu[1].d, m.mu[2].d],
            },
            pinion: body(0, m.speeds[0]),
            gear: body(4, m.speeds[1]),
            holding_torque,
        }
    }
}
