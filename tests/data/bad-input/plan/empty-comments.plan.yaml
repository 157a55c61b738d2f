# Empty: a file of comments and blank lines only.

# nothing else
