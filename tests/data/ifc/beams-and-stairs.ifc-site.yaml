# A side file of `rubicon import ifc` (docs/import.md, "The side file"): the lift units a tower
# crane sets in the buildingSMART Duplex (tests/data/ifc/SOURCE.md), whose slabs and brick walls
# are cast in place and far past any crane's chart.
include: [beam, stair]
