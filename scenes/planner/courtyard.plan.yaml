# No way: the panel's place is in a courtyard whose walls, 48 m high, close it on every side. The
# hook cannot lift the panel over them (it rises to 50 m, the panel hangs 2.7 m below it), and
# there is no way round: the task is rejected, the script's reason and the planner's both given.
plan: courtyard
site:
  ground: {size: [140, 140]}
  obstacles:
    court-south: {kind: site, box: [12, 0.6, 48], pose: "translate(0, 24, 24)"}
    court-north: {kind: site, box: [12, 0.6, 48], pose: "translate(0, 36, 24)"}
    court-west: {kind: site, box: [0.6, 12.6, 48], pose: "translate(-6.3, 30, 24)"}
    court-east: {kind: site, box: [0.6, 12.6, 48], pose: "translate(6.3, 30, 24)"}
components:
  W-panel:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(30, 0, 1.35)"
    placement: "translate(0, 30, 1.35)"
    hold: "translate(0, 0, 1.35)"
agents:
  crane:
    robot: ../../robots/tower-crane.robot.yaml
    behaviour: ../../behaviours/tower-crane.paper.motion
    initial: {theta: 0, x: 30, z: 10}
    hourly_cost: 25000
    planner: {algorithm: RRTConnect, budget: 20000}   # a fifth of the default: there is no way to find
  crew:
    crew: 4
    hourly_cost: 4500
tasks:
  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
