# An unknown kind: refused by rubicon and by the schema.
include: [walls]
