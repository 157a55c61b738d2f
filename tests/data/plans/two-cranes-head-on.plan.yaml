# Two tower cranes of one height, 60 m apart, whose jibs (50 m) sweep through each other's reach:
# crane-1 slews clockwise from north to its pallet due east of it, crane-2 counter-clockwise from
# north to its pallet due west of it. Their jibs meet head-on between the masts and each waits for
# the other; crane-2 (the later task in the plan, so the one with less right of way) gives way.
plan: two-cranes-head-on
site:
  ground: {size: [160, 120], centre: [30, 0]}
components:
  P-1:
    kind: pallet
    box: [1.2, 1.0, 0.6]
    mass: 1 t
    delivery: "translate(40, -1.5, 0.3)"
    placement: "translate(0, -40, 0.3)"
    hold: "translate(0, 0, 0.3)"
  P-2:
    kind: pallet
    box: [1.2, 1.0, 0.6]
    mass: 1 t
    delivery: "translate(20, 1.5, 0.3)"
    placement: "translate(60, -40, 0.3)"
    hold: "translate(0, 0, 0.3)"
agents:
  crane-1:
    robot: ../../../robots/tower-crane.robot.yaml
    behaviour: ../../../behaviours/tower-crane.site.motion
    placement: "translate(0, 0, 0)"
    initial: {theta: 90, x: 30, z: 30}
  crane-2:
    robot: ../../../robots/tower-crane.robot.yaml
    behaviour: ../../../behaviours/tower-crane.site.motion
    placement: "translate(60, 0, 0)"
    initial: {theta: 90, x: 30, z: 30}
  crew-1: {crew: 2}
  crew-2: {crew: 2}
tasks:
  - {id: L-1, component: P-1, robot: crane-1, crew: crew-1, connect: 2 min, disconnect: 2 min}
  - {id: L-2, component: P-2, robot: crane-2, crew: crew-2, connect: 2 min, disconnect: 2 min}
