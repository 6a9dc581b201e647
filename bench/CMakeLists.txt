# Benchmarks: built with the project, run by hand (see README), never timed in ctest.
