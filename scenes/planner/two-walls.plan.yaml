# A tow-motor on a wide site (70 m square) that must cross two walls across the site, each with
# one gap, the gaps far apart: from its start in the south-east, through both, to a pallet in the
# north, and with it on to its place. Its script turns towards the pallet and drives straight,
# into the first wall. The forklift's limits (x and y within 500 m) are far wider than the site: the
# planner searches over the ground, where the wheels can stand (docs/motion-language.md,
# "Search"); over the whole of its limits it spent its budget at the ground's edge and found no
# way. (Course 14 of the planner benchmark, tests/benchmarks/planner_bench.cpp, seed 1.)
plan: two-walls
site:
  ground: {size: [70, 70]}
  obstacles:
    block-1: {kind: site, box: [8.399, 0.300, 1.500], pose: "translate(-25.800, -11.415, 0.750) * rotate_z(0.000)"}
    block-2: {kind: site, box: [47.588, 0.300, 1.500], pose: "translate(6.206, -11.415, 0.750) * rotate_z(0.000)"}
    block-3: {kind: site, box: [24.457, 0.300, 1.500], pose: "translate(-17.771, 7.096, 0.750) * rotate_z(0.000)"}
    block-4: {kind: site, box: [31.754, 0.300, 1.500], pose: "translate(14.123, 7.096, 0.750) * rotate_z(0.000)"}
    block-5: {kind: site, box: [1.206, 1.935, 1.724], pose: "translate(16.739, 17.743, 0.862) * rotate_z(50.845)"}
    block-6: {kind: site, box: [2.509, 2.993, 1.067], pose: "translate(0.227, -16.127, 0.534) * rotate_z(53.707)"}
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
    delivery: "translate(-6.298, 12.778, 0.072) * rotate_z(-172.487)"
    placement: "translate(-13.510, 18.856, 0.072) * rotate_z(64.185)"
    hold: "translate(-0.03, 0, 0.028)"
agents:
  tow:
    robot: ../../robots/tow-motor.robot.yaml
    behaviour: ../../behaviours/tow-motor.motion
    placement: "translate(19.536, -17.861, 0) * rotate_z(34.941)"
    hourly_cost: 6000
tasks:
  - {id: T-pallet, component: P-1, robot: tow}
