"""One chain experiment (``Chain``): the components, their connections and start values, what
is recorded; the steady state by hand (``operating_point``).

One stage (``Chain()``): motor -> gear pair -> (flexible shaft ->) propeller. Two stages
(``Chain(stages=2)``): motor -> stage-1 pair ``gear1`` -> intermediate shaft ``shaft1`` ->
stage-2 pair ``gear2`` -> propeller shaft ``shaft2`` -> propeller. Both gear pairs are inertia-type
components (torques in, speeds out), so the intermediate shaft between them is the
flexible_shaft FMU as a massless coupling (``shaft.driven_end = 2``: both flange speeds in, its
torque out to both pairs); the propeller shaft is the flexible_shaft FMU with its inertia at the
propeller (``shaft.driven_end = 1``)."""

from __future__ import annotations

import dataclasses
import math

from .fmus import COMPONENTS, model_variables

RPM = math.pi / 30.0

# (start component, output, end component, input)
CONNECTIONS = [
    ("motor", "motor.torque", "gear", "drive.torque"),
    ("gear", "pinion.speed", "motor", "shaft.speed"),
    ("gear", "gear.speed", "propeller", "shaft.speed"),
    ("propeller", "shaft.torque", "gear", "load.torque"),
]
# With the flexible shaft between the gear and the propeller (Chain(shaft=True)).
SHAFT_CONNECTIONS = [
    ("motor", "motor.torque", "gear", "drive.torque"),
    ("gear", "pinion.speed", "motor", "shaft.speed"),
    ("gear", "gear.speed", "shaft", "flange_a.speed"),
    ("shaft", "flange_a.torque", "gear", "load.torque"),
    ("shaft", "flange_b.speed", "propeller", "shaft.speed"),
    ("propeller", "shaft.torque", "shaft", "flange_b.torque"),
]

# The two-stage chain (Chain(stages=2)).
TWO_STAGE_CONNECTIONS = [
    ("motor", "motor.torque", "gear1", "drive.torque"),
    ("gear1", "pinion.speed", "motor", "shaft.speed"),
    ("gear1", "gear.speed", "shaft1", "flange_a.speed"),
    ("shaft1", "flange_a.torque", "gear1", "load.torque"),
    ("gear2", "pinion.speed", "shaft1", "flange_b.speed_input"),
    ("shaft1", "flange_b.drive_torque", "gear2", "drive.torque"),
    ("gear2", "gear.speed", "shaft2", "flange_a.speed"),
    ("shaft2", "flange_a.torque", "gear2", "load.torque"),
    ("shaft2", "flange_b.speed", "propeller", "shaft.speed"),
    ("propeller", "shaft.torque", "shaft2", "flange_b.torque"),
]
TWO_STAGE_COMPONENTS = ["motor", "gear1", "shaft1", "gear2", "shaft2", "propeller"]

DEG = math.pi / 180.0
# The stages of a marine reduction gearbox, 1800 rpm -> 331 rpm (overall 5.43): each pair its
# own teeth, helix and cone angles, module, face width and bores. Stage 2 carries 2.4 times the
# torque of stage 1 (1.4 kN.m on its pinion at the operating point), so it has the larger
# module and face width; the tooth root load per face width, F_t/b = T_p/(r_p b), is 313 N/mm
# in stage 1 and 446 N/mm in stage 2 at the operating point (the default pair: 410 N/mm at its
# 800 N.m). The harmonic mean mesh stiffness of the cheap model scales with the face width
# (c_gamma ~ 20 N/(mm um)). Cone angles: the profile shift varies along the face by
# z tan(delta)/m_n, here at most +-0.33 (stage 1) and +-0.20 (stage 2), clear of undercut.
GEAR_STAGE1 = {
    "pinion.teeth": 31, "gear.teeth": 73,
    "pinion.helix_angle": 12 * DEG, "gear.helix_angle": -12 * DEG,
    "pinion.cone_angle": 5 * DEG, "gear.cone_angle": -7 * DEG,
    "mesh.normal_module": 4e-3, "mesh.face_width": 0.030,
    "pinion.bore_radius": 0.020, "gear.bore_radius": 0.035,
    "mesh.k_mean": 6e8,
}
GEAR_STAGE2 = {
    "pinion.teeth": 23, "gear.teeth": 53,
    "pinion.helix_angle": 8 * DEG, "gear.helix_angle": -8 * DEG,
    "pinion.cone_angle": 3 * DEG, "gear.cone_angle": -4 * DEG,
    "mesh.normal_module": 6e-3, "mesh.face_width": 0.045,
    "pinion.bore_radius": 0.030, "gear.bore_radius": 0.050,
    "mesh.k_mean": 9e8,
}
# The intermediate shaft: an elastic coupling between the stages (massless: the inertias are the
# two pairs'), k = 2e4 N.m/rad, c = 25 N.m.s/rad. The meshes being far stiffer, its mode is
# that of the stage-1 pair reflected to its gear (0.183 + 0.0059/r1^2 = 0.216 kg.m2) against
# the stage-2 pair reflected to its pinion (0.0126 + 0.365 r2^2 = 0.081 kg.m2): about 90 Hz,
# damping ratio ~0.36 from its own damper (more in the chain), omega h ~ 0.06 at the 100 us
# step.
SHAFT_COUPLING = {"shaft.driven_end": 2, "shaft.stiffness": 2e4, "shaft.damping": 25.0}
# The propeller shaft: k = 1e5 N.m/rad, c = 100 N.m.s/rad, 25 kg.m2 of propeller and entrained
# water at its end.
SHAFT_PROPELLER = {"shaft.driven_end": 1, "shaft.stiffness": 1e5, "shaft.damping": 100.0,
                   "shaft.inertia": 25.0}
# A 1.3 m propeller (the FMU's default K_Q(J)); at 5 m/s and 331 rpm J = 0.63, Q = 3.2 kN.m.
PROPELLER_TWO_STAGE = {"propeller.diameter": 1.3}
# Set-point and ship speed of the two-stage chain (Chain(stages=2) without them).
TWO_STAGE_SETPOINT_RPM = 1800.0
TWO_STAGE_SHIP_SPEED = 5.0

# The gear pair in the chain: drivetrain mode, no once-per-revolution torque ripple (the motor
# drives it), initial speed = the set-point (set in Chain.gear_values).
GEAR_CHAIN = {"model.drive_mode": 2, "drive.torque_fluctuation": 0.0}
# Cheap gear model for the tests: harmonic mesh stiffness and STE, no fractal roughness, no
# friction (so the mesh is lossless and the torque balance is exact).
GEAR_CHEAP = {"mesh.stiffness_model": 2, "model.roughness": False, "model.friction": False}

# Variables recorded by default: (component, variable).
RECORD = [
    ("motor", "motor.torque"),
    ("motor", "motor.speed_error"),
    ("gear", "pinion.speed"),
    ("gear", "gear.speed"),
    ("gear", "mesh.dte"),
    ("gear", "mesh.force"),
    ("gear", "gear.bearing_force_x"),
    ("propeller", "shaft.torque"),
]


@dataclasses.dataclass
class Chain:
    """One chain experiment. Values are SI; ``*_params`` are extra start values by FMI name."""

    step: float = 1e-4
    stop: float = 0.5
    # Default: 2500 rpm with one stage, TWO_STAGE_SETPOINT_RPM with two.
    setpoint_rpm: float = None
    # Default: 10 m/s with one stage, TWO_STAGE_SHIP_SPEED with two.
    ship_speed: float = None
    cheap_gear: bool = True
    shaft: bool = False
    # Over every gear pair's values (both pairs with two stages).
    gear_params: dict = dataclasses.field(default_factory=dict)
    motor_params: dict = dataclasses.field(default_factory=dict)
    propeller_params: dict = dataclasses.field(default_factory=dict)
    # Over the shaft's values (one stage, shaft=True).
    shaft_params: dict = dataclasses.field(default_factory=dict)
    # 1: motor -> gear -> (shaft ->) propeller; 2: the two-stage gearbox (module docstring).
    stages: int = 1
    # {component: {variable: value}} over everything else, for any component (e.g. "gear2").
    params: dict = dataclasses.field(default_factory=dict)

    def __post_init__(self):
        if self.stages not in (1, 2):
            raise ValueError(f"stages: {self.stages!r}, 1 or 2")
        if self.stages == 2 and self.shaft:
            raise ValueError("shaft=True is the one-stage chain's option: the two-stage chain "
                             "has its intermediate and propeller shafts always")
        if self.setpoint_rpm is None:
            self.setpoint_rpm = 2500.0 if self.stages == 1 else TWO_STAGE_SETPOINT_RPM
        if self.ship_speed is None:
            self.ship_speed = 10.0 if self.stages == 1 else TWO_STAGE_SHIP_SPEED
        unknown = set(self.params) - set(self.components())
        if unknown:
            raise ValueError(f"params for components not in the chain: {sorted(unknown)}")

    def components(self) -> list:
        """The component names in use, in the chain's order."""
        if self.stages == 2:
            return list(TWO_STAGE_COMPONENTS)
        return [c for c in COMPONENTS if c != "shaft" or self.shaft]

    def connections(self) -> list:
        if self.stages == 2:
            return TWO_STAGE_CONNECTIONS
        return SHAFT_CONNECTIONS if self.shaft else CONNECTIONS

    def gears(self) -> list:
        """The gear-pair components, input stage first."""
        return ["gear1", "gear2"] if self.stages == 2 else ["gear"]

    def record(self) -> list:
        """The variables recorded by default."""
        if self.stages == 2:
            rec = [("motor", "motor.torque"), ("motor", "motor.speed_error")]
            for g in ("gear1", "gear2"):
                rec += [(g, "pinion.speed"), (g, "gear.speed"), (g, "mesh.dte"),
                        (g, "mesh.force"), (g, "gear.bearing_force_x")]
            rec += [("shaft1", "flange_a.torque"), ("shaft1", "shaft.twist"),
                    ("shaft2", "flange_a.torque"), ("shaft2", "shaft.twist"),
                    ("shaft2", "flange_b.speed"), ("propeller", "shaft.torque")]
            return rec
        extra = [("shaft", "flange_a.torque"), ("shaft", "shaft.twist")] if self.shaft else []
        return RECORD + extra

    @property
    def step_ns(self) -> int:
        return int(round(self.step * 1e9))

    @property
    def steps(self) -> int:
        return int(round(self.stop / self.step))

    def values(self, component: str) -> dict:
        """Every start value given to ``component`` (parameters and unconnected inputs)."""
        v = self._values(component)
        v.update(self.params.get(component, {}))
        return v

    def _values(self, component: str) -> dict:
        setpoint = self.setpoint_rpm * RPM
        if self.stages == 2:
            return self._two_stage_values(component, setpoint)
        if component == "gear":
            v = dict(GEAR_CHAIN)
            if self.cheap_gear:
                v.update(GEAR_CHEAP)
            v["operating.speed"] = setpoint
            v.update(self.gear_params)
        elif component == "motor":
            v = {"speed.setpoint": setpoint, "shaft.speed": setpoint}
            v.update(self.motor_params)
        elif component == "shaft":
            n_p = start_value("gear", "pinion.teeth", self)
            n_g = start_value("gear", "gear.teeth", self)
            w_g = setpoint * n_p / n_g
            v = {"shaft.initial_speed": w_g, "flange_a.speed": w_g}
            v.update(self.shaft_params)
        else:
            v = {"ship.speed": self.ship_speed}
            v.update(self.propeller_params)
        return v

    def _two_stage_values(self, component: str, setpoint: float) -> dict:
        """The start values of the two-stage chain: every component starts at the speeds of the
        operating point (ratios of the stages' teeth), with no torque in the shafts."""
        def ratio(gear, stage):
            p = {**stage, **self.gear_params, **self.params.get(gear, {})}
            return p["pinion.teeth"] / p["gear.teeth"]

        r1, r2 = ratio("gear1", GEAR_STAGE1), ratio("gear2", GEAR_STAGE2)
        w_g1 = setpoint * r1
        w_g2 = w_g1 * r2
        if component in ("gear1", "gear2"):
            v = dict(GEAR_CHAIN)
            if self.cheap_gear:
                v.update(GEAR_CHEAP)
            v.update(GEAR_STAGE1 if component == "gear1" else GEAR_STAGE2)
            v["operating.speed"] = setpoint if component == "gear1" else w_g1
            v.update(self.gear_params)
        elif component == "motor":
            v = {"speed.setpoint": setpoint, "shaft.speed": setpoint}
            v.update(self.motor_params)
        elif component == "shaft1":
            v = dict(SHAFT_COUPLING)
            v.update({"flange_a.speed": w_g1, "flange_b.speed_input": w_g1})
        elif component == "shaft2":
            v = dict(SHAFT_PROPELLER)
            v.update({"shaft.initial_speed": w_g2, "flange_a.speed": w_g2})
        elif component == "propeller":
            v = dict(PROPELLER_TWO_STAGE)
            v["ship.speed"] = self.ship_speed
            v.update(self.propeller_params)
        else:
            raise KeyError(component)
        return v


def start_value(component: str, name: str, chain: Chain) -> float:
    values = chain.values(component)
    if name in values:
        return float(values[name])
    return float(model_variables(component)[name].start)


def propeller_torque(chain: Chain, omega: float) -> float:
    """Q = K_Q(J) rho n|n| D^5, J = V_s (1 - w)/(|n| D), K_Q floored at 0."""
    g = lambda n: start_value("propeller", n, chain)  # noqa: E731
    d, rho = g("propeller.diameter"), g("propeller.water_density")
    kq = [g("propeller.kq0"), g("propeller.kq1"), g("propeller.kq2")]
    w, vs = g("propeller.wake_fraction"), g("ship.speed")
    n = omega / (2 * math.pi)
    if n == 0:
        return 0.0
    j = vs * (1 - w) / (abs(n) * d)
    k = max(kq[0] + kq[1] * j + kq[2] * j * j, 0.0)
    return k * rho * n * abs(n) * d**5


def operating_point(chain: Chain) -> dict:
    """The steady state by hand: the PI controller's integral action holds the pinion at the
    set-point, the gear turns at omega_set N_p/N_g, and the lossless mesh balances the torques
    through the same ratio: T_motor = Q(omega_g) N_p/N_g.

    Two stages: the same through both ratios r1 = N_p1/N_g1, r2 = N_p2/N_g2 (omega_g1 =
    omega_p2 = omega_set r1, omega_g2 = omega_prop = omega_g1 r2; T_g2 = Q, T_p2 = T_g1 = Q r2,
    T_motor = Q r1 r2); in the steady state the shafts only twist, by their torque over their
    stiffness (no slip: each shaft's damper carries nothing). Keys "gear1.pinion.speed", ...,
    "motor.torque", "propeller.shaft.torque", "shaft1.twist", "ratio" (r1 r2)."""
    if chain.stages == 2:
        return _two_stage_operating_point(chain)
    n_p = start_value("gear", "pinion.teeth", chain)
    n_g = start_value("gear", "gear.teeth", chain)
    w_p = chain.setpoint_rpm * RPM
    w_g = w_p * n_p / n_g
    q = propeller_torque(chain, w_g)
    return {"pinion.speed": w_p, "gear.speed": w_g, "shaft.torque": q,
            "motor.torque": q * n_p / n_g, "ratio": n_p / n_g}


def _two_stage_operating_point(chain: Chain) -> dict:
    r = []
    for g in ("gear1", "gear2"):
        r.append(start_value(g, "pinion.teeth", chain) / start_value(g, "gear.teeth", chain))
    w_p1 = chain.setpoint_rpm * RPM
    w_g1 = w_p1 * r[0]
    w_g2 = w_g1 * r[1]
    q = propeller_torque(chain, w_g2)
    t_p2 = q * r[1]
    return {
        "gear1.pinion.speed": w_p1, "gear1.gear.speed": w_g1,
        "gear2.pinion.speed": w_g1, "gear2.gear.speed": w_g2, "propeller.speed": w_g2,
        "propeller.shaft.torque": q, "shaft2.torque": q, "shaft1.torque": t_p2,
        "motor.torque": t_p2 * r[0],
        "shaft1.twist": t_p2 / start_value("shaft1", "shaft.stiffness", chain),
        "shaft2.twist": q / start_value("shaft2", "shaft.stiffness", chain),
        "ratio1": r[0], "ratio2": r[1], "ratio": r[0] * r[1],
    }


def checked_quantities(chain: Chain) -> list:
    """(recorded series, key of ``operating_point``) of the steady state by hand."""
    if chain.stages == 2:
        keys = [(f"{g}.{s}", f"{g}.{s}") for g in ("gear1", "gear2")
                for s in ("pinion.speed", "gear.speed")]
        return keys + [("motor.motor.torque", "motor.torque"),
                       ("shaft1.flange_a.torque", "shaft1.torque"),
                       ("shaft2.flange_a.torque", "shaft2.torque"),
                       ("propeller.shaft.torque", "propeller.shaft.torque"),
                       ("shaft1.shaft.twist", "shaft1.twist"),
                       ("shaft2.shaft.twist", "shaft2.twist")]
    return [("gear.pinion.speed", "pinion.speed"), ("gear.gear.speed", "gear.speed"),
            ("motor.motor.torque", "motor.torque"), ("propeller.shaft.torque", "shaft.torque")]
