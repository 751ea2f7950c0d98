# robot: filled in by its module
