#!/usr/bin/env python3
"""inertia_error_split.py BAG --object NAME [--at SECONDS]: where the J_t error of an inertia
flight (`scripts/experiment inertia --object NAME --bag BAG`) comes from.

The loaded system is two bodies about its CoM (Eq. 8 with the vehicle and arm as one body):
    J_t = J_va + J_o + mu (|d|^2 I - d d^T),   mu = M_va m_o / M,   d = p_O - c_va
(manipulator frame M, body axes). The simulator's truth gives J_t, c_t and M of the loaded system
(ground_truth/system_inertia), the object's pose (ground_truth/object_pose) and the vehicle's
(ground_truth/odom); the object's mass and inertia are the uniform solid of
sim/models/objects/objects.yaml. From these the true vehicle-and-arm part (J_va, c_va, M_va)
follows. The estimate (system_inertia) gives its m^_o and c_t; with the true vehicle-and-arm part
its c_t puts the object at p^_O. Each part of the estimate is then swapped in alone: the object's
height, its lateral position, its mass, its own inertia (the pre-sensed J~_o of object_estimate
scaled by Eq. 5); what is left is the vehicle-and-arm model. Prints one JSON object: per body axis
the relative error of the estimate's J_t diagonal and of each part, in percent."""

import argparse
import json
import os
import subprocess
import sys

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
OBJECTS = os.path.join(HERE, "..", "sim", "models", "objects", "objects.yaml")
PLATFORM = os.path.join(HERE, "..", "config", "platform.yaml")


def parallel_axis(mass, d):
    """m ((d.d) I - d d^T), the parallel-axis term of Eq. (8)."""
    d = np.asarray(d, dtype=float)
    return mass * (d @ d * np.eye(3) - np.outer(d, d))


def solid_inertia(shape, size, mass):
    """Principal inertia of the uniform solid box [l, w, h] or cylinder [d, d, h] (axis z)."""
    l, w, h = size
    if shape == "cylinder":
        r = 0.25 * (l + w)
        across = mass * (3 * r * r + h * h) / 12.0
        return np.array([across, across, 0.5 * mass * r * r])
    return mass / 12.0 * np.array([w * w + h * h, l * l + h * h, l * l + w * w])


def two_body(J_va, c_va, M_va, J_o, p_o, m_o):
    """J_t and c_t of the vehicle-and-arm body and the object about their common CoM."""
    M = M_va + m_o
    return (J_va + J_o + parallel_axis(M_va * m_o / M, np.asarray(p_o) - c_va),
            (M_va * np.asarray(c_va) + m_o * np.asarray(p_o)) / M)


def vehicle_part(J_t, c_t, M, J_o, p_o, m_o):
    """The vehicle-and-arm body (J_va about c_va, c_va, M_va) that two_body joins with the object
    into the system (J_t, c_t, M)."""
    M_va = M - m_o
    c_va = (M * np.asarray(c_t) - m_o * np.asarray(p_o)) / M_va
    return J_t - J_o - parallel_axis(M_va * m_o / M, np.asarray(p_o) - c_va), c_va, M_va


def split_error(truth, estimate):
    """truth: J_t, c_t, M of the system, J_o (body axes), p_o, m_o of the object; estimate: J_t,
    c_t, m_o and J_o (the object's own inertia as the estimator holds it). Returns the object
    position the estimate implies and, per body axis, the relative error of J_t's diagonal [%]
    of the estimate and of each part swapped in alone."""
    J_va, c_va, M_va = vehicle_part(truth["J_t"], truth["c_t"], truth["M"], truth["J_o"], truth["p_o"], truth["m_o"])
    m_e = estimate["m_o"]
    # The estimate's c_t with the true vehicle-and-arm part: where it holds the object.
    p_e = ((M_va + m_e) * np.asarray(estimate["c_t"]) - M_va * c_va) / m_e
    p_t = np.asarray(truth["p_o"], dtype=float)
    ref = np.diag(truth["J_t"])

    def rel(J):
        return ((np.diag(J) - ref) / ref * 100.0).tolist()

    def swapped(p=p_t, m=truth["m_o"], J_o=truth["J_o"]):
        return rel(two_body(J_va, c_va, M_va, J_o, p, m)[0])

    parts = {
        "object_height": swapped(p=np.array([p_t[0], p_t[1], p_e[2]])),
        "object_lateral": swapped(p=np.array([p_e[0], p_e[1], p_t[2]])),
        "object_mass": swapped(m=m_e),
        "object_own_inertia": swapped(J_o=estimate["J_o"]),
    }
    total = rel(estimate["J_t"])
    joint = swapped(p=p_e, m=m_e, J_o=estimate["J_o"])
    parts["vehicle_and_arm_model"] = [t - j for t, j in zip(total, joint)]
    return {"J_t_error_pct": total, "parts_pct": parts,
            "object_position_m": {"truth": p_t.tolist(), "estimate": p_e.tolist()},
            "object_mass_kg": {"truth": truth["m_o"], "estimate": m_e}}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("bag")
    parser.add_argument("--object", required=True, help="the flight's object (sim/models/objects/objects.yaml)")
    parser.add_argument("--at", type=float, default=None, help="sim time [s] (default: the last sample)")
    args = parser.parse_args()
    import rosbag
    import yaml
    from probe_util import rotation_matrix
    objects = yaml.safe_load(open(OBJECTS))["objects"]
    if args.object not in objects:
        sys.exit("inertia_error_split: no object %r in %s" % (args.object, OBJECTS))
    spec = objects[args.object]
    topics = {"/system_inertia": {}, "/ground_truth/system_inertia": {}, "/ground_truth/object_pose": {},
              "/ground_truth/odom": {}}
    prior = None
    with rosbag.Bag(args.bag) as bag:
        for topic, msg, _ in bag.read_messages(topics=list(topics) + ["/object_estimate"]):
            if topic == "/object_estimate":
                prior = msg if msg.found else prior
            else:
                topics[topic][msg.header.stamp.to_sec()] = msg
    stamps = sorted(set.intersection(*(set(v) for v in topics.values())))
    stamps = [s for s in stamps if args.at is None or s <= args.at]
    if not stamps or prior is None:
        sys.exit("inertia_error_split: %s lacks system_inertia, ground truth or a found object_estimate" % args.bag)
    t = stamps[-1]
    est, gt = topics["/system_inertia"][t], topics["/ground_truth/system_inertia"][t]
    if est.object_mass_kg <= 0.0:
        sys.exit("inertia_error_split: the estimate holds no object at %.2f s" % t)
    odom, obj = topics["/ground_truth/odom"][t].pose.pose, topics["/ground_truth/object_pose"][t].pose
    R = rotation_matrix(odom.orientation)
    pos = np.array([odom.position.x, odom.position.y, odom.position.z])
    R_o = R.T @ rotation_matrix(obj.orientation)
    p_mb = np.array(yaml.safe_load(open(PLATFORM))["p_MB_m"], dtype=float)  # O_M to O_B
    m_o = float(spec["mass_kg"])
    vec = lambda p: np.array([p.x, p.y, p.z])
    truth = {"J_t": np.array(gt.inertia_kg_m2).reshape(3, 3), "c_t": vec(gt.com_m), "M": gt.mass_kg,
             "J_o": R_o @ np.diag(solid_inertia(spec["shape"], spec["size_m"], m_o)) @ R_o.T,
             "p_o": R.T @ (vec(obj.position) - pos) + p_mb, "m_o": m_o}  # base_link to M
    # The estimator's J^_o: the pre-sensed J~_o (box axes, l the longer side as in objects.yaml)
    # scaled to m^_o (Eq. 5), in the true object's axes: the pre-sensed yaw's error left out.
    estimate = {"J_t": np.array(est.inertia_kg_m2).reshape(3, 3), "c_t": vec(est.com_m), "m_o": est.object_mass_kg,
                "J_o": R_o @ np.array(prior.inertia_kg_m2).reshape(3, 3) @ R_o.T * (est.object_mass_kg / prior.mass_kg)}
    commit = subprocess.run(["git", "-C", HERE, "rev-parse", "--short", "HEAD"], capture_output=True,
                            text=True).stdout.strip()
    out = {"commit": commit, "bag": os.path.abspath(args.bag), "object": args.object, "time_s": t, "stage": int(est.stage),
           "axes": ["roll", "pitch", "yaw"]}
    out.update(split_error(truth, estimate))
    print(json.dumps(out))


if __name__ == "__main__":
    main()
