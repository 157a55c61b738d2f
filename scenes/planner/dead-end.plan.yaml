# A tow-motor that must back out of a dead end: it stands in a bay 1.6 m wide (it is 1.15 m wide
# and 3.2 m long with its forks, too long to turn in it), nose to the bay's closed end, and the
# pallet it is sent for is beyond that end. Its script turns towards the pallet (it already faces
# it) and drives straight, into the end wall. The way is backwards out of the bay, round it, and
# in to the pallet from the west.
plan: dead-end
site:
  ground: {size: [80, 80]}
  obstacles:
    bay-north: {kind: site, box: [8, 0.3, 1.5], pose: "translate(0, 0.95, 0.75)"}
    bay-south: {kind: site, box: [8, 0.3, 1.5], pose: "translate(0, -0.95, 0.75)"}
    bay-end: {kind: site, box: [0.3, 2.2, 1.5], pose: "translate(4.15, 0, 0.75)"}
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
    delivery: "translate(10, 0, 0.072)"
    placement: "translate(10, 10, 0.072)"
    hold: "translate(-0.03, 0, 0.028)"
agents:
  tow:
    robot: ../../robots/tow-motor.robot.yaml
    behaviour: ../../behaviours/tow-motor.motion
    placement: "translate(1.5, 0, 0)"
    hourly_cost: 6000
tasks:
  - {id: T-pallet, component: P-1, robot: tow}
