# Every key of the side file (docs/import.md, "The side file"), for kinds.ifc.
delivery: {x: 10 m, y: -20 m, z: 1.2 m}
crane:
  position: [5 m, -12 m]
  height: 40 m
  jib: 45 m
  robot: ../../../robots/tower-crane.robot.yaml
  behaviour: ../../../behaviours/tower-crane.site.motion
densities: {unobtainium: 1000 kg/m3, "brick": 2.0 t/m3}
include: [footing, column, wall, beam, member, assembly, slab, stair]
exclude: [plate]
storeys: [Ground, First]
order: x_then_y
