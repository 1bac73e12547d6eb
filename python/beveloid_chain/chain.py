"""One chain experiment (``Chain``): the components, their connections and start values, what
is recorded; the steady state by hand (``operating_point``)."""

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
    setpoint_rpm: float = 2500.0
    ship_speed: float = 10.0
    cheap_gear: bool = True
    shaft: bool = False
    gear_params: dict = dataclasses.field(default_factory=dict)
    motor_params: dict = dataclasses.field(default_factory=dict)
    propeller_params: dict = dataclasses.field(default_factory=dict)
    shaft_params: dict = dataclasses.field(default_factory=dict)

    def components(self) -> list:
        """The component names in use, in the chain's order."""
        return [c for c in COMPONENTS if c != "shaft" or self.shaft]

    def connections(self) -> list:
        return SHAFT_CONNECTIONS if self.shaft else CONNECTIONS

    def record(self) -> list:
        """The variables recorded by default."""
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
        setpoint = self.setpoint_rpm * RPM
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
    through the same ratio: T_motor = Q(omega_g) N_p/N_g."""
    n_p = start_value("gear", "pinion.teeth", chain)
    n_g = start_value("gear", "gear.teeth", chain)
    w_p = chain.setpoint_rpm * RPM
    w_g = w_p * n_p / n_g
    q = propeller_torque(chain, w_g)
    return {"pinion.speed": w_p, "gear.speed": w_g, "shaft.torque": q,
            "motor.torque": q * n_p / n_g, "ratio": n_p / n_g}
