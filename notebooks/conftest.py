# The notebook sources and their build/timing scripts are not tests and must not be
# imported by --doctest-modules (importing a source would run the whole notebook).
collect_ignore_glob = ["_src/*"]
