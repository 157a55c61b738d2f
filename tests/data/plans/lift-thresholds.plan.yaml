# The paper's panel plan with lift thresholds of its own (docs/task-plans.md, "lifts"): a plan the
# loader and the task-plan schema both accept with the key (tests/schemas/schema_test.py).
plan: paper-panel-lift-thresholds
lifts: {warning: 70 %, critical: 87.5 %}
description: The wall panel of the paper's figures 7 to 11, placed by the paper's crane script.
currency: JPY

site:
  ground: {size: [100, 100], centre: [0, 5]}
  obstacles:
    pad-north: {kind: site, box: [9, 4, 0.2], pose: "translate(1.62, 18.53, 0.1) * rotate_z(85)"}
    pad-east:  {kind: site, box: [8, 8, 0.2], pose: "translate(18, 8, 0.1)"}
    truck:     {kind: site, box: [12, 2.5, 1.2], pose: "translate(-15, 10, 0.6) * rotate_z(146.31)"}

components:
  W-standing:        # a wall already standing between the truck and the panel's place (placed a
                     # little farther out than the truck, so that the printed script's trolley-in
                     # chain, which has no way around anything, has nothing to do)
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 2.55) * rotate_z(146.31)"
    placement: "translate(1.6211, 18.5292, 1.55) * rotate_z(85)"
    hold: "translate(0, 0, 1.35)"
    colour: "#c8c0b0"
  W-panel:           # the panel of the figures
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 2.55) * rotate_z(146.31)"
    placement: "translate(18, 8, 1.55)"
    hold: "translate(0, 0, 1.35)"
    colour: "#5a78c8"

agents:
  crane:
    robot: ../../../robots/tower-crane.robot.yaml
    behaviour: ../../../behaviours/tower-crane.paper.motion
    placement: "translate(0, 0, 0)"
    initial: {theta: 120, x: 14, z: 12}
    home: "translate(-15, 10, 12)"
    hourly_cost: 25000
  crew:
    crew: 4
    hourly_cost: 4500

tasks:
  - {id: T-standing, component: W-standing, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min, after: [T-standing]}
