# A crane that must take its load in towards the mast to pass a tower: the tower (48 m high,
# from 25 m from the mast to beyond the jib's reach) stands on the short way from the pick-up (30 m
# east) to the placement (30 m north), and a radial wall of the same height closes the long way. The
# hook cannot lift the panel over either (it rises to 50 m, the panel hangs 2.7 m below it); the
# jib, the counter-jib and the counterweight pass over both. The way is inside the tower: trolley
# in to less than 25 m, slew, trolley out. The paper's script takes the trolley in only as far as
# the goal's radius, so it meets the tower and raises the hook in vain.
plan: trolley-in
site:
  ground: {size: [140, 140]}
  obstacles:
    tower: {kind: site, box: [32, 6, 48], pose: "rotate_z(45) * translate(41, 0, 24)"}
    wall: {kind: site, box: [50, 0.6, 48], pose: "rotate_z(225) * translate(31, 0, 24)"}
components:
  W-panel:
    kind: wall_panel
    box: [5, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(30, 0, 1.35)"
    placement: "translate(0, 30, 1.35) * rotate_z(90)"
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
