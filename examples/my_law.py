"""A control law written once against hsct_sim's controller interface (hsct_sim.control.interface), flown
here in the library; the same file flies over ROS 2 (controller node ``law:=examples/my_law.py:NzPitchDamper``)
and in the Gymnasium vector env (examples/gym_pd_rollout.py).

    delta_e = k_q q + k_nz (nz - nz_0)      deg; q in deg/s, nz at the CG in g (up +), nz_0 at engagement
    DELEV = DELEV_0 + delta_e, DSTAB = DSTAB_0 + delta_e / 2

Trailing edge down elevator pitches the nose down: a nose-up rate or a load factor above its value at
engagement calls for positive delta_e, so positive gains damp the short period.

    python examples/my_law.py [--seconds 10]
"""
from __future__ import annotations

import argparse

import numpy as np

DEG_PER_RAD = 180.0 / np.pi


class NzPitchDamper:
    """The law (numpy over aircraft): a pitch-rate and load-factor damper on the elevator and stabilizer."""

    name = "examples/my_law.py:NzPitchDamper"
    signals = ("q_rps", "nz_g")
    inputs = ("DELEV", "DSTAB")
    state_names = ("nz0_g", "delev0_deg", "dstab0_deg")

    def __init__(self, setup, k_q_deg_per_dps: float = 1.0, k_nz_deg_per_g: float = 2.0):
        self.k_q, self.k_nz = float(k_q_deg_per_dps), float(k_nz_deg_per_g)

    def reset(self, t_s, y, u):
        return {"nz0_g": np.array(y["nz_g"], float), "delev0_deg": np.array(u["DELEV"], float),
                "dstab0_deg": np.array(u["DSTAB"], float)}

    def __call__(self, t_s, y, state):
        de = self.k_q * y["q_rps"] * DEG_PER_RAD + self.k_nz * (y["nz_g"] - state["nz0_g"])
        return np.column_stack([state["delev0_deg"] + de, state["dstab0_deg"] + 0.5 * de])


def main(argv=None) -> int:
    from hsct_sim import load_scenario, simulate
    from hsct_sim.control.maneuvers import InputSchedule, Maneuver

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0)
    args = ap.parse_args(argv)
    sc = load_scenario("yaw_doublet")
    # A stabilizer pulse disturbs the pitch axis; the law drives DELEV and DSTAB, the pulse goes on the
    # flaperons' inboard pair here so the law sees its effect without overriding it.
    kick = InputSchedule(sc.model.input_names, sc.u0, [Maneuver(("DTE4", "DTE5"), "pulse", 1.0, 5.0, 0.5)])
    for label, law in (("open loop", None), ("NzPitchDamper", NzPitchDamper(sc.law_setup()))):
        th = simulate(sc.model, sc.x0, kick, args.seconds, sc.dt_s, sc.method, controller=law,
                      sensor_names=sc.sensor_names)
        late = th.time_s > 3.0
        print(f"{label:14s}: q peak {np.degrees(np.abs(th['q'][:, 0]).max()):.3f} deg/s, "
              f"q rms after 3 s {np.degrees(np.sqrt(np.mean(th['q'][late, 0] ** 2))):.4f} deg/s, "
              f"nz peak {th['nz_g'][:, 0].max():.4f} g")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
