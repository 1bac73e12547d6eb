//! The gear pair as an ODE system: parameters reduced to the matrices and vectors of the
//! equations of motion, the mesh evaluation shared by the right-hand side and the outputs.

use super::{
    BodyOutputs, FrictionLaw, Inputs, MeshOutputs, Outputs, State, NDOF, NSTATE, THETA_G, THETA_P,
    TRANSLATIONS,
};
use crate::friction::{ContactKinematics, ContactTerms};
use crate::geometry::DirectionCosines;
use crate::mesh::{Cell, MeshExcitation, MeshSample, TabulatedMesh, MAX_PAIRS};
use crate::params::{DriveMode, GearParams, Params};
use crate::solver::OdeSystem;
use std::f64::consts::TAU;

mod tangent;

/// The gear pair's equations of motion, ready to be integrated.
#[derive(Debug, Clone)]
pub struct GearPair {
    /// Mesh excitation k(φ), e(φ), b(φ) and contact data (private, as the friction law: the
    /// friction table below belongs to both).
    mesh: MeshExcitation,
    /// Flank friction law.
    friction: FrictionLaw,
    /// External torques (inputs).
    pub inputs: Inputs,
    inv_mass: [f64; NDOF],
    support_k: [f64; NDOF],
    support_c: [f64; NDOF],
    normal: [f64; NDOF],
    friction_dir: [f64; NDOF],
    mesh_damping: f64,
    damping_in_contact_only: bool,
    translational: bool,
    drivetrain: bool,
    pinion_teeth: f64,
    speed_ratio: f64,
    nominal_speed: f64,
    torque_fluctuation: f64,
    /// Rotations (u_p, u_g) of the torsional rigid-body mode, V_θp u_p + V_θg u_g = 0.
    rigid_mode: (f64, f64),
    /// 1 / (u_p² J_p + u_g² J_g), the inverse modal inertia of the rigid-body mode.
    rigid_mode_inv_mass: f64,
    /// The friction law's load- and speed-independent terms per mesh-table point and pair slot,
    /// always of [`GearPair::friction`] (none: the law is evaluated in full).
    friction_table: Option<FrictionTable>,
}

/// [`ContactTerms`] of every grid point and pair slot of a tabulated mesh, for the pair's
/// friction law (the [`GearPair`] keeps the two together).
#[derive(Debug, Clone)]
struct FrictionTable {
    slots: usize,
    /// (resolution + 1) rows of `slots` terms, as the mesh table's rows.
    terms: Vec<ContactTerms>,
}

impl FrictionTable {
    fn new(mesh: &MeshExcitation, friction: &FrictionLaw) -> Option<Self> {
        let (MeshExcitation::Tabulated(table), FrictionLaw::XuKahraman(law)) = (mesh, friction)
        else {
            return None;
        };
        let slots = table.slots();
        let terms = (0..=table.resolution())
            .flat_map(|row| (0..slots).map(move |slot| table.grid_pair(row, slot)))
            .map(|p| {
                if p.share > 0.0 && p.length > 0.0 {
                    law.contact_terms(p.share / p.length, p.rho_pinion, p.rho_gear)
                } else {
                    ContactTerms::NONE
                }
            })
            .collect();
        Some(Self { slots, terms })
    }

    /// [`FrictionTable::at`] and the slope of its interpolant (per mesh cycle, the table having
    /// `resolution` cells per cycle).
    fn at_with_slope(
        &self,
        cell: Cell,
        slot: usize,
        resolution: f64,
    ) -> (ContactTerms, ContactTerms) {
        let a = cell.index * self.slots + slot;
        let (p, q) = (&self.terms[a], &self.terms[a + self.slots]);
        let slope = ContactTerms {
            pressure_factor: (q.pressure_factor - p.pressure_factor) * resolution,
            ln_geometry: (q.ln_geometry - p.ln_geometry) * resolution,
        };
        (self.at(cell, slot), slope)
    }

    /// The terms of pair slot `slot` in `cell`, interpolated linearly like the mesh table.
    #[inline]
    fn at(&self, cell: Cell, slot: usize) -> ContactTerms {
        let a = cell.index * self.slots + slot;
        ContactTerms::lerp(&self.terms[a], &self.terms[a + self.slots], cell.t)
    }
}

/// The mesh at one instant: sample, deflection, force and friction.
#[derive(Debug, Clone, Copy)]
pub struct MeshState {
    /// The mesh excitation at the current phase.
    pub sample: MeshSample,
    /// Mesh phase φ (mesh cycles, not wrapped).
    pub phase: f64,
    /// Dynamic transmission error δ = V·q − e (m).
    pub delta: f64,
    /// δ̇ = V·q̇ − ė (m/s).
    pub delta_rate: f64,
    /// Elastic mesh deflection f(δ) that the stiffness multiplies (m), see
    /// [`MeshSample::deflection`].
    pub deflection: f64,
    /// Normal mesh force F_m = k f(δ) + c_m δ̇ (N).
    pub force: f64,
    /// Contact state: 1 drive flank, 0 separated, −1 coast flank.
    pub contact: i32,
    /// Friction coefficient μ_i per tooth pair (-).
    pub mu: [f64; MAX_PAIRS],
    /// Total friction force Σ λ_i μ_i |F_i| (N).
    pub friction_force: f64,
    /// Friction moment on the pinion Σ λ_i μ_i |F_i| ρ_p,i (N·m).
    pub friction_moment_pinion: f64,
    /// Friction moment on the gear −Σ λ_i μ_i |F_i| ρ_g,i (N·m).
    pub friction_moment_gear: f64,
    /// Absolute speeds ω_p, ω_g (rad/s).
    pub speeds: [f64; 2],
}

/// The part of [`MeshState`] the right-hand side reads (everything but the sample and μ_i).
#[derive(Debug, Clone, Copy)]
struct MeshCore {
    phase: f64,
    delta: f64,
    delta_rate: f64,
    deflection: f64,
    force: f64,
    contact: i32,
    friction_force: f64,
    friction_moment_pinion: f64,
    friction_moment_gear: f64,
    speeds: [f64; 2],
}

fn transverse_pressure_angle(params: &Params, gear: &GearParams) -> f64 {
    libm::atan(
        libm::tan(params.mesh.normal_pressure_angle) * libm::cos(gear.cone_angle)
            / libm::cos(gear.helix_angle),
    )
}

impl GearPair {
    /// Builds the equations of motion for a validated parameter set and its mesh excitation.
    pub fn new(params: &Params, mesh: MeshExcitation, friction: FrictionLaw) -> Self {
        let (p, g) = (&params.pinion, &params.gear);
        let (bp, bg) = (p.body(&params.mesh), g.body(&params.mesh));
        let alpha_n = params.mesh.normal_pressure_angle;
        let cp = DirectionCosines::new(alpha_n, p.helix_angle, p.cone_angle);
        let cg = DirectionCosines::new(alpha_n, g.helix_angle, g.cone_angle);
        let module = params.mesh.normal_module;
        let (rp, rg) = (p.reference_radius(module), g.reference_radius(module));
        let normal = [
            cp.radial,
            cp.tangential,
            cp.axial,
            rp * cp.tangential,
            cg.radial,
            -cg.tangential,
            -cg.axial,
            -rg * cg.tangential,
        ];
        // Sliding direction: perpendicular to the line of action in the transverse plane, the
        // direction in which both surfaces move; friction on the pinion is +λμF along it.
        let (atp, atg) = (
            transverse_pressure_angle(params, p),
            transverse_pressure_angle(params, g),
        );
        let friction_dir = [
            -libm::cos(atp),
            libm::sin(atp),
            0.0,
            0.0,
            -libm::cos(atg),
            -libm::sin(atg),
            0.0,
            0.0,
        ];
        let inv_mass = [
            1.0 / bp.mass,
            1.0 / bp.mass,
            1.0 / bp.mass,
            1.0 / bp.inertia,
            1.0 / bg.mass,
            1.0 / bg.mass,
            1.0 / bg.mass,
            1.0 / bg.inertia,
        ];
        let ks = |g: &GearParams| g.support_stiffness;
        let cs = |g: &GearParams| g.support_damping;
        let support_k = [
            ks(p)[0],
            ks(p)[1],
            ks(p)[2],
            0.0,
            ks(g)[0],
            ks(g)[1],
            ks(g)[2],
            0.0,
        ];
        let support_c = [
            cs(p)[0],
            cs(p)[1],
            cs(p)[2],
            0.0,
            cs(g)[0],
            cs(g)[1],
            cs(g)[2],
            0.0,
        ];
        // Mesh damping c_m = 2ζ sqrt(k̄ m_e), m_e from the torsional equivalent masses J/r².
        let (arm_p, arm_g) = (normal[THETA_P].abs(), normal[THETA_G].abs());
        let m_eq = 1.0 / (arm_p * arm_p / bp.inertia + arm_g * arm_g / bg.inertia);
        let mesh_damping = 2.0 * params.mesh.damping_ratio * (mesh.mean_stiffness() * m_eq).sqrt();
        Self {
            friction_table: FrictionTable::new(&mesh, &friction),
            mesh,
            friction,
            inputs: Inputs {
                drive_torque: params.operating.drive_torque,
                load_torque: params.operating.load_torque,
            },
            inv_mass,
            support_k,
            support_c,
            normal,
            friction_dir,
            mesh_damping,
            damping_in_contact_only: params.mesh.damping_in_contact_only,
            translational: params.model.translational_dofs,
            drivetrain: params.model.drive_mode == DriveMode::Drivetrain,
            pinion_teeth: p.teeth as f64,
            speed_ratio: p.teeth as f64 / g.teeth as f64,
            nominal_speed: params.operating.speed,
            torque_fluctuation: params.operating.torque_fluctuation,
            rigid_mode: (-normal[THETA_G], normal[THETA_P]),
            rigid_mode_inv_mass: 1.0
                / (normal[THETA_G].powi(2) * bp.inertia + normal[THETA_P].powi(2) * bg.inertia),
        }
    }

    /// The same pair with the friction law evaluated in full at every contact (the reference
    /// for the tabulated split form the right-hand side uses by default, see
    /// [`crate::friction::XuKahraman::mu_split`]).
    pub fn with_exact_friction(mut self) -> Self {
        self.friction_table = None;
        self
    }

    /// Mesh excitation k(φ), e(φ), b(φ) and contact data.
    pub fn mesh(&self) -> &MeshExcitation {
        &self.mesh
    }

    /// Moves the mesh excitation out (e.g. into a rebuilt pair), leaving `placeholder` and no
    /// friction table (the law is then evaluated in full).
    pub fn take_mesh(&mut self, placeholder: MeshExcitation) -> MeshExcitation {
        self.friction_table = None;
        std::mem::replace(&mut self.mesh, placeholder)
    }

    /// Flank friction law.
    pub fn friction(&self) -> &FrictionLaw {
        &self.friction
    }

    /// Replaces the flank friction law (its tabulated split form rebuilt for the new law).
    pub fn set_friction(&mut self, friction: FrictionLaw) {
        self.friction_table = FrictionTable::new(&self.mesh, &friction);
        self.friction = friction;
    }

    /// Mesh damping coefficient c_m (N·s/m).
    pub fn mesh_damping(&self) -> f64 {
        self.mesh_damping
    }

    /// Projection vector V of the DOFs on the mesh normal (m/m, m/rad).
    pub fn normal(&self) -> &[f64; NDOF] {
        &self.normal
    }

    /// Equivalent torsional mass m_e = 1/(r_p²a_t²/J_p + r_g²a_t²/J_g) along the mesh normal (kg).
    pub fn equivalent_mass(&self) -> f64 {
        let (a, b) = (self.normal[THETA_P], self.normal[THETA_G]);
        1.0 / (a * a * self.inv_mass[THETA_P] + b * b * self.inv_mass[THETA_G])
    }

    /// Whether the drivetrain mode is active (mesh phase from the pinion angle).
    pub fn is_drivetrain(&self) -> bool {
        self.drivetrain
    }

    /// Mesh phase φ (mesh cycles) and its rate φ̇ (1/s) at (t, y).
    #[inline]
    pub fn phase(&self, t: f64, y: &State) -> (f64, f64) {
        let n = self.pinion_teeth / TAU;
        if self.drivetrain {
            (n * y[THETA_P], n * y[NDOF + THETA_P])
        } else {
            (n * self.nominal_speed * t, n * self.nominal_speed)
        }
    }

    /// Absolute shaft speeds ω_p, ω_g (rad/s).
    #[inline]
    pub fn speeds(&self, y: &State) -> [f64; 2] {
        let (wp, wg) = (y[NDOF + THETA_P], y[NDOF + THETA_G]);
        if self.drivetrain {
            [wp, wg]
        } else {
            [
                self.nominal_speed + wp,
                self.nominal_speed * self.speed_ratio + wg,
            ]
        }
    }

    /// Driving torque T_p = T_pm + T_pv sin(θ_rev) with θ_rev the pinion's rigid rotation angle.
    #[inline]
    pub fn drive_torque(&self, t: f64, y: &State) -> f64 {
        if self.torque_fluctuation == 0.0 {
            return self.inputs.drive_torque;
        }
        let angle = if self.drivetrain {
            y[THETA_P]
        } else {
            self.nominal_speed * t
        };
        self.inputs.drive_torque + self.torque_fluctuation * libm::sin(angle)
    }

    /// Evaluates the mesh at (t, y): deflection, force, contact and friction.
    pub fn mesh_state(&self, t: f64, y: &State) -> MeshState {
        let mut mu = [0.0; MAX_PAIRS];
        let c = self.mesh_core(t, y, &mut mu);
        MeshState {
            sample: self.mesh.sample(c.phase),
            phase: c.phase,
            delta: c.delta,
            delta_rate: c.delta_rate,
            deflection: c.deflection,
            force: c.force,
            contact: c.contact,
            mu,
            friction_force: c.friction_force,
            friction_moment_pinion: c.friction_moment_pinion,
            friction_moment_gear: c.friction_moment_gear,
            speeds: c.speeds,
        }
    }

    /// The mesh at (t, y) as the right-hand side needs it (no copy of the mesh sample): the
    /// same values as [`GearPair::mesh_state`], μ_i written into `mu`.
    #[inline]
    fn mesh_core(&self, t: f64, y: &State, mu: &mut [f64; MAX_PAIRS]) -> MeshCore {
        let (q, qd) = y.split_at(NDOF);
        let mut vq = 0.0;
        let mut vqd = 0.0;
        for i in 0..NDOF {
            vq += self.normal[i] * q[i];
            vqd += self.normal[i] * qd[i];
        }
        self.mesh_core_at(t, y, vq, vqd, mu)
    }

    /// [`GearPair::mesh_core`] with V·q = `vq` and V·q̇ = `vqd` given (e.g. by the torsional
    /// pair, whose translations are at rest).
    #[inline]
    fn mesh_core_at(
        &self,
        t: f64,
        y: &State,
        vq: f64,
        vqd: f64,
        mu: &mut [f64; MAX_PAIRS],
    ) -> MeshCore {
        let (phase, phase_rate) = self.phase(t, y);
        let (sample, cell) = self.mesh.scalars(phase);
        let delta = vq - sample.ste;
        let delta_rate = vqd - sample.ste_slope * phase_rate;
        let elastic = sample.deflection(delta);
        let contact = if elastic > 0.0 {
            1
        } else if elastic < 0.0 {
            -1
        } else {
            0
        };
        let damping = if self.damping_in_contact_only && contact == 0 {
            0.0
        } else {
            self.mesh_damping * delta_rate
        };
        let force = sample.stiffness * elastic + damping;
        let speeds = self.speeds(y);
        let mut core = MeshCore {
            phase,
            delta,
            delta_rate,
            deflection: elastic,
            force,
            contact,
            friction_force: 0.0,
            friction_moment_pinion: 0.0,
            friction_moment_gear: 0.0,
            speeds,
        };
        if self.friction != FrictionLaw::None {
            if let (MeshExcitation::Tabulated(table), Some(cell)) = (&self.mesh, cell) {
                self.add_friction(table, cell, &mut core, mu);
            }
        }
        core
    }

    /// Friction of every pair in contact: μ_i from the law, λ_i = sign(V_g − V_p) so that friction
    /// always opposes sliding (it dissipates), forces and moments summed.
    #[inline]
    fn add_friction(
        &self,
        table: &TabulatedMesh,
        cell: Cell,
        s: &mut MeshCore,
        mu_out: &mut [f64; MAX_PAIRS],
    ) {
        let [wp, wg] = s.speeds;
        let force = s.force;
        // The split form of the law (tabulated contact terms, shared force terms) where it is
        // tabulated (the table is always of the law in use).
        let split = match (&self.friction, &self.friction_table) {
            (FrictionLaw::XuKahraman(law), Some(tab)) if force != 0.0 => {
                Some((law, tab, law.force_terms(force)))
            }
            _ => None,
        };
        let mut i = 0;
        table.for_each_pair(cell, |slot, pair| {
            let k = i;
            i += 1;
            let load = (pair.share * force).abs();
            if load <= 0.0 || pair.length <= 0.0 {
                return;
            }
            let (vp, vg) = (wp * pair.rho_pinion, wg * pair.rho_gear);
            let fast = split
                .as_ref()
                .and_then(|(law, tab, f)| law.mu_split(tab.at(cell, slot), f, vp, vg));
            let mu = match fast {
                Some(mu) => mu,
                None => self.friction.mu(&ContactKinematics::from_rotation(
                    wp,
                    pair.rho_pinion,
                    wg,
                    pair.rho_gear,
                    load / pair.length,
                )),
            };
            mu_out[k] = mu;
            let sliding = vg - vp;
            let lambda = if sliding > 0.0 {
                1.0
            } else if sliding < 0.0 {
                -1.0
            } else {
                0.0
            };
            let f = lambda * mu * load;
            s.friction_force += f;
            s.friction_moment_pinion += f * pair.rho_pinion;
            s.friction_moment_gear -= f * pair.rho_gear;
        });
    }

    /// Static equilibrium guess: mesh deflected by F/k̄ beyond the threshold of the loaded flank
    /// (drive or coast) under the mean drive torque, bearings
    /// deflected by their share of the mesh force, speeds at the operating point.
    pub fn initial_state(&self, t0: f64) -> State {
        let mut y = [0.0; NSTATE];
        let sample = self.mesh.sample(self.phase(t0, &y).0);
        let force = self.inputs.drive_torque / self.normal[THETA_P];
        let k_mean = self.mesh.mean_stiffness();
        let threshold = if force.is_sign_negative() {
            sample.coast_threshold()
        } else {
            sample.drive_threshold()
        };
        let delta0 = threshold + force / k_mean;
        let mut vq = 0.0;
        if self.translational {
            for &i in &TRANSLATIONS {
                if self.support_k[i] > 0.0 {
                    y[i] = -self.normal[i] * force / self.support_k[i];
                    vq += self.normal[i] * y[i];
                }
            }
        }
        y[THETA_P] = (delta0 + sample.ste - vq) / self.normal[THETA_P];
        if self.drivetrain {
            y[NDOF + THETA_P] = self.nominal_speed;
            y[NDOF + THETA_G] = self.nominal_speed * self.speed_ratio;
        }
        y
    }

    /// Mechanical energy ½q̇ᵀMq̇ + ½qᵀK_s q + ½k f(δ)² with the stiffness at the current phase
    /// (J); conserved when k is constant and there is no damping, forcing or friction.
    pub fn energy(&self, t: f64, y: &State) -> f64 {
        let m = self.mesh_state(t, y);
        let mut e = 0.5 * m.sample.stiffness * m.deflection.powi(2);
        for i in 0..NDOF {
            e += 0.5 * y[NDOF + i].powi(2) / self.inv_mass[i]
                + 0.5 * self.support_k[i] * y[i].powi(2);
        }
        e
    }

    /// Every output at (t, y).
    pub fn outputs(&self, t: f64, y: &State) -> Outputs {
        let m = self.mesh_state(t, y);
        let body = |o: usize, speed: f64| {
            let mut b = BodyOutputs {
                theta: y[o + 3],
                theta_rate: y[NDOF + o + 3],
                speed,
                ..BodyOutputs::default()
            };
            for j in 0..3 {
                b.displacement[j] = y[o + j];
                b.velocity[j] = y[NDOF + o + j];
                b.bearing_force[j] =
                    self.support_k[o + j] * y[o + j] + self.support_c[o + j] * y[NDOF + o + j];
            }
            b
        };
        let n = m.sample.pairs_in_contact;
        let pairs = &m.sample.pairs[..n];
        let load: f64 = pairs.iter().map(|p| p.share).sum();
        let weighted = |f: &dyn Fn(usize) -> f64| {
            if load > 0.0 {
                (0..n).map(|i| pairs[i].share * f(i)).sum::<f64>() / load
            } else {
                0.0
            }
        };
        let mut pair_friction = [0.0; 3];
        pair_friction.copy_from_slice(&m.mu[..3]);
        Outputs {
            time: t,
            mesh: MeshOutputs {
                dte: m.delta,
                dte_rate: m.delta_rate,
                force: m.force,
                stiffness: m.sample.stiffness,
                ste: m.sample.ste,
                backlash: m.sample.backlash,
                deflection: m.deflection,
                drive_threshold: m.sample.drive_threshold(),
                coast_threshold: m.sample.coast_threshold(),
                contact: m.contact,
                friction_coefficient: weighted(&|i| m.mu[i]),
                friction_force: m.friction_force,
                contact_position: weighted(&|i| pairs[i].position),
                phase: m.phase.rem_euclid(1.0),
                pair_friction,
            },
            pinion: body(0, m.speeds[0]),
            gear: body(4, m.speeds[1]),
            holding_torque: if self.drivetrain {
                0.0
            } else {
                let tp = self.drive_torque(t, y);
                let f_p = -self.normal[THETA_P] * m.force + tp + m.friction_moment_pinion;
                let f_g = -self.normal[THETA_G] * m.force - self.inputs.load_torque
                    + m.friction_moment_gear;
                -self.rigid_mode_force(f_p, f_g) / self.rigid_mode.0
            },
        }
    }

    /// Generalized force u_p f_θp + u_g f_θg on the torsional rigid-body mode from the torsional
    /// forces f_θp, f_θg (N·m per unit modal coordinate).
    #[inline]
    fn rigid_mode_force(&self, f_p: f64, f_g: f64) -> f64 {
        self.rigid_mode.0 * f_p + self.rigid_mode.1 * f_g
    }
}

/// The torsional-only gear pair (`model.translational_dofs` off) as a 4-state system
/// [θ_p, θ_g, θ̇_p, θ̇_g]: the same equations as [`GearPair`]'s with the translations at rest,
/// without the work on the frozen states.
pub struct TorsionalPair<'a>(pub &'a GearPair);

impl OdeSystem<4> for TorsionalPair<'_> {
    #[inline]
    fn rhs(&self, t: f64, y: &[f64; 4], dy: &mut [f64; 4]) {
        let pair = self.0;
        let mut full = [0.0; NSTATE];
        full[THETA_P] = y[0];
        full[THETA_G] = y[1];
        full[NDOF + THETA_P] = y[2];
        full[NDOF + THETA_G] = y[3];
        // V·q and V·q̇ of the two angles alone: the translations' terms of the full sum are
        // exact zeros, which leave the partial sums as they are (for a finite state the same
        // bits, up to the sign of a sum that is exactly zero).
        let (vp, vg) = (pair.normal[THETA_P], pair.normal[THETA_G]);
        let (vq, vqd) = (vp * y[0] + vg * y[1], vp * y[2] + vg * y[3]);
        let m = pair.mesh_core_at(t, &full, vq, vqd, &mut [0.0; MAX_PAIRS]);
        let tp = pair.drive_torque(t, &full);
        // Summed in the order of GearPair::rhs, so that both give the same bits; its support
        // and sliding-friction terms of the angles, −k_s θ − c_s θ̇ + d F_f, are exact zeros (the
        // shafts have no torsional support, friction acts on them through its moments only),
        // which leave the sum as it is.
        let f_p = -pair.normal[THETA_P] * m.force + (tp + m.friction_moment_pinion);
        let f_g =
            -pair.normal[THETA_G] * m.force + (-pair.inputs.load_torque + m.friction_moment_gear);
        dy[0] = y[2];
        dy[1] = y[3];
        dy[2] = f_p * pair.inv_mass[THETA_P];
        dy[3] = f_g * pair.inv_mass[THETA_G];
        if !pair.drivetrain {
            let (u_p, u_g) = pair.rigid_mode;
            let lambda = pair.rigid_mode_force(f_p, f_g) * pair.rigid_mode_inv_mass;
            dy[2] -= lambda * u_p;
            dy[3] -= lambda * u_g;
        }
    }
}

impl OdeSystem<{ super::NSTATE }> for GearPair {
    fn rhs(&self, t: f64, y: &State, dy: &mut State) {
        let m = self.mesh_core(t, y, &mut [0.0; MAX_PAIRS]);
        let (q, qd) = y.split_at(NDOF);
        let tp = self.drive_torque(t, y);
        let mut f = [0.0; NDOF];
        for i in 0..NDOF {
            f[i] = -self.normal[i] * m.force - self.support_k[i] * q[i] - self.support_c[i] * qd[i]
                + self.friction_dir[i] * m.friction_force;
        }
        f[THETA_P] += tp + m.friction_moment_pinion;
        f[THETA_G] += -self.inputs.load_torque + m.friction_moment_gear;
        for i in 0..NDOF {
            dy[i] = qd[i];
            dy[NDOF + i] = f[i] * self.inv_mass[i];
        }
        if !self.drivetrain {
            // Nominal speed: the rigid rotation is imposed, so the rigid-body mode u (the rotation
            // with V·u = 0) takes no acceleration; the net torque imbalance, friction losses
            // included, is absorbed by the speed-holding drive.
            let (u_p, u_g) = self.rigid_mode;
            let lambda = self.rigid_mode_force(f[THETA_P], f[THETA_G]) * self.rigid_mode_inv_mass;
            dy[NDOF + THETA_P] -= lambda * u_p;
            dy[NDOF + THETA_G] -= lambda * u_g;
        }
        if !self.translational {
            for &i in &TRANSLATIONS {
                dy[i] = 0.0;
                dy[NDOF + i] = 0.0;
            }
        }
    }
}
