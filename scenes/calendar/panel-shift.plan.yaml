# The paper's panel (scenes/paper-panel) on a working calendar: the crane starts the standing wall
# five minutes before the shift ends on a Friday and finishes it (a load is never left on the
# hook: the minutes past 17:00 are overtime); the panel, ready after the shift, waits for the next
# working day, Monday 3 May being a holiday; the crew then grouts for four hours of working time,
# pausing for the morning break and lunch (docs/task-plans.md, "calendar").
plan: paper-panel-calendar
description: The paper's panel on MS Project's standard calendar, across a shift's end, a weekend and a holiday.
currency: JPY

calendar:
  start: 2027-04-30T16:50      # a Friday, local time in the zone below
  time_zone: Europe/Paris
  hours:
    weekdays: ["08:00-12:00", "13:00-17:00"]
  breaks: ["10:00-10:15"]
  holidays: [2027-05-03]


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
    robot: ../../robots/tower-crane.robot.yaml
    behaviour: ../../behaviours/tower-crane.paper.motion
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
  - {id: G-panel, crew: crew, duration: 4 h, after: [T-panel]}
