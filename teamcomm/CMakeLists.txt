# teamcomm: filled in by its module
