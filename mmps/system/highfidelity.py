"""The higher-fidelity plant: a richer system (``specs/highfidelity.yaml``) driven through the controllers' view.

The plant's spec carries the controllers' states and inputs under the same names (``vx, vy, r`` and
``Fxf, Fxr, delta`` for the vehicle) plus states of its own (actuators, load transfer). The closed
loop sees only the shared states: :meth:`HighFidelityPlant.step` takes them, keeps the hidden ones
from its previous step and integrates ``substeps`` RK4 steps of the plant's model per control step
(input held, the friction schedule's ``mu0`` at the start of each RK4 step, as the single-track plant).
At the first step a hidden state named ``<input>_act`` starts at that input's first command (the
actuators settled), the others at 0. Its true constraints are its spec's.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from mmps.errors import MmpsError
from mmps.system.model import System
from mmps.system.simulate import FrictionSchedule

#: the higher-fidelity plant's spec, beside the vehicle spec
FILE = "highfidelity.yaml"
#: the plant names ``--plant`` / the bench ``plant`` axis accept
PLANTS = ("single-track", "high-fidelity")


def spec_path(spec: str | Path) -> Path:
    """``<spec dir>/highfidelity.yaml``, the higher-fidelity plant of the spec ``spec``."""
    path = Path(spec).parent / FILE
    if not path.is_file():
        raise MmpsError(f"--plant high-fidelity needs {path} (the higher-fidelity plant beside {spec})")
    return path


def load_system(spec: str | Path) -> System:
    """The compiled higher-fidelity system of ``spec`` (its ``highfidelity.yaml``)."""
    from mmps.spec import load

    return System.from_problem(load(spec_path(spec)))


class HighFidelityPlant:
    """The plant :class:`System` ``hf`` seen through ``states`` / ``inputs`` (the controllers' names); ``params``
    replaces some of its parameter values (``{"tau_delta": 0.005}``: a plant with one effect switched off)."""

    def __init__(self, hf: System, states: list[str], inputs: list[str], friction=None,
                 friction_parameter: str = "mu0", params: dict[str, float] | None = None):
        missing = [n for n in states if n not in hf.state_names]
        if missing or list(inputs) != list(hf.input_names):
            raise MmpsError(f"the higher-fidelity plant must have the states {states} among its own "
                            f"({hf.state_names}) and exactly the inputs {inputs} (it has {hf.input_names})")
        if hf.kind != "continuous":
            raise MmpsError("the higher-fidelity plant must be a continuous model")
        self.system = hf
        self.idx = np.array([hf.state_names.index(n) for n in states])
        self.settle = {i: inputs.index(n[: -len("_act")]) for i, n in enumerate(hf.state_names)
                       if n.endswith("_act") and n[: -len("_act")] in inputs}
        self.schedule = friction if isinstance(friction, FrictionSchedule) else FrictionSchedule.constant(friction)
        self.imu = hf.param_index(friction_parameter) if friction_parameter in hf.param_names else None
        self.p_base = hf.params(**(params or {}))
        self.constraint_names = list(hf.constraint_names)
        self.constraint_lo = np.asarray(hf.constraint_lo, float)
        self.constraint_hi = np.asarray(hf.constraint_hi, float)
        self.t_sc = float(hf.sample_time)
        self.n_sub = int(hf.substeps)
        self.full: np.ndarray | None = None
        self.history: list[np.ndarray] = []

    def reset(self) -> None:
        self.full = None
        self.history = []

    def params_at(self, t: float) -> np.ndarray:
        p = self.p_base.copy()
        if self.imu is not None:
            p[self.imu] = self.schedule(t, self.p_base[self.imu])
        return p

    def full_state(self, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The plant's whole state with the shared states set to ``x`` (hidden ones kept or started)."""
        if self.full is None:
            full = np.zeros(self.system.nx)
            for i, j in self.settle.items():
                full[i] = u[j]
        else:
            full = self.full.copy()
        full[self.idx] = x
        return full

    def step(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        u = np.asarray(u, float)
        z = self.full_state(np.asarray(x, float), u)
        self.history.append(np.concatenate([z, u]))
        h = self.t_sc / self.n_sub
        sub = self.system.casadi_substep
        for j in range(self.n_sub):
            z = np.asarray(sub(z, u, self.params_at(k * self.t_sc + j * h), h), float).ravel()
        self.full = z
        return z[self.idx].copy()

    def fork(self, k: int) -> HighFidelityPlant:
        """A copy that goes on from the start of step ``k`` of this plant's run (its hidden states then), with
        its own history: rolling a plan out from a recorded step leaves this run untouched."""
        import copy

        other = copy.copy(self)
        other.history = list(self.history[:k])
        other.full = self.history[k][: self.system.nx].copy() if k < len(self.history) else self.full
        return other

    def constraints(self, k: int, x: np.ndarray, u: np.ndarray) -> np.ndarray:
        """The plant's constraints at the state it had at the start of step ``k`` (or would have now)."""
        z = self.history[k][: self.system.nx] if k < len(self.history) else self.full_state(x, u)
        p = self.params_at(k * self.t_sc)
        return np.asarray(self.system.constraints_np(z[None], np.asarray(u, float)[None], p), float).ravel()

    def outputs(self) -> tuple[list[str], np.ndarray]:
        """The plant's outputs along the steps taken so far: ``(names, (K, n_y))``."""
        if not self.history:
            return list(self.system.output_names), np.zeros((0, len(self.system.output_names)))
        H = np.array(self.history)
        nx = self.system.nx
        P = np.array([self.params_at(k * self.t_sc) for k in range(len(H))])
        return list(self.system.output_names), self.system.outputs_np(H[:, :nx], H[:, nx:], P)


def make_plant(spec: str | Path, problem, friction=None) -> HighFidelityPlant:
    """The higher-fidelity plant of ``spec`` for ``problem``'s states and inputs, with a friction schedule."""
    return HighFidelityPlant(load_system(spec), problem.state_names, problem.input_names, friction)


#: the directory of the references generated on the higher-fidelity plant, beside the spec
REFERENCE_DIR = "maneuvers-hf"
#: seconds of held first input before a cornering maneuver starts (reaches the plant's own steady state)
PREROLL = 3.0


def generate_reference(plant: HighFidelityPlant, maneuver, x0_single_track: np.ndarray):
    """Drive the plant with the maneuver's input profile (nominal friction) over ``STEPS + EXTENSION``
    control steps, as the own-model references drive the single-track model. A cornering maneuver first
    holds its first input for :data:`PREROLL` s from the single-track model's quasi-steady state and
    restarts from the state reached with ``vx`` reset to the maneuver's speed."""
    from mmps.system.maneuvers import EXTENSION, STEPS
    from mmps.system.simulate import Trajectory

    dt = plant.t_sc
    t = np.arange(STEPS + EXTENSION) * dt
    U = maneuver.inputs(t)
    x = np.asarray(x0_single_track, float).copy()
    plant.reset()
    if maneuver.steady:
        for k in range(int(round(PREROLL / dt))):
            x = plant.step(k, x, U[0])
        x[0] = maneuver.vx0
        hidden = plant.full.copy()
        plant.reset()
        plant.full = hidden
    X = [x.copy()]
    for k, u in enumerate(U):
        x = plant.step(k, x, u)
        X.append(x.copy())
    return Trajectory(times=np.arange(len(U) + 1) * dt, states=np.array(X), inputs=U, friction=np.full(len(U), np.nan),
                      constraints=np.zeros((len(U), 0)), outputs=np.zeros((len(U), 0)), constraint_names=[],
                      output_names=[])
