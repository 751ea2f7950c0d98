# launch: filled in by its module
