# Crew tasks whose order, lags and durations come from an MS Project schedule
# (docs/schedules.md): G-1 and G-2 are linked by name ("Do {task}"), G-3 keeps its own `after`,
# with a lag. tests/cli/schedule_cli_test.sh runs it.
plan: crews on a schedule
site: {ground: {size: [20, 20]}}
components: {}
agents:
  crew-a: {crew: 2, hourly_cost: 1000}
  crew-b: {crew: 1, hourly_cost: 1000}
schedule: {file: ../schedules/erection.xml, link: {by: name, pattern: "Do {task}"}}
tasks:
  - {id: G-1, crew: crew-a, duration: 1 h}
  - {id: G-2, crew: crew-b, duration: 1 h}
  - {id: G-3, crew: crew-a, duration: 1 h, after: [{task: G-1, lag: 30 min}]}
