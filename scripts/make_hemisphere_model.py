#!/usr/bin/env python3
"""Writes meshes/hemisphere.yaml: a floating hemisphere of radius 1 m as a stack of cones between
latitudes uniform in polar angle (the bottom cone ends in an apex), under a collar cylinder that
carries the body through the free surface. Usage: scripts/make_hemisphere_model.py [BANDS]"""
import math
import sys

bands = int(sys.argv[1]) if len(sys.argv) > 1 else 16
out = [
    "# Floating hemisphere, radius 1 m, centre at the origin, as a stack of %d cones between latitudes" % bands,
    "# uniform in polar angle (the bottom one ends in an apex), under a collar cylinder through the free",
    "# surface. The cones keep the true circle areas at each latitude, so the volume converges to 2/3 pi",
    "# m^3 with refinement (O(h^2)). Written by scripts/make_hemisphere_model.py; checked by",
    "# MesherModels.HemisphereOfConesConvergesToTheSphere and MesherCommand.BundledModelsMesh.",
    "name: hemisphere",
    "panelling: {circumferential: 48, target_length: 0.25, surface_length: 0.1, growth: 1.3}",
    "joints:",
    "  - {id: top, x: 0, y: 0, z: 2.0}",
]
for k in range(bands + 1):
    out.append("  - {id: L%d, x: 0, y: 0, z: %.15g}" % (k, -math.sin(math.pi / 2 * k / bands) if k else 0.0))
out.append("members:")
out.append("  - {id: 1, name: collar, joints: [L0, top], section: {shape: circular, diameter: 2.0}, ends: [open, open]}")
for k in range(bands):
    d0 = 2 * math.cos(math.pi / 2 * k / bands)
    d1 = 0.0 if k + 1 == bands else 2 * math.cos(math.pi / 2 * (k + 1) / bands)
    out.append("  - {id: %d, name: band_%d, joints: [L%d, L%d], section: {shape: cone, diameters: [%.15g, %.15g]}}"
               % (k + 2, k + 1, k, k + 1, d0, d1))
sys.stdout.write("\n".join(out) + "\n")
