#!/usr/bin/env python3
"""Tethys from Python, notebook style: read a mesh, solve, look at the results as numpy arrays.

    PYTHONPATH=build/python python3 python/example.py [meshes/hemisphere.gdf]

The bundled floating hemisphere (radius 1 m, 1,024 panels) in deep water against Hulme (1982),
"The wave forces acting on a floating hemisphere undergoing forced periodic oscillations",
J. Fluid Mech. 121, 443-463, Table 1: heave added mass A33 / (rho 2/3 pi a^3) = 0.5861 at
K a = 0.5 and 0.4284 at K a = 1.0 (K = omega^2 / g). Exits non-zero when a value is more than
1% off: the discretisation error of constant panels at this mesh is 0.1-0.6% (tests/
hemisphere_test.cpp), so 1% fails on a real regression, not on the mesh. CTest runs this file.
"""
import math
import os
import sys

import numpy as np

import tethys

here = os.path.dirname(os.path.abspath(__file__))
path = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "meshes", "hemisphere.gdf")

# --- the mesh: per-panel arrays -----------------------------------------------------------------
mesh = tethys.read_mesh(path)
print(mesh)
print("panels:", len(mesh), " wetted area: %.4f m^2" % mesh.areas.sum(),
      " lowest point: %.3f m" % mesh.vertices[:, :, 2].min())
# The divergence theorem on the panels (normals out of the body) gives the displaced volume:
# V = sum(z n_z dS); the waterplane, at z = 0, adds nothing.
volume = np.sum(mesh.centroids[:, 2] * mesh.normals[:, 2] * mesh.areas)
print("volume from the panels: %.5f m^3 (sphere: %.5f)" % (volume, 2 / 3 * math.pi))

# --- the solve ----------------------------------------------------------------------------------
radius, rho, g = 1.0, 1025.0, 9.81
ka = np.array([0.5, 1.0])
omega = np.sqrt(ka * g / radius)
result = tethys.solve(mesh, omega, headings_deg=[0.0], rho=rho, g=g)
print("arrays:", ", ".join("%s %s" % (k, np.shape(v)) for k, v in result.items()))

# --- the results --------------------------------------------------------------------------------
scale = rho * 2 / 3 * math.pi * radius**3
a33 = result["added_mass"][:, 2, 2] / scale
b33 = result["radiation_damping"][:, 2, 2] / (omega * scale)
x3 = np.abs(result["excitation_force"][:, 0, 2])
hulme_a33 = np.array([0.5861, 0.4284])
error = a33 / hulme_a33 - 1
for k in range(len(ka)):
    print("K a = %.1f: A33 = %.4f (Hulme %.4f, %+.2f%%), B33 = %.4f, |X3| = %.0f N/m"
          % (ka[k], a33[k], hulme_a33[k], 100 * error[k], b33[k], x3[k]))
# Haskind and diffraction excitation are two routes to the same force.
haskind = np.abs(result["excitation_force_haskind"][:, 0, 2])
print("Haskind / diffraction |X3|:", np.round(haskind / x3, 4))
print("C33 = %.0f N/m (rho g pi a^2 = %.0f), volume %.5f m^3"
      % (result["hydrostatic_stiffness"][2, 2], rho * g * math.pi * radius**2, result["displaced_volume"]))
# Bad input is a ValueError with the program's one-line message.
try:
    tethys.solve(mesh, [-1.0])
except ValueError as refusal:
    print("refused:", refusal)

if np.any(np.abs(error) > 0.01):
    print("FAILED: heave added mass more than 1% from Hulme", file=sys.stderr)
    sys.exit(1)
print("OK: heave added mass within 1% of Hulme (1982)")
