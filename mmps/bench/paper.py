"""The numbers Part II of the paper publishes, shown beside ours in reports.

Transcribed from the paper's figure sources (the team's ``reference/paper-numbers.yaml``): MATLAB
R2020b on a 4-core Xeon 3.6 GHz, Gurobi for MILP/MIQCP, TOMLAB/KNITRO for NLP. Times are seconds
per control step, errors the paper's relative error in percent.
"""

from __future__ import annotations

#: Fig. disttimes: mean step time per maneuver M1..M5 under the friction disturbance
DISTURBANCE_MEAN_STEP_TIME: dict[str, list[float]] = {
    "NL-1": [1.68, 1.49, 0.39, 1.26, 7.33],
    "NL-5": [6.39, 4.68, 4.50, 5.85, 20.32],
    "R-RMP": [0.31, 0.31, 0.20, 0.23, 0.24],
    "R-BMP": [0.43, 0.45, 0.43, 0.16, 0.37],
    "T-RMP": [0.31, 0.33, 0.43, 0.43, 0.97],
    "T-BMP": [0.26, 0.34, 0.24, 0.19, 0.93],
}


def _box(time_mean, err_mean, time_range, err_range) -> dict[str, object]:
    return {"time_mean": time_mean, "err_mean": err_mean, "time_range": time_range, "err_range": err_range}


#: Fig. comp: per controller, the mean point and the box (time range, error range) over the scenario's runs
SUMMARY: dict[str, dict[str, dict[str, object]]] = {
    "offset": {
        "NL-1": _box(4.71, 20.68, (1.24, 17.55), (1.3, 68.9)),
        "NL-5": _box(10.20, 8.64, (4.1, 21.58), (1.3, 21.5)),
        "R-RMP": _box(0.27, 8.64, (0.2, 0.35), (3.4, 13.3)),
        "R-BMP": _box(0.37, 8.84, (0.15, 0.50), (2.3, 13.5)),
        "T-RMP": _box(0.50, 9.32, (0.29, 0.91), (5.1, 16.9)),
        "T-BMP": _box(0.32, 9.78, (0.19, 0.42), (5.1, 16.0)),
    },
    "disturbance": {
        "NL-1": _box(2.43, 19.7, (0.39, 7.33), (2.74, 64.21)),
        "NL-5": _box(8.34, 9.56, (4.5, 20.32), (2.83, 17.13)),
        "R-RMP": _box(0.25, 7.84, (0.2, 0.31), (3.74, 15.61)),
        "R-BMP": _box(0.37, 8.48, (0.16, 0.45), (3.49, 15.33)),
        "T-RMP": _box(0.49, 7.54, (0.31, 0.97), (5.92, 10.83)),
        "T-BMP": _box(0.39, 8.76, (0.19, 0.93), (6.00, 15.08)),
    },
}

#: handling limits: the acceleration ticks of the paper's figure and its mu g line (m/s^2)
LIMITS_TICKS = (5.33, 6.19, 7.14, 8.21)
LIMITS_MU_G = 8.3
