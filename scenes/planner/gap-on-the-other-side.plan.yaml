# A tow-motor whose only way is through a gap on its left: a wall across the site, from one edge of
# the ground to the other, stands across its way to the pallet it is sent for, with one gap, 4 m
# wide, 6 m to the north of the straight line; to the south a second wall closes a pocket. Its
# script turns towards the pallet and drives straight, into the wall. (The script it once had
# turned clockwise first when it was blocked, the way the demonstration site wanted, and went
# round in the pocket.)
plan: gap-on-the-other-side
site:
  ground: {size: [100, 100]}
  obstacles:
    wall-south: {kind: site, box: [0.3, 56, 1.5], pose: "translate(0, -22, 0.75)"}
    wall-north: {kind: site, box: [0.3, 40, 1.5], pose: "translate(0, 30, 0.75)"}
    pocket: {kind: site, box: [10, 0.3, 1.5], pose: "translate(-5, -10, 0.75)"}
components:
  P-1:
    kind: pallet
    boxes:
      - {box: [1.2, 0.1, 0.1], pose: "translate(0, -0.45, -0.022)"}
      - {box: [1.2, 0.1, 0.1], pose: "translate(0, 0, -0.022)"}
      - {box: [1.2, 0.1, 0.1], pose: "translate(0, 0.45, -0.022)"}
      - {box: [1.2, 1.0, 0.044], pose: "translate(0, 0, 0.05)"}
      - {box: [1.1, 0.9, 0.8], pose: "translate(0, 0, 0.472)"}
    mass: 1 t
    delivery: "translate(12, 0, 0.072)"
    placement: "translate(12, -6, 0.072)"
    hold: "translate(-0.03, 0, 0.028)"
agents:
  tow:
    robot: ../../robots/tow-motor.robot.yaml
    behaviour: ../../behaviours/tow-motor.motion
    placement: "translate(-12, 0, 0)"
    hourly_cost: 6000
tasks:
  - {id: T-pallet, component: P-1, robot: tow}
