# rubicon task plan (docs/task-plans.md), written by `rubicon import csv` from components.csv and base.plan.yaml (docs/import.md)
plan: import-example
description: A four-storey block of precast walls and hollow-core slabs, imported from a components table.
currency: JPY
site:
  ground: {size: [60, 60], centre: [3, -6]}
  obstacles:
    foundation: {kind: site, box: [6, 6, 0.2], pose: "translate(3, 3, 0.1)", density: 2400 kg/m3}
    truck-1: {kind: site, box: [12, 2.5, 1.2], pose: "translate(3, -20, 0.6)"}
    site-office: {kind: site, box: [6, 3, 3], pose: "translate(22, -16, 1.5)"}
components:
  W-1-front:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 0.09, 1.55)"
    hold: "translate(0, 0, 1.35)"
  W-1-back:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 5.91, 1.55)"
    hold: "translate(0, 0, 1.35)"
  W-1-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-104.8)"
    placement: "translate(0.09, 3, 1.55) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  W-1-far-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-75.1821)"
    placement: "translate(5.91, 3, 1.55) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  S-1-1:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(169.6952)"
    placement: "translate(1, 3, 3)"
    hold: "translate(0, 0, 0.1)"
  S-1-2:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(180)"
    placement: "translate(3, 3, 3)"
    hold: "translate(0, 0, 0.1)"
  S-1-3:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(-169.6952)"
    placement: "translate(5, 3, 3)"
    hold: "translate(0, 0, 0.1)"
  W-2-front:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 0.09, 4.45)"
    hold: "translate(0, 0, 1.35)"
  W-2-back:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 5.91, 4.45)"
    hold: "translate(0, 0, 1.35)"
  W-2-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-104.8179)"
    placement: "translate(0.09, 3, 4.45) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  W-2-far-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-75.1821)"
    placement: "translate(5.91, 3, 4.45) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  S-2-1:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(169.6952)"
    placement: "translate(1, 3, 5.9)"
    hold: "translate(0, 0, 0.1)"
  S-2-2:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(180)"
    placement: "translate(3, 3, 5.9)"
    hold: "translate(0, 0, 0.1)"
  S-2-3:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(-169.6952)"
    placement: "translate(5, 3, 5.9)"
    hold: "translate(0, 0, 0.1)"
  W-3-front:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 0.09, 7.35)"
    hold: "translate(0, 0, 1.35)"
  W-3-back:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 5.91, 7.35)"
    hold: "translate(0, 0, 1.35)"
  W-3-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-104.8179)"
    placement: "translate(0.09, 3, 7.35) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  W-3-far-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-75.1821)"
    placement: "translate(5.91, 3, 7.35) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  S-3-1:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(169.6952)"
    placement: "translate(1, 3, 8.8)"
    hold: "translate(0, 0, 0.1)"
  S-3-2:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(180)"
    placement: "translate(3, 3, 8.8)"
    hold: "translate(0, 0, 0.1)"
  S-3-3:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(-169.6952)"
    placement: "translate(5, 3, 8.8)"
    hold: "translate(0, 0, 0.1)"
  W-4-front:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 0.09, 10.25)"
    hold: "translate(0, 0, 1.35)"
  W-4-back:
    kind: wall_panel
    box: [6, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(180)"
    placement: "translate(3, 5.91, 10.25)"
    hold: "translate(0, 0, 1.35)"
  W-4-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-104.8179)"
    placement: "translate(0.09, 3, 10.25) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  W-4-far-end:
    kind: wall_panel
    box: [5.62, 0.18, 2.7]
    density: 2400 kg/m3
    delivery: "translate(3, -20, 2.55) * rotate_z(-75.1821)"
    placement: "translate(5.91, 3, 10.25) * rotate_z(90)"
    hold: "translate(0, 0, 1.35)"
  S-4-1:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(169.6952)"
    placement: "translate(1, 3, 11.7)"
    hold: "translate(0, 0, 0.1)"
  S-4-2:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(180)"
    placement: "translate(3, 3, 11.7)"
    hold: "translate(0, 0, 0.1)"
  S-4-3:
    kind: floor_slab
    box: [1.99, 6, 0.2]
    mass: 5.7312 t
    delivery: "translate(3, -20, 1.3) * rotate_z(-169.6952)"
    placement: "translate(5, 3, 11.7)"
    hold: "translate(0, 0, 0.1)"
agents:
  crane-1:
    robot: ../../robots/tower-crane.robot.yaml
    behaviour: ../../behaviours/tower-crane.site.motion
    placement: translate(3, -8, 0)
    configure: {height: 30 m, jib: 30 m}
    initial: {theta: -90, x: 12, z: 20}
    home: translate(3, -20, 20)
    hourly_cost: 25000
  crew-a:
    crew: 4
    hourly_cost: 4500
keep_out:
  office-zone: {box: [10, 7, 20], pose: "translate(22, -16, 10)", active: always}
tasks:
  - id: T-W-1-front
    component: W-1-front
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-1-back
    component: W-1-back
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-1-end
    component: W-1-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-W-1-far-end
    component: W-1-far-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
  - id: T-S-1-1
    component: S-1-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-1-end, T-W-1-far-end]
  - id: T-S-1-2
    component: S-1-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-1-end, T-W-1-far-end]
  - id: T-S-1-3
    component: S-1-3
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-1-end, T-W-1-far-end]
  - id: T-S-1-3-grout
    crew: crew-a
    duration: 60 min
    after: [T-S-1-3]
  - id: T-W-2-front
    component: W-2-front
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-1-front, T-W-1-back, T-W-1-end, T-W-1-far-end, T-S-1-1, T-S-1-2, T-S-1-3, T-S-1-3-grout]
  - id: T-W-2-back
    component: W-2-back
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-2-front]
  - id: T-W-2-end
    component: W-2-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-2-front]
  - id: T-W-2-far-end
    component: W-2-far-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-2-front]
  - id: T-S-2-1
    component: S-2-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-2-end, T-W-2-far-end]
  - id: T-S-2-2
    component: S-2-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-2-end, T-W-2-far-end]
  - id: T-S-2-3
    component: S-2-3
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-2-end, T-W-2-far-end]
  - id: T-S-2-3-grout
    crew: crew-a
    duration: 60 min
    after: [T-S-2-3]
  - id: T-W-3-front
    component: W-3-front
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-2-front, T-W-2-back, T-W-2-end, T-W-2-far-end, T-S-2-1, T-S-2-2, T-S-2-3, T-S-2-3-grout]
  - id: T-W-3-back
    component: W-3-back
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-3-front]
  - id: T-W-3-end
    component: W-3-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-3-front]
  - id: T-W-3-far-end
    component: W-3-far-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-3-front]
  - id: T-S-3-1
    component: S-3-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-3-end, T-W-3-far-end]
  - id: T-S-3-2
    component: S-3-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-3-end, T-W-3-far-end]
  - id: T-S-3-3
    component: S-3-3
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-3-end, T-W-3-far-end]
  - id: T-S-3-3-grout
    crew: crew-a
    duration: 60 min
    after: [T-S-3-3]
  - id: T-W-4-front
    component: W-4-front
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-3-front, T-W-3-back, T-W-3-end, T-W-3-far-end, T-S-3-1, T-S-3-2, T-S-3-3, T-S-3-3-grout]
  - id: T-W-4-back
    component: W-4-back
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-4-front]
  - id: T-W-4-end
    component: W-4-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-4-front]
  - id: T-W-4-far-end
    component: W-4-far-end
    robot: crane-1
    crew: crew-a
    connect: 3 min
    align: 2 min
    disconnect: 4 min
    after: [T-W-4-front]
  - id: T-S-4-1
    component: S-4-1
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-4-end, T-W-4-far-end]
  - id: T-S-4-2
    component: S-4-2
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-4-end, T-W-4-far-end]
  - id: T-S-4-3
    component: S-4-3
    robot: crane-1
    crew: crew-a
    connect: 2 min
    align: 1 min
    disconnect: 3 min
    after: [T-W-4-end, T-W-4-far-end]
  - id: T-S-4-3-grout
    crew: crew-a
    duration: 60 min
    after: [T-S-4-3]
