# worldsim: filled in by its module
