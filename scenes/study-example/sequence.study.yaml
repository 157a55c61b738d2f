# An example study of sequences (docs/studies.md, "Sequences"): the one-story building erected
# farthest piece first or along the building (two plans of the demonstration-building generator,
# `--order`), each with an erection crew of 3 or 6: 4 variants.
study: sequence
axes:
  - path: base
    name: sequence
    values: [building.plan.yaml, building-along.plan.yaml]
  - path: agents.crew-a.crew
    name: crew
    values: [3, 6]
collect: [makespan, cost, rejected, waits, utilisation]
