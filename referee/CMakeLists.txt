# referee: filled in by its module
