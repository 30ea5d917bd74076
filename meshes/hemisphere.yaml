# Floating hemisphere, radius 1 m, centre at the origin, as a stack of 16 cones between latitudes
# uniform in polar angle (the bottom one ends in an apex), under a collar cylinder through the free
# surface. The cones keep the true circle areas at each latitude, so the volume converges to 2/3 pi
# m^3 with refinement (O(h^2)). Written by scripts/make_hemisphere_model.py; checked by
# MesherModels.HemisphereOfConesConvergesToTheSphere and MesherCommand.BundledModelsMesh.
name: hemisphere
panelling: {circumferential: 48, target_length: 0.25, surface_length: 0.1, growth: 1.3}
joints:
  - {id: top, x: 0, y: 0, z: 2.0}
  - {id: L0, x: 0, y: 0, z: 0}
  - {id: L1, x: 0, y: 0, z: -0.0980171403295606}
  - {id: L2, x: 0, y: 0, z: -0.195090322016128}
  - {id: L3, x: 0, y: 0, z: -0.290284677254462}
  - {id: L4, x: 0, y: 0, z: -0.38268343236509}
  - {id: L5, x: 0, y: 0, z: -0.471396736825998}
  - {id: L6, x: 0, y: 0, z: -0.555570233019602}
  - {id: L7, x: 0, y: 0, z: -0.634393284163645}
  - {id: L8, x: 0, y: 0, z: -0.707106781186547}
  - {id: L9, x: 0, y: 0, z: -0.773010453362737}
  - {id: L10, x: 0, y: 0, z: -0.831469612302545}
  - {id: L11, x: 0, y: 0, z: -0.881921264348355}
  - {id: L12, x: 0, y: 0, z: -0.923879532511287}
  - {id: L13, x: 0, y: 0, z: -0.956940335732209}
  - {id: L14, x: 0, y: 0, z: -0.98078528040323}
  - {id: L15, x: 0, y: 0, z: -0.995184726672197}
  - {id: L16, x: 0, y: 0, z: -1}
members:
  - {id: 1, name: collar, joints: [L0, top], section: {shape: circular, diameter: 2.0}, ends: [open, open]}
  - {id: 2, name: band_1, joints: [L0, L1], section: {shape: cone, diameters: [2, 1.99036945334439]}}
  - {id: 3, name: band_2, joints: [L1, L2], section: {shape: cone, diameters: [1.99036945334439, 1.96157056080646]}}
  - {id: 4, name: band_3, joints: [L2, L3], section: {shape: cone, diameters: [1.96157056080646, 1.91388067146442]}}
  - {id: 5, name: band_4, joints: [L3, L4], section: {shape: cone, diameters: [1.91388067146442, 1.84775906502257]}}
  - {id: 6, name: band_5, joints: [L4, L5], section: {shape: cone, diameters: [1.84775906502257, 1.76384252869671]}}
  - {id: 7, name: band_6, joints: [L5, L6], section: {shape: cone, diameters: [1.76384252869671, 1.66293922460509]}}
  - {id: 8, name: band_7, joints: [L6, L7], section: {shape: cone, diameters: [1.66293922460509, 1.54602090672547]}}
  - {id: 9, name: band_8, joints: [L7, L8], section: {shape: cone, diameters: [1.54602090672547, 1.4142135623731]}}
  - {id: 10, name: band_9, joints: [L8, L9], section: {shape: cone, diameters: [1.4142135623731, 1.26878656832729]}}
  - {id: 11, name: band_10, joints: [L9, L10], section: {shape: cone, diameters: [1.26878656832729, 1.1111404660392]}}
  - {id: 12, name: band_11, joints: [L10, L11], section: {shape: cone, diameters: [1.1111404660392, 0.942793473651996]}}
  - {id: 13, name: band_12, joints: [L11, L12], section: {shape: cone, diameters: [0.942793473651996, 0.76536686473018]}}
  - {id: 14, name: band_13, joints: [L12, L13], section: {shape: cone, diameters: [0.76536686473018, 0.580569354508925]}}
  - {id: 15, name: band_14, joints: [L13, L14], section: {shape: cone, diameters: [0.580569354508925, 0.390180644032257]}}
  - {id: 16, name: band_15, joints: [L14, L15], section: {shape: cone, diameters: [0.390180644032257, 0.196034280659122]}}
  - {id: 17, name: band_16, joints: [L15, L16], section: {shape: cone, diameters: [0.196034280659122, 0]}}
