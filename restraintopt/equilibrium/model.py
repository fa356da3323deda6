"""An aircraft on its restraint, ready to solve: built once, reused for every load case."""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from restraintopt.aircraft.model import Aircraft
from restraintopt.aircraft.wind import wind_force
from restraintopt.configuration import describe_wind
from restraintopt.equilibrium.assembly import EquilibriumSystem
from restraintopt.equilibrium.certificates import Certifier
from restraintopt.equilibrium.fitting import fit_rest_tensions
from restraintopt.equilibrium.outcome import Status
from restraintopt.equilibrium.result import EquilibriumResult, HistoryResult, LoadSet
from restraintopt.equilibrium.solver import HistorySolver, SolveOutcome, StaticSolver, Tolerances
from restraintopt.restraints import Element, TyreContact, elements_for
from restraintopt.restraints.registry import rigid_relaxation


class EquilibriumModel:
    """The CasADi equilibrium of one aircraft + restraint, with its solvers.

    Args:
        aircraft: the aircraft (brake settings on its wheels).
        elements: restraint elements (default: a tyre contact per wheel).
        mu: deck friction coefficient (can be overridden per solve).
        conditions: what results hold for, copied into every result.
        wind_force: constant wind force on the airframe, ship axes, N.
        expanded: formulate with explicit attachment displacements and element forces.
    """

    def __init__(
        self,
        aircraft: Aircraft,
        elements: list[Element] | None = None,
        *,
        mu: float,
        conditions: dict | None = None,
        tolerances: Tolerances | None = None,
        wind_force: np.ndarray | None = None,
        expanded: bool = False,
    ) -> None:
        self.aircraft = aircraft
        self.elements = elements if elements is not None else elements_for(aircraft)
        self.mu = float(mu)
        self.conditions = dict(conditions or {})
        self.system = EquilibriumSystem(aircraft, self.elements, expanded=expanded)
        # the rigid-body no-equilibrium certificates hold only for tyres alone
        self.free_standing = all(isinstance(e, TyreContact) for e in self.elements)
        self.certifier = _certifier(aircraft, self.elements, tolerances or Tolerances())
        self.static = StaticSolver(self.system, tolerances=tolerances, certifier=self.certifier)
        self._history: HistorySolver | None = None
        self.wheel_names = tuple(w.name for w in aircraft.wheels)
        self.main_gear = np.array([w.main_gear for w in aircraft.wheels])
        self.wind_force = np.zeros(3) if wind_force is None else np.asarray(wind_force, float)
        sys = self.system
        self.loadset = LoadSet(
            tuple(sys.load_labels), tuple(sys.load_kinds), tuple(sys.load_limits)
        )

    @classmethod
    def from_configuration(cls, config, *, expanded: bool = False) -> EquilibriumModel:
        """Build from a ``restraintopt.configuration.Configuration``.

        ``expanded=True`` makes every attachment displacement and element force an
        unknown of its own (same solution, larger system: a cross-check)."""
        ac = config.aircraft
        conditions = {
            "configuration": config.name,
            "ship": config.ship.name,
            "aircraft": ac.name,
            "mass_kg": ac.mass,
            "centre_of_mass_m": tuple(ac.centre_of_mass),
            "restraint": config.restraint.name or config.restraint.kind,
            "braked_wheels": tuple(config.restraint.braked_wheels),
            "deck_position_m": tuple(config.deck_position),
            "deck_friction": config.environment.deck_friction,
            "wind": describe_wind(config.environment.wind, ac),
        }
        rest, restraint = None, config.restraint
        mu = config.environment.deck_friction
        if restraint.elements:
            # the restraint is fitted to the aircraft standing on the deck; it stands
            # there on its brakes (a rolling or castoring aircraft has no unique rest)
            braked = ac.with_changes(
                wheels=tuple(replace(w, braked=True, castoring=False) for w in ac.wheels)
            )
            try:
                rest = cls(braked, mu=mu).rest_displacement()
                conditions["restraint_fitted"] = "at rest on the gear, brakes on"
            except ValueError as exc:
                # the aircraft does not stand on its own: the restraint is fitted to the
                # undeformed aircraft at the datum, and every result says so
                rest = None
                conditions["restraint_fitted"] = f"at the datum ({exc})"
        model = cls(
            ac,
            elements_for(ac, restraint, rest),
            mu=mu,
            conditions=conditions,
            wind_force=wind_force(ac.wind, config.environment.wind),
            expanded=expanded,
        )
        if restraint.elements:
            # pretensions and preloads read at rest with the restraint fitted
            model.conditions["pretensions"] = fit_rest_tensions(model)
        return model

    def full_load(
        self, load_factors, angular_acceleration=(0.0, 0.0, 0.0), wind_force=None
    ) -> np.ndarray:
        """The load parameter vector: load factors, angular acceleration, wind per weight
        (``wind_force``, N, ship axes: default the configuration's)."""
        force = self.wind_force if wind_force is None else np.asarray(wind_force, float)
        return np.concatenate(
            [
                np.asarray(load_factors, float).reshape(3),
                np.asarray(angular_acceleration, float).reshape(3),
                force.reshape(3) / self.aircraft.weight,
            ]
        )

    def rest_displacement(self):
        """Displacement field at rest, (0, 0, 1): aircraft point r (m) -> displacement (m).

        The rest state is where every solve starts and what every restraint is fitted
        to: it must verify (a ValueError says why not)."""
        x, outcome = self.static.rest_state(self.mu)
        if not outcome.verified:
            raise ValueError(
                f"{self.aircraft.name}: no verified equilibrium at rest: {outcome.describe()}"
            )
        u, theta = self.system.airframe_displacement(x)
        c = np.asarray(self.aircraft.centre_of_mass, float)

        def field(r) -> np.ndarray:
            return u + np.cross(theta, np.asarray(r, float) - c)

        return field

    @property
    def history_solver(self) -> HistorySolver:
        if self._history is None:
            self._history = HistorySolver(self.static)
        return self._history

    # ------------------------------------------------------------------ one case
    def solve(
        self,
        load_factors,
        angular_acceleration=(0.0, 0.0, 0.0),
        *,
        mu: float | None = None,
        history: np.ndarray | None = None,
        wind_force: np.ndarray | None = None,
    ) -> EquilibriumResult:
        """Equilibrium under load factors (Nx, Ny, Nz), loaded from rest.

        Load factors are the apparent force per unit weight in ship axes,
        (Fx, Fy, -Fz)/(m*g): (0, 0, 1) at rest, Ny > 0 pushes to starboard.
        ``angular_acceleration`` (rad/s^2, ship axes) adds the rotary-inertia moment.
        """
        mu = self.mu if mu is None else float(mu)
        load = self.full_load(load_factors, angular_acceleration, wind_force)
        out = self.static.solve(load, mu, history)
        return self._result(out, load, mu)

    def _result(self, out: SolveOutcome, load: np.ndarray, mu: float) -> EquilibriumResult:
        sys = self.system
        common = {
            "outcome": out.outcome,
            "load_factors": tuple(float(v) for v in load),
            "weight": self.aircraft.weight,
            "wheel_names": self.wheel_names,
            "main_gear": self.main_gear,
            "loadset": self.loadset,
            "conditions": {**self.conditions, "deck_friction": mu},
            "method": out.method,
        }
        if not out.verified:
            return EquilibriumResult(**common)
        named = np.asarray(sys.outputs(out.x, out.p)[5]).reshape(1, -1)
        wheels = {k: v[0] for k, v in self._wheel_arrays(named).items()}
        u, theta = sys.airframe_displacement(out.x)
        vectors = np.asarray(sys.loads(out.x, out.p)).reshape(3, -1, order="F").T
        outputs = {
            e: {k: float(v[0]) for k, v in d.items()}
            for e, d in self._element_outputs(named).items()
        }
        return EquilibriumResult(
            **common,
            **wheels,
            translation_m=np.asarray(u, float),
            rotation_rad=np.asarray(theta, float),
            outputs=outputs,
            load_vectors=vectors,
        )

    def _wheel_arrays(self, named: np.ndarray) -> dict[str, np.ndarray]:
        """Per-wheel arrays [nt, nw] (or [nt, nw, 2]) from named outputs [nt, n_named]."""
        sys = self.system

        def per_wheel(key):
            return np.stack([sys.output(named, n, key) for n in self.wheel_names], axis=-1)

        return {
            "normal": per_wheel("normal"),
            "alpha": per_wheel("alpha"),
            "gap": per_wheel("gap"),
            "tangential": np.stack([per_wheel("tangential_x"), per_wheel("tangential_y")], -1),
            "slip": np.stack([per_wheel("slip_x"), per_wheel("slip_y")], axis=-1),
        }

    def _element_outputs(self, named: np.ndarray) -> dict[str, dict[str, np.ndarray]]:
        """Named outputs [nt] of the non-wheel elements (tensions, strokes, gaps ...)."""
        out: dict[str, dict[str, np.ndarray]] = {}
        for (element, key), i in self.system.output_layout.index.items():
            if element not in self.wheel_names:
                out.setdefault(element, {})[key] = named[:, i]
        return out

    # ------------------------------------------------------------------ histories
    def solve_history(
        self,
        load_factors: np.ndarray,
        angular_acceleration: np.ndarray | None = None,
        *,
        mu: float | None = None,
        wind_force: np.ndarray | None = None,
        dt_s: float | None = None,
        x0: np.ndarray | None = None,
        history0: np.ndarray | None = None,
    ) -> HistoryResult:
        """Equilibria along a time history of load factors [nt, 3] (+ angular acc. [nt, 3]).

        ``mu`` and ``wind_force`` (N, ship axes, [3] or [nt, 3]) override the model's deck
        friction and wind without rebuilding anything (both are solve parameters).
        Every step gets a typed verdict (``HistoryResult.status``): verified, no
        equilibrium (proven, with its kind), or flagged (missing data). ``x0``,
        ``history0``: continue from a previous history's ``end_state`` (default: from
        rest)."""
        mu = self.mu if mu is None else float(mu)
        lf = np.asarray(load_factors, float)
        aa = (
            np.zeros_like(lf)
            if angular_acceleration is None
            else np.asarray(angular_acceleration, float)
        )
        force = self.wind_force if wind_force is None else np.asarray(wind_force, float)
        wind = np.broadcast_to(force / self.aircraft.weight, lf.shape)
        loads = np.hstack([lf, aa, wind])
        out = self.history_solver.solve(loads, mu, x0=x0, history0=history0)
        nt = len(loads)
        done = np.flatnonzero(out.status == Status.VERIFIED)
        end = (out.x[done[-1]].copy(), out.history[-1].copy()) if done.size else None
        u, theta = self.system.airframe_displacement(out.x[:, :6])
        return HistoryResult(
            status=out.status,
            kind=out.kind,
            evidence=out.evidence,
            detail=out.detail,
            weight=self.aircraft.weight,
            wheel_names=self.wheel_names,
            main_gear=self.main_gear,
            loadset=self.loadset,
            **self._wheel_arrays(out.named),
            translation_m=u,
            rotation_rad=theta,
            outputs=self._element_outputs(out.named),
            load_vectors=out.loads.reshape(nt, -1, 3),
            load_factors=loads,
            conditions={**self.conditions, "deck_friction": mu},
            resolved=out.resolved,
            restarts=out.restarts,
            ipopt_calls=out.ipopt_calls,
            lp_calls=out.lp_calls,
            dt_s=dt_s,
            end_state=end,
        )


def _certifier(aircraft: Aircraft, elements: list[Element], tol: Tolerances) -> Certifier | None:
    """The no-equilibrium certificates: tyres alone, or with every restraint element's
    rigid relaxation; None where an element gives none (continuation evidence only)."""
    restraint = [e for e in elements if not isinstance(e, TyreContact)]
    if any(getattr(e, "rigid_relaxation", None) is None for e in restraint):
        return None
    return Certifier(
        aircraft,
        rigid_relaxation(restraint),
        translation_m=tol.translation_m,
        rotation_rad=tol.rotation_rad,
    )
