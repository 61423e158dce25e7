"""Reference traces of CommonRoad's vehicle 2 (BMW 320i) for the vehicle lab's tests.

Run once, by hand (CI does not need Python):

    python3 -m venv /tmp/cr && /tmp/cr/bin/pip install commonroad-vehicle-models==3.0.2 scipy
    /tmp/cr/bin/python tests/reference/vehicle/commonroad.py

It writes, next to itself, one CSV per model and manoeuvre (columns t, x, y, psi, r, beta, v):

- step_steer_{st,mb}.csv: 60 km/h, a 0.05 rad road-wheel step from t = 0.5 s reached at the
  steering-rate limit of 0.4 rad/s, speed held (ST: zero acceleration input; MB: a
  proportional speed hold on the acceleration input, 2 (v_set - v) m/s^2).
- sine_with_dwell_{st,mb}.csv: 80 km/h, a road-wheel sine with dwell of 0.05 rad amplitude
  (0.7 Hz, 0.5 s dwell at the second peak, from t = 0.5 s), speed held until the steering
  begins and then no acceleration input (the throttle released), to 4.5 s.

The steering is driven as the lab drives it: a servo whose rate is (delta_cmd - delta) / 0.01 s
within the model's own rate limit. Integration: scipy's LSODA at rtol 1e-8, atol 1e-10,
sampled every 10 ms.
"""

import csv
import math
import os

import numpy as np
from scipy.integrate import solve_ivp
from vehiclemodels.init_mb import init_mb
from vehiclemodels.init_st import init_st
from vehiclemodels.parameters_vehicle2 import parameters_vehicle2
from vehiclemodels.vehicle_dynamics_mb import vehicle_dynamics_mb
from vehiclemodels.vehicle_dynamics_st import vehicle_dynamics_st

HERE = os.path.dirname(os.path.abspath(__file__))
P = parameters_vehicle2()
TAU = 0.01


def sine_with_dwell(tau, amplitude, f=0.7, dwell=0.5):
    period = 1.0 / f
    w = 2.0 * math.pi * f
    if tau < 0.0:
        return 0.0
    if tau < 0.75 * period:
        return amplitude * math.sin(w * tau)
    if tau < 0.75 * period + dwell:
        return -amplitude
    if tau < period + dwell:
        return amplitude * math.sin(w * (tau - dwell))
    return 0.0


def servo(delta, cmd):
    rate = (cmd - delta) / TAU
    return max(P.steering.v_min, min(P.steering.v_max, rate))


def run(model, steer, v_set, hold_until, t_end):
    """model: 'st' or 'mb'; steer(t) the road-wheel command; speed held while t < hold_until."""
    init = [0.0, 0.0, 0.0, v_set, 0.0, 0.0, 0.0]
    if model == "st":
        x0 = init_st(init)
        f = vehicle_dynamics_st
        speed = lambda x: x[3]
    else:
        x0 = init_mb(init, P)
        f = vehicle_dynamics_mb
        speed = lambda x: math.hypot(x[3], x[10])

    def rhs(t, x):
        accel = 0.0
        if model == "mb" and t < hold_until:
            accel = 2.0 * (v_set - speed(x))
        u = [servo(x[2], steer(t)), accel]
        return f(list(x), u, P)

    ts = np.arange(0.0, t_end + 1e-9, 0.01)
    sol = solve_ivp(rhs, (0.0, t_end), x0, method="LSODA", t_eval=ts, rtol=1e-8, atol=1e-10,
                    max_step=0.005)
    assert sol.success, sol.message
    rows = []
    for k, t in enumerate(sol.t):
        x = sol.y[:, k]
        if model == "st":
            psi, r, beta, v = x[4], x[5], x[6], x[3]
        else:
            vx, vy = x[3], x[10]
            psi, r, beta, v = x[4], x[5], math.atan2(vy, vx), math.hypot(vx, vy)
        rows.append([t, x[0], x[1], psi, r, beta, v])
    return rows


def write(name, rows):
    with open(os.path.join(HERE, name), "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["t", "x", "y", "psi", "r", "beta", "v"])
        for row in rows:
            w.writerow([f"{row[0]:.2f}"] + [f"{v:.9g}" for v in row[1:]])


def main():
    step = lambda t: 0.05 if t >= 0.5 else 0.0
    swd = lambda t: sine_with_dwell(t - 0.5, 0.05)
    for model in ("st", "mb"):
        write(f"step_steer_{model}.csv", run(model, step, 60 / 3.6, 1e9, 5.0))
        write(f"sine_with_dwell_{model}.csv", run(model, swd, 80 / 3.6, 0.5, 4.5))


if __name__ == "__main__":
    main()
