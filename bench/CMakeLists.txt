# bench: filled in later
