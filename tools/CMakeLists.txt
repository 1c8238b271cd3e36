# the cndt command (issue 4)
