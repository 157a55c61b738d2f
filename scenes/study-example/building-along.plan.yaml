# rubicon task plan (docs/task-plans.md), written by the demonstration-building generator
# (docs/demo-building.md). Regenerate it rather than edit it.
plan: study-example-along
description: >-
  A wall-type precast concrete (WR-PC) apartment block: 1 stories of 2 units, 21 wall panels, 12 floor and roof slabs, 2 balcony slabs and 0 pallets of interior materials, erected by 1 tower crane, a tow-motor and two crews.
currency: JPY
wait_limit: 10 min
site:
  ground: {size: [79.0000, 63.0000], centre: [8.5000, -3.5000]}
  obstacles:
    foundation: {kind: site, box: [12.0000, 12.3050, 0.2000], pose: "translate(6.0000, 6.1525, 0.1000)", density: 2400 kg/m3}
    truck-1: {kind: site, box: [12.0000, 2.5000, 1.2000], pose: "translate(6.0000, -20.0000, 0.6000)"}
    site-office: {kind: site, box: [6.0000, 3.0000, 3.0000], pose: "translate(28.0000, -16.0000, 1.5000)"}
components:
  W-F1-U01-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(150.9153)"
    placement: "translate(1.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(166.2644)"
    placement: "translate(1.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(169.4958)"
    placement: "translate(4.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(175.3420)"
    placement: "translate(4.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-105.6343)"
    placement: "translate(3.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-inner-b:
    kind: wall_panel
    box: [2.8100, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(163.1126)"
    placement: "translate(1.5950, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-front-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-169.4958)"
    placement: "translate(7.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-back-a:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-175.3420)"
    placement: "translate(7.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-front-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-150.9153)"
    placement: "translate(10.5000, 0.0900, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-back-b:
    kind: wall_panel
    box: [2.9900, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-166.2644)"
    placement: "translate(10.5000, 10.4100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-inner-a:
    kind: wall_panel
    box: [5.0600, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-74.3657)"
    placement: "translate(9.0000, 2.7200, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-inner-b:
    kind: wall_panel
    box: [2.9000, 0.1500, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-173.9026)"
    placement: "translate(7.5500, 6.5100, 1.5500)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-120.9040)"
    placement: "translate(0.0900, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-114.0387)"
    placement: "translate(0.0900, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-109.5679)"
    placement: "translate(0.0900, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-90.0000)"
    placement: "translate(6.0000, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-90.0000)"
    placement: "translate(6.0000, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U01-U02-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-90.0000)"
    placement: "translate(6.0000, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-end-1:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-59.0960)"
    placement: "translate(11.9100, 1.8733, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-end-2:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-65.9613)"
    placement: "translate(11.9100, 5.2500, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  W-F1-U02-end-3:
    kind: wall_panel
    box: [3.3667, 0.1800, 2.7000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 2.5500) * rotate_z(-70.4321)"
    placement: "translate(11.9100, 8.6267, 1.5500) * rotate_z(90.0000)"
    hold: "translate(0.0000, 0.0000, 1.3500)"
    colour: "#cdc5b4"
  S-F1-U01-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(154.7989)"
    placement: "translate(1.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(162.5176)"
    placement: "translate(1.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(164.2328)"
    placement: "translate(3.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(169.2986)"
    placement: "translate(3.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(174.6233)"
    placement: "translate(5.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U01-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(176.3956)"
    placement: "translate(5.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-1-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-174.6233)"
    placement: "translate(7.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-1-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-176.3956)"
    placement: "translate(7.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-2-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-164.2328)"
    placement: "translate(9.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-2-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-169.2986)"
    placement: "translate(9.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-3-1:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-154.7989)"
    placement: "translate(11.0000, 2.6250, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  S-F1-U02-3-2:
    kind: floor_slab
    box: [1.9900, 5.2400, 0.2000]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.3000) * rotate_z(-162.5176)"
    placement: "translate(11.0000, 7.8750, 3.0000)"
    hold: "translate(0.0000, 0.0000, 0.1000)"
    colour: "#a3a3a3"
  B-F1-U01:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.2750) * rotate_z(171.2117)"
    placement: "translate(3.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
  B-F1-U02:
    kind: balcony_slab
    box: [5.9900, 1.8000, 0.1500]
    density: 2400 kg/m3
    delivery: "translate(6.0000, -20.0000, 1.2750) * rotate_z(-171.2117)"
    placement: "translate(9.0000, 11.4050, 3.0250)"
    hold: "translate(0.0000, 0.0000, 0.0750)"
    colour: "#7c7c7c"
agents:
  crane-1:
    robot: "../../robots/tower-crane.robot.yaml"
    behaviour: "../../behaviours/tower-crane.site.motion"
    placement: "translate(6.0000, -8.0000, 0.0000)"
    initial: {theta: -90.0000, x: 12.0000, z: 30.0000}
    home: "translate(6.0000, -20.0000, 30.0000)"
    hourly_cost: 25000
  tow-1:
    robot: "../../robots/tow-motor.robot.yaml"
    behaviour: "../../behaviours/tow-motor.motion"
    placement: "translate(-12.5000, -10.0000, 0.0000)"
    home: "translate(-10.6500, -10.0000, 0.3000)"
    hourly_cost: 6000
  crew-a:
    crew: 4
    hourly_cost: 4500
  crew-b:
    crew: 3
    hourly_cost: 4500
keep_out:
  office-zone: {box: [10.0000, 7.0000, 20.0000], pose: "translate(28.0000, -16.0000, 10.0000)", active: always}
  grouting-F1: {box: [12.0000, 10.5000, 4.0000], pose: "translate(6.0000, 5.2500, 2.2000)", during: [G-F1]}
tasks:
  - id: T-W-F1-U01-end-1
    component: W-F1-U01-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-end-2
    component: W-F1-U01-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-end-3
    component: W-F1-U01-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-front-a
    component: W-F1-U01-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-back-a
    component: W-F1-U01-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-inner-b
    component: W-F1-U01-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-inner-a
    component: W-F1-U01-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-front-b
    component: W-F1-U01-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-back-b
    component: W-F1-U01-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-1
    component: W-F1-U01-U02-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-2
    component: W-F1-U01-U02-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U01-U02-3
    component: W-F1-U01-U02-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-front-a
    component: W-F1-U02-front-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-back-a
    component: W-F1-U02-back-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-inner-b
    component: W-F1-U02-inner-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-inner-a
    component: W-F1-U02-inner-a
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-front-b
    component: W-F1-U02-front-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-back-b
    component: W-F1-U02-back-b
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-end-1
    component: W-F1-U02-end-1
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-end-2
    component: W-F1-U02-end-2
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-F1-U02-end-3
    component: W-F1-U02-end-3
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: G-F1
    crew: crew-b
    duration: 90 min
    after: [T-W-F1-U01-end-1, T-W-F1-U01-end-2, T-W-F1-U01-end-3, T-W-F1-U01-front-a, T-W-F1-U01-back-a, T-W-F1-U01-inner-b, T-W-F1-U01-inner-a, T-W-F1-U01-front-b, T-W-F1-U01-back-b, T-W-F1-U01-U02-1, T-W-F1-U01-U02-2, T-W-F1-U01-U02-3, T-W-F1-U02-front-a, T-W-F1-U02-back-a, T-W-F1-U02-inner-b, T-W-F1-U02-inner-a, T-W-F1-U02-front-b, T-W-F1-U02-back-b, T-W-F1-U02-end-1, T-W-F1-U02-end-2, T-W-F1-U02-end-3]
  - id: T-S-F1-U01-1-1
    component: S-F1-U01-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-1-2
    component: S-F1-U01-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-2-1
    component: S-F1-U01-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-2-2
    component: S-F1-U01-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-3-1
    component: S-F1-U01-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U01-3-2
    component: S-F1-U01-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-1-1
    component: S-F1-U02-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-1-2
    component: S-F1-U02-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-2-1
    component: S-F1-U02-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-2-2
    component: S-F1-U02-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-3-1
    component: S-F1-U02-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-S-F1-U02-3-2
    component: S-F1-U02-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [G-F1]
  - id: T-B-F1-U01
    component: B-F1-U01
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U01-1-1, T-S-F1-U01-1-2, T-S-F1-U01-2-1, T-S-F1-U01-2-2, T-S-F1-U01-3-1, T-S-F1-U01-3-2, T-S-F1-U02-1-1, T-S-F1-U02-1-2, T-S-F1-U02-2-1, T-S-F1-U02-2-2, T-S-F1-U02-3-1, T-S-F1-U02-3-2]
  - id: T-B-F1-U02
    component: B-F1-U02
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 1 min
    disconnect: 4 min
    after: [T-S-F1-U01-1-1, T-S-F1-U01-1-2, T-S-F1-U01-2-1, T-S-F1-U01-2-2, T-S-F1-U01-3-1, T-S-F1-U01-3-2, T-S-F1-U02-1-1, T-S-F1-U02-1-2, T-S-F1-U02-2-1, T-S-F1-U02-2-2, T-S-F1-U02-3-1, T-S-F1-U02-3-2]
