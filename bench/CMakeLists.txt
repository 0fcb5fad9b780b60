# Benchmarks: print figures, assert nothing.
