# Floating hemisphere, radius 1 m, centre at the origin, as a stack of 8 cones between latitudes
# uniform in polar angle (the bottom cone ends in an apex). The cone sections keep the true circle
# areas at each latitude, so the volume converges to 2/3 pi m^3 with refinement (O(h^2)). Generated
# by a few lines of Python (see meshes/README.md). Symmetric about x = 0 and y = 0 by construction,
# but given whole: a member on both planes is its own mirror image.
name: hemisphere
panelling: {circumferential: 48, target_length: 0.25, surface_length: 0.1, growth: 1.3}
joints:
  - {id: top, x: 0, y: 0, z: 2.0}
  - {id: L0, x: 0, y: 0, z: -0}
  - {id: L1, x: 0, y: 0, z: -0.195090322016128}
  - {id: L2, x: 0, y: 0, z: -0.38268343236509}
  - {id: L3, x: 0, y: 0, z: -0.555570233019602}
  - {id: L4, x: 0, y: 0, z: -0.707106781186547}
  - {id: L5, x: 0, y: 0, z: -0.831469612302545}
  - {id: L6, x: 0, y: 0, z: -0.923879532511287}
  - {id: L7, x: 0, y: 0, z: -0.98078528040323}
  - {id: L8, x: 0, y: 0, z: -1}
members:
  - {id: 1, name: collar, joints: [L0, top], section: {shape: circular, diameter: 2.0}, ends: [open, open]}
  - {id: 2, name: band_1, joints: [L0, L1], section: {shape: cone, diameters: [2, 1.96157056080646]}, ends: [open, open]}
  - {id: 3, name: band_2, joints: [L1, L2], section: {shape: cone, diameters: [1.96157056080646, 1.84775906502257]}, ends: [open, open]}
  - {id: 4, name: band_3, joints: [L2, L3], section: {shape: cone, diameters: [1.84775906502257, 1.66293922460509]}, ends: [open, open]}
  - {id: 5, name: band_4, joints: [L3, L4], section: {shape: cone, diameters: [1.66293922460509, 1.4142135623731]}, ends: [open, open]}
  - {id: 6, name: band_5, joints: [L4, L5], section: {shape: cone, diameters: [1.4142135623731, 1.1111404660392]}, ends: [open, open]}
  - {id: 7, name: band_6, joints: [L5, L6], section: {shape: cone, diameters: [1.1111404660392, 0.76536686473018]}, ends: [open, open]}
  - {id: 8, name: band_7, joints: [L6, L7], section: {shape: cone, diameters: [0.76536686473018, 0.390180644032257]}, ends: [open, open]}
  - {id: 9, name: band_8, joints: [L7, L8], section: {shape: cone, diameters: [0.390180644032257, 0]}, ends: [open, closed]}
