# Empty: comments only.
#
