#!/usr/bin/env python3
"""scripts/inertia_error_split.py's two-body split (no simulator): the vehicle-and-arm part it
takes out of a system joins the object back into that system, and an error put into one part of
an estimate (the object's height, its mass, its own inertia, the vehicle model) is found in that
part and in no other."""
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
from inertia_error_split import parallel_axis, solid_inertia, split_error, two_body, vehicle_part  # noqa: E402

# A vehicle and arm like config/platform.yaml's (1.379 kg) with the coffee can 0.215 m below O_M.
J_VA = np.array([[0.0095, 0.0001, 0.0], [0.0001, 0.0108, 0.0], [0.0, 0.0, 0.0147]])
C_VA = np.array([0.0005, -0.0003, 0.06])
M_VA = 1.379
M_O = 0.219
J_O = np.diag(solid_inertia("cylinder", [0.085, 0.085, 0.12], M_O))
P_O = np.array([-0.0016, 0.0031, -0.215])


def system(J_va=J_VA, c_va=C_VA, J_o=J_O, p_o=P_O, m_o=M_O):
    J_t, c_t = two_body(J_va, c_va, M_VA, J_o, p_o, m_o)
    return {"J_t": J_t, "c_t": c_t, "M": M_VA + m_o, "J_o": J_o, "p_o": p_o, "m_o": m_o}


def estimate_of(sys_, J_o=J_O):
    return {"J_t": sys_["J_t"], "c_t": sys_["c_t"], "m_o": sys_["m_o"], "J_o": J_o}


class TwoBody(unittest.TestCase):
    def test_the_coffee_can_solid_is_the_simulators(self):
        # sim/models/objects/objects.xml: diaginertia of the coffee can.
        np.testing.assert_allclose(J_O.diagonal(), [3.616922e-04, 3.616922e-04, 1.977844e-04], rtol=1e-6)
        box = solid_inertia("box", [0.150, 0.100, 0.070], 0.095)
        np.testing.assert_allclose(box, [1.179583e-04, 2.169167e-04, 2.572917e-04], rtol=1e-6)

    def test_the_vehicle_part_joins_back_into_the_system(self):
        s = system()
        J_va, c_va, M_va = vehicle_part(s["J_t"], s["c_t"], s["M"], J_O, P_O, M_O)
        np.testing.assert_allclose(J_va, J_VA, atol=1e-12)
        np.testing.assert_allclose(c_va, C_VA, atol=1e-12)
        self.assertAlmostEqual(M_va, M_VA)

    def test_the_parallel_axis_term_is_steiners(self):
        # A point mass 0.2 m below: m d^2 about the horizontal axes, nothing about the vertical.
        np.testing.assert_allclose(parallel_axis(0.5, [0, 0, -0.2]), np.diag([0.02, 0.02, 0.0]), atol=1e-15)


class Split(unittest.TestCase):
    def assertOnly(self, out, part):
        for name, pct in out["parts_pct"].items():
            if name != part:
                np.testing.assert_allclose(pct, 0.0, atol=1e-6, err_msg=name)
        np.testing.assert_allclose(out["parts_pct"][part], out["J_t_error_pct"], atol=1e-6)
        self.assertGreater(max(abs(v) for v in out["J_t_error_pct"]), 0.01)

    def test_a_right_estimate_has_no_error_in_any_part(self):
        out = split_error(system(), estimate_of(system()))
        np.testing.assert_allclose(out["J_t_error_pct"], 0.0, atol=1e-9)
        for pct in out["parts_pct"].values():
            np.testing.assert_allclose(pct, 0.0, atol=1e-9)
        np.testing.assert_allclose(out["object_position_m"]["estimate"], P_O, atol=1e-12)

    def test_the_object_held_1_mm_high_is_the_height_part(self):
        out = split_error(system(), estimate_of(system(p_o=P_O + [0, 0, 0.001])))
        self.assertOnly(out, "object_height")
        # 1 mm nearer the CoM: less roll and pitch inertia, the yaw unchanged.
        self.assertLess(out["J_t_error_pct"][0], -0.1)
        self.assertAlmostEqual(out["J_t_error_pct"][2], 0.0, places=6)
        self.assertAlmostEqual(out["object_position_m"]["estimate"][2], P_O[2] + 0.001, places=9)

    def test_a_light_mass_estimate_is_the_mass_part(self):
        out = split_error(system(), estimate_of(system(m_o=0.99 * M_O)))
        self.assertOnly(out, "object_mass")
        self.assertLess(out["J_t_error_pct"][0], 0.0)

    def test_a_small_pre_sensed_diameter_is_the_own_inertia_part(self):
        J_small = np.diag(solid_inertia("cylinder", [0.080, 0.080, 0.12], M_O))
        out = split_error(system(), estimate_of(system(J_o=J_small), J_o=J_small))
        self.assertOnly(out, "object_own_inertia")

    def test_a_vehicle_model_error_is_the_vehicle_part(self):
        out = split_error(system(), estimate_of(system(J_va=J_VA + np.diag([1e-4, 0, 0]))))
        self.assertOnly(out, "vehicle_and_arm_model")
        self.assertGreater(out["J_t_error_pct"][0], 0.0)


if __name__ == "__main__":
    unittest.main()
