# One change from good.plan.yaml: a priority naming an agent the plan does not have (a misspelt crane).
plan: bad-input-base
site:
  ground: {size: [100, 100], centre: [0, 5]}
  obstacles:
    truck: {kind: site, box: [12, 2.5, 1.2], pose: "translate(-15, 10, 0.6) * rotate_z(146.31)"}
components:
  W-panel:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(-15, 10, 2.55) * rotate_z(146.31)"
    placement: "translate(18, 8, 1.55)"
    hold: "translate(0, 0, 1.35)"
agents:
  crane:
    robot: ../../../../robots/tower-crane.robot.yaml
    behaviour: ../../../../behaviours/tower-crane.paper.motion
    placement: "translate(0, 0, 0)"
    initial: {theta: 120, x: 14, z: 12}
    hourly_cost: 25000
  crew:
    crew: 4
    hourly_cost: 4500
tasks:
  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
priority: [cranes]
