#!/usr/bin/env python3
"""px4_rate_reference.py > px4_rate_reference.csv: reference outputs of PX4 v1.14's multicopter
rate loop for test_rate_controller's PX4-semantics cases, computed here in float32 (PX4's type)
from the published algorithm, written out step by step below (not PX4's code). The inputs are
generated (seeded): a rate and setpoint history with noise, dt jitter, dt outliers, NaN samples,
a landed phase and steps of K.

The algorithm, PX4 v1.14 (src/modules/mc_rate_control, src/lib/rate_control,
src/modules/sensors/vehicle_angular_velocity), per gyro sample:
1. dt of the rate loop: the time since the last sample, constrained to [0.125 ms, 20 ms].
2. Angular acceleration (VehicleAngularVelocity, non-FIFO path): a non-finite gyro sample is
   dropped before any filter (nothing below changes for that axis); else the raw derivative
   (w - w_prev) / dt_s, dt_s the sample interval constrained to [20 us, 20 ms], low-passed by a
   first-order filter a += alpha (raw - a), alpha = dt0 / (dt0 + 1 / (2 pi f_c)) fixed from the
   nominal sample interval dt0 = 1 / IMU rate and f_c = IMU_DGYRO_CUTOFF; at boot w_prev = 0
   and a = 0 (the first sample is differentiated against 0).
3. Gains (MulticopterRateControl::parameters_updated): P' = K P, I' = K I, D' = K D, with K the
   MC_*RATE_K of the axis; the FF gain is not scaled.
4. Torque (RateControl::update): e = sp - w; u = P' e + integral - D' a + FF sp, with the integral
   before this sample's update; a non-finite u on an axis is sent as 0 (the torque setpoint).
5. Integral, unless landed (RateControl::updateIntegral): e clipped to <= 0 when the axis is
   saturated positive, >= 0 when negative; factor = max(0, 1 - (e / 400 deg/s)^2);
   i = integral + factor I' e dt, kept only when finite, then constrained to +-MC_*R_INT_LIM.
Columns: t, dt, landed, w (3), sp (3), K (3), u (3), normalized torque."""
import math
import random
import sys

import numpy as np

f32 = np.float32

P = np.array([0.15, 0.15, 0.2], dtype=f32)
I = np.array([0.2, 0.2, 0.1], dtype=f32)
D = np.array([0.003, 0.003, 0.0], dtype=f32)
FF = np.array([0.0, 0.0, 0.0], dtype=f32)
INT_LIM = np.array([0.3, 0.3, 0.3], dtype=f32)
IMU_RATE_HZ = 1000.0
DGYRO_CUTOFF_HZ = 30.0
STEPS = 2000


def inputs(seed=7):
    """(dt, landed, w, sp, K) per step: 1 kHz with jitter, a few outliers, NaN, K steps."""
    rng = random.Random(seed)
    t = 0.0
    rows = []
    for k in range(STEPS):
        dt = 0.001 * (1.0 + rng.uniform(-0.2, 0.2))
        if k in (300, 1200):
            dt = 0.05   # a late sample: PX4 clamps it to 20 ms
        if k in (700, 1500):
            dt = 5e-5   # an early one: clamped to 0.125 ms
        t += dt
        w = [0.8 * math.sin(2 * math.pi * 1.3 * t + a) + rng.gauss(0.0, 0.05) for a in (0.0, 1.0, 2.0)]
        sp = [0.6 * math.sin(2 * math.pi * 0.7 * t + a) for a in (0.5, 1.5, 2.5)]
        if 900 <= k < 905:
            w[1] = float("nan")  # NaN gyro samples on pitch
        if k == 1300:
            sp[0] = float("nan")  # a NaN setpoint on roll
        if k < 1000:
            K = [1.0, 1.0, 1.0]
        elif k < 1600:
            K = [2.6, 2.4, 1.05]  # the schedule of a grasped object
        else:
            K = [1.3, 1.2, 1.0]
        if 1000 <= k < 1200:
            sp = [s + 3.0 for s in sp]  # a large error: the integral meets its limit
        rows.append((t, dt, k < 50, w, sp, K))
    return rows


def main():
    alpha = f32(1.0 / IMU_RATE_HZ / (1.0 / IMU_RATE_HZ + 1.0 / (2.0 * math.pi * DGYRO_CUTOFF_HZ)))
    w_prev = np.zeros(3, dtype=f32)
    accel = np.zeros(3, dtype=f32)
    integral = np.zeros(3, dtype=f32)
    out = sys.stdout
    out.write("# " + __doc__.splitlines()[0] + "\n")
    out.write("t,dt,landed,w0,w1,w2,sp0,sp1,sp2,k0,k1,k2,u0,u1,u2\n")
    for t, dt_in, landed, w_in, sp_in, K_in in inputs():
        w = np.array(w_in, dtype=f32)
        sp = np.array(sp_in, dtype=f32)
        K = np.array(K_in, dtype=f32)
        dt = f32(min(max(dt_in, 0.000125), 0.02))
        inv_dt_s = f32(1.0) / f32(min(max(dt_in, 0.00002), 0.02))
        for i in range(3):
            if math.isfinite(w[i]):
                raw = (w[i] - w_prev[i]) * inv_dt_s
                accel[i] = accel[i] + alpha * (raw - accel[i])
                w_prev[i] = w[i]
        Pk, Ik, Dk = K * P, K * I, K * D
        u = np.zeros(3, dtype=f32)
        with np.errstate(invalid="ignore"):
            e = sp - w
            for i in range(3):
                ui = Pk[i] * e[i] + integral[i] - Dk[i] * accel[i] + FF[i] * sp[i]
                u[i] = ui if math.isfinite(ui) else f32(0.0)
            if not landed:
                for i in range(3):
                    x = e[i] / f32(math.radians(400.0))
                    factor = max(f32(0.0), f32(1.0) - x * x)
                    nxt = integral[i] + factor * Ik[i] * e[i] * dt
                    if math.isfinite(nxt):
                        integral[i] = min(max(nxt, -INT_LIM[i]), INT_LIM[i])
        fmt = lambda v: "%.9g" % v
        out.write(",".join([fmt(t), fmt(dt_in), "1" if landed else "0"] + [fmt(v) for v in w_in] +
                           [fmt(v) for v in sp_in] + [fmt(v) for v in K_in] + [fmt(v) for v in u]) + "\n")


if __name__ == "__main__":
    main()
