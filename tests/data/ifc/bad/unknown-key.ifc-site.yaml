# An unknown key: refused by rubicon and by the schema.
colour: red
