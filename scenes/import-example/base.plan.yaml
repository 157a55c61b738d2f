# The site, the crane and the crew of the import example (docs/import.md): a base plan for
# `rubicon import csv`, whose components and tasks come from components.csv. It is a task plan of
# its own, with none of either, and `rubicon validate` checks it as one.
plan: import-example
description: A four-storey block of precast walls and hollow-core slabs, imported from a components table.
currency: JPY
site:
  ground: {size: [60, 60], centre: [3, -6]}
  obstacles:
    foundation: {kind: site, box: [6, 6, 0.2], pose: "translate(3, 3, 0.1)", density: 2400 kg/m3}
    truck-1: {kind: site, box: [12, 2.5, 1.2], pose: "translate(3, -20, 0.6)"}
    site-office: {kind: site, box: [6, 3, 3], pose: "translate(22, -16, 1.5)"}
components: {}
agents:
  crane-1:
    robot: ../../robots/tower-crane.robot.yaml
    behaviour: ../../behaviours/tower-crane.site.motion
    placement: "translate(3, -8, 0)"
    configure: {height: 30 m, jib: 30 m}
    initial: {theta: -90, x: 12, z: 20}
    home: "translate(3, -20, 20)"
    hourly_cost: 25000
  crew-a:
    crew: 4
    hourly_cost: 4500
keep_out:
  office-zone: {box: [10, 7, 20], pose: "translate(22, -16, 10)", active: always}
tasks: []
