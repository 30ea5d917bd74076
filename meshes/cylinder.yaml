# Truncated vertical cylinder, radius 1 m, draft 1.5 m, flat closed bottom, in deep water: the case
# of tests/cylinder_test.cpp (made there with make_vertical_cylinder). The column runs to z = +0.5 m
# and is clipped at the free surface; the bottom cap is panelled in rings.
name: cylinder
joints:
  - {id: keel, x: 0, y: 0, z: -1.5}
  - {id: top,  x: 0, y: 0, z: 0.5}
members:
  - id: 1
    name: cylinder
    joints: [keel, top]
    section: {shape: circular, diameter: 2.0}
    ends: [closed, open]
    panelling: {circumferential: 40, target_length: 0.2, surface_length: 0.1, growth: 1.2}
