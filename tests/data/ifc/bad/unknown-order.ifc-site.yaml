# An order rule that does not exist.
order: random
