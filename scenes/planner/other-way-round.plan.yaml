# A crane that must slew the long way round: a radial wall 48 m high stands between the pick-up
# (east of the mast) and the placement (north), from the foundation out past the jib's reach. The
# hook cannot lift the panel over it (the hook rises to 50 m, the panel hangs 2.7 m below it); the
# jib, the counter-jib and the counterweight (its underside at 49 m) pass over it. The short way
# (90 degrees anticlockwise) is closed at every radius and height; the long way (270 degrees
# clockwise) is open. The paper's script only ever turns the short way and raises the hook.
plan: other-way-round
site:
  ground: {size: [140, 140]}
  obstacles:
    wall: {kind: site, box: [50, 0.6, 48], pose: "rotate_z(45) * translate(31, 0, 24)"}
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
  crew:
    crew: 4
    hourly_cost: 4500
tasks:
  - {id: T-panel, component: W-panel, robot: crane, crew: crew, connect: 3 min, align: 2 min, disconnect: 4 min}
