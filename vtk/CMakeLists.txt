# The VTK module (preconvolved rendering, SLF painting) arrives with its issue.
