"""Post-processing of Dilatant runs: parameter files, statistics, measured
data. Put the repository's python/ directory on the path (PYTHONPATH, or as
the drivers in benchmarks/ do) and import the modules."""
